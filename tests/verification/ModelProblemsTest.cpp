// The seed paper's model problems 1-3 (samples/model-problem-N.json) with the finite element
// solver against the closed-form modal series, for the seed's three schemes and both damping
// models, at the seed's settings (0.25 m elements, 1 ms). The error bounds below are the
// measured errors of docs/verification.md with a margin of about 30 %: they guard the accuracy
// reached, and the convergence tests show the errors vanish at the schemes' orders.
#include "analytic/ModelProblemStudy.h"
#include "analytic/StringSolutions.h"
#include "io/ModelIO.h"

#include <cmath>
#include <cstdio>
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

analytic::StudySettings settings(int problem, const IntegratorSpec& integrator, DampingModel damping) {
    analytic::StudySettings s;
    s.problem = problem;
    s.integrator = integrator;
    s.damping = damping;
    return s;
}

analytic::StudySettings settings(int problem, const char* scheme, DampingModel damping) {
    return settings(problem, *namedIntegrator(scheme), damping);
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
double refinementOrder(int problem, const IntegratorSpec& integrator, bool shape) {
    const Model base = sample(problem);
    double previous = 0.0, order = 0.0;
    for (double h : {0.25, 0.125, 0.0625}) {
        analytic::StudySettings s = settings(problem, integrator, DampingModel::Rayleigh);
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

double refinementOrder(int problem, const char* scheme, bool shape) {
    return refinementOrder(problem, *namedIntegrator(scheme), shape);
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

// The candidates for a second-order default (docs/validation.md, "Second-order default scheme"):
// generalized-alpha with rho_inf 0.3 to 0.9 keeps the second order under refinement.
TEST(ModelProblems, GeneralizedAlphaCandidatesConvergeWithSecondOrderUnderRefinement) {
    for (double rho : {0.3, 0.5, 0.8, 0.9}) {
        const double p1 = refinementOrder(1, generalizedAlphaIntegrator(rho), false);
        const double p3 = refinementOrder(3, generalizedAlphaIntegrator(rho), true);
        std::printf("rho_inf %.1f: order %.2f (problem 1), %.2f (problem 3)\n", rho, p1, p3);
        EXPECT_NEAR(p1, 2.0, 0.2) << rho;
        EXPECT_NEAR(p3, 2.0, 0.3) << rho;
    }
}

// Spurious mid-span velocity of problem 2 (RMS away from the pulses, h = 0.25 m, dt = 1 ms)
// along the generalized-alpha family, against the seed's Newmark 0.3025/0.6, without and with
// the samples' Rayleigh damping (docs/verification.md, "Spurious velocity along the
// generalized-alpha family"). Measured: seed 1.271 / 0.304 m/s; rho_inf 0.1: 1.327 / 0.280,
// 0.3: 1.290 / 0.151, 0.5: 1.626 / 0.381, 0.8: 6.107 / 0.684, 0.9: 10.02 / 0.689, 1.0: 11.51 / 0.683.
TEST(ModelProblems, SpuriousVelocityOfProblem2AlongTheGeneralizedAlphaFamily) {
    const Model base = sample(2);
    const auto rms = [&](const IntegratorSpec& integrator, DampingModel damping) {
        return analytic::runModelProblem(base, settings(2, integrator, damping)).velocityRmsError;
    };
    const IntegratorSpec seed = *namedIntegrator("newmark-0.3025-0.6");
    const double seedViscous = rms(seed, DampingModel::Viscous);
    const double seedRayleigh = rms(seed, DampingModel::Rayleigh);
    std::printf("scheme | viscous m/s | Rayleigh m/s\nnewmark-0.3025-0.6 | %.4f | %.4f\n", seedViscous, seedRayleigh);
    const double rhos[] = {0.1, 0.3, 0.5, 0.8, 0.9, 1.0};
    enum { Rho01, Rho03, Rho05, Rho08, Rho09, Rho10, Count };
    double viscous[Count], rayleigh[Count];
    for (int i = 0; i < Count; ++i) {
        viscous[i] = rms(generalizedAlphaIntegrator(rhos[i]), DampingModel::Viscous);
        rayleigh[i] = rms(generalizedAlphaIntegrator(rhos[i]), DampingModel::Rayleigh);
        std::printf("generalized-alpha %.1f | %.4f | %.4f\n", rhos[i], viscous[i], rayleigh[i]);
        if (i > Rho03) {
            EXPECT_GT(viscous[i], viscous[i - 1]) << rhos[i]; // less dissipation, more left
        }
    }
    // rho_inf 0.1 and 0.3 suppress it as well as the seed's scheme (within 10 %; with Rayleigh
    // damping 0.3 leaves half of it), 0.5 within 35 %.
    EXPECT_LT(viscous[Rho01], 1.10 * seedViscous);
    EXPECT_LT(rayleigh[Rho01], 1.10 * seedRayleigh);
    EXPECT_LT(viscous[Rho03], 1.10 * seedViscous);
    EXPECT_LT(rayleigh[Rho03], 0.6 * seedRayleigh);
    EXPECT_LT(viscous[Rho05], 1.35 * seedViscous);
    EXPECT_LT(rayleigh[Rho05], 1.35 * seedRayleigh);
    // rho_inf 0.8 and 0.9 leave 5-8 times the seed's without Rayleigh damping, and the samples'
    // Rayleigh damping brings them only to the trapezoidal rule's level, twice the seed's.
    EXPECT_GT(viscous[Rho08], 4.0 * seedViscous);
    EXPECT_GT(viscous[Rho09], 7.0 * seedViscous);
    EXPECT_GT(rayleigh[Rho08], 2.0 * seedRayleigh);
    EXPECT_GT(rayleigh[Rho09], 2.0 * seedRayleigh);
    EXPECT_NEAR(rayleigh[Rho09], rayleigh[Rho10], 0.05 * rayleigh[Rho10]);
}
