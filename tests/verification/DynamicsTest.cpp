// Linear dynamics about the static state: string frequencies, wave speed, convergence order of
// the integrators against the exact solution of the semi-discrete system, 3D versus vertical
// plane, dropper slackening.
#include "TestModels.h"
#include "dynamics/TransientSolver.h"
#include "fem/Mesh.h"
#include "statics/StaticSolver.h"

#include <Eigen/Dense>
#include <cmath>
#include <gtest/gtest.h>

using namespace catenary;

namespace {

Eigen::MatrixXd dense(const BandMatrix& a) {
    Eigen::MatrixXd d(a.size(), a.size());
    for (int i = 0; i < a.size(); ++i) {
        for (int j = 0; j < a.size(); ++j) {
            d(i, j) = a.at(i, j);
        }
    }
    return d;
}

struct Prepared {
    Model model;
    Mesh mesh;
    StaticResult statics;
};

Prepared prepare(Model model) {
    Prepared p{std::move(model), {}, {}};
    p.mesh = buildMesh(p.model);
    p.statics = solveStatics(p.model, p.mesh);
    EXPECT_TRUE(p.statics.converged) << p.statics.message;
    return p;
}

// Natural frequencies (rad/s, increasing) of the modes that move mostly vertically.
std::vector<double> verticalFrequencies(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K,
                                        const TransientSolver& solver, const Mesh& mesh) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, M);
    EXPECT_EQ(eig.info(), Eigen::Success);
    std::vector<double> vertical;
    for (int i = 0; i < eig.eigenvalues().size(); ++i) {
        const Eigen::VectorXd v = eig.eigenvectors().col(i);
        double zNorm = 0.0;
        for (std::size_t node = 0; node < mesh.nodes.size(); ++node) {
            const int d = solver.dofs().dof(static_cast<int>(node), 2);
            if (d >= 0) {
                zNorm += v[d] * v[d];
            }
        }
        if (zNorm > 0.5 * v.squaredNorm()) {
            vertical.push_back(std::sqrt(eig.eigenvalues()[i]));
        }
    }
    return vertical;
}

} // namespace

// Vertical modes of the discretized string are sin(n pi x / L) exactly; their frequencies follow
// the dispersion relation of linear elements with consistent mass and tend to n pi c / L.
TEST(Dynamics, StringFrequenciesMatchNPiCOverL) {
    Model model = test::singleWire(50.0, 20000.0, 1.0, 1.5e7, 0.0, 0.25);
    model.dynamics.plane = Plane::Vertical;
    Prepared p = prepare(model);
    TransientSolver solver(p.model, p.mesh, p.statics);
    const Eigen::MatrixXd M = dense(solver.massMatrix()), K = dense(solver.stiffnessMatrix());
    const std::vector<double> vertical = verticalFrequencies(M, K, solver, p.mesh);
    ASSERT_GE(vertical.size(), 10u);
    const double c = std::sqrt(20000.0 / 1.0), L = 50.0, h = 0.25;
    for (int n = 1; n <= 10; ++n) {
        const double omega = n * M_PI * c / L;
        const double kh = n * M_PI / L * h;
        // K stencil (T/h)(-1, 2, -1), M stencil (m h/6)(1, 4, 1) applied to sin(k x):
        const double discrete = c / h * std::sqrt(6.0 * (1 - std::cos(kh)) / (2 + std::cos(kh)));
        EXPECT_NEAR(vertical[static_cast<std::size_t>(n - 1)] / discrete, 1.0, 1e-9) << "mode " << n;
        EXPECT_NEAR(vertical[static_cast<std::size_t>(n - 1)] / omega, 1.0, 1.1 * kh * kh / 24) << "mode " << n;
    }
    EXPECT_NEAR(vertical[0] / (2 * M_PI), 1.41421, 1e-4); // f1 = c / 2L
}

