// The linear system about the static state (core/dynamics/LinearSystem) and the support
// rules shared with the statics (core/fem/SupportConstraints).

#include "dynamics/LinearSystem.h"

#include "fem/Mesh.h"
#include "fem/SupportConstraints.h"
#include "model/DiscretizationRule.h"
#include "statics/StaticSolver.h"
#include "TestModels.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <set>

using namespace catenary;

namespace {

// e^T A e with e = 1 on every vertical DOF.
double verticalSum(const BandMatrix& A, const DofMap& dofs, std::vector<double>* product = nullptr) {
    std::vector<double> e(static_cast<std::size_t>(dofs.count), 0.0), y(e.size(), 0.0);
    for (const auto& slots : dofs.index) {
        if (slots[2] >= 0) {
            e[static_cast<std::size_t>(slots[2])] = 1.0;
        }
    }
    A.multiply(e.data(), y.data());
    double s = 0.0;
    for (std::size_t i = 0; i < e.size(); ++i) {
        s += e[i] * y[i];
    }
    if (product) {
        *product = y;
    }
    return s;
}

} // namespace

// The wire's mass less what sits on its held ends: consistent, each end element keeps m/3 on
// its free node; lumped, half of each end element.
TEST(LinearSystem, MassMatrixCarriesTheWiresMass) {
    for (const MassMatrix kind : {MassMatrix::Consistent, MassMatrix::Lumped}) {
        Model model = test::singleWire(50.0, 20000.0, 1.2);
        model.discretization.mass = kind;
        Mesh mesh = buildMesh(model);
        const StaticResult statics = solveStatics(model, mesh);
        const LinearSystem system(model, mesh, statics);
        const double h = 50.0 / static_cast<double>(mesh.elements.size()); // m
        const double held = kind == MassMatrix::Consistent ? 2.0 * (2.0 / 3.0) * 1.2 * h : 1.2 * h;
        EXPECT_NEAR(verticalSum(system.mass(), system.dofs()), 1.2 * 50.0 - held, 1e-9)
            << (kind == MassMatrix::Consistent ? "consistent" : "lumped");
    }
}

// A rigid vertical shift stretches no element between free nodes: K e_z has entries only at
// nodes tied to something held (the wire ends, the spring supports), and on a single taut
// wire they are the two end reactions T / h.
TEST(LinearSystem, RigidVerticalShiftLoadsOnlyTheSupports) {
    const double tension = 20000.0;
    Model model = test::singleWire(50.0, tension);
    Mesh mesh = buildMesh(model);
    const StaticResult statics = solveStatics(model, mesh);
    const LinearSystem system(model, mesh, statics);
    std::vector<double> ke;
    const double h = 50.0 / static_cast<double>(mesh.elements.size());
    EXPECT_NEAR(verticalSum(system.stiffness(), system.dofs(), &ke), 2.0 * tension / h, 1e-6 * tension / h);

    Model cat = test::simpleCatenary();
    Mesh cmesh = buildMesh(cat);
    const StaticResult cstatics = solveStatics(cat, cmesh);
    const LinearSystem csystem(cat, cmesh, cstatics);
    verticalSum(csystem.stiffness(), csystem.dofs(), &ke);
    std::set<int> tied; // nodes next to a held node, and spring-support nodes
    for (const MeshElement& e : cmesh.elements) {
        const bool held1 = csystem.dofs().dof(e.node1, 2) < 0;
        const bool held2 = e.node2 < 0 || csystem.dofs().dof(e.node2, 2) < 0;
        if (held1 && e.node2 >= 0) {
            tied.insert(e.node2);
        }
        if (held2) {
            tied.insert(e.node1);
        }
    }
    for (const MeshSupport& s : cmesh.supports) {
        tied.insert(s.node);
    }
    int loaded = 0;
    for (std::size_t node = 0; node < cmesh.nodes.size(); ++node) {
        for (int comp = 0; comp < 3; ++comp) {
            const int d = csystem.dofs().dof(static_cast<int>(node), comp);
            if (d < 0 || tied.count(static_cast<int>(node))) {
                continue;
            }
            EXPECT_NEAR(ke[static_cast<std::size_t>(d)], 0.0, 1e-6) << "node " << node << " comp " << comp;
            ++loaded;
        }
    }
    EXPECT_GT(loaded, 100);
}

