#include "dynamics/LinearSystem.h"

#include "fem/SupportConstraints.h"

namespace catenary {

using Eigen::Matrix3d;

std::vector<std::array<bool, 3>> dynamicConstraints(const Model& model, const Mesh& mesh) {
    SupportRules rules;
    rules.dropLateral = model.dynamics.plane == Plane::Vertical;
    rules.dropAlongTrack = model.dynamics.formulation == Formulation::Transverse;
    return supportConstraints(mesh, rules);
}

LinearSystem::LinearSystem(const Model& model, const Mesh& mesh, const StaticResult& statics)
    : m_dofs(numberDofs(mesh, dynamicConstraints(model, mesh))) {
    if (model.damping.model == DampingModel::Rayleigh) {
        m_alphaR = model.damping.alpha;
        m_betaR = model.damping.beta;
    }
    assembleElements(model, mesh, statics);
    // M couples only neighbours on a wire: its own band is about half of K's, and every step
    // streams it once (docs/performance.md).
    m_M = m_M.narrowed(m_M.occupiedBandwidth());
    addBending(mesh, statics);
    addSupportSprings(mesh);
}

void LinearSystem::addNodalDiagonal(BandMatrix& mat, int node, double value) const {
    for (int k = 0; k < 3; ++k) {
        const int d = m_dofs.dof(node, k);
        if (d >= 0) {
            mat.add(d, d, value);
        }
    }
}

void LinearSystem::assembleElements(const Model& model, const Mesh& mesh, const StaticResult& statics) {
    const int n = m_dofs.count;
    const bool lumped = model.discretization.mass == MassMatrix::Lumped;
    m_M = BandMatrix(n, lumped ? 0 : m_dofs.bandwidth);
    m_K = BandMatrix(n, m_dofs.bandwidth);
    m_C.assign(static_cast<std::size_t>(n), 0.0);
    const bool viscous = model.damping.model == DampingModel::Viscous;
    const bool transverse = model.dynamics.formulation == Formulation::Transverse;
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
        addNodalDiagonal(m_M, static_cast<int>(i), mesh.nodes[i].lumpedMass);
    }
    const auto& x = statics.positions;
    for (const MeshElement& e : mesh.elements) {
        const double mass = e.massPerLength * e.designLength; // kg
        const LinkState s = linkState(x[static_cast<std::size_t>(e.node1)], secondEnd(e, x), e.restLength,
                                      e.axialStiffness, e.tensionOnly);
        // Transverse formulation: a wire segment is a string, N/l in y and z. Its axial term
        // EA/l0 e e^T would, without the DOFs along the track that relax it, stiffen every
        // sloped segment by EA sin^2(theta)/l0 (docs/theory.md).
        const bool string = transverse && e.kind == ElementKind::WireSegment;
        const Matrix3d k = string ? Matrix3d(std::max(0.0, s.force) / s.length * Matrix3d::Identity())
                                  : linkTangent(s, e.restLength, e.axialStiffness);
        switch (e.kind) {
        case ElementKind::WireSegment: {
            const double rate = viscous ? mesh.wires[static_cast<std::size_t>(e.owner)].spec->viscousDamping : 0.0;
            addWireSegment(e, k, model.discretization.mass, viscous, rate);
            break;
        }
        case ElementKind::Dropper: {
            addNodalDiagonal(m_M, e.node1, 0.5 * mass);
            addNodalDiagonal(m_M, e.node2, 0.5 * mass);
            DropperLink d;
            d.node1 = e.node1;
            d.node2 = e.node2;
            d.direction = s.direction;
            d.staticForce = s.force;
            d.axialStiffness = e.axialStiffness / e.restLength;
            // A dropper slack at rest gets the tangent it will have once taut again.
            d.block = s.slack ? linkTangent(LinkState{s.length, s.direction, 0.0, false}, e.restLength,
                                            e.axialStiffness)
                              : k;
            d.slackAtRest = s.slack;
            m_droppers.push_back(d);
            if (!d.slackAtRest) {
                addLinkBlock(m_K, m_dofs, d.node1, d.node2, d.block);
            }
            break;
        }
        case ElementKind::TrussMember:
            addNodalDiagonal(m_M, e.node1, 0.5 * mass);
            addLinkBlock(m_K, m_dofs, e.node1, -1, k);
            break;
        }
    }
}

