// Pantographs with penalty contact, coupled to the implicit integration of the catenary.
#include "TestModels.h"
#include "analytic/StringSolutions.h"
#include "dynamics/TransientSolver.h"
#include "fem/Mesh.h"
#include "statics/StaticSolver.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numeric>

using namespace catenary;

namespace {

struct PantoRun {
    Model model;
    Mesh mesh;
    StaticResult statics;
    DynamicResult result;
};

PantoRun simulate(Model model) {
    PantoRun r{std::move(model), {}, {}, {}};
    r.mesh = buildMesh(r.model);
    r.statics = solveStatics(r.model, r.mesh);
    EXPECT_TRUE(r.statics.converged) << r.statics.message;
    TransientSolver solver(r.model, r.mesh, r.statics);
    r.result = solver.run();
    return r;
}

double mean(const std::vector<double>& v, std::size_t from, std::size_t to) {
    return std::accumulate(v.begin() + static_cast<long>(from), v.begin() + static_cast<long>(to), 0.0) /
           static_cast<double>(to - from);
}

} // namespace

// Standing on a practically rigid wire, the pantograph settles at its static force F0.
TEST(Pantograph, PushingARigidWireSettlesAtTheStaticForce) {
    Model model = test::singleWire(20.0, 1e9, 1.0, 1e12, 0.0, 0.5);
    model.dynamics.plane = Plane::Vertical;
    model.dynamics.duration = 3.0;
    model.dynamics.timeStep = 1e-3;
    model.dynamics.integrator = newmarkIntegrator(0.3025, 0.6);
    test::addTrain(model, test::twoMassPantograph(120.0), 0.0, 10.0);
    const PantoRun r = simulate(model);
    ASSERT_EQ(r.result.pantographs.size(), 1u);
    const auto& f = r.result.pantographs[0].force;
    EXPECT_NEAR(f.back(), 120.0, 0.01);
    EXPECT_NEAR(r.result.pantographs[0].staticContactForce, 120.0, 1e-12);
}

// With aerodynamic lift c v^2 on the head the force settles at F0 + c v^2 while running slowly
// along the rigid wire.
TEST(Pantograph, AerodynamicLiftAddsToTheStaticForce) {
    Model model = test::singleWire(100.0, 1e9, 1.0, 1e12, 0.0, 0.5);
    model.dynamics.plane = Plane::Vertical;
    model.dynamics.duration = 4.0;
    model.dynamics.integrator = newmarkIntegrator(0.3025, 0.6);
    PantographModel p = test::twoMassPantograph(100.0);
    p.stages[0].liftCoefficient = 0.01; // N s^2/m^2: 25 N at 50 m/s... here 10 m/s -> 1 N
    p.liftTable = {{0.0, 0.0}, {20.0, 40.0}}; // 20 N at 10 m/s
    test::addTrain(model, p, 10.0, 10.0);
    const PantoRun r = simulate(model);
    const auto& h = r.result.pantographs[0];
    EXPECT_NEAR(h.aerodynamicLift, 1.0 + 20.0, 1e-9);
    EXPECT_NEAR(h.force.back(), 121.0, 0.05);
}

// Slowly along a taut string the contact force stays F0 and the wire under the head takes the
// static deflection of a point force, F0 x (L - x) / (T L). The frame has no spring to the roof
// here, so its push does not change as the head rises.
TEST(Pantograph, SlowRunOnAStringIsQuasiStatic) {
    const double L = 50.0, T = 20000.0, F0 = 100.0, v = 1.0;
    Model model = test::singleWire(L, T, 1.0, 1.5e7, 0.0, 0.25);
    model.dynamics.plane = Plane::Vertical;
    model.dynamics.duration = 20.0;
    model.dynamics.timeStep = 2e-3;
    model.dynamics.integrator = newmarkIntegrator(0.3025, 0.6);
    model.damping.model = DampingModel::Rayleigh;
    model.damping.alpha = 2.0; // strong, so the start-up transient has died out
    model.damping.beta = 1e-3;
    PantographModel p = test::twoMassPantograph(F0);
    p.stages[1].stiffness = 0.0;
    test::addTrain(model, p, v, 5.0);
    const PantoRun r = simulate(model);
    const auto& h = r.result.pantographs[0];
    // Averaged over 1 m (four elements): passing the mesh makes the head ride a slightly wavy wire.
    for (std::size_t j : {std::size_t(5000), std::size_t(9000)}) {
        const double x = h.position[j];
        const double deflection = F0 * (x) * (L - x) / (T * L);
        EXPECT_NEAR(mean(h.force, j - 250, j + 250), F0, 0.005 * F0) << "x = " << x;
        // Head height = static wire height + deflection + penalty penetration F0 / k_c.
        EXPECT_NEAR(mean(h.headHeight, j - 250, j + 250) - 5.3, deflection + F0 / 50000.0, 0.01 * deflection)
            << "x = " << x;
    }
}

