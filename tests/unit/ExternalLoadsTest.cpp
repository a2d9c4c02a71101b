// External forces of the dynamic run (core/dynamics/ExternalLoads).

#include "dynamics/ExternalLoads.h"

#include "dynamics/LinearSystem.h"
#include "fem/Mesh.h"
#include "TestModels.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace catenary;

namespace {

double total(const std::vector<double>& f) { return std::accumulate(f.begin(), f.end(), 0.0); }

LoadSpec load(LoadKind kind, double x, double time) {
    LoadSpec l;
    l.kind = kind;
    l.wire = "W";
    l.x = x;
    l.time = time;
    return l;
}

} // namespace

TEST(ExternalLoads, ReleasedMovingAndImpulseForces) {
    Model model = test::singleWire();
    LoadSpec released = load(LoadKind::Released, 10.0, 0.05);
    released.force = -200.0;
    LoadSpec moving = load(LoadKind::Moving, 20.0, 0.01);
    moving.force = 150.0;
    moving.speed = 100.0;
    LoadSpec impulse = load(LoadKind::Impulse, 30.0, 0.02);
    impulse.impulse = 0.5;
    model.loads = {released, moving, impulse};
    Mesh mesh = buildMesh(model);
    const StaticResult statics = solveStatics(model, mesh);
    const LinearSystem system(model, mesh, statics);
    const double dt = 1e-3;
    const ExternalLoads loads(model, mesh, system.dofs(), dt);
    std::vector<double> f(static_cast<std::size_t>(system.size()), 0.0);

    loads.force(0.0, f); // held force only
    EXPECT_NEAR(total(f), -200.0, 1e-12);
    loads.force(0.015, f); // held + moving (at x = 20.5 m)
    EXPECT_NEAR(total(f), -50.0, 1e-12);
    const WirePoint at = wirePoint(mesh, system.dofs(), 0, 20.5);
    std::vector<double> moved(f.size(), 0.0);
    at.add(moved, 150.0);
    loads.force(0.015, f);
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (moved[i] != 0.0) {
            EXPECT_NEAR(f[i], moved[i], 1e-12);
        }
    }
    loads.force(0.02, f); // the impulse acts as S / tau in the step ending at its time
    EXPECT_NEAR(total(f), -200.0 + 150.0 + 0.5 / dt, 1e-9);
    loads.force(0.0215, f);
    EXPECT_NEAR(total(f), -200.0 + 150.0, 1e-9);
    loads.force(0.06, f); // released; the moving force is still on the wire (x = 25 m)
    EXPECT_NEAR(total(f), 150.0, 1e-12);
    loads.force(0.5, f); // the moving force has left the wire (x = 69 m)
    EXPECT_NEAR(total(f), 0.0, 1e-12);

    std::vector<double> held(f.size(), 0.0);
    EXPECT_TRUE(loads.addHeldForces(held));
    EXPECT_NEAR(total(held), -200.0, 1e-12);
}

TEST(ExternalLoads, ImpulseAtTheStartIsInitialMomentum) {
    Model model = test::singleWire();
    LoadSpec impulse = load(LoadKind::Impulse, 25.0, 0.0);
    impulse.impulse = 2.0;
    model.loads = {impulse};
    Mesh mesh = buildMesh(model);
    const StaticResult statics = solveStatics(model, mesh);
    const LinearSystem system(model, mesh, statics);
    const ExternalLoads loads(model, mesh, system.dofs(), 1e-3);
    std::vector<double> p(static_cast<std::size_t>(system.size()), 0.0);
    loads.addInitialImpulses(p);
    EXPECT_NEAR(total(p), 2.0, 1e-12);
    std::vector<double> f(p.size(), 0.0);
    loads.force(0.0, f);
    EXPECT_EQ(total(f), 0.0);
    EXPECT_FALSE(loads.addHeldForces(f));
}
