#pragma once
// Where the stitch wires of a section hang, and which stitch wire a dropper hung from one
// belongs to: one home for the mesh, the size estimate and the validation.
//
// A stitch wire (role Stitch) is a short wire around a support, clamped to the section's
// messenger at half its length on either side of the support and free at the support itself.
// A dropper pattern whose upper wire is a stitch wire gives its positions from the left support
// of each span, like every pattern; each position belongs to the stitch wire of the nearer
// support of that span, and is hung only where that support carries a stitch wire.

#include "model/Model.h"

#include <optional>
#include <vector>

namespace catenary {

// m, x of every support of the section, in order (0 = first end).
std::vector<double> supportPositions(const SectionSpec& section);

// The section's messenger, or nullptr.
const WireSpec* sectionMessenger(const SectionSpec& section);

// The supports carrying the stitch wire: its stitch_supports, or every intermediate support.
std::vector<int> stitchedSupports(const SectionSpec& section, const WireSpec& stitch);

// The support whose stitch wire carries a dropper at `position` m from the left support of
// `span`: the nearer support of the span (the left one at mid-span), or nullopt where that
// support carries no stitch wire.
std::optional<int> stitchSupportOf(const SectionSpec& section, const WireSpec& stitch, int span, double position);

// m, the distance of that dropper from its support.
double distanceFromSupport(const SectionSpec& section, int span, double position);

} // namespace catenary

namespace catenary {

// A stitch wire to add to a section: BzII 35 at 2.8 kN (Bane NOR System 25, source H; mass
// derived from the section, L; EA assumed, U), 18 m long where every span is at least 55 m and
// 14 m otherwise (the Re 250 / Re 330 rule, L), never longer than the shortest span.
struct StitchDesign {
    double length = 18.0;       // m
    double tension = 2800.0;    // N
    double massPerLength = 0.31; // kg/m
    double axialStiffness = 3.5e6; // N
};
StitchDesign defaultStitchDesign(const SectionSpec& section);

// Adds a stitch wire (at every intermediate support) to a section with a messenger and none, and
// hangs from it the messenger's droppers that lie on it; the dropper patterns are split by span
// where needed, so every dropper stays where it was. Returns the new wire's name. Throws
// std::invalid_argument when the section has no messenger or already a stitch wire.
std::string addStitchWire(SectionSpec& section, const StitchDesign& design);

// Removes the section's stitch wire and hangs the droppers that were on it from the messenger
// (the droppers beside supports without a stitch wire, which were not hung, go). No-op without one.
void removeStitchWire(SectionSpec& section);

} // namespace catenary