// Statics and dynamics share the support rules; only the statics' design phase holds spring
// supports vertically, and only the dynamics drop whole directions.
TEST(LinearSystem, SupportRulesOfStaticsAndDynamics) {
    Model model = test::simpleCatenary();
    const Mesh mesh = buildMesh(model);
    const MeshSupport* spring = nullptr;
    for (const MeshSupport& s : mesh.supports) {
        if (s.spec.kind == SupportKind::Spring) {
            spring = &s;
            break;
        }
    }
    ASSERT_NE(spring, nullptr);
    const auto node = static_cast<std::size_t>(spring->node);
    SupportRules design;
    design.springsHeldVertically = true;
    EXPECT_TRUE(supportConstraints(mesh, design)[node][2]);
    EXPECT_TRUE(supportConstraints(mesh, design)[node][1]);
    const auto dynamic = dynamicConstraints(model, mesh);
    EXPECT_FALSE(dynamic[node][2]);
    EXPECT_TRUE(dynamic[node][1]);
    EXPECT_FALSE(dynamic[node][0]);

    model.dynamics.plane = Plane::Vertical;
    model.dynamics.formulation = Formulation::Transverse;
    for (const auto& f : dynamicConstraints(model, mesh)) {
        EXPECT_TRUE(f[0]);
        EXPECT_TRUE(f[1]);
    }
}

// Rayleigh damping stays in its coefficients; the diagonal C holds the support dampers only.
TEST(LinearSystem, RayleighCoefficientsAndSupportDampers) {
    Model model = test::simpleCatenary();
    model.damping.model = DampingModel::Rayleigh;
    model.damping.alpha = 0.0125;
    model.damping.beta = 1e-4;
    for (auto& [wire, support] : model.sections.front().supports) {
        support.damping = 25.0;
    }
    Mesh mesh = buildMesh(model);
    const StaticResult statics = solveStatics(model, mesh);
    const LinearSystem system(model, mesh, statics);
    EXPECT_EQ(system.rayleighMass(), 0.0125);
    EXPECT_EQ(system.rayleighStiffness(), 1e-4);
    double total = 0.0;
    for (double c : system.damping()) {
        total += c;
    }
    int springs = 0;
    for (const MeshSupport& s : mesh.supports) {
        springs += s.spec.kind == SupportKind::Spring && system.dofs().dof(s.node, 2) >= 0 ? 1 : 0;
    }
    EXPECT_GT(springs, 0);
    EXPECT_NEAR(total, 25.0 * springs, 1e-12);
    EXPECT_FALSE(system.droppers().empty());
}

// The vertical modes of a taut wire held at both ends are sin(n pi x / L) on the mesh too, so
// their frequencies are those of the dispersion relation the accuracy rule uses
// (model/DiscretizationRule.h), for each mass matrix, with and without bending.
TEST(LinearSystem, StringModesFollowTheDispersionRelation) {
    const double length = 10.0, tension = 20000.0, mass = 1.35; // m, N, kg/m
    for (const double ei : {0.0, 195.0}) {
        for (const MassMatrix kind : {MassMatrix::Consistent, MassMatrix::Lumped, MassMatrix::Averaged}) {
            Model model = test::singleWire(length, tension, mass, 1.5e7, 0.0, 0.25);
            model.sections[0].wires[0].bendingStiffness = ei;
            model.discretization.mass = kind;
            Mesh mesh = buildMesh(model);
            const StaticResult statics = solveStatics(model, mesh);
            const LinearSystem system(model, mesh, statics);
            std::vector<int> vertical;
            for (const auto& slots : system.dofs().index) {
                if (slots[2] >= 0) {
                    vertical.push_back(slots[2]);
                }
            }
            const int n = static_cast<int>(vertical.size());
            ASSERT_EQ(n, 39);
            Eigen::MatrixXd M(n, n), K(n, n);
            for (int i = 0; i < n; ++i) {
                for (int j = 0; j < n; ++j) {
                    M(i, j) = system.mass().at(vertical[i], vertical[j]);
                    K(i, j) = system.stiffness().at(vertical[i], vertical[j]);
                }
            }
            const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(K, M);
            for (int mode = 1; mode <= 12; ++mode) {
                const double k = mode * std::numbers::pi / length; // 1/m
                const double exact = std::sqrt((tension * k * k + ei * k * k * k * k) / mass);
                const double discrete = std::sqrt(modes.eigenvalues()[mode - 1]);
                const double predicted = dispersionError(tension, mass, ei, kind, 2.0 * length / mode, 0.25);
                EXPECT_NEAR(std::abs(discrete / exact - 1.0), predicted, 1e-6 + 1e-4 * predicted)
                    << "mode " << mode << ", EI " << ei << ", mass " << static_cast<int>(kind);
            }
        }
    }
}
