// A re-run after an edit of the dynamic settings reuses the mesh and statics of the earlier
// result (run/Job.h), and gives exactly the results of a fresh run.
#include "io/ModelIO.h"
#include "run/Job.h"

#include <gtest/gtest.h>
#include <string>

using namespace catenary;

namespace {

Model shortRun() {
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/en50318-2002-250.json");
    m.dynamics.duration = 2.5;
    m.dynamics.frameRate = 0.0;
    m.analysis.from = 60.0;
    m.analysis.to = 150.0;
    m.discretization.maxElementLength = 0.5; // coarse and transverse: a short test
    m.dynamics.timeStep = 0.002;
    m.dynamics.formulation = Formulation::Transverse;
    return m;
}

} // namespace

TEST(StaticReuse, OnlyDynamicEditsReuseTheStaticsAndGiveTheSameResults) {
    const Model first = shortRun();
    try {
        EXPECT_FALSE(staticKey(first).empty());
    } catch (const std::exception& e) {
        ADD_FAILURE() << e.what();
    }
    const JobResult earlier = runJob(first, true);
    EXPECT_FALSE(earlier.staticsReused);

    Model edited = first;
    edited.dynamics.integrator = newmarkIntegrator(0.25, 0.5);
    edited.damping.alpha = 0.02;
    const JobResult reused = runJob(edited, true, nullptr, {}, false, &earlier);
    const JobResult fresh = runJob(edited, true);
    EXPECT_TRUE(reused.staticsReused);
    ASSERT_EQ(reused.dynamics->probes.size(), fresh.dynamics->probes.size());
    for (std::size_t i = 0; i < fresh.dynamics->probes.size(); ++i) {
        EXPECT_EQ(reused.dynamics->probes[i].displacement, fresh.dynamics->probes[i].displacement);
    }
    EXPECT_EQ(reused.dynamics->pantographs.at(0).force, fresh.dynamics->pantographs.at(0).force);

    Model speed = first; // with max_element_length_m the mesh does not depend on the speed
    speed.train.speed = 300.0 / 3.6;
    EXPECT_TRUE(runJob(speed, false, nullptr, {}, false, &earlier).staticsReused);

    Model tension = first;
    tension.sections[0].wires[1].tension = 21000.0;
    EXPECT_FALSE(runJob(tension, false, nullptr, {}, false, &earlier).staticsReused);
    Model element = first;
    element.discretization.maxElementLength = 0.25;
    EXPECT_FALSE(runJob(element, false, nullptr, {}, false, &earlier).staticsReused);
    Model accuracy = first; // the rule's element length differs from 0.5 m
    accuracy.discretization.accuracy = 0.02;
    EXPECT_FALSE(runJob(element, false, nullptr, {}, false, &earlier).staticsReused);
}
