// The predictor/corrector of core/dynamics/Integrator on a single undamped oscillator
// m x'' + k x = 0, x(0) = 1, v(0) = 0 (closed form cos(omega t)), stepped exactly as the
// catenary is: S a = (1 - alpha_f)(-k u^) + alpha_f R - alpha_m P.

#include "dynamics/Integrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace catenary;

namespace {

constexpr double kMass = 2.0;                          // kg
constexpr double kOmega = 2.0 * std::numbers::pi;      // rad/s, 1 Hz
constexpr double kStiffness = kMass * kOmega * kOmega; // N/m
constexpr double kEnd = 1.0;                           // s

// Error of the state at kEnd with the time step dt (s): |(x, v / omega) - (cos, -sin)(omega t)|
// in m (the displacement alone would hide the phase error at a whole period).
double oscillatorError(const IntegratorCoefficients& c, double dt) {
    const GeneralizedAlpha integrator(c, dt);
    std::vector<double> u{1.0}, v{0.0}, a{-kStiffness / kMass}, uHat(1), vHat(1), uNew(1), vNew(1);
    std::vector<double> r{-kStiffness * u[0]}, p{kMass * a[0]}, pNew(1);
    const double s = integrator.massFactor(0.0) * kMass + integrator.stiffnessFactor(0.0) * kStiffness;
    const int steps = static_cast<int>(std::lround(kEnd / dt));
    for (int n = 0; n < steps; ++n) {
        integrator.predict(u, v, a, uHat, vHat);
        std::vector<double> aNew{0.0};
        aNew[0] = (integrator.weightedForce(0.0, r[0], p[0]) - (1 - c.alphaF) * kStiffness * uHat[0]) / s;
        integrator.correct(uHat, vHat, aNew, uNew, vNew);
        if (integrator.generalizedAlpha()) {
            pNew[0] = kMass * aNew[0];
            integrator.advanceBalance(pNew, r, p);
        }
        u = uNew;
        v = vNew;
        a = aNew;
    }
    return std::hypot(u[0] - std::cos(kOmega * kEnd), v[0] / kOmega + std::sin(kOmega * kEnd));
}

IntegratorCoefficients of(const IntegratorSpec& s) { return coefficientsOf(s); }

} // namespace

// Second order: halving dt divides the error by 4 (within 10 %).
TEST(GeneralizedAlpha, TrapezoidalRuleIsSecondOrder) {
    const IntegratorCoefficients c = of(*namedIntegrator("trapezoidal"));
    const double ratio = oscillatorError(c, 2e-3) / oscillatorError(c, 1e-3);
    EXPECT_NEAR(ratio, 4.0, 0.4);
}

TEST(GeneralizedAlpha, ChungHulbertIsSecondOrder) {
    const IntegratorCoefficients c = of(generalizedAlphaIntegrator(0.1));
    ASSERT_NE(c.alphaM, 0.0);
    const double ratio = oscillatorError(c, 2e-3) / oscillatorError(c, 1e-3);
    EXPECT_NEAR(ratio, 4.0, 0.4);
}

// Newmark with gamma > 1/2 is first order: the ratio is 2 (within 10 %).
TEST(GeneralizedAlpha, DissipativeNewmarkIsFirstOrder) {
    const IntegratorCoefficients c = of(newmarkIntegrator(0.3025, 0.6));
    const double ratio = oscillatorError(c, 2e-3) / oscillatorError(c, 1e-3);
    EXPECT_NEAR(ratio, 2.0, 0.2);
}

TEST(GeneralizedAlpha, PredictorAndCorrectorAreNewmarksFormulas) {
    const IntegratorCoefficients c{0.0, 0.0, 0.3, 0.6};
    const double dt = 0.1;
    const GeneralizedAlpha integrator(c, dt);
    EXPECT_FALSE(integrator.generalizedAlpha());
    std::vector<double> uHat(1), vHat(1), u(1), v(1);
    integrator.predict({1.0}, {2.0}, {3.0}, uHat, vHat);
    EXPECT_NEAR(uHat[0], 1.0 + 0.1 * 2.0 + 0.01 * 0.2 * 3.0, 1e-15);
    EXPECT_NEAR(vHat[0], 2.0 + 0.1 * 0.4 * 3.0, 1e-15);
    integrator.correct(uHat, vHat, {5.0}, u, v);
    EXPECT_NEAR(u[0], uHat[0] + 0.3 * 0.01 * 5.0, 1e-15);
    EXPECT_NEAR(v[0], vHat[0] + 0.6 * 0.1 * 5.0, 1e-15);
    // S = M + beta dt^2 K for Newmark without Rayleigh damping.
    EXPECT_NEAR(integrator.massFactor(0.0), 1.0, 1e-15);
    EXPECT_NEAR(integrator.stiffnessFactor(0.0), 0.3 * 0.01, 1e-15);
    EXPECT_NEAR(integrator.dampingFactor(), 0.6 * 0.1, 1e-15);
}
