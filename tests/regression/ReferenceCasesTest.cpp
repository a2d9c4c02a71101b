// Regression of the reference samples against stored results (docs/validation.md). The stored
// values are this program's own results; the tolerances are tight enough to see any change of
// the numerics (a faster solver must give the same answer) and loose enough for round-off.
#include "io/ModelIO.h"
#include "run/Job.h"
#include "util/ThreadChoice.h"

#include <gtest/gtest.h>
#include <string>

using namespace catenary;

namespace {

struct Expected {
    const char* pantograph;
    double mean, std, max, min; // N, 0-20 Hz, analysis section
    double contactLoss;         // %
};

JobResult runSample(const std::string& name) {
    const Model model = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/" + name + ".json");
    return runJob(model, true);
}

void check(const JobResult& r, const std::vector<Expected>& expected, double upliftMm) {
    ASSERT_TRUE(r.contact);
    ASSERT_EQ(r.contact->pantographs.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const post::PantographAnalysis& p = r.contact->pantographs[i];
        const Expected& e = expected[i];
        EXPECT_EQ(p.name, e.pantograph);
        EXPECT_NEAR(p.statistics.mean, e.mean, 0.1) << e.pantograph;
        EXPECT_NEAR(p.statistics.std, e.std, 0.1) << e.pantograph;
        EXPECT_NEAR(p.statistics.max, e.max, 0.5) << e.pantograph;
        EXPECT_NEAR(p.statistics.min, e.min, 0.5) << e.pantograph;
        EXPECT_NEAR(p.contactLossPercent, e.contactLoss, 0.02) << e.pantograph;
    }
    EXPECT_NEAR(1000.0 * r.contact->maxUpliftAtSupports, upliftMm, 0.2);
}

} // namespace

TEST(ReferenceCases, En50318_2002At250) {
    check(runSample("en50318-2002-250"), {{"pantograph", 115.702, 27.803, 167.032, 52.430, 0.0}}, 51.288);
}

TEST(ReferenceCases, En50318_2002At300) {
    check(runSample("en50318-2002-300"), {{"pantograph", 113.616, 34.213, 204.718, 34.038, 0.0}}, 64.000);
}

TEST(ReferenceCases, SectionOverlapTouchesBothContactWires) {
    const JobResult r = runSample("section-overlap");
    check(r, {{"pantograph", 114.497, 31.072, 224.256, 5.047, 0.550}}, 58.530);
    // In the overlap the strip carries both contact wires for a stretch around the crossing.
    const post::PantographAnalysis& p = r.contact->pantographs[0];
    ASSERT_EQ(p.wireNames.size(), 2u);
    int both = 0;
    double from = 1e9, to = -1e9;
    for (std::size_t k = 0; k < p.position.size(); ++k) {
        if (p.wireForce[0][k] > 0.0 && p.wireForce[1][k] > 0.0) {
            ++both;
            from = std::min(from, p.position[k]);
            to = std::max(to, p.position[k]);
        }
        EXPECT_NEAR(p.wireForce[0][k] + p.wireForce[1][k], p.rawForce[k], 1e-9);
    }
    EXPECT_GT(both, 10);
    EXPECT_GT(from, 400.0);
    EXPECT_LT(to, 440.0);
    // Before the overlap only section A's wire is touched, after it only B's.
    for (std::size_t k = 0; k < p.position.size(); ++k) {
        if (p.position[k] < 390.0) {
            EXPECT_EQ(p.wireForce[1][k], 0.0);
        }
        if (p.position[k] > 450.0) {
            EXPECT_EQ(p.wireForce[0][k], 0.0);
        }
    }
}

TEST(ReferenceCases, DcLineWithTwoContactWiresAndTwoPantographs) {
    const JobResult r = runSample("dc-two-contact-wires");
    check(r, {{"leading", 146.310, 21.338, 233.838, 91.900, 0.0}, {"trailing", 146.871, 25.278, 222.736, 84.874, 0.0}},
          43.670);
    // Both contact wires carry about half of the force.
    const post::PantographAnalysis& p = r.contact->pantographs[0];
    ASSERT_EQ(p.wireNames.size(), 2u);
    double f1 = 0.0, f2 = 0.0;
    for (std::size_t k = 0; k < p.position.size(); ++k) {
        f1 += p.wireForce[0][k];
        f2 += p.wireForce[1][k];
    }
    EXPECT_NEAR(f1 / (f1 + f2), 0.5, 0.05);
}

// Stitched and compound lines (samples with data sources; docs/validation.md, "Stitched and
// compound catenaries"): statistics, uplift at the supports and the elasticity uniformity of the
// analysis spans.
TEST(ReferenceCases, StitchedLineAt250) {
    const JobResult r = runSample("stitched-250");
    check(r, {{"pantograph", 69.714, 19.113, 118.751, 28.791, 0.0}}, 47.418);
    EXPECT_EQ(r.statics.slackDroppers, 0);
}

TEST(ReferenceCases, StitchedLineAt350) {
    check(runSample("stitched-350"), {{"pantograph", 115.314, 26.626, 182.601, 54.040, 0.0}}, 60.109);
}

TEST(ReferenceCases, CompoundLineAt270) {
    check(runSample("compound-270"), {{"pantograph", 114.504, 23.716, 159.779, 64.164, 0.0}}, 38.313);
}

// The time step's work on one thread or on two (split solve, products, passes, refactorizations,
// contact columns solved ahead) gives the same bits: the thread choice never changes a result.
// The DC line (27 324 DOFs, split solve, two pantographs, dropper changes), its first 2 s.
TEST(ReferenceCases, OneThreadAndTwoGiveTheSameBits) {
    if (!secondThreadAvailable()) {
        GTEST_SKIP() << "needs a second thread (OpenMP with 2 or more threads)";
    }
    Model model = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/dc-two-contact-wires.json");
    model.dynamics.duration = 2.0;
    model.analysis.from.reset(); // the whole run
    model.analysis.to.reset();
    std::vector<JobResult> results;
    for (const StepThreads threads : {StepThreads::One, StepThreads::Two, StepThreads::Auto}) {
        const StepThreadsOfThisThread fixed(threads);
        results.push_back(runJob(model, true));
    }
    ASSERT_TRUE(results[0].contact && results[0].dynamics);
    EXPECT_EQ(results[0].dynamics->parallelSolves, 0);
    EXPECT_EQ(results[1].dynamics->parallelSolves, results[1].dynamics->solves);
    EXPECT_GT(results[0].dynamics->factorizations, 1) << "no dropper change in the first 2 s";
    for (std::size_t k = 1; k < results.size(); ++k) {
        ASSERT_TRUE(results[k].contact);
        const auto& a = results[0].contact->pantographs;
        const auto& b = results[k].contact->pantographs;
        ASSERT_EQ(a.size(), 2u);
        ASSERT_EQ(b.size(), a.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i].rawForce, b[i].rawForce) << a[i].name << ", run " << k;
            EXPECT_EQ(a[i].headHeight, b[i].headHeight) << a[i].name << ", run " << k;
        }
        EXPECT_EQ(results[0].contact->maxUpliftAtSupports, results[k].contact->maxUpliftAtSupports);
    }
}
