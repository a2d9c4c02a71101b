// Checks of the closed-form string solutions (core/analytic) with the seed paper's data:
// L = 50 m, T = 20 kN, m = 1 kg/m, F = 10 N and S = 25 kg m/s at mid-span, moving F = 110 N at
// V = 135 m/s, viscous 2D/m = 0.010185342 1/s, Rayleigh alpha = 1.25e-2 1/s, beta = 1e-4 s.

#include "analytic/StringSolutions.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <gtest/gtest.h>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace {

using namespace catenary::analytic;

constexpr double kPi = std::numbers::pi;
constexpr double kLength = 50.0;             // m
constexpr double kTension = 20000.0;         // N
constexpr double kMass = 1.0;                // kg/m
constexpr double kForce = 10.0;              // N, problem 1
constexpr double kImpulse = 25.0;            // kg m/s, problem 2
constexpr double kMovingForce = 110.0;       // N, problem 3
constexpr double kSpeed = 135.0;             // m/s, problem 3
constexpr double kViscousRate = 0.010185342; // 1/s
constexpr double kAlpha = 1.25e-2;           // 1/s
constexpr double kBeta = 1e-4;               // s
constexpr double kMid = 0.5 * kLength;       // m

StringData seedData(Damping damping = Damping::None, int modes = 2000) {
    StringData d;
    d.length = kLength;
    d.tension = kTension;
    d.massPerLength = kMass;
    d.damping = damping;
    d.viscousRate = kViscousRate;
    d.alpha = kAlpha;
    d.beta = kBeta;
    d.modes = modes;
    return d;
}

double waveSpeed() {
    return std::sqrt(kTension / kMass);
}

// Exact static deflection under an upward force at xF.
double staticShape(double force, double xF, double x) {
    return x <= xF ? force * x * (kLength - xF) / (kTension * kLength)
                   : force * xF * (kLength - x) / (kTension * kLength);
}

// Distance from x to the nearest wave front of the impulse solution at time t (fronts at
// p +- c t for the images p = +-xS + 2kL).
double distanceToFront(double xS, double x, double t) {
    double best = 1e300;
    const double ct = waveSpeed() * t;
    for (int k = -20; k <= 20; ++k) {
        for (double p : {xS + 2.0 * kLength * k, -xS + 2.0 * kLength * k}) {
            best = std::min({best, std::abs(x - p - ct), std::abs(x - p + ct)});
        }
    }
    return best;
}

// Same for the kinks of the released static shape (images of xF and of the supports).
double distanceToKink(double xF, double x, double t) {
    double best = distanceToFront(xF, x, t);
    const double ct = waveSpeed() * t;
    for (int k = -20; k <= 20; ++k) {
        const double p = kLength * k;
        best = std::min({best, std::abs(x - p - ct), std::abs(x - p + ct)});
    }
    return best;
}

// Independent classical RK4 integration of one modal equation q'' + 2 h q' + w^2 q = f(t).
struct ModeOde {
    double omega; // rad/s
    double h;     // 1/s
    std::function<double(double)> load;
};

void rk4(const ModeOde& ode, double& q, double& v, double t0, double t1, int steps) {
    const double dt = (t1 - t0) / steps;
    const auto acc = [&](double t, double qq, double vv) {
        return ode.load(t) - 2.0 * ode.h * vv - ode.omega * ode.omega * qq;
    };
    double t = t0;
    for (int i = 0; i < steps; ++i) {
        const double k1q = v;
        const double k1v = acc(t, q, v);
        const double k2q = v + 0.5 * dt * k1v;
        const double k2v = acc(t + 0.5 * dt, q + 0.5 * dt * k1q, v + 0.5 * dt * k1v);
        const double k3q = v + 0.5 * dt * k2v;
        const double k3v = acc(t + 0.5 * dt, q + 0.5 * dt * k2q, v + 0.5 * dt * k2v);
        const double k4q = v + dt * k3v;
        const double k4v = acc(t + dt, q + dt * k3q, v + dt * k3v);
        q += dt / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
        v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        t += dt;
    }
}

