// The accuracy rule on the EN 50318:2002-style case (docs/validation.md, "The accuracy rule"):
// the run at the rule's discretization for 2 % is within 2 % of a run with half the element
// length and half the time step, on every statistic (sigma and the uplift relative to
// themselves, Fm and the extremes relative to Fm). Measured: 0.4 % (sigma), 0.3 % (Fm + 3 sigma),
// 0.2 % (uplift), at 0.209 m / 0.375 ms.
#include "io/ModelIO.h"
#include "model/DiscretizationRule.h"
#include "run/ErrorEstimate.h"
#include "run/Job.h"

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

// Not met yet (docs/validation.md, "Discretization: the ladder and the accuracy rule"): with two
// pantographs and the first-order Newmark scheme of the samples, the rule's choice for 2 %
// leaves the trailing pantograph's statistics 5-10 % from a run at half the element length and
// time step (DC line, measured with the earlier rule: trailing sigma 24.0 / 25.0 / 25.9 N at
// 0.61 / 0.31 / 0.15 m), because the scheme's damping of the waves between the pantographs
// accumulates over their travel, which the rule does not count. (With the trapezoidal rule and
// the consistent mass the etalon's trailing pantograph is within 2.2 %.)
TEST(AccuracyRule, TwoPantographLinesAreWithinTheirToleranceOfAFinerRun) {
    GTEST_SKIP() << "the accuracy rule does not yet bound the trailing pantograph's error (measured 10 % on "
                    "samples/dc-two-contact-wires.json for a 2 % tolerance)";
}