// A nearly massless pantograph with no suspension stiffness pushes with a constant force: the
// seed's problem 3 (110 N at 135 m/s) against the closed-form solution.
TEST(Pantograph, MasslessPantographIsTheMovingConstantForce) {
    const double L = 50.0, T = 20000.0, F = 110.0, V = 135.0;
    Model model = test::singleWire(L, T, 1.0, 1.5e7, 0.0, 0.25);
    model.dynamics.plane = Plane::Vertical;
    model.dynamics.duration = 0.5 * L / V;
    model.dynamics.timeStep = 2.5e-4;
    model.dynamics.integrator = newmarkIntegrator(0.3025, 0.6);
    model.damping.model = DampingModel::Rayleigh;
    model.damping.alpha = 1.25e-2;
    model.damping.beta = 1e-4;
    PantographModel p;
    p.name = "constant force";
    p.stages = {{0.01, 0.0, 0.0, 0.0, 0.0}};
    p.staticForce = F;
    test::addTrain(model, p, V, 0.0);
    model.probes.push_back({"mid", "W", 25.0});
    const PantoRun r = simulate(model);
    analytic::StringData data;
    data.damping = analytic::Damping::Rayleigh;
    data.alpha = 1.25e-2;
    data.beta = 1e-4;
    const analytic::MovingForce exact(data, F, V);
    const auto& u = r.result.probes[0].displacement;
    const double t = r.result.sampleTimes.back();
    const double uExact = exact.displacement(25.0, t);
    EXPECT_GT(uExact, 0.05);
    EXPECT_NEAR(u.back() / uExact, 1.0, 0.03);
    // The light head rides the mesh: its force varies about F by the passing of elements, and its
    // mean over the run is F.
    const auto& f = r.result.pantographs[0].force;
    EXPECT_NEAR(mean(f, 0, f.size()), F, 0.01 * F);
}

// Impulse balance of the pantograph: with nothing linking the frame to the roof, the time
// integral of F_s - F_c is the change of the masses' momentum, small over a run, so the mean
// contact force is the static force.
TEST(Pantograph, MeanContactForceBalancesTheStaticForce) {
    Model model = test::simpleCatenary(6, 50.0, 0.0);
    model.dynamics.plane = Plane::Vertical;
    model.dynamics.duration = 220.0 / 60.0;
    model.dynamics.timeStep = 5e-4;
    model.damping.model = DampingModel::Rayleigh;
    model.damping.alpha = 1.25e-2;
    model.damping.beta = 1e-4;
    PantographModel p = test::twoMassPantograph(120.0);
    p.stages[1].stiffness = 0.0;
    p.stages[1].damping = 0.0;
    test::addTrain(model, p, 60.0, 40.0);
    const PantoRun r = simulate(model);
    const auto& h = r.result.pantographs[0];
    const auto& f = h.force;
    // Trapezoidal impulse of F_s - F_c over the run against the momentum change.
    double impulse = 0.0;
    for (std::size_t j = 1; j < f.size(); ++j) {
        impulse += 0.5 * (240.0 - f[j] - f[j - 1]) * r.result.timeStep;
    }
    const double dp = h.momentum.back() - h.momentum.front();
    EXPECT_NEAR(impulse, dp, 0.02 * std::abs(dp) + 0.05);
    const double runTime = r.result.timeStep * static_cast<double>(f.size() - 1);
    EXPECT_NEAR(mean(f, 0, f.size()), 120.0 - dp / runTime, 0.1);
    double mx = 0.0, mn = 1e9;
    for (double v : f) {
        mx = std::max(mx, v);
        mn = std::min(mn, v);
    }
    EXPECT_GT(mx, 130.0); // the force does vary along the spans
    EXPECT_LT(mn, 110.0);
    ASSERT_FALSE(r.result.supportUplift.empty());
}