// Contribution of mode n alone, as the difference of the n- and (n-1)-mode series.
template <class Problem, class... Args>
double modeContribution(StringData data, int n, double x, double t, bool velocity, Args... args) {
    data.modes = n;
    const Problem full(data, args...);
    data.modes = n - 1;
    const Problem rest(data, args...);
    return velocity ? full.velocity(x, t) - rest.velocity(x, t)
                    : full.displacement(x, t) - rest.displacement(x, t);
}

// ---------------------------------------------------------------------------------------------

TEST(AnalyticStringData, WaveSpeedFrequenciesAndDecay) {
    StringData d = seedData();
    EXPECT_NEAR(d.waveSpeed(), 141.42135623730951, 1e-12);
    EXPECT_NEAR(2.0 * kLength / d.waveSpeed(), 0.70710678118654752, 1e-14); // period, s
    EXPECT_NEAR(d.omega(1), kPi * d.waveSpeed() / kLength, 1e-12);
    EXPECT_NEAR(d.omega(7), 7.0 * d.omega(1), 1e-11);
    EXPECT_EQ(d.decay(1), 0.0);
    EXPECT_EQ(d.decay(1500), 0.0);

    d.damping = Damping::Viscous;
    EXPECT_DOUBLE_EQ(d.decay(1), 0.5 * kViscousRate);
    EXPECT_DOUBLE_EQ(d.decay(1500), 0.5 * kViscousRate);

    d.damping = Damping::Rayleigh;
    for (int n : {1, 10, 100, 2000, 6000}) {
        const double w = d.omega(n);
        EXPECT_DOUBLE_EQ(d.decay(n), 0.5 * (kAlpha + kBeta * w * w)) << "mode " << n;
    }
    // Critical damping h = omega near omega = 2/beta - alpha/2 = 19999.99 rad/s: modes up to 2250
    // are under-damped, from 2251 on over-damped.
    EXPECT_LT(d.decay(2250), d.omega(2250));
    EXPECT_GT(d.decay(2251), d.omega(2251));
    EXPECT_GT(kBeta * d.omega(2251), 2.0);
}

TEST(AnalyticStringData, RejectsInvalidInput) {
    StringData bad = seedData();
    bad.tension = 0.0;
    EXPECT_THROW(ReleasedForce(bad, kForce, kMid), std::invalid_argument);
    bad = seedData();
    bad.modes = -1;
    EXPECT_THROW(Impulse(bad, kImpulse, kMid), std::invalid_argument);
    bad = seedData(Damping::Rayleigh);
    bad.beta = -1e-4;
    EXPECT_THROW(MovingForce(bad, kMovingForce, kSpeed), std::invalid_argument);
    EXPECT_THROW(ReleasedForce(seedData(), kForce, kLength + 1.0), std::invalid_argument);
    EXPECT_THROW(Impulse(seedData(), kImpulse, -1.0), std::invalid_argument);
    EXPECT_THROW(MovingForce(seedData(), kMovingForce, 0.0), std::invalid_argument);
}

// ---- Problem 1: released force ----

TEST(AnalyticReleasedForce, StaticMidSpanDeflection) {
    const StringData d = seedData();
    const ReleasedForce p(d, kForce, kMid);
    const double exact = kForce * kLength / (4.0 * kTension);
    EXPECT_NEAR(exact, 6.25e-3, 1e-15);
    EXPECT_NEAR(p.staticDisplacement(kMid), exact, 1e-15);
    EXPECT_EQ(p.displacement(kMid, 0.0), p.staticDisplacement(kMid)); // t <= 0: exact static shape
    EXPECT_EQ(p.displacement(12.0, -1.0), p.staticDisplacement(12.0));
    EXPECT_EQ(p.velocity(12.0, -1.0), 0.0);
    EXPECT_NEAR(p.staticDisplacement(10.0), staticShape(kForce, kMid, 10.0), 1e-15);

    // Series just after release: at the kink all terms are positive and the tail
    // sum_{odd n > N} 2FL/(n^2 pi^2 T) = F L / (pi^2 T N) is missing (1.27e-6 m for N = 2000).
    const double tail = kForce * kLength / (kPi * kPi * kTension * d.modes);
    EXPECT_NEAR(p.displacement(kMid, 1e-9), exact - tail, 1e-9);
    for (double x : {2.0, 12.5, 20.0, 31.0, 40.0, 48.0}) {
        EXPECT_NEAR(p.displacement(x, 1e-9), p.staticDisplacement(x), tail) << "x = " << x;
    }
    EXPECT_NEAR(p.velocity(10.0, 1e-9), 0.0, 1e-9);
}

