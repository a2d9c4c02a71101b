#pragma once
// The linear system about the static state (docs/theory.md, "Linear dynamics about the static
// state"): M U'' + B U' + K U = F(t), B = alpha_R M + beta_R K + diag(C), with K the tangent
// stiffness of the static state including the taut droppers (DropperSlack changes them later).

#include "fem/Assembly.h"
#include "statics/StaticSolver.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace catenary {

// A dropper of the dynamic model as the static state leaves it.
struct DropperLink {
    int node1 = -1, node2 = -1;   // upper, lower
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ(); // static direction, upper -> lower
    double staticForce = 0.0;     // N
    double axialStiffness = 0.0;  // N/m, EA / l0
    Eigen::Matrix3d block = Eigen::Matrix3d::Zero(); // tangent block of the taut dropper
    bool slackAtRest = false;     // already slack in the static state
};

// Slots held in the dynamic model (fem/SupportConstraints): fixed supports hold every
// direction, spring supports the lateral one (they are visco-elastic vertically, free along the
// track), truss supports nothing (their members are linearized); plane: vertical drops every
// lateral slot, formulation: transverse every slot along the track.
std::vector<std::array<bool, 3>> dynamicConstraints(const Model& model, const Mesh& mesh);

class LinearSystem {
public:
    LinearSystem(const Model& model, const Mesh& mesh, const StaticResult& statics);

    const DofMap& dofs() const { return m_dofs; }
    int size() const { return m_dofs.count; }
    const BandMatrix& mass() const { return m_M; }       // kg
    const BandMatrix& stiffness() const { return m_K; }  // N/m, current dropper states
    const std::vector<double>& damping() const { return m_C; } // N s/m, diagonal
    double rayleighMass() const { return m_alphaR; }     // 1/s
    double rayleighStiffness() const { return m_betaR; } // s
    // Every dropper in Mesh::elements order; the taut ones are in K.
    const std::vector<DropperLink>& droppers() const { return m_droppers; }

    // Adds (sign +1) or removes (sign -1) a dropper's stiffness (a slack/taut change).
    void addDropperStiffness(const DropperLink& d, double sign);
    // out = B v + K u + offset, K and M in one pass over the band; work: scratch of size n.
    void internalForce(const std::vector<double>& u, const std::vector<double>& v,
                       const std::vector<double>& offset, std::vector<double>& work,
                       std::vector<double>& out) const;

private:
    void assembleElements(const Model& model, const Mesh& mesh, const StaticResult& statics);
    void addWireSegment(const MeshElement& e, const Eigen::Matrix3d& k, MassMatrix kind, bool viscous, double viscousRate);
    void addBending(const Mesh& mesh, const StaticResult& statics);
    void addSupportSprings(const Mesh& mesh);
    void addNodalDiagonal(BandMatrix& mat, int node, double value) const;

    DofMap m_dofs;
    BandMatrix m_M, m_K;
    std::vector<double> m_C;
    double m_alphaR = 0.0, m_betaR = 0.0; // Rayleigh coefficients (1/s, s)
    std::vector<DropperLink> m_droppers;
};

} // namespace catenary
