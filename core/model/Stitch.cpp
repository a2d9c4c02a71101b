#include "model/Stitch.h"

#include <algorithm>
#include <numeric>

namespace catenary {

std::vector<double> supportPositions(const SectionSpec& section) {
    std::vector<double> x{section.start};
    for (const double length : section.spanLengths) {
        x.push_back(x.back() + length);
    }
    return x;
}

const WireSpec* sectionMessenger(const SectionSpec& section) {
    for (const WireSpec& wire : section.wires) {
        if (wire.role == WireRole::Messenger) {
            return &wire;
        }
    }
    return nullptr;
}

std::vector<int> stitchedSupports(const SectionSpec& section, const WireSpec& stitch) {
    if (!stitch.stitchSupports.empty()) {
        return stitch.stitchSupports;
    }
    const int supports = static_cast<int>(section.spanLengths.size()) + 1;
    std::vector<int> inner(static_cast<std::size_t>(std::max(0, supports - 2)));
    std::iota(inner.begin(), inner.end(), 1);
    return inner;
}

namespace {

bool nearLeft(const SectionSpec& section, int span, double position) {
    return position <= 0.5 * section.spanLengths[static_cast<std::size_t>(span)];
}

} // namespace

std::optional<int> stitchSupportOf(const SectionSpec& section, const WireSpec& stitch, int span, double position) {
    const int support = nearLeft(section, span, position) ? span : span + 1;
    const std::vector<int> stitched = stitchedSupports(section, stitch);
    if (std::find(stitched.begin(), stitched.end(), support) == stitched.end()) {
        return std::nullopt;
    }
    return support;
}

double distanceFromSupport(const SectionSpec& section, int span, double position) {
    const double length = section.spanLengths[static_cast<std::size_t>(span)];
    return nearLeft(section, span, position) ? position : length - position;
}

} // namespace catenary
