// The seed paper's model problems 1-3 (samples/model-problem-N.json) with the finite element
// solver against the closed-form modal series, for the seed's three schemes and both damping
// models, at the seed's settings (0.25 m elements, 1 ms). The error bounds below are the
// measured errors of docs/verification.md with a margin of about 30 %: they guard the accuracy
// reached, and the convergence tests show the errors vanish at the schemes' orders.
#include "analytic/ModelProblemStudy.h"
#include "analytic/StringSolutions.h"
#include "io/ModelIO.h"

#include <cmath>
#include <gtest/gtest.h>
#include <string>

using namespace catenary;

namespace {

Model sample(int problem) {
    return loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/model-problem-" + std::to_string(problem) + ".json");
}

struct Bounds {
    int problem;
    const char* scheme;
    DampingModel damping;
    double displacement; // relative L2 of the mid-span displacement history
    double velocity;     // relative L2 of the mid-span velocity (P1, P3); RMS m/s away from pulses (P2)
    double shape;        // relative L2 of the wave shape (P2 at 0.1 s, P3 with the force at mid-span)
};

// Measured (h = 0.25 m, dt = 1 ms): see docs/verification.md.
const Bounds kBounds[] = {
    {1, "generalized-alpha-0.1", DampingModel::Viscous, 0.0091, 0.21, 0},
    {1, "newmark-0.3025-0.6", DampingModel::Viscous, 0.015, 0.20, 0},
    {1, "trapezoidal", DampingModel::Viscous, 0.0053, 0.23, 0},
    {1, "generalized-alpha-0.1", DampingModel::Rayleigh, 0.0030, 0.040, 0},
    {1, "newmark-0.3025-0.6", DampingModel::Rayleigh, 0.011, 0.061, 0},
    {1, "trapezoidal", DampingModel::Rayleigh, 0.0008, 0.021, 0},
    {2, "generalized-alpha-0.1", DampingModel::Viscous, 0.16, 1.7, 0.12},
    {2, "newmark-0.3025-0.6", DampingModel::Viscous, 0.15, 1.7, 0.11},
    {2, "trapezoidal", DampingModel::Viscous, 0.20, 15.0, 0.17},
    {2, "generalized-alpha-0.1", DampingModel::Rayleigh, 0.038, 0.36, 0.040},
    {2, "newmark-0.3025-0.6", DampingModel::Rayleigh, 0.049, 0.40, 0.032},
    {2, "trapezoidal", DampingModel::Rayleigh, 0.028, 0.89, 0.015},
    {3, "generalized-alpha-0.1", DampingModel::Viscous, 0.041, 0.74, 0.073},
    {3, "newmark-0.3025-0.6", DampingModel::Viscous, 0.029, 0.54, 0.054},
    {3, "trapezoidal", DampingModel::Viscous, 0.019, 0.74, 0.034},
    {3, "generalized-alpha-0.1", DampingModel::Rayleigh, 0.020, 0.39, 0.034},
    {3, "newmark-0.3025-0.6", DampingModel::Rayleigh, 0.017, 0.25, 0.030},
    {3, "trapezoidal", DampingModel::Rayleigh, 0.0059, 0.15, 0.010},
};

analytic::StudySettings settings(int problem, const char* scheme, DampingModel damping) {
    analytic::StudySettings s;
    s.problem = problem;
    s.integrator = *namedIntegrator(scheme);
    s.damping = damping;
    return s;
}

} // namespace

TEST(ModelProblems, AllSchemesAndDampingModelsStayWithinTheirErrorBounds) {
    Model base[3] = {sample(1), sample(2), sample(3)};
    for (const Bounds& b : kBounds) {
        const auto r = analytic::runModelProblem(base[b.problem - 1], settings(b.problem, b.scheme, b.damping));
        const std::string label = "problem " + std::to_string(b.problem) + " " + b.scheme +
                                  (b.damping == DampingModel::Viscous ? " viscous" : " rayleigh");
        EXPECT_LT(r.displacementError, b.displacement) << label;
        EXPECT_LT(b.problem == 2 ? r.velocityRmsError : r.velocityError, b.velocity) << label;
        if (b.problem > 1) {
            EXPECT_LT(r.shapeError, b.shape) << label;
        }
    }
}

