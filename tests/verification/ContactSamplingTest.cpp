// How the contact force is sampled (docs/theory.md, "Post-processing"): the statistics come from
// the mean over each sample interval of the step-rate force, filtered at the sample rate. This
// compares them with the force filtered at the step rate and then decimated (no aliasing),
// on the EN 50318:2002-style case, and checks that the section's ends see no filter edge.
#include "io/ModelIO.h"
#include "post/ContactAnalysis.h"
#include "post/Filter.h"
#include "post/Statistics.h"
#include "run/Job.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <string>

using namespace catenary;

namespace {

JobResult run2002(double speedKmH) {
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/en50318-2002-" +
                        std::to_string(static_cast<int>(speedKmH)) + ".json");
    m.dynamics.formulation = Formulation::Transverse; // the same sampling question, half the cost
    m.dynamics.frameRate = 0.0;
    return runJob(m, true);
}

// The step-rate force filtered at the step rate (0-20 Hz), then taken at the sample times.
std::vector<double> filteredThenDecimated(const PantographHistory& h, double dt, double rate, std::size_t samples) {
    const std::vector<double> fine = post::filterZeroPhase(h.force, 1.0 / dt, post::FilterBand{0.0, 20.0, 4});
    std::vector<double> out;
    for (std::size_t k = 0; k < samples; ++k) {
        const auto j = static_cast<std::size_t>(std::llround(static_cast<double>(k) / rate / dt));
        out.push_back(fine[std::min(j, fine.size() - 1)]);
    }
    return out;
}

} // namespace

TEST(ContactSampling, BoxMeanBeforeDecimationAgreesWithFilteringAtTheStepRate) {
    for (double speed : {250.0, 300.0}) {
        const JobResult r = run2002(speed);
        const post::PantographAnalysis& a = r.contact->pantographs.at(0);
        const std::vector<double> reference = filteredThenDecimated(
            r.dynamics->pantographs.at(0), r.dynamics->timeStep, r.contact->sampleRate, a.position.size());
        const post::ForceStatistics s = a.statistics;
        const post::ForceStatistics t = post::forceStatistics(post::select(reference, a.position, a.from, a.to));
        std::printf("%g km/h: box mean sigma %.3f max %.3f min %.3f; step-rate filter sigma %.3f max %.3f min %.3f\n",
                    speed, s.std, s.max, s.min, t.std, t.max, t.min);
        // Measured: sigma 0.3 % (250 km/h) and 0.45 % (300 km/h) lower, the extremes within
        // 0.8 N. Bounds with a margin.
        EXPECT_NEAR(s.mean, t.mean, 0.05) << speed;
        EXPECT_LT(std::abs(s.std - t.std) / t.std, 0.01) << speed;
        EXPECT_LT(std::abs(s.max - t.max), 0.02 * t.mean) << speed;
        EXPECT_LT(std::abs(s.min - t.min), 0.02 * t.mean) << speed;
    }
}

// The filters run over the whole run, so the statistics of a section inside the run do not
// depend on where the run starts: cutting the first 1.5 s of the filtered signal changes them
// by nothing more than the filter's own transient (below 1e-3 N here).
TEST(ContactSampling, SectionInsideTheRunSeesNoFilterEdge) {
    const JobResult r = run2002(250.0);
    const post::PantographAnalysis& a = r.contact->pantographs.at(0);
    const std::size_t cut = static_cast<std::size_t>(1.5 * r.contact->sampleRate);
    ASSERT_LT(a.position[cut], a.from); // the pantograph reaches the section later
    const std::vector<double> tail(a.meanForce.begin() + static_cast<std::ptrdiff_t>(cut), a.meanForce.end());
    const std::vector<double> pos(a.position.begin() + static_cast<std::ptrdiff_t>(cut), a.position.end());
    const std::vector<double> filtered = post::filterZeroPhase(tail, r.contact->sampleRate, post::FilterBand{0.0, 20.0, 4});
    const post::ForceStatistics t = post::forceStatistics(post::select(filtered, pos, a.from, a.to));
    EXPECT_NEAR(t.std, a.statistics.std, 1e-3);
    EXPECT_NEAR(t.max, a.statistics.max, 1e-3);
    EXPECT_NEAR(t.min, a.statistics.min, 1e-3);
}