TEST(AnalyticReleasedForce, UndampedSeriesMatchesDalembert) {
    const StringData d = seedData();
    const ReleasedForce p(d, kForce, kMid);
    const double c = d.waveSpeed();
    // Truncation error is largest at a kink, bounded by F L / (pi^2 T N) = 1.27e-6 m.
    const double tol = kForce * kLength / (kPi * kPi * kTension * d.modes);
    int checked = 0;
    for (double t : {0.01, 0.05, 0.1, 0.1768, 0.25, 0.3536, 0.5, 0.7071, 0.9, 1.3, 1.77, 2.0}) {
        for (double x = 0.5; x < kLength; x += 2.3) {
            EXPECT_NEAR(p.displacement(x, t), releasedForceDalembert(d, kForce, kMid, x, t), tol)
                << "x = " << x << ", t = " << t;
            ++checked;
        }
    }
    EXPECT_GT(checked, 200);
    // d'Alembert landmarks: quarter period the mid-span passes 0, half period the shape is inverted.
    EXPECT_NEAR(releasedForceDalembert(d, kForce, kMid, kMid, kLength / (2.0 * c)), 0.0, 1e-15);
    EXPECT_NEAR(releasedForceDalembert(d, kForce, kMid, kMid, kLength / c), -6.25e-3, 1e-15);
    EXPECT_NEAR(releasedForceDalembert(d, kForce, kMid, 10.0, kLength / c), -staticShape(kForce, kMid, 10.0),
                1e-15);
    // An off-centre force, after several reflections.
    const ReleasedForce q(d, kForce, 12.0);
    for (double t : {0.07, 0.61, 1.45, 1.99}) {
        for (double x : {3.0, 17.0, 29.0, 44.0}) {
            EXPECT_NEAR(q.displacement(x, t), releasedForceDalembert(d, kForce, 12.0, x, t), tol)
                << "x = " << x << ", t = " << t;
        }
    }
}

TEST(AnalyticReleasedForce, PeriodIsTwoLengthsOverWaveSpeed) {
    const StringData d = seedData();
    const ReleasedForce p(d, kForce, kMid);
    const double period = 2.0 * kLength / d.waveSpeed();
    EXPECT_NEAR(period, 0.7071, 1e-4);
    for (double t : {0.03, 0.1, 0.2, 0.25, 0.4, 0.6}) {
        const double w = p.displacement(kMid, t);
        EXPECT_NEAR(p.displacement(kMid, t + period), w, 1e-11) << "t = " << t;
        EXPECT_NEAR(p.displacement(kMid, t + 2.0 * period), w, 1e-11) << "t = " << t;
        EXPECT_NEAR(releasedForceDalembert(d, kForce, kMid, kMid, t + period),
                    releasedForceDalembert(d, kForce, kMid, kMid, t), 1e-15);
    }
}

// ---- Problem 2: impulse ----

