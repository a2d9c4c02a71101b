// What a run keeps (core/dynamics/Recorder): sampling between layers and the step-rate
// histories.

#include "dynamics/Recorder.h"

#include "dynamics/TransientSolver.h"
#include "fem/Mesh.h"
#include "TestModels.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace catenary;

// Cubic Hermite interpolation reproduces a cubic exactly.
TEST(Recorder, HermiteIsExactForACubic) {
    const double dt = 0.5;
    auto y = [](double t) { return 2.0 * t * t * t - t * t + 3.0 * t - 1.0; };
    auto dy = [](double t) { return 6.0 * t * t - 2.0 * t + 3.0; };
    const double t0 = 1.25;
    for (double theta : {0.0, 0.2, 0.5, 0.9, 1.0}) {
        EXPECT_NEAR(hermite(theta, dt, y(t0), dy(t0), y(t0 + dt), dy(t0 + dt)), y(t0 + theta * dt), 1e-12);
    }
}

// Samples at the output rate (not a multiple of the step), frames at the frame rate, a
// pantograph history at every layer, and snapshots at their times.
TEST(Recorder, RunKeepsSamplesFramesAndHistories) {
    Model model = test::singleWire();
    test::addTrain(model, test::twoMassPantograph(), 20.0, 10.0);
    model.dynamics.duration = 0.05;
    model.dynamics.timeStep = 1e-3;
    model.dynamics.outputRate = 700.0; // samples between layers
    model.dynamics.frameRate = 100.0;
    model.snapshots.times = {0.0305, 0.0};
    model.probes.push_back({"mid", "W", 25.0});
    Mesh mesh = buildMesh(model);
    const StaticResult statics = solveStatics(model, mesh);
    TransientSolver solver(model, mesh, statics);
    const DynamicResult r = solver.run();
    EXPECT_EQ(r.steps, 50);
    EXPECT_EQ(r.sampleTimes.size(), static_cast<std::size_t>(std::floor(0.05 * 700.0 + 1e-9)) + 1);
    ASSERT_EQ(r.probes.size(), 1u);
    EXPECT_EQ(r.probes[0].displacement.size(), r.sampleTimes.size());
    EXPECT_EQ(r.frameTimes.size(), 6u);
    EXPECT_EQ(r.frameUz.size(), 6u * mesh.nodes.size());
    EXPECT_EQ(r.frameNodes, static_cast<int>(mesh.nodes.size()));
    ASSERT_EQ(r.snapshots.size(), 2u); // one wire, two times, sorted
    EXPECT_EQ(r.snapshots[0].time, 0.0);
    EXPECT_EQ(r.snapshots[1].time, 0.0305);
    ASSERT_EQ(r.pantographs.size(), 1u);
    EXPECT_EQ(r.pantographs[0].force.size(), 51u);
    EXPECT_EQ(r.pantographs[0].position.size(), 51u);
    EXPECT_NEAR(r.pantographs[0].position.back(), 10.0 + 20.0 * 0.05, 1e-12);
    EXPECT_NEAR(r.pantographs[0].force.front(), 120.0, 1e-9);
    ASSERT_EQ(r.envelopes.size(), 1u);
    // The pantograph pushes the wire up: the probe's largest displacement is within the
    // envelope, which sees every step.
    double probeMax = 0.0;
    for (double u : r.probes[0].displacement) {
        probeMax = std::max(probeMax, u);
    }
    double envelopeMax = 0.0;
    for (double u : r.envelopes[0].maxUz) {
        envelopeMax = std::max(envelopeMax, u);
    }
    EXPECT_GT(probeMax, 0.0);
    EXPECT_GE(envelopeMax, probeMax - 1e-12);
}

// Between layers the sample is the Hermite interpolant of the two layers' displacement and
// velocity: a sample exactly at a layer equals the layer.
TEST(Recorder, SampleAtALayerIsTheLayer) {
    Model model = test::singleWire();
    LoadSpec impulse;
    impulse.kind = LoadKind::Impulse;
    impulse.wire = "W";
    impulse.x = 25.0;
    impulse.impulse = 0.2;
    model.loads = {impulse};
    model.dynamics.duration = 0.01;
    model.dynamics.outputRate = 1000.0;
    model.probes.push_back({"mid", "W", 25.0});
    Mesh mesh = buildMesh(model);
    const StaticResult statics = solveStatics(model, mesh);
    TransientSolver stepped(model, mesh, statics);
    std::vector<double> layers{stepped.verticalDisplacement(0, 25.0)};
    for (int k = 0; k < 10; ++k) {
        stepped.step();
        layers.push_back(stepped.verticalDisplacement(0, 25.0));
    }
    TransientSolver solver(model, mesh, statics);
    const DynamicResult r = solver.run();
    ASSERT_EQ(r.probes[0].displacement.size(), layers.size());
    for (std::size_t i = 0; i < layers.size(); ++i) {
        EXPECT_NEAR(r.probes[0].displacement[i], layers[i], 1e-9 * std::abs(layers[i]) + 1e-18) << "sample " << i;
    }
    EXPECT_GT(std::abs(layers.back()), 0.0);
}

namespace {

// Keeps every partial contact force a run offers.
class PartialCollector : public ProgressObserver {
public:
    explicit PartialCollector(bool wants) : m_wants(wants) {}
    void progress(std::string_view, double, double) override {}
    bool wantsPartialContact() const override { return m_wants; }
    void partialContact(const PartialContact& partial) override {
        ++calls;
        if (all.pantographs.empty()) {
            all.pantographs.resize(partial.pantographs.size());
        }
        for (std::size_t k = 0; k < partial.pantographs.size(); ++k) {
            all.pantographs[k].name = partial.pantographs[k].name;
            for (std::size_t i = 0; i < partial.pantographs[k].force.size(); ++i) {
                all.pantographs[k].time.push_back(partial.pantographs[k].time[i]);
                all.pantographs[k].position.push_back(partial.pantographs[k].position[i]);
                all.pantographs[k].force.push_back(partial.pantographs[k].force[i]);
            }
        }
    }
    int calls = 0;
    PartialContact all;

private:
    bool m_wants;
};

} // namespace

// The partial contact force offered during run() adds up to the step-rate history, each layer
// once and in order; an observer that does not ask gets none.
TEST(Recorder, PartialContactAddsUpToTheHistory) {
    Model model = test::singleWire();
    test::addTrain(model, test::twoMassPantograph(), 20.0, 10.0, {0.0, -8.0});
    model.dynamics.duration = 0.05;
    model.dynamics.timeStep = 1e-3;
    Mesh mesh = buildMesh(model);
    const StaticResult statics = solveStatics(model, mesh);
    PartialCollector collector(true);
    const DynamicResult r = TransientSolver(model, mesh, statics).run(&collector);
    EXPECT_GE(collector.calls, 1); // at least the last step
    ASSERT_EQ(collector.all.pantographs.size(), 2u);
    ASSERT_EQ(r.pantographs.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        const auto& p = collector.all.pantographs[k];
        EXPECT_EQ(p.name, r.pantographs[k].name);
        EXPECT_EQ(p.force, r.pantographs[k].force);
        EXPECT_EQ(p.position, r.pantographs[k].position);
        ASSERT_EQ(p.time.size(), r.pantographs[k].force.size());
        EXPECT_NEAR(p.time.back(), 0.05, 1e-12);
    }
    PartialCollector ignoring(false);
    TransientSolver(model, mesh, statics).run(&ignoring);
    EXPECT_EQ(ignoring.calls, 0);
}
