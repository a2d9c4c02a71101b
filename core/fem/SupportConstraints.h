#pragma once
// Which DOF slots the supports hold, shared by the static and the dynamic analysis. Both hold
// every direction at fixed supports, the lateral direction at spring supports and nothing at
// truss supports (their members hold the node). They differ in what the caller asks for:
// the static design phase holds spring supports vertically at their design height, the
// dynamic model drops whole directions (vertical plane: y, transverse formulation: x).

#include "fem/Mesh.h"

#include <array>
#include <vector>

namespace catenary {

struct SupportRules {
    bool springsHeldVertically = false; // static design phase
    bool dropLateral = false;           // every y slot held (dynamics, plane: vertical)
    bool dropAlongTrack = false;        // every x slot held (dynamics, formulation: transverse)
};

// fixed[node][c]: slot c (x, y, z) of the node is held; the input of numberDofs.
std::vector<std::array<bool, 3>> supportConstraints(const Mesh& mesh, const SupportRules& rules);

} // namespace catenary