TEST(AnalyticImpulse, MidSpanPlateau) {
    const StringData d = seedData();
    const Impulse p(d, kImpulse, kMid);
    const double plateau = kImpulse / (2.0 * kMass * d.waveSpeed());
    EXPECT_NEAR(plateau, 88.39e-3, 1e-5);
    EXPECT_EQ(p.displacement(kMid, -0.01), 0.0);
    EXPECT_EQ(p.velocity(kMid, -0.01), 0.0);
    EXPECT_EQ(p.displacement(kMid, 0.0), 0.0);
    // The series converges slowly (jumps at the fronts): error ~ plateau L / (pi^2 N d) at a
    // distance d from a front; >= 2.8 m here.
    for (double t = 0.02; t <= 0.16 + 1e-12; t += 0.01) {
        EXPECT_NEAR(p.displacement(kMid, t), plateau, 2e-4) << "t = " << t;
        EXPECT_NEAR(impulseDalembert(d, kImpulse, kMid, kMid, t), plateau, 1e-15) << "t = " << t;
    }
}

TEST(AnalyticImpulse, UndampedSeriesMatchesDalembert) {
    const StringData d = seedData();
    int checked = 0;
    for (double xS : {kMid, 13.0}) {
        const Impulse p(d, kImpulse, xS);
        for (double t : {0.03, 0.1, 0.21, 0.33, 0.47, 0.8, 1.1, 1.6}) {
            for (double x = 0.7; x < kLength; x += 1.9) {
                if (distanceToFront(xS, x, t) < 2.0) {
                    continue;
                }
                EXPECT_NEAR(p.displacement(x, t), impulseDalembert(d, kImpulse, xS, x, t), 2e-4)
                    << "xS = " << xS << ", x = " << x << ", t = " << t;
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 250);
    // After the inverted reflections meet (L/c < t < 2L/c) mid-span sits at -S/(2mc).
    const double plateau = kImpulse / (2.0 * kMass * d.waveSpeed());
    EXPECT_NEAR(impulseDalembert(d, kImpulse, kMid, kMid, 0.5), -plateau, 1e-15);
}

TEST(AnalyticImpulse, WaveShapeAtTenthOfSecond) {
    const StringData d = seedData();
    const Impulse p(d, kImpulse, kMid);
    const double t = 0.1;
    const double halfWidth = d.waveSpeed() * t;
    EXPECT_NEAR(halfWidth, 14.14, 0.01);
    const double plateau = kImpulse / (2.0 * kMass * d.waveSpeed());
    for (double x = 0.5; x < kLength; x += 0.5) {
        if (std::abs(std::abs(x - kMid) - halfWidth) < 1.0) {
            continue;
        }
        const double expected = std::abs(x - kMid) < halfWidth ? plateau : 0.0;
        EXPECT_NEAR(p.displacement(x, t), expected, 2e-4) << "x = " << x;
    }
    // The fronts: where the series crosses half the plateau (bisection).
    const auto crossing = [&](double lo, double hi) {
        const bool rising = p.displacement(lo, t) < p.displacement(hi, t);
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            if ((p.displacement(mid, t) < 0.5 * plateau) == rising) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return 0.5 * (lo + hi);
    };
    EXPECT_NEAR(crossing(9.0, 12.5), kMid - halfWidth, 0.02);
    EXPECT_NEAR(crossing(37.5, 41.0), kMid + halfWidth, 0.02);
}

// ---- Damping ----

TEST(AnalyticDamping, ViscousDecayOverPeriods) {
    const StringData undamped = seedData();
    const StringData viscous = seedData(Damping::Viscous);
    const ReleasedForce u(undamped, kForce, kMid);
    const ReleasedForce v(viscous, kForce, kMid);
    const double period = 2.0 * kLength / undamped.waveSpeed();
    // Every mode decays as exp(-(2D/m)/2 t); the frequency shift h^2/(2 omega) is negligible.
    for (int k : {1, 2, 10}) {
        const double t = k * period;
        const double expected = std::exp(-0.5 * kViscousRate * t);
        EXPECT_NEAR(v.displacement(kMid, t) / u.displacement(kMid, t), expected, 1e-7) << k << " periods";
    }
    EXPECT_NEAR(v.displacement(kMid, period) / u.displacement(kMid, period), 0.99640541, 1e-7);
}

TEST(AnalyticDamping, RayleighModeDecayRates) {
    const StringData d = seedData(Damping::Rayleigh);
    for (int n : {1, 10, 100, 1000}) {
        // Mode n alone from the released force at x = xF = L/(2n): q_n(0) = 2FL/(n^2 pi^2 T) and
        // q_n(t) = q_n(0) e^{-h t} (cos wd t + h/wd sin wd t) = q_n(0) e^{-h t} at t = 2 pi / wd.
        const double x = kLength / (2.0 * n);
        const double q0 = 2.0 * kForce * kLength / (n * n * kPi * kPi * kTension);
        const double w = d.omega(n);
        const double h = 0.5 * (kAlpha + kBeta * w * w);
        const double wd = std::sqrt(w * w - h * h);
        const double t = 2.0 * kPi / wd;
        const double q = modeContribution<ReleasedForce>(d, n, x, t, false, kForce, x);
        EXPECT_NEAR(-std::log(q / q0) / t, h, 1e-6 * h) << "mode " << n;
        EXPECT_NEAR(d.decay(n), h, 1e-12 * h) << "mode " << n;
    }
}

TEST(AnalyticDamping, RayleighOverdampedModesStayFinite) {
    // 6000 modes: modes 2251..6000 have beta omega_n > 2 (over-damped).
    const StringData d = seedData(Damping::Rayleigh, 6000);
    ASSERT_GT(kBeta * d.omega(6000), 2.0);
    ASSERT_GT(d.decay(6000), d.omega(6000));
    const ReleasedForce released(d, kForce, kMid);
    const Impulse impulse(d, kImpulse, kMid);
    const MovingForce moving(d, kMovingForce, kSpeed);
    const double plateau = kImpulse / (2.0 * kMass * d.waveSpeed());
    for (double t : {1e-12, 1e-9, 1e-6, 1e-4, 1e-2, 0.1, 0.37, 1.0, 10.0, 100.0}) {
        for (double x : {0.3, 12.0, kMid, 41.0}) {
            for (double value :
                 {released.displacement(x, t), released.velocity(x, t), impulse.displacement(x, t),
                  impulse.velocity(x, t), moving.displacement(x, t), moving.velocity(x, t)}) {
                EXPECT_TRUE(std::isfinite(value)) << "x = " << x << ", t = " << t;
            }
            EXPECT_LT(std::abs(released.displacement(x, t)), 6.3e-3);
            EXPECT_LT(std::abs(impulse.displacement(x, t)), 1.05 * plateau);
            EXPECT_LT(std::abs(moving.displacement(x, t)), 0.2); // free vibration after the exit
        }
    }
    // Free vibration decays: mid-span amplitude over one period at t ~ 0 vs t ~ 10 s.
    const auto amplitude = [&](double t0) {
        double a = 0.0;
        for (double t = t0; t < t0 + 0.71; t += 0.005) {
            a = std::max(a, std::abs(released.displacement(kMid, t)));
        }
        return a;
    };
    EXPECT_LT(amplitude(10.0), 0.95 * amplitude(0.001));

    // A single over-damped mode (n = 3001) after an impulse: never changes sign, decays.
    const int n = 3001;
    ASSERT_GT(d.decay(n), d.omega(n));
    double previous = 1e300;
    for (double t : {2e-4, 5e-4, 1e-3, 2e-3}) {
        const double q = modeContribution<Impulse>(d, n, kMid, t, false, kImpulse, kMid);
        EXPECT_TRUE(std::isfinite(q));
        EXPECT_GT(q, 0.0) << "t = " << t; // g(t) > 0 and sin^2(n pi/2) = 1
        EXPECT_LT(std::abs(q), previous);
        previous = std::abs(q);
    }
}

TEST(AnalyticDamping, ModeResponsesMatchNumericalIntegration) {
    // Mode n of each problem against RK4 of its modal equation, in each damping regime.
    struct Case {
        const char* name;
        StringData data;
        int n;
    };
    std::vector<Case> cases;
    cases.push_back({"undamped", seedData(), 5});
    cases.push_back({"viscous", seedData(Damping::Viscous), 5});
    for (double zeta : {0.3, 1.0, 1.5, 8.0}) {
        StringData r = seedData(Damping::Rayleigh);
        r.alpha = 0.0;
        r.beta = 2.0 * zeta / r.omega(5); // h_5 / omega_5 = zeta
        const char* name = zeta < 1.0 ? "under-damped" : (zeta == 1.0 ? "near-critical" : "over-damped");
        cases.push_back({name, r, 5});
    }
    StringData critical = seedData(Damping::Viscous);
    critical.viscousRate = 2.0 * critical.omega(1); // h_1 == omega_1 exactly
    cases.push_back({"critical", critical, 1});

    const double tExit = kLength / kSpeed;
    for (const Case& c : cases) {
        const int n = c.n;
        const double w = c.data.omega(n);
        const double h = c.data.decay(n);
        const double xF = 0.37 * kLength;
        const double x = 0.61 * kLength;
        const double shape = std::sin(n * kPi * x / kLength);
        const ModeOde free{w, h, [](double) { return 0.0; }};
        const double freq = n * kPi * kSpeed / kLength;
        const double amp = 2.0 * kMovingForce / (kMass * kLength);
        const ModeOde forced{w, h, [=](double t) { return t <= tExit ? amp * std::sin(freq * t) : 0.0; }};
        const double stiff = std::max(w, 2.0 * h);
        for (double t : {0.02, 0.15, 0.3, 0.6}) {
            const int steps = static_cast<int>(std::ceil(t * stiff / 2e-3)) + 1000;
            // Problem 1: q(0) = 2 F L sin(n pi xF/L)/(n^2 pi^2 T), q'(0) = 0.
            double q =
                2.0 * kForce * kLength * std::sin(n * kPi * xF / kLength) / (n * n * kPi * kPi * kTension);
            double v = 0.0;
            const double scale1 = std::abs(q);
            rk4(free, q, v, 0.0, t, steps);
            EXPECT_NEAR(modeContribution<ReleasedForce>(c.data, n, x, t, false, kForce, xF), q * shape,
                        1e-7 * scale1)
                << c.name << " released, t = " << t;
            EXPECT_NEAR(modeContribution<ReleasedForce>(c.data, n, x, t, true, kForce, xF), v * shape,
                        1e-7 * scale1 * w)
                << c.name << " released velocity, t = " << t;
            // Problem 2: q(0) = 0, q'(0) = 2 S sin(n pi xS/L)/(m L).
            q = 0.0;
            v = 2.0 * kImpulse * std::sin(n * kPi * xF / kLength) / (kMass * kLength);
            const double scale2 = std::abs(v) / w;
            rk4(free, q, v, 0.0, t, steps);
            EXPECT_NEAR(modeContribution<Impulse>(c.data, n, x, t, false, kImpulse, xF), q * shape,
                        1e-7 * scale2)
                << c.name << " impulse, t = " << t;
            EXPECT_NEAR(modeContribution<Impulse>(c.data, n, x, t, true, kImpulse, xF), v * shape,
                        1e-7 * scale2 * w)
                << c.name << " impulse velocity, t = " << t;
            // Problem 3 from rest, the force leaves at L/V = 0.37 s: integrate to the exit exactly.
            q = 0.0;
            v = 0.0;
            const double scale3 = amp / (w * w);
            if (t <= tExit) {
                rk4(forced, q, v, 0.0, t, steps);
            } else {
                rk4(forced, q, v, 0.0, tExit, steps);
                rk4(forced, q, v, tExit, t, steps);
            }
            EXPECT_NEAR(modeContribution<MovingForce>(c.data, n, x, t, false, kMovingForce, kSpeed),
                        q * shape, 1e-7 * scale3)
                << c.name << " moving, t = " << t;
            EXPECT_NEAR(modeContribution<MovingForce>(c.data, n, x, t, true, kMovingForce, kSpeed), v * shape,
                        1e-7 * scale3 * w)
                << c.name << " moving velocity, t = " << t;
        }
    }
}

// ---- Problem 3: moving force ----

TEST(AnalyticMovingForce, ZeroBeforeStart) {
    const MovingForce p(seedData(), kMovingForce, kSpeed);
    EXPECT_EQ(p.displacement(kMid, -0.1), 0.0);
    EXPECT_EQ(p.velocity(kMid, -0.1), 0.0);
    EXPECT_EQ(p.displacement(kMid, 0.0), 0.0);
    // Ahead of the wave front (x > c t) the string is still at rest.
    EXPECT_NEAR(p.displacement(30.0, 0.1), 0.0, 1e-6);
}

TEST(AnalyticMovingForce, QuasiStaticForSlowForce) {
    const StringData d = seedData();
    const double peak = kMovingForce * kLength / (4.0 * kTension); // 68.75 mm
    // The residual free vibration scales with V/c: halving the speed halves the error.
    const auto maxError = [&](double speed) {
        const MovingForce p(d, kMovingForce, speed);
        double err = 0.0;
        for (double s = 2.0; s < kLength; s += 1.7) { // s = V t, the force position
            for (double x = 1.0; x < kLength; x += 2.1) {
                err = std::max(err, std::abs(p.displacement(x, s / speed) - staticShape(kMovingForce, s, x)));
            }
        }
        return err;
    };
    const double slow = maxError(1.0);
    EXPECT_LT(slow, 0.015 * peak); // V/c = 0.7 %
    EXPECT_LT(maxError(0.5), 0.6 * slow);
    const MovingForce p(d, kMovingForce, 1.0);
    EXPECT_NEAR(p.displacement(kMid, kMid / 1.0), peak, 0.015 * peak);
}

TEST(AnalyticMovingForce, MaximumNearForcePoint) {
    for (Damping damping : {Damping::None, Damping::Viscous, Damping::Rayleigh}) {
        const MovingForce p(seedData(damping), kMovingForce, kSpeed);
        const double t = kLength / (2.0 * kSpeed);
        double best = -1.0;
        double xBest = 0.0;
        for (double x = 0.1; x < kLength; x += 0.1) {
            const double w = p.displacement(x, t);
            if (w > best) {
                best = w;
                xBest = x;
            }
        }
        // V = 135 m/s < c = 141.4 m/s: the peak rides with the force, close to the static 68.75 mm
        // (about 70.2 mm undamped, 68.7 mm with Rayleigh damping).
        const double staticPeak = kMovingForce * kLength / (4.0 * kTension);
        EXPECT_NEAR(xBest, kSpeed * t, 0.5) << static_cast<int>(damping);
        EXPECT_NEAR(best, staticPeak, 0.05 * staticPeak) << static_cast<int>(damping);
    }
}

TEST(AnalyticMovingForce, VelocityIsTimeDerivative) {
    for (Damping damping : {Damping::None, Damping::Viscous, Damping::Rayleigh}) {
        const MovingForce p(seedData(damping), kMovingForce, kSpeed);
        // dt small against the highest period (omega_2000 = 1.8e4 rad/s): (omega dt)^2/6 = 5e-7.
        const double dt = 1e-7;
        for (double t = 0.013; t < 1.0; t += 0.062) { // before and after the exit at 0.37 s
            for (double x = 1.1; x < kLength; x += 3.7) {
                const double fd = (p.displacement(x, t + dt) - p.displacement(x, t - dt)) / (2.0 * dt);
                EXPECT_NEAR(p.velocity(x, t), fd, 2e-6 + 1e-6 * std::abs(fd))
                    << "x = " << x << ", t = " << t << ", damping " << static_cast<int>(damping);
            }
        }
    }
}

TEST(AnalyticMovingForce, ContinuousWhenForceLeaves) {
    const StringData d = seedData(Damping::Viscous);
    const MovingForce p(d, kMovingForce, kSpeed);
    const double tExit = kLength / kSpeed;
    for (double x : {5.0, 20.0, 35.0, 45.0}) {
        EXPECT_NEAR(p.displacement(x, tExit + 1e-10), p.displacement(x, tExit - 1e-10), 1e-8) << x;
        EXPECT_NEAR(p.velocity(x, tExit + 1e-10), p.velocity(x, tExit - 1e-10), 1e-5) << x;
    }
}

TEST(AnalyticMovingForce, ResonantSpeedIsFinite) {
    // V == c undamped: every mode is exactly resonant, q_n = A/(2 w^2)(sin wt - wt cos wt).
    StringData d = seedData();
    const double c = d.waveSpeed();
    const MovingForce resonant(d, kMovingForce, c);
    const MovingForce near(d, kMovingForce, c * (1.0 + 1e-9));
    for (double t : {0.05, 0.2, 0.34}) {
        for (double x : {7.0, 19.0, 42.0}) {
            const double w = resonant.displacement(x, t);
            EXPECT_TRUE(std::isfinite(w));
            EXPECT_TRUE(std::isfinite(resonant.velocity(x, t)));
            EXPECT_NEAR(near.displacement(x, t), w, 1e-9 + 1e-6 * std::abs(w)) << x << " " << t;
        }
    }
    const int n = 3;
    const double w3 = d.omega(n);
    const double amp = 2.0 * kMovingForce / (kMass * kLength);
    const double t = 0.2;
    const double expected = amp / (2.0 * w3 * w3) * (std::sin(w3 * t) - w3 * t * std::cos(w3 * t));
    EXPECT_NEAR(modeContribution<MovingForce>(d, n, 19.0, t, false, kMovingForce, c),
                expected * std::sin(n * kPi * 19.0 / kLength), 1e-12);
}

// ---- Series ----

TEST(AnalyticSeries, ConvergesWithModeCount) {
    const StringData d2 = seedData(Damping::None, 2000);
    const StringData d4 = seedData(Damping::None, 4000);
    const ReleasedForce r2(d2, kForce, kMid);
    const ReleasedForce r4(d4, kForce, kMid);
    const Impulse i2(d2, kImpulse, kMid);
    const Impulse i4(d4, kImpulse, kMid);
    const MovingForce m2(d2, kMovingForce, kSpeed);
    const MovingForce m4(d4, kMovingForce, kSpeed);
    for (double t : {0.05, 0.1, 0.3, 0.9}) {
        for (double x = 1.5; x < kLength; x += 3.0) {
            if (distanceToKink(kMid, x, t) > 1.0) {
                EXPECT_NEAR(r2.displacement(x, t), r4.displacement(x, t), 1e-8) << x << " " << t;
            }
            if (distanceToFront(kMid, x, t) > 2.0) {
                // slow 1/(N d) convergence next to the jumps
                EXPECT_NEAR(i2.displacement(x, t), i4.displacement(x, t), 3e-4) << x << " " << t;
            }
            if (std::abs(x - kSpeed * t) > 1.0 && std::abs(x - waveSpeed() * t) > 1.0 && t < 0.3) {
                EXPECT_NEAR(m2.displacement(x, t), m4.displacement(x, t), 1e-6) << x << " " << t;
            }
        }
    }
}

TEST(AnalyticSeries, DisplacementCallIsCheap) {
    const MovingForce p(seedData(Damping::Rayleigh), kMovingForce, kSpeed);
    const auto start = std::chrono::steady_clock::now();
    double sum = 0.0;
    for (int i = 0; i < 50; ++i) {
        sum += p.displacement(10.0 + 0.5 * i, 0.2);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_TRUE(std::isfinite(sum));
    EXPECT_LT(seconds / 50.0, 0.01); // ~0.1 ms per 2000-mode call in an optimised build
}

} // namespace
