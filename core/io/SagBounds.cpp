#include "io/ModelError.h"
#include "io/RunBounds.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace catenary {

namespace {

const WireSpec* findWire(const SectionSpec& section, const std::string& name) {
    for (const WireSpec& wire : section.wires) {
        if (wire.name == name) {
            return &wire;
        }
    }
    return nullptr;
}

// m above rail at the supports, with the role defaults of docs/model-format.md.
double heightOf(const SectionSpec& section, const WireSpec& wire) {
    if (wire.heightAtSupports) {
        return *wire.heightAtSupports;
    }
    return wire.role == WireRole::Contact || wire.role == WireRole::Auxiliary
               ? section.contactHeight
               : section.contactHeight + section.encumbrance;
}

bool appliesTo(const DropperSpec& d, std::size_t span) {
    return d.spans.empty() ||
           std::find(d.spans.begin(), d.spans.end(), static_cast<int>(span)) != d.spans.end();
}

// m, the longest length of the wire between two points that hold it: supports, and the
// droppers it hangs from.
double longestFreeLength(const SectionSpec& section, const WireSpec& wire) {
    double longest = 0.0;
    for (std::size_t span = 0; span < section.spanLengths.size(); ++span) {
        const double length = section.spanLengths[span];
        std::vector<double> points{0.0, length};
        for (const DropperSpec& d : section.droppers) {
            if (d.lowerWire == wire.name && appliesTo(d, span)) {
                points.insert(points.end(), d.positions.begin(), d.positions.end());
            }
        }
        std::sort(points.begin(), points.end());
        for (std::size_t i = 1; i < points.size(); ++i) {
            longest = std::max(longest, points[i] - points[i - 1]);
        }
    }
    return longest;
}

// N/m, the wire's own weight and that of the wires hanging from it through droppers.
double carriedWeight(const Model& model, const SectionSpec& section, const WireSpec& wire) {
    double mass = wire.massPerLength; // kg/m
    std::vector<std::string> carried;
    for (const DropperSpec& d : section.droppers) {
        const WireSpec* lower = findWire(section, d.lowerWire);
        if (d.upperWire == wire.name && lower &&
            std::find(carried.begin(), carried.end(), lower->name) == carried.end()) {
            carried.push_back(lower->name);
            mass += lower->massPerLength;
        }
    }
    return mass * model.gravity;
}

} // namespace

void checkWireSag(const Model& model) {
    if (!(model.gravity > 0.0)) {
        return;
    }
    for (std::size_t s = 0; s < model.sections.size(); ++s) {
        const SectionSpec& section = model.sections[s];
        for (std::size_t w = 0; w < section.wires.size(); ++w) {
            const WireSpec& wire = section.wires[w];
            const double weight = carriedWeight(model, section, wire); // N/m
            const double free = longestFreeLength(section, wire);      // m
            const double height = heightOf(section, wire);             // m
            const double sag = weight * free * free / (8.0 * wire.tension);
            if (sag < height) {
                continue;
            }
            char text[400];
            std::snprintf(
                text, sizeof text,
                "%g N cannot hold wire '%s' above the rail: under %.4g N/m (its weight and the wires "
                "it carries, gravity_m_per_s2 = %g) it would sag about %.3g m over a free length of "
                "%.4g m, more than its height of %.4g m (the tension must exceed %.3g N)",
                wire.tension, wire.name.c_str(), weight, model.gravity, sag, free, height,
                weight * free * free / (8.0 * height));
            throw ModelError("/sections/" + std::to_string(s) + "/wires/" + std::to_string(w) + "/tension_N",
                             text);
        }
    }
}

} // namespace catenary