// The front of the impulse wave (half the plateau S / 2mc) passes 10 m from the impulse at 10 / c.
TEST(Dynamics, ImpulseWaveTravelsAtSqrtTOverM) {
    Model model = test::singleWire(50.0, 20000.0, 1.0, 1.5e7, 0.0, 0.05);
    model.dynamics.plane = Plane::Vertical;
    model.dynamics.integrator = newmarkIntegrator(0.3025, 0.6);
    model.dynamics.timeStep = 1e-4;
    model.dynamics.duration = 0.12;
    model.dynamics.outputRate = 10000.0;
    LoadSpec s;
    s.kind = LoadKind::Impulse;
    s.wire = "W";
    s.x = 25.0;
    s.impulse = 25.0;
    model.loads.push_back(s);
    model.probes.push_back({"p", "W", 35.0});
    Prepared p = prepare(model);
    TransientSolver solver(p.model, p.mesh, p.statics);
    const DynamicResult r = solver.run();
    const double c = std::sqrt(20000.0), plateau = 25.0 / (2 * c);
    const auto& u = r.probes[0].displacement;
    double tCross = -1.0;
    for (std::size_t i = 1; i < u.size(); ++i) {
        if (u[i - 1] < 0.5 * plateau && u[i] >= 0.5 * plateau) {
            const double f = (0.5 * plateau - u[i - 1]) / (u[i] - u[i - 1]);
            tCross = r.sampleTimes[i - 1] + f * (r.sampleTimes[i] - r.sampleTimes[i - 1]);
            break;
        }
    }
    // The discrete front is smeared over a few elements; its half-height point is within 1.5
    // elements (h = 0.05 m) of the exact one.
    EXPECT_NEAR(tCross, 10.0 / c, 1.5 * 0.05 / c);
    EXPECT_NEAR(u.back(), plateau, 0.03 * plateau); // before the reflections return
}

namespace {

// Max error over 0..0.5 s of the mid-span displacement against the exact modal solution of
// M U'' + B U' + K U = 0 (Rayleigh damping) from the static deflection under 10 N at x = 20 m.
double semiDiscreteError(const IntegratorSpec& integrator, double dt) {
    Model model = test::singleWire(50.0, 20000.0, 1.0, 1.5e7, 0.0, 1.0);
    model.dynamics.plane = Plane::Vertical;
    model.dynamics.integrator = integrator;
    model.dynamics.timeStep = dt;
    model.dynamics.duration = 0.5;
    model.dynamics.outputRate = 1000.0;
    model.damping.model = DampingModel::Rayleigh;
    model.damping.alpha = 1.25e-2;
    model.damping.beta = 1e-4;
    LoadSpec f;
    f.kind = LoadKind::Released;
    f.wire = "W";
    f.x = 20.0;
    f.force = 10.0;
    model.loads.push_back(f);
    model.probes.push_back({"mid", "W", 25.0});
    Prepared p = prepare(model);
    TransientSolver solver(p.model, p.mesh, p.statics);
    const Eigen::MatrixXd M = dense(solver.massMatrix()), K = dense(solver.stiffnessMatrix());
    const Eigen::VectorXd u0 = Eigen::Map<const Eigen::VectorXd>(solver.displacement().data(),
                                                                 static_cast<Eigen::Index>(solver.displacement().size()));
    const DynamicResult r = solver.run();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, M);
    const Eigen::MatrixXd& phi = eig.eigenvectors(); // M-orthonormal
    const Eigen::VectorXd q0 = phi.transpose() * M * u0;
    int seg = 0;
    double w2 = 0.0;
    p.mesh.locate(0, 25.0, seg, w2);
    const int dMid = solver.dofs().dof(p.mesh.wires[0].nodes[static_cast<std::size_t>(seg)], 2);
    double maxError = 0.0;
    for (std::size_t k = 0; k < r.sampleTimes.size(); ++k) {
        const double t = r.sampleTimes[k];
        double exact = 0.0;
        for (int i = 0; i < phi.cols(); ++i) {
            const double w = std::sqrt(eig.eigenvalues()[i]);
            const double h = 0.5 * (1.25e-2 + 1e-4 * w * w);
            const double wd = std::sqrt(w * w - h * h);
            const double qi = q0[i] * std::exp(-h * t) * (std::cos(wd * t) + h / wd * std::sin(wd * t));
            exact += phi(dMid, i) * qi;
        }
        maxError = std::max(maxError, std::abs(r.probes[0].displacement[k] - exact));
    }
    return maxError;
}

double observedOrder(const IntegratorSpec& integrator) {
    const double e1 = semiDiscreteError(integrator, 4e-4);
    const double e2 = semiDiscreteError(integrator, 2e-4);
    const double e3 = semiDiscreteError(integrator, 1e-4);
    EXPECT_LT(e3, e2);
    EXPECT_LT(e2, e1);
    return std::log2(e2 / e3);
}

} // namespace

