#include "fem/MeshSize.h"

#include "model/DiscretizationRule.h"
#include "model/Stitch.h"

#include "io/ModelError.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

namespace catenary {

namespace {

constexpr double kMergeTolerance = 1e-9; // m, as in buildMesh

// Nodes of one wire: supports and dropper points as break points, each gap cut into pieces no
// longer than h (the rule of buildMesh).
double wireNodes(std::vector<double> breaks, double h) {
    std::sort(breaks.begin(), breaks.end());
    double nodes = 1.0;
    double last = breaks.front();
    for (std::size_t i = 1; i < breaks.size(); ++i) {
        const double gap = breaks[i] - last;
        if (gap <= kMergeTolerance) {
            continue;
        }
        nodes += std::max(1.0, std::ceil(gap / h - 1e-9));
        last = breaks[i];
    }
    return nodes;
}

bool appliesTo(const DropperSpec& d, std::size_t span) {
    return d.spans.empty() || std::find(d.spans.begin(), d.spans.end(), static_cast<int>(span)) != d.spans.end();
}

const WireSpec* wireNamed(const SectionSpec& section, const std::string& name) {
    for (const WireSpec& w : section.wires) {
        if (w.name == name) {
            return &w;
        }
    }
    return nullptr;
}

// The droppers a pattern hangs (on a stitch wire: only beside supports with a stitch wire).
double droppersOf(const SectionSpec& section, const DropperSpec& d) {
    const WireSpec* upper = wireNamed(section, d.upperWire);
    double count = 0.0;
    for (std::size_t span = 0; span < section.spanLengths.size(); ++span) {
        for (std::size_t k = 0; appliesTo(d, span) && k < d.positions.size(); ++k) {
            const bool hung = !upper || upper->role != WireRole::Stitch ||
                              stitchSupportOf(section, *upper, static_cast<int>(span), d.positions[k]).has_value();
            count += hung ? 1.0 : 0.0;
        }
    }
    return count;
}

// The clamps of the section's stitch wires are nodes of the messenger.
void addStitchClamps(const SectionSpec& section, std::vector<double>& breaks) {
    const std::vector<double> supportX = supportPositions(section);
    for (const WireSpec& w : section.wires) {
        if (w.role != WireRole::Stitch) {
            continue;
        }
        const double half = 0.5 * w.stitchLength.value_or(0.0);
        for (const int k : stitchedSupports(section, w)) {
            breaks.push_back(supportX[static_cast<std::size_t>(k)] - half);
            breaks.push_back(supportX[static_cast<std::size_t>(k)] + half);
        }
    }
}

// One wire per stitched support: its inner nodes (its ends are the messenger's) and segments.
void countStitchWires(const Model& model, const SectionSpec& section, const WireSpec& stitch,
                      const std::vector<double>& supportX, MeshSize& size) {
    const double half = 0.5 * stitch.stitchLength.value_or(0.0);
    for (const int k : stitchedSupports(section, stitch)) {
        const double xs = supportX[static_cast<std::size_t>(k)];
        std::vector<double> breaks{xs - half, xs, xs + half};
        for (const DropperSpec& d : section.droppers) {
            for (std::size_t span = 0; d.upperWire == stitch.name && span < section.spanLengths.size(); ++span) {
                for (std::size_t q = 0; appliesTo(d, span) && q < d.positions.size(); ++q) {
                    const double x = supportX[span] + d.positions[q];
                    if (stitchSupportOf(section, stitch, static_cast<int>(span), d.positions[q]) == k) {
                        breaks.push_back(x);
                    }
                }
            }
        }
        const double nodes = wireNodes(std::move(breaks), elementLength(model));
        size.nodes += nodes - 2.0;
        size.elements += nodes - 1.0;
    }
}

double sectionEnd(const SectionSpec& section) {
    return std::accumulate(section.spanLengths.begin(), section.spanLengths.end(), section.start);
}

void countSection(const Model& model, const SectionSpec& section, MeshSize& size) {
    std::vector<double> supportX{section.start};
    for (double length : section.spanLengths) {
        supportX.push_back(supportX.back() + length);
    }
    const double spans = static_cast<double>(section.spanLengths.size());
    for (const WireSpec& wire : section.wires) {
        if (wire.role == WireRole::Stitch) {
            countStitchWires(model, section, wire, supportX, size);
            continue;
        }
        std::vector<double> breaks = supportX;
        for (const DropperSpec& d : section.droppers) {
            if (d.upperWire != wire.name && d.lowerWire != wire.name) {
                continue;
            }
            for (std::size_t span = 0; span < section.spanLengths.size(); ++span) {
                const bool applies = d.spans.empty() || std::find(d.spans.begin(), d.spans.end(),
                                                                  static_cast<int>(span)) != d.spans.end();
                for (std::size_t k = 0; applies && k < d.positions.size(); ++k) {
                    breaks.push_back(supportX[span] + d.positions[k]);
                }
            }
        }
        if (wire.role == WireRole::Messenger) {
            addStitchClamps(section, breaks);
        }
        const double nodes = wireNodes(std::move(breaks), elementLength(model));
        size.nodes += nodes;
        size.elements += nodes - 1.0;
        size.contactWires += wire.role == WireRole::Contact ? 1 : 0;
        // truss members at the supports of this wire, fixed nodes at fixed supports
        const SupportSpec* intermediate = &section.ends;
        for (const WireSupportSpec& entry : section.supports) {
            intermediate = entry.wire == wire.name ? &entry.support : intermediate;
        }
        const bool listed = intermediate != &section.ends;
        const SupportSpec fixed;
        const SupportSpec& inner = listed ? *intermediate : fixed;
        size.elements += 2.0 * static_cast<double>(section.ends.members.size()) +
                         (spans - 1.0) * static_cast<double>(inner.members.size());
        size.fixedNodes += (section.ends.kind == SupportKind::Fixed ? 2.0 : 0.0) +
                           (inner.kind == SupportKind::Fixed ? spans - 1.0 : 0.0);
    }
    for (const DropperSpec& d : section.droppers) {
        size.droppers += droppersOf(section, d);
    }
}

} // namespace

MeshSize estimateMeshSize(const Model& model) {
    MeshSize size;
    for (const SectionSpec& section : model.sections) {
        countSection(model, section, size);
    }
    size.elements += size.droppers;
    // Wires side by side: those of all sections overlapping a section (overlaps, parallel tracks).
    for (const SectionSpec& a : model.sections) {
        int wires = 0;
        for (const SectionSpec& b : model.sections) {
            if (b.start <= sectionEnd(a) && a.start <= sectionEnd(b)) {
                wires +=
                    static_cast<int>(b.wires.size()); // a stitch wire lies beside the messenger at its support
            }
        }
        size.parallelWires = std::max(size.parallelWires, wires);
    }
    return size;
}

void checkMeshSize(const Model& model) {
    const double nodes = estimateMeshSize(model).nodes;
    if (!(nodes <= kMaxMeshNodes)) {
        char text[256];
        std::snprintf(
            text, sizeof text,
            "%g m gives a mesh of about %.3g nodes, more than the limit of %.3g (use longer elements)",
            elementLength(model), nodes, kMaxMeshNodes);
        throw ModelError(model.discretization.accuracy ? "/discretization/accuracy" : "/discretization/max_element_length_m",
                         text);
    }
}

} // namespace catenary