// The seed's observation: without Rayleigh damping the trapezoidal rule leaves strong spurious
// velocity oscillations after the impulse; the dissipative schemes remove most of them.
TEST(ModelProblems, TrapezoidalRuleKeepsSpuriousOscillationsAfterTheImpulse) {
    const Model base = sample(2);
    const double trap = analytic::runModelProblem(base, settings(2, "trapezoidal", DampingModel::Viscous)).velocityRmsError;
    const double ga =
        analytic::runModelProblem(base, settings(2, "generalized-alpha-0.1", DampingModel::Viscous)).velocityRmsError;
    const double nm =
        analytic::runModelProblem(base, settings(2, "newmark-0.3025-0.6", DampingModel::Viscous)).velocityRmsError;
    EXPECT_GT(trap, 5.0 * ga);
    EXPECT_GT(trap, 5.0 * nm);
}

TEST(ModelProblems, KeyNumbersOfTheSeedData) {
    // Problem 1: static deflection F L / 4T = 6.25 mm, period 2 L / c = 0.7071 s.
    const auto p1 = analytic::runModelProblem(sample(1), settings(1, "trapezoidal", DampingModel::Viscous));
    EXPECT_NEAR(p1.displacement.front(), 6.25e-3, 1e-9); // linear elements are exact at nodes
    std::vector<double> upCrossings;
    for (std::size_t i = 1; i < p1.displacement.size(); ++i) {
        if (p1.displacement[i - 1] < 0 && p1.displacement[i] >= 0) {
            const double f = -p1.displacement[i - 1] / (p1.displacement[i] - p1.displacement[i - 1]);
            upCrossings.push_back(p1.times[i - 1] + f * (p1.times[i] - p1.times[i - 1]));
        }
    }
    ASSERT_GE(upCrossings.size(), 2u);
    EXPECT_NEAR(upCrossings[1] - upCrossings[0], 2 * 50.0 / std::sqrt(20000.0), 2e-3);
    // Problem 2: plateau S / (2 m c) = 88.4 mm at mid-span before the reflections return.
    const auto p2 = analytic::runModelProblem(sample(2), settings(2, "newmark-0.3025-0.6", DampingModel::Rayleigh));
    double plateau = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < p2.times.size(); ++i) {
        if (p2.times[i] > 0.05 && p2.times[i] < 0.15) {
            plateau += p2.displacement[i];
            ++n;
        }
    }
    EXPECT_NEAR(plateau / n, 25.0 / (2 * std::sqrt(20000.0)), 1.5e-3);
    // Problem 3: the largest displacement is at the force (subcritical speed 135 < c = 141 m/s).
    const auto p3 = analytic::runModelProblem(sample(3), settings(3, "newmark-0.3025-0.6", DampingModel::Rayleigh));
    std::size_t imax = 0;
    for (std::size_t i = 0; i < p3.shape.size(); ++i) {
        if (p3.shape[i] > p3.shape[imax]) {
            imax = i;
        }
    }
    EXPECT_NEAR(p3.shapeX[imax], 25.0, 1.0);
}

namespace {

// Observed order when h and dt are halved together at Courant number 0.5.
double refinementOrder(int problem, const char* scheme, bool shape) {
    const Model base = sample(problem);
    double previous = 0.0, order = 0.0;
    for (double h : {0.25, 0.125, 0.0625}) {
        analytic::StudySettings s = settings(problem, scheme, DampingModel::Rayleigh);
        s.elementLength = h;
        s.timeStep = 0.5 * h / std::sqrt(20000.0);
        if (problem == 1) {
            s.duration = 0.5;
        }
        const auto r = analytic::runModelProblem(base, s);
        const double e = shape ? r.shapeError : r.displacementError;
        if (previous > 0.0) {
            order = std::log2(previous / e);
        }
        previous = e;
    }
    return order;
}

} // namespace

TEST(ModelProblems, SecondOrderSchemesConvergeWithSecondOrderUnderRefinement) {
    EXPECT_NEAR(refinementOrder(1, "trapezoidal", false), 2.0, 0.2);
    EXPECT_NEAR(refinementOrder(1, "generalized-alpha-0.1", false), 2.0, 0.2);
    EXPECT_NEAR(refinementOrder(3, "trapezoidal", true), 2.0, 0.3);
    EXPECT_NEAR(refinementOrder(3, "generalized-alpha-0.1", true), 2.0, 0.3);
}

TEST(ModelProblems, DissipativeNewmarkConvergesWithFirstOrderUnderRefinement) {
    EXPECT_NEAR(refinementOrder(1, "newmark-0.3025-0.6", false), 1.0, 0.15);
    EXPECT_NEAR(refinementOrder(3, "newmark-0.3025-0.6", true), 1.0, 0.15);
}
