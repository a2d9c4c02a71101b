// The discretization ladder (study/Convergence) against closed forms: on the seed's model
// problems its estimated errors must bound the true errors of the probe extremes, and on the
// EN 50318:2002-style case the chosen level must be within the tolerance of a finer run.
#include "analytic/StringSolutions.h"
#include "io/ModelIO.h"
#include "study/Convergence.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <string>

using namespace catenary;

namespace {

Model sample(const std::string& name) {
    return loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/" + name + ".json");
}

analytic::StringData stringOf(const Model& m) {
    analytic::StringData d;
    const WireSpec& w = m.sections[0].wires[0];
    d.length = m.sections[0].spanLengths[0];
    d.tension = w.tension;
    d.massPerLength = w.massPerLength;
    d.damping = analytic::Damping::Viscous;
    d.viscousRate = w.viscousDamping;
    return d;
}

// Extremes of the closed form at the probe's sample times (the same times as the solver's).
template <class Exact> std::pair<double, double> exactExtremes(const Exact& exact, double x, double rate, double end) {
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k / rate <= end + 1e-12; ++k) {
        const double w = exact.displacement(x, k / rate);
        lo = std::min(lo, w);
        hi = std::max(hi, w);
    }
    return {1e3 * lo, 1e3 * hi}; // mm
}

void expectBounded(const study::LadderResult& r, std::pair<double, double> exact, const std::string& label) {
    const double truth[2] = {exact.second, exact.first}; // max, then min (defineQuantities order)
    for (int i = 0; i < 2; ++i) {
        const study::ConvergenceQuantity& q = r.quantities[static_cast<std::size_t>(i)];
        for (std::size_t k = 0; k < q.value.size(); ++k) {
            const double trueError = std::abs(q.value[k] - truth[i]);
            // The modal series itself is exact to about 1e-4 of the range (2000 modes; its ringing
            // ahead of the moving force gives a minimum of -0.01 mm where the string is at rest).
            EXPECT_LE(trueError, q.estimatedError[k] + 1e-3 * q.scale)
                << label << " " << q.label << " level " << k << ": value " << q.value[k] << " exact " << truth[i]
                << " estimated error " << q.estimatedError[k];
        }
    }
}

} // namespace

TEST(Convergence, LadderErrorEstimatesBoundTheTrueErrorOfModelProblem1) {
    Model m = sample("model-problem-1");
    m.dynamics.outputRate = 250.0;
    study::LadderOptions o;
    o.levels = 4;
    o.finestElement_m = 0.125;
    o.finestTimeStep_s = 0.0005;
    const study::LadderResult r = study::runLadder(m, o);
    const analytic::ReleasedForce exact(stringOf(m), 10.0, 25.0);
    expectBounded(r, exactExtremes(exact, 25.0, 250.0, m.dynamics.duration), "problem 1");
}

TEST(Convergence, LadderErrorEstimatesBoundTheTrueErrorOfModelProblem3) {
    // At 135 m/s the force runs at 0.955 of the wave speed: elements of 0.125 m and more still
    // overshoot the maximum by 6-9 % (pre-asymptotic, the ladder 1 m ... 0.125 m alone would
    // not see it); from 0.0625 m on the levels agree to 0.01 %. The ladder reaches that range.
    Model m = sample("model-problem-3");
    m.dynamics.outputRate = 250.0;
    study::LadderOptions o;
    o.levels = 5;
    o.finestElement_m = 0.03125;
    o.finestTimeStep_s = 0.000125;
    const study::LadderResult r = study::runLadder(m, o);
    const analytic::MovingForce exact(stringOf(m), 110.0, 135.0);
    expectBounded(r, exactExtremes(exact, 25.0, 250.0, m.dynamics.duration), "problem 3");
    EXPECT_EQ(r.chosenLevel, 3); // 0.125 m overshoots by 5.8 %, 0.0625 m is within 0.02 %
}

// The error sequence of a second-order method: values S_k = S + c h_k^2 give the observed order
// 2, the exact extrapolation and the chosen level from the tolerance.
TEST(Convergence, RichardsonEstimateOfAnExactSecondOrderSequence) {
    study::LadderResult r;
    r.tolerance = 0.02;
    r.levels.resize(4);
    study::ConvergenceQuantity q;
    q.label = "σ";
    q.key = "p/std_N";
    q.scaleName = "σ";
    for (int k = 0; k < 4; ++k) {
        const double h = std::exp2(3 - k); // 8, 4, 2, 1
        q.value.push_back(30.0 + 0.05 * h * h);
    }
    r.quantities.push_back(q);
    study::estimateErrors(r);
    const study::ConvergenceQuantity& e = r.quantities[0];
    EXPECT_NEAR(e.order, 2.0, 1e-12);
    EXPECT_NEAR(e.extrapolated, 30.0, 1e-12);
    // The true errors, plus the finest level's correction (0.05) on the coarser levels.
    for (int k = 0; k < 4; ++k) {
        const double plus = k < 3 ? 0.05 : 0.0;
        EXPECT_NEAR(e.estimatedError[static_cast<std::size_t>(k)], e.value[static_cast<std::size_t>(k)] - 30.0 + plus,
                    1e-12);
    }
    // Relative errors 10.8 %, 2.8 %, 0.83 %, 0.17 %: level 2 is the coarsest within 2 %.
    EXPECT_EQ(r.chosenLevel, 2);
}

// Differences that change sign are not in the asymptotic range: the order falls back to 1,
// which doubles the finest level's correction compared with order 2.
TEST(Convergence, OscillatingSequenceFallsBackToFirstOrder) {
    study::LadderResult r;
    r.tolerance = 0.02;
    r.levels.resize(3);
    study::ConvergenceQuantity q;
    q.label = "uplift";
    q.key = "uplift_mm";
    q.scaleName = "uplift";
    q.value = {50.0, 54.0, 52.0};
    r.quantities.push_back(q);
    study::estimateErrors(r);
    EXPECT_DOUBLE_EQ(r.quantities[0].order, 1.0);
    EXPECT_DOUBLE_EQ(r.quantities[0].extrapolated, 50.0);
    EXPECT_DOUBLE_EQ(r.quantities[0].estimatedError[2], 2.0);
    EXPECT_DOUBLE_EQ(r.quantities[0].estimatedError[0], 2.0); // |50 - 50| + 2
    EXPECT_EQ(r.chosenLevel, -1);                             // 2 / 52 = 3.8 % > 2 %
}
