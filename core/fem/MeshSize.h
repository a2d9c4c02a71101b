#pragma once
// The size of a model's mesh counted from the model alone, without building it: the work
// estimate (run/WorkEstimate) and buildMesh use it before anything large is allocated.

#include "model/Model.h"

namespace catenary {

// Nodes beyond which buildMesh refuses a model (the mesh alone would hold gigabytes; no contact
// line needs more than a few hundred thousand nodes).
inline constexpr double kMaxMeshNodes = 1e7;

struct MeshSize {
    double nodes = 0.0;    // as buildMesh creates them
    double elements = 0.0; // wire segments, droppers and truss members
    double droppers = 0.0;
    double fixedNodes = 0.0; // nodes held by fixed supports (no DOFs)
    int parallelWires = 0;   // most wires side by side at one x (sets the bandwidth)
    int contactWires = 0;
};

// Counts in double precision, so that absurd inputs (an element length of 1e-9 m) give a large
// finite number instead of an overflow. Expects the single fields to be checked.
MeshSize estimateMeshSize(const Model& model);

// Throws ModelError at /discretization/max_element_length_m when the mesh would have more
// than kMaxMeshNodes nodes.
void checkMeshSize(const Model& model);

} // namespace catenary
