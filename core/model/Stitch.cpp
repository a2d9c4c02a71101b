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

#include <map>
#include <stdexcept>

namespace catenary {

StitchDesign defaultStitchDesign(const SectionSpec& section) {
    StitchDesign design;
    const double shortest = section.spanLengths.empty()
                                ? 0.0
                                : *std::min_element(section.spanLengths.begin(), section.spanLengths.end());
    design.length = std::min(shortest >= 55.0 ? 18.0 : 14.0, shortest);
    return design;
}

namespace {

std::vector<int> spansOf(const SectionSpec& section, const DropperSpec& d) {
    if (!d.spans.empty()) {
        return d.spans;
    }
    std::vector<int> all(section.spanLengths.size());
    std::iota(all.begin(), all.end(), 0);
    return all;
}

// Rebuilds the dropper patterns with each dropper's upper wire chosen per span by `upperOf`
// (an empty name: the dropper goes), splitting a pattern by span where its droppers part.
template <class UpperOf> void rehang(SectionSpec& section, UpperOf upperOf) {
    std::vector<DropperSpec> patterns;
    const int spanCount = static_cast<int>(section.spanLengths.size());
    for (const DropperSpec& d : section.droppers) {
        std::vector<std::pair<std::string, std::vector<int>>> keys; // in order of first use
        std::vector<std::vector<double>> positions;
        for (const double p : d.positions) {
            std::map<std::string, std::vector<int>> spansByUpper;
            for (const int span : spansOf(section, d)) {
                const std::string upper = upperOf(d, span, p);
                if (!upper.empty()) {
                    spansByUpper[upper].push_back(span);
                }
            }
            for (auto& [upper, spans] : spansByUpper) {
                if (static_cast<int>(spans.size()) == spanCount) {
                    spans.clear(); // all spans
                }
                const std::pair<std::string, std::vector<int>> key{upper, spans};
                const auto it = std::find(keys.begin(), keys.end(), key);
                if (it == keys.end()) {
                    keys.push_back(key);
                    positions.push_back({p});
                } else {
                    positions[static_cast<std::size_t>(it - keys.begin())].push_back(p);
                }
            }
        }
        for (std::size_t k = 0; k < keys.size(); ++k) {
            DropperSpec pattern = d;
            pattern.upperWire = keys[k].first;
            pattern.spans = keys[k].second;
            pattern.positions = positions[k];
            patterns.push_back(std::move(pattern));
        }
    }
    section.droppers = std::move(patterns);
}

const WireSpec* stitchOf(const SectionSpec& section) {
    for (const WireSpec& w : section.wires) {
        if (w.role == WireRole::Stitch) {
            return &w;
        }
    }
    return nullptr;
}

} // namespace

std::string addStitchWire(SectionSpec& section, const StitchDesign& design) {
    const WireSpec* messenger = sectionMessenger(section);
    if (!messenger) {
        throw std::invalid_argument("section '" + section.name + "' has no messenger to clamp a stitch wire to");
    }
    if (stitchOf(section)) {
        throw std::invalid_argument("section '" + section.name + "' already has a stitch wire");
    }
    WireSpec stitch;
    stitch.name = "SW";
    for (int k = 2; std::any_of(section.wires.begin(), section.wires.end(),
                                [&](const WireSpec& w) { return w.name == stitch.name; });
         ++k) {
        stitch.name = "SW" + std::to_string(k);
    }
    stitch.role = WireRole::Stitch;
    stitch.tension = design.tension;
    stitch.massPerLength = design.massPerLength;
    stitch.axialStiffness = design.axialStiffness;
    stitch.stitchLength = design.length;
    const std::string messengerName = messenger->name;
    section.wires.push_back(stitch);
    const WireSpec& added = section.wires.back();
    const double half = 0.5 * design.length;
    constexpr double kClampClearance = 0.01; // m: a dropper this close to a clamp stays on the messenger
    rehang(section, [&](const DropperSpec& d, int span, double p) {
        const bool onStitch = d.upperWire == messengerName && stitchSupportOf(section, added, span, p) &&
                              distanceFromSupport(section, span, p) < half - kClampClearance;
        return onStitch ? added.name : d.upperWire;
    });
    return added.name;
}

void removeStitchWire(SectionSpec& section) {
    const WireSpec* stitch = stitchOf(section);
    const WireSpec* messenger = sectionMessenger(section);
    if (!stitch || !messenger) {
        return;
    }
    const WireSpec stitchCopy = *stitch;
    const std::string messengerName = messenger->name;
    rehang(section, [&](const DropperSpec& d, int span, double p) {
        if (d.upperWire != stitchCopy.name) {
            return d.upperWire;
        }
        return stitchSupportOf(section, stitchCopy, span, p) ? messengerName : std::string();
    });
    section.wires.erase(std::find_if(section.wires.begin(), section.wires.end(),
                                     [&](const WireSpec& w) { return w.name == stitchCopy.name; }));
}

} // namespace catenary