TEST(Dynamics, TrapezoidalRuleConvergesWithSecondOrder) {
    EXPECT_NEAR(observedOrder(newmarkIntegrator(0.25, 0.5)), 2.0, 0.15);
}

TEST(Dynamics, GeneralizedAlphaConvergesWithSecondOrder) {
    EXPECT_NEAR(observedOrder(generalizedAlphaIntegrator(0.1)), 2.0, 0.2);
}

// The less dissipative members of the family (rho_inf 0.3 to 0.9), the candidates for the
// default scheme (docs/validation.md, "Second-order default scheme"), keep the second order.
TEST(Dynamics, GeneralizedAlphaCandidatesConvergeWithSecondOrder) {
    EXPECT_NEAR(observedOrder(generalizedAlphaIntegrator(0.3)), 2.0, 0.15);
    EXPECT_NEAR(observedOrder(generalizedAlphaIntegrator(0.5)), 2.0, 0.15);
    EXPECT_NEAR(observedOrder(generalizedAlphaIntegrator(0.8)), 2.0, 0.15);
    EXPECT_NEAR(observedOrder(generalizedAlphaIntegrator(0.9)), 2.0, 0.15);
}

TEST(Dynamics, DissipativeNewmarkConvergesWithFirstOrder) {
    EXPECT_NEAR(observedOrder(newmarkIntegrator(0.3025, 0.6)), 1.0, 0.15);
}

// Without stagger and with vertical loads the lateral DOFs of the 3D model stay at rest, so the
// vertical-plane model gives the same answer.
TEST(Dynamics, VerticalPlaneAgreesWith3DWithoutStagger) {
    std::vector<double> uz[2];
    int dofs[2];
    for (int k = 0; k < 2; ++k) {
        Model model = test::simpleCatenary(3, 50.0, 0.03);
        model.dynamics.plane = k == 0 ? Plane::Full3D : Plane::Vertical;
        model.dynamics.duration = 1.0;
        model.damping.model = DampingModel::Rayleigh;
        model.damping.alpha = 1.25e-2;
        model.damping.beta = 1e-4;
        LoadSpec f;
        f.kind = LoadKind::Moving;
        f.wire = "CW";
        f.x = 10.0;
        f.force = 150.0;
        f.speed = 80.0;
        model.loads.push_back(f);
        model.probes.push_back({"cw", "CW", 75.0});
        model.probes.push_back({"mw", "MW", 75.0});
        Prepared p = prepare(model);
        TransientSolver solver(p.model, p.mesh, p.statics);
        const DynamicResult r = solver.run();
        dofs[k] = r.dofs;
        uz[k] = r.probes[0].displacement;
        uz[k].insert(uz[k].end(), r.probes[1].displacement.begin(), r.probes[1].displacement.end());
    }
    EXPECT_GT(dofs[0], dofs[1]);
    ASSERT_EQ(uz[0].size(), uz[1].size());
    double peak = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < uz[0].size(); ++i) {
        peak = std::max(peak, std::abs(uz[0][i]));
        diff = std::max(diff, std::abs(uz[0][i] - uz[1][i]));
    }
    EXPECT_GT(peak, 0.01);
    EXPECT_LT(diff, 1e-9 * peak);
}

namespace {

// The dynamic model holds the wire ends (the tensioning device's effective mass is large); for a
// like-for-like static comparison the wires are cut to length instead of balance-weighted.
Model fixedEnds(Model m) {
    for (WireSpec& w : m.sections[0].wires) {
        w.tensioning = Tensioning::Fixed;
    }
    return m;
}

} // namespace

