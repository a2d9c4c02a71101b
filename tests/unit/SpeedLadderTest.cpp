// The speed ladder of `assess --speeds`: the line at increasing speeds, stopping at the first
// that fails the design criteria; each run covers the model's own stretch of line.
#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "study/SpeedLadder.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace catenary;

namespace {

// The stitched 250 km/h sample, short and coarse: 1.5 s at 250 km/h over spans 1 and 2.
Model shortStitchedLine() {
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/stitched-250.json");
    m.dynamics.duration = 1.5;
    m.dynamics.timeStep = 1e-3;
    m.discretization.maxElementLength = 0.5;
    m.analysis.from = 20.0;
    m.analysis.to = 90.0;
    return m;
}

post::CriteriaSpec bundledCriteria() {
    return post::loadCriteria(std::string(CATENARY_SOURCE_DIR) + "/resources/criteria/en50367-design.json");
}

} // namespace

TEST(SpeedLadder, StopsAtTheFirstSpeedThatFailsAndScalesTheDuration) {
    const Model model = shortStitchedLine();
    const study::SpeedLadder ladder =
        study::runSpeedLadder(model, {200.0, 260.0, 300.0, 340.0}, bundledCriteria(), post::DesignChoice{});
    ASSERT_EQ(ladder.steps.size(), 3u); // 340 km/h is not run
    ASSERT_TRUE(ladder.fitUpToKmh && ladder.firstFailureKmh);
    EXPECT_EQ(*ladder.fitUpToKmh, 260.0);
    EXPECT_EQ(*ladder.firstFailureKmh, 300.0);
    EXPECT_TRUE(ladder.steps[0].failed.empty());
    EXPECT_TRUE(ladder.steps[1].failed.empty());
    EXPECT_NEAR(ladder.steps[0].duration, 1.5 * 250.0 / 200.0, 1e-12); // the same stretch of line
    EXPECT_EQ(ladder.steps[0].assessment.speedKmh, 200.0);
    // 300 km/h is above 70 % of the contact wire's wave speed: 0.7 sqrt(15 kN / 1.067 kg/m) = 298.8 km/h
    bool waveSpeedFailed = false;
    for (const post::CriterionResult& row : ladder.steps[2].assessment.rows) {
        if (row.criterion == "wave_speed") {
            EXPECT_NEAR(row.limit, 0.7 * std::sqrt(15000.0 / 1.067) * 3.6, 1e-9);
            waveSpeedFailed = row.verdict == post::Verdict::Failed;
        }
    }
    EXPECT_TRUE(waveSpeedFailed);
    const std::string csv = study::speedLadderCsv(ladder);
    EXPECT_NE(csv.find("speed_km_h,duration_s,verdict"), std::string::npos);
    EXPECT_NE(study::speedLadderJson(ladder).find("\"fit_up_to_km_h\": 260"), std::string::npos);
}

TEST(SpeedLadder, RefusesSpeedsThatDoNotIncrease) {
    const Model model = shortStitchedLine();
    EXPECT_THROW(study::runSpeedLadder(model, {250.0, 200.0}, bundledCriteria(), post::DesignChoice{}), Error);
    EXPECT_THROW(study::runSpeedLadder(model, {}, bundledCriteria(), post::DesignChoice{}), Error);
    post::DesignChoice bad;
    bad.supply = "dc-25kv";
    EXPECT_THROW(study::runSpeedLadder(model, {200.0}, bundledCriteria(), bad), Error);
}