// viscousRate (1/s) acts on the segment's lumped mass.
// The element mass matrix is m [[d, o], [o, d]] per direction: consistent d = 1/3, o = 1/6;
// lumped 1/2, 0; averaged their mean, 5/12, 1/12.
void LinearSystem::addWireSegment(const MeshElement& e, const Matrix3d& k, MassMatrix kind, bool viscous,
                                  double viscousRate) {
    const double mass = e.massPerLength * e.designLength; // kg
    // Written as m / 3, m / 6 and 0.5 m, not 0.5 - 1/6: the consistent and lumped entries stay
    // bit for bit what they were before the averaged mass existed.
    const double diagonal = kind == MassMatrix::Lumped     ? 0.5 * mass
                            : kind == MassMatrix::Averaged ? 5.0 * mass / 12.0
                                                           : mass / 3.0;
    const double off = kind == MassMatrix::Lumped ? 0.0 : kind == MassMatrix::Averaged ? mass / 12.0 : mass / 6.0;
    for (int comp = 0; comp < 3; ++comp) {
        const int d1 = m_dofs.dof(e.node1, comp), d2 = m_dofs.dof(e.node2, comp);
        if (d1 >= 0) {
            m_M.add(d1, d1, diagonal);
        }
        if (d2 >= 0) {
            m_M.add(d2, d2, diagonal);
        }
        if (off > 0.0 && d1 >= 0 && d2 >= 0) {
            m_M.add(d1, d2, off);
        }
    }
    addLinkBlock(m_K, m_dofs, e.node1, e.node2, k);
    if (!viscous) {
        return;
    }
    for (int node : {e.node1, e.node2}) {
        for (int comp = 0; comp < 3; ++comp) {
            const int d = m_dofs.dof(node, comp);
            if (d >= 0) {
                m_C[static_cast<std::size_t>(d)] += viscousRate * 0.5 * mass;
            }
        }
    }
}

// Bending stiffness EI of a wire, rotation-free: the curvature at each inner node is the
// second difference of the transverse displacement, kappa = b . (w_prev, w, w_next) with
// b = 2/(h1+h2) (1/h1, -(1/h1+1/h2), 1/h2), and the bending energy EI kappa^2 (h1+h2)/4
// adds EI (h1+h2)/2 b b^T to K in both transverse directions. This keeps the band of K.
void LinearSystem::addBending(const Mesh& mesh, const StaticResult& statics) {
    const auto& x = statics.positions;
    for (const MeshWire& w : mesh.wires) {
        const double ei = w.spec->bendingStiffness; // N m^2
        if (ei <= 0.0) {
            continue;
        }
        for (std::size_t i = 1; i + 1 < w.nodes.size(); ++i) {
            const int nodes[3] = {w.nodes[i - 1], w.nodes[i], w.nodes[i + 1]};
            const double h1 = x[static_cast<std::size_t>(nodes[1])].x() - x[static_cast<std::size_t>(nodes[0])].x();
            const double h2 = x[static_cast<std::size_t>(nodes[2])].x() - x[static_cast<std::size_t>(nodes[1])].x();
            const double scale = 2.0 / (h1 + h2);
            const double b[3] = {scale / h1, -scale * (1.0 / h1 + 1.0 / h2), scale / h2};
            const double weight = ei * 0.5 * (h1 + h2);
            for (int comp : {1, 2}) {
                for (int a = 0; a < 3; ++a) {
                    const int da = m_dofs.dof(nodes[a], comp);
                    for (int c2 = a; c2 < 3 && da >= 0; ++c2) {
                        const int db = m_dofs.dof(nodes[c2], comp);
                        if (db >= 0) {
                            m_K.add(da, db, weight * b[a] * b[c2]);
                        }
                    }
                }
            }
        }
    }
}

// Spring supports: visco-elastic vertically.
void LinearSystem::addSupportSprings(const Mesh& mesh) {
    for (const MeshSupport& s : mesh.supports) {
        if (s.spec.kind == SupportKind::Spring) {
            const int d = m_dofs.dof(s.node, 2);
            if (d >= 0) {
                m_K.add(d, d, s.spec.stiffness);
                m_C[static_cast<std::size_t>(d)] += s.spec.damping;
            }
        }
    }
}

void LinearSystem::addDropperStiffness(const DropperLink& d, double sign) {
    addLinkBlock(m_K, m_dofs, d.node1, d.node2, d.block, sign);
}

void LinearSystem::internalForce(const std::vector<double>& u, const std::vector<double>& v,
                                 const std::vector<double>& offset, std::vector<double>& work,
                                 std::vector<double>& out) const {
    for (std::size_t i = 0; i < out.size(); ++i) {
        work[i] = u[i] + m_betaR * v[i];
        out[i] = m_C[i] * v[i] + offset[i];
    }
    if (m_alphaR != 0.0) {
        m_K.multiplyAddPair(1.0, work.data(), m_alphaR, m_M, v.data(), out.data());
    } else {
        m_K.multiplyAdd(1.0, work.data(), out.data());
    }
}

} // namespace catenary
