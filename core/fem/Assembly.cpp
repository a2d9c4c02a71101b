#include "fem/Assembly.h"

#include <algorithm>
#include <cmath>

namespace catenary {

DofMap numberDofs(const Mesh& mesh, const std::vector<std::array<bool, 3>>& fixed) {
    DofMap map;
    map.index.resize(mesh.nodes.size());
    int next = 0;
    for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
        for (int c = 0; c < 3; ++c) {
            map.index[n][static_cast<std::size_t>(c)] = fixed[n][static_cast<std::size_t>(c)] ? -1 : next++;
        }
    }
    map.count = next;
    int kd = 0;
    auto span = [&](int a, int b) {
        int lo = next, hi = -1;
        for (int node : {a, b}) {
            if (node < 0) {
                continue;
            }
            for (int c = 0; c < 3; ++c) {
                const int d = map.index[static_cast<std::size_t>(node)][static_cast<std::size_t>(c)];
                if (d >= 0) {
                    lo = std::min(lo, d);
                    hi = std::max(hi, d);
                }
            }
        }
        if (hi >= lo) {
            kd = std::max(kd, hi - lo);
        }
    };
    for (const MeshElement& e : mesh.elements) {
        span(e.node1, e.node2);
    }
    // Consecutive wire nodes also couple through bending (three-node stencils).
    for (const MeshWire& w : mesh.wires) {
        for (std::size_t i = 0; i + 2 < w.nodes.size(); ++i) {
            span(w.nodes[i], w.nodes[i + 2]);
        }
    }
    map.bandwidth = kd;
    return map;
}

LinkState linkState(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2, double restLength, double axialStiffness,
                    bool tensionOnly) {
    LinkState s;
    const Eigen::Vector3d d = x2 - x1;
    s.length = d.norm();
    if (s.length > 0.0) {
        s.direction = d / s.length;
    }
    s.force = axialStiffness * (s.length - restLength) / restLength;
    if (tensionOnly && s.force < 0.0) {
        s.force = 0.0;
        s.slack = true;
    }
    return s;
}

Eigen::Matrix3d linkTangent(const LinkState& state, double restLength, double axialStiffness) {
    if (state.slack) {
        return Eigen::Matrix3d::Zero();
    }
    const Eigen::Matrix3d eet = state.direction * state.direction.transpose();
    return (axialStiffness / restLength) * eet + (state.force / state.length) * (Eigen::Matrix3d::Identity() - eet);
}

void addLinkBlock(BandMatrix& A, const DofMap& dofs, int node1, int node2, const Eigen::Matrix3d& k, double scale) {
    const int nodes[2] = {node1, node2};
    for (int a = 0; a < 2; ++a) {
        if (nodes[a] < 0) {
            continue;
        }
        for (int b = a; b < 2; ++b) {
            if (nodes[b] < 0) {
                continue;
            }
            const double sign = (a == b) ? scale : -scale;
            for (int i = 0; i < 3; ++i) {
                const int di = dofs.dof(nodes[a], i);
                if (di < 0) {
                    continue;
                }
                for (int j = 0; j < 3; ++j) {
                    const int dj = dofs.dof(nodes[b], j);
                    if (dj < 0) {
                        continue;
                    }
                    // Diagonal node blocks: add only the upper triangle of the 3x3 block once.
                    if (a == b && dj < di) {
                        continue;
                    }
                    A.add(di, dj, sign * k(i, j));
                }
            }
        }
    }
}

} // namespace catenary