// A strong upward force lifts the contact wire: droppers near it go slack and never push.
// Moving slowly, the response is quasi-static and agrees with the nonlinear static analysis
// with the same force; without slackening (droppers pushing) it does not.
TEST(Dynamics, DroppersGoSlackAndTheQuasiStaticUpliftMatchesStatics) {
    const double force = 250.0, xForce = 75.0;
    double uplift[2];
    for (int slack = 1; slack >= 0; --slack) {
        Model model = fixedEnds(test::simpleCatenary(3, 50.0, 0.0));
        model.dynamics.plane = Plane::Vertical;
        model.dynamics.dropperSlack = slack == 1;
        model.dynamics.timeStep = 2e-3;
        model.dynamics.duration = (xForce - 40.0) / 2.0;
        model.damping.model = DampingModel::Rayleigh;
        model.damping.alpha = 0.5; // strong, to keep the slow run quasi-static
        model.damping.beta = 1e-3;
        LoadSpec f;
        f.kind = LoadKind::Moving;
        f.wire = "CW";
        f.x = 40.0;
        f.force = force;
        f.speed = 2.0;
        model.loads.push_back(f);
        Prepared p = prepare(model);
        TransientSolver solver(p.model, p.mesh, p.statics);
        int slackSeen = 0;
        for (int k = 0; k < solver.stepCount(); ++k) {
            solver.step();
            slackSeen = std::max(slackSeen, solver.slackDropperCount());
            if (slack == 1) {
                for (double fd : solver.dropperForces()) {
                    ASSERT_GE(fd, -1e-9);
                }
            }
        }
        if (slack == 1) {
            EXPECT_GE(slackSeen, 1);
        }
        uplift[slack] = solver.verticalDisplacement(1, xForce);
    }
    // Nonlinear statics with the force standing at xForce.
    Model model = fixedEnds(test::simpleCatenary(3, 50.0, 0.0));
    Prepared base = prepare(model);
    LoadSpec f;
    f.kind = LoadKind::StaticPoint;
    f.wire = "CW";
    f.x = xForce;
    f.force = force;
    model.loads.push_back(f);
    model.statics.formFinding = false;
    Mesh mesh = base.mesh; // same dropper lengths as the unloaded line
    const StaticResult loaded = solveStatics(model, mesh);
    ASSERT_TRUE(loaded.converged) << loaded.message;
    int seg = 0;
    double w2 = 0.0;
    mesh.locate(1, xForce, seg, w2);
    const int node = mesh.wires[1].nodes[static_cast<std::size_t>(seg) + (w2 > 0.5 ? 1 : 0)];
    const double staticUplift = loaded.positions[static_cast<std::size_t>(node)].z() -
                                base.statics.positions[static_cast<std::size_t>(node)].z();
    EXPECT_GT(loaded.slackDroppers, 0);
    EXPECT_NEAR(uplift[1] / staticUplift, 1.0, 0.03);
    EXPECT_GT(std::abs(uplift[0] / staticUplift - 1.0), 0.05);
}

// Bending stiffness EI (rotation-free second differences): the modes of the pinned-pinned
// beam-string are still sin(n pi x / L), with omega^2 = (T k^2 + EI k^4) / m in the continuum
// and, exactly, the discrete stencils' eigenvalues on the mesh.
TEST(Dynamics, BendingStiffnessRaisesTheFrequenciesAsABeamString) {
    const double T = 20000.0, m = 1.35, ei = 195.0, L = 50.0, h = 0.25;
    Model model = test::singleWire(L, T, m, 1.5e7, 0.0, h);
    model.sections[0].wires[0].bendingStiffness = ei;
    model.dynamics.plane = Plane::Vertical;
    Prepared p = prepare(model);
    TransientSolver solver(p.model, p.mesh, p.statics);
    const Eigen::MatrixXd M = dense(solver.massMatrix()), K = dense(solver.stiffnessMatrix());
    const std::vector<double> vertical = verticalFrequencies(M, K, solver, p.mesh);
    ASSERT_GE(vertical.size(), 40u);
    for (int n : {1, 5, 20, 40}) {
        const double k = n * M_PI / L, kh = k * h;
        const double s = 2.0 - 2.0 * std::cos(kh);
        const double discrete = std::sqrt((T / h * s + ei / (h * h * h) * s * s) / (m * h / 6.0 * (4.0 + 2.0 * std::cos(kh))));
        const double continuum = std::sqrt((T * k * k + ei * k * k * k * k) / m);
        EXPECT_NEAR(vertical[static_cast<std::size_t>(n - 1)] / discrete, 1.0, 1e-8) << "mode " << n;
        EXPECT_NEAR(vertical[static_cast<std::size_t>(n - 1)] / continuum, 1.0, 1.1 * kh * kh / 24) << "mode " << n;
    }
    // At mode 40 bending adds about 3 % to the frequency of the string.
    const double k40 = 40 * M_PI / L;
    EXPECT_NEAR(std::sqrt(1 + ei * k40 * k40 / T) - 1.0, 0.0301, 5e-4);
}
