#pragma once
// DOF numbering, the link element (ideally flexible cable segment, dropper, truss member) and
// the assembly of banded system matrices.

#include "fem/BandMatrix.h"
#include "fem/Mesh.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace catenary {

// Three slots (x, y, z) per node; a slot holds its equation number or -1 (fixed or not modelled).
struct DofMap {
    std::vector<std::array<int, 3>> index;
    int count = 0;
    int bandwidth = 0; // superdiagonals of the assembled matrices

    int dof(int node, int component) const { return index[static_cast<std::size_t>(node)][static_cast<std::size_t>(component)]; }
};

// `fixed[node][c]` marks constrained slots. Numbers the free slots node by node (nodes are
// already ordered along the track) and computes the bandwidth from the elements.
DofMap numberDofs(const Mesh& mesh, const std::vector<std::array<bool, 3>>& fixed);

// State of a link element between two points.
struct LinkState {
    double length = 0.0;                       // m, current length l
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX(); // unit vector from end 1 to end 2
    double force = 0.0;                        // N, axial force (tension positive)
    bool slack = false;                        // tension-only link shorter than its rest length
};

LinkState linkState(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2, double restLength, double axialStiffness,
                    bool tensionOnly);

// Tangent stiffness block k (3x3) of a link: the element matrix is [k -k; -k k].
// k = EA/l0 e e^T + N/l (I - e e^T); zero for a slack link.
Eigen::Matrix3d linkTangent(const LinkState& state, double restLength, double axialStiffness);

// Adds the 6x6 block [k -k; -k k] of a two-node element (node2 = -1: a fixed anchor) to A.
void addLinkBlock(BandMatrix& A, const DofMap& dofs, int node1, int node2, const Eigen::Matrix3d& k, double scale = 1.0);

// Position of element end 2 (node or anchor).
inline Eigen::Vector3d secondEnd(const MeshElement& e, const std::vector<Eigen::Vector3d>& positions) {
    return e.node2 >= 0 ? positions[static_cast<std::size_t>(e.node2)] : e.anchor;
}

} // namespace catenary
