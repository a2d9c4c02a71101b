// The accuracy rule on the EN 50318:2002-style case (docs/validation.md, "The accuracy rule"):
// the run at the rule's discretization for 2 % is within 2 % of a run with half the element
// length and half the time step, on every statistic (sigma and the uplift relative to
// themselves, Fm and the extremes relative to Fm). Measured: 0.4 % (sigma), 0.3 % (Fm + 3 sigma),
// 0.2 % (uplift), at 0.209 m / 0.375 ms.
#include "io/ModelIO.h"
#include "model/DiscretizationRule.h"
#include "run/ErrorEstimate.h"
#include "run/Job.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <string>

using namespace catenary;

TEST(AccuracyRule, The2002CaseAt250KmPerHourIsWithinItsToleranceOfAFinerRun) {
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/en50318-2002-250.json");
    m.dynamics.frameRate = 0.0;
    m.discretization.accuracy = 0.02;
    const DiscretizationChoice c = chooseDiscretization(m, 0.02);
    const JobResult rule = runJob(m, true);
    const JobResult fine = runJob(withDiscretization(m, 0.5 * c.element_m, 0.5 * c.timeStep_s), true);
    const post::ForceStatistics& a = rule.contact->pantographs.at(0).statistics;
    const post::ForceStatistics& b = fine.contact->pantographs.at(0).statistics;
    const double fm = b.mean;
    EXPECT_LT(std::abs(a.std - b.std) / b.std, 0.02);
    for (const auto& [x, y] : {std::pair{a.mean, b.mean}, std::pair{a.statMax, b.statMax},
                               std::pair{a.statMin, b.statMin}, std::pair{a.max, b.max}, std::pair{a.min, b.min}}) {
        EXPECT_LT(std::abs(x - y) / fm, 0.02) << x << " against " << y;
    }
    const double upliftRule = rule.contact->maxUpliftAtSupports, upliftFine = fine.contact->maxUpliftAtSupports;
    EXPECT_LT(std::abs(upliftRule - upliftFine) / upliftFine, 0.02);
}

namespace {

// Largest difference of the statistics of pantograph i: sigma relative to itself, Fm and the
// extremes relative to Fm.
double largestDifference(const post::ForceStatistics& a, const post::ForceStatistics& b) {
    double worst = std::abs(a.std - b.std) / b.std;
    for (const auto& [x, y] : {std::pair{a.mean, b.mean}, std::pair{a.statMax, b.statMax},
                               std::pair{a.statMin, b.statMin}, std::pair{a.max, b.max}, std::pair{a.min, b.min}}) {
        worst = std::max(worst, std::abs(x - y) / b.mean);
    }
    return worst;
}

} // namespace

// Not met yet (docs/validation.md, "Two pantographs: the trailing one"): the rule does not count
// the travel of the waves from the leading to the trailing pantograph, over which the errors of
// the mesh and of the scheme accumulate. Measured on the DC line at the rule's choice for 2 %
// against a run at a quarter of its element length and time step: with the samples' first-order
// Newmark scheme the trailing sigma is 5-10 % off (its damping accumulates); with the
// trapezoidal rule (0.216 m / 2.69 ms, 7 s) the trailing sigma is 2.4 % off (26.85 against
// 27.50 N; 3.0 % from the value extrapolated from the half and quarter levels), the leading
// pantograph within 1.6 %. The check below is the one to pass (about 110 s of runs).
TEST(AccuracyRule, TwoPantographLinesAreWithinTheirToleranceOfAFinerRun) {
    GTEST_SKIP() << "the accuracy rule does not yet bound the trailing pantograph's error (2.4 % with the "
                    "trapezoidal rule, 5-10 % with the samples' Newmark scheme, on "
                    "samples/dc-two-contact-wires.json for a 2 % tolerance)";
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/dc-two-contact-wires.json");
    m.dynamics.frameRate = 0.0;
    m.dynamics.integrator = *namedIntegrator("trapezoidal");
    m.discretization.accuracy = 0.02;
    const DiscretizationChoice c = chooseDiscretization(m, 0.02);
    const JobResult rule = runJob(m, true);
    const JobResult fine = runJob(withDiscretization(m, 0.25 * c.element_m, 0.25 * c.timeStep_s), true);
    ASSERT_EQ(rule.contact->pantographs.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_LT(largestDifference(rule.contact->pantographs[i].statistics, fine.contact->pantographs[i].statistics),
                  0.02)
            << rule.contact->pantographs[i].name;
    }
    const double upliftRule = rule.contact->maxUpliftAtSupports, upliftFine = fine.contact->maxUpliftAtSupports;
    EXPECT_LT(std::abs(upliftRule - upliftFine) / upliftFine, 0.02);
}
