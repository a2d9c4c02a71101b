#include "analytic/StringSolutions.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace catenary::analytic {

namespace {

constexpr double kPi = std::numbers::pi;

void require(bool ok, const char* what) {
    if (!ok) {
        throw std::invalid_argument(std::string("analytic string solution: ") + what);
    }
}

void checkData(const StringData& data) {
    require(std::isfinite(data.length) && data.length > 0.0, "length must be > 0");
    require(std::isfinite(data.tension) && data.tension > 0.0, "tension must be > 0");
    require(std::isfinite(data.massPerLength) && data.massPerLength > 0.0, "mass per length must be > 0");
    require(std::isfinite(data.viscousRate) && data.viscousRate >= 0.0, "viscous rate must be >= 0");
    require(std::isfinite(data.alpha) && data.alpha >= 0.0, "Rayleigh alpha must be >= 0");
    require(std::isfinite(data.beta) && data.beta >= 0.0, "Rayleigh beta must be >= 0");
    require(data.modes >= 0, "number of modes must be >= 0");
}

void checkPosition(const StringData& data, double x) {
    require(std::isfinite(x) && x >= 0.0 && x <= data.length, "load position must lie on the string");
}

// h_n of a mode with circular frequency omega (rad/s); the single definition used everywhere.
double modeDecay(const StringData& data, double omega) {
    switch (data.damping) {
    case Damping::None:
        return 0.0;
    case Damping::Viscous:
        return 0.5 * data.viscousRate;
    case Damping::Rayleigh:
        return 0.5 * (data.alpha + data.beta * omega * omega);
    }
    return 0.0;
}

// omega_1 = pi c / L; omega_n = n omega_1 (the same expression as StringData::omega).
double fundamental(const StringData& data) {
    return kPi * data.waveSpeed() / data.length;
}

// sin(n theta) for n = 1, 2, ... by repeated rotation of (cos, sin); the rounding error grows only
// linearly with n (a three-term Chebyshev recurrence amplifies it by 1/sin(theta) near the ends).
class SineSequence {
public:
    explicit SineSequence(double theta) : m_cosStep(std::cos(theta)), m_sinStep(std::sin(theta)) {}
    double next() {
        const double c = m_cos * m_cosStep - m_sin * m_sinStep;
        m_sin = m_sin * m_cosStep + m_cos * m_sinStep;
        m_cos = c;
        return m_sin;
    }

private:
    double m_cosStep;
    double m_sinStep;
    double m_cos = 1.0;
    double m_sin = 0.0;
};

// Free responses of q'' + 2 h q' + omega^2 q = 0 at t >= 0:
//   g:  q(0) = 0, q'(0) = 1 (unit impulse response),  dg = g'
//   u:  q(0) = 1, q'(0) = 0,                           u = g' + 2 h g
// so that from (q0, v0):  q = q0 u + v0 g,  q' = v0 g' - omega^2 q0 g.
struct FreeResponse {
    double g;
    double dg;
    double u;
};

FreeResponse freeResponse(double omega, double h, double t) {
    if (h < omega) {
        // Under-damped: g = e^{-ht} sin(wd t) / wd, wd = sqrt(omega^2 - h^2).
        const double wd = std::sqrt((omega - h) * (omega + h));
        const double e = std::exp(-h * t);
        const double s = std::sin(wd * t) / wd;
        const double c = std::cos(wd * t);
        return {e * s, e * (c - h * s), e * (c + h * s)};
    }
    if (h == omega) {
        // Critically damped: g = t e^{-ht}.
        const double e = std::exp(-h * t);
        return {e * t, e * (1.0 - h * t), e * (1.0 + h * t)};
    }
    // Over-damped: roots -r1, -r2 with r2 = h + mu, r1 = omega^2 / r2 (= h - mu without its
    // cancellation), mu = sqrt(h^2 - omega^2). Only exponentials of negative arguments appear:
    //   g = (e^{-r1 t} - e^{-r2 t}) / (2 mu) = -e^{-r1 t} expm1(-2 mu t) / (2 mu)
    //   g' = e^{-r2 t} - r1 g,   u = e^{-r2 t} + r2 g
    const double mu = std::sqrt((h - omega) * (h + omega));
    const double r2 = h + mu;
    const double r1 = omega * omega / r2;
    const double e1 = std::exp(-r1 * t);
    const double e2 = std::exp(-r2 * t);
    const double g = -e1 * std::expm1(-2.0 * mu * t) / (2.0 * mu);
    return {g, e2 - r1 * g, e2 + r2 * g};
}

struct ModeState {
    double q; // m
    double v; // m/s
};

ModeState freeMotion(double omega, double h, double q0, double v0, double t) {
    const FreeResponse r = freeResponse(omega, h, t);
    return {q0 * r.u + v0 * r.g, v0 * r.dg - omega * omega * q0 * r.g};
}

// Response of q'' + 2 h q' + omega^2 q = amp sin(freq t) from rest, t >= 0.
ModeState forcedFromRest(double omega, double h, double freq, double amp, double t) {
    if (h == 0.0) {
        // q = amp / (omega^2 - freq^2) (sin freq t - (freq/omega) sin omega t), written with the beat
        // d = omega - freq so that resonance (d = 0, only for V = c) is the exact limit:
        //   q  = amp / (omega (omega + freq)) [sin omega t - 2 omega cos((omega + freq) t/2) B]
        //   q' = amp 2 freq / (omega + freq) sin((omega + freq) t/2) B,   B = sin(d t/2) / d -> t/2
        const double sum = omega + freq;
        const double d = omega - freq;
        const double beat = d == 0.0 ? 0.5 * t : std::sin(0.5 * d * t) / d;
        return {amp / (omega * sum) * (std::sin(omega * t) - 2.0 * omega * std::cos(0.5 * sum * t) * beat),
                amp * 2.0 * freq / sum * std::sin(0.5 * sum * t) * beat};
    }
    // Particular solution q_p = P sin(freq t) + Q cos(freq t) with a = omega^2 - freq^2, b = 2 h freq,
    // P = amp a / (a^2 + b^2), Q = -amp b / (a^2 + b^2); a^2 + b^2 > 0 since h > 0. The free
    // response from (-Q, -P freq) brings the mode to rest at t = 0.
    const double a = (omega - freq) * (omega + freq);
    const double b = 2.0 * h * freq;
    const double den = a * a + b * b;
    const double p = amp * a / den;
    const double qc = -amp * b / den;
    const double s = std::sin(freq * t);
    const double c = std::cos(freq * t);
    const ModeState hom = freeMotion(omega, h, -qc, -p * freq, t);
    return {p * s + qc * c + hom.q, freq * (p * c - qc * s) + hom.v};
}

// Series of free vibrations: from q_n(0) = q0[n-1] (displacementStart) or from q_n'(0) = v0[n-1].
double freeSeries(const StringData& data, const std::vector<double>& start, bool displacementStart, double x,
                  double t, bool wantVelocity) {
    const double w1 = fundamental(data);
    SineSequence shape(kPi * x / data.length);
    double sum = 0.0;
    for (std::size_t i = 0; i < start.size(); ++i) {
        const double omega = static_cast<double>(i + 1) * w1;
        const ModeState s = displacementStart ? freeMotion(omega, modeDecay(data, omega), start[i], 0.0, t)
                                              : freeMotion(omega, modeDecay(data, omega), 0.0, start[i], t);
        sum += (wantVelocity ? s.v : s.q) * shape.next();
    }
    return sum;
}

bool onString(const StringData& data, double x) {
    return x > 0.0 && x < data.length;
}

// Exact static deflection under an upward point force F at xF (piecewise linear), m.
double pointForceShape(const StringData& data, double force, double xForce, double x) {
    const double l = data.length;
    if (x <= xForce) {
        return force * x * (l - xForce) / (data.tension * l);
    }
    return force * xForce * (l - x) / (data.tension * l);
}

// Number of the points p + k period (k integer) up to u, up to a constant, with a point at u
// counting one half (the mean of both sides, the value the Fourier series converges to).
double staircase(double y, double p, double period) {
    const double u = (y - p) / period;
    const double f = std::floor(u);
    return u == f ? f - 0.5 : f;
}

} // namespace

double StringData::waveSpeed() const {
    return std::sqrt(tension / massPerLength);
}

double StringData::omega(int n) const {
    return static_cast<double>(n) * fundamental(*this);
}

double StringData::decay(int n) const {
    return modeDecay(*this, omega(n));
}

// ---- Problem 1 ----

ReleasedForce::ReleasedForce(StringData data, double force, double xForce)
    : m_data(data), m_force(force), m_xForce(xForce) {
    checkData(m_data);
    checkPosition(m_data, xForce);
    // q_n(0) = (2/L) int w0 sin(n pi x/L) dx = 2 F L sin(n pi xF/L) / (n^2 pi^2 T)
    // (= f_n / omega_n^2: the static modal deflection).
    m_amplitude.resize(static_cast<std::size_t>(m_data.modes));
    SineSequence load(kPi * xForce / m_data.length);
    for (std::size_t i = 0; i < m_amplitude.size(); ++i) {
        const double npi = static_cast<double>(i + 1) * kPi;
        m_amplitude[i] = 2.0 * m_force * m_data.length * load.next() / (npi * npi * m_data.tension);
    }
}

double ReleasedForce::staticDisplacement(double x) const {
    if (!onString(m_data, x)) {
        return 0.0;
    }
    return pointForceShape(m_data, m_force, m_xForce, x);
}

double ReleasedForce::displacement(double x, double t) const {
    if (t <= 0.0) {
        return staticDisplacement(x);
    }
    if (!onString(m_data, x)) {
        return 0.0;
    }
    return freeSeries(m_data, m_amplitude, true, x, t, false);
}

double ReleasedForce::velocity(double x, double t) const {
    if (t <= 0.0 || !onString(m_data, x)) {
        return 0.0;
    }
    return freeSeries(m_data, m_amplitude, true, x, t, true);
}

// ---- Problem 2 ----

Impulse::Impulse(StringData data, double impulse, double xImpulse)
    : m_data(data), m_impulse(impulse), m_xImpulse(xImpulse) {
    checkData(m_data);
    checkPosition(m_data, xImpulse);
    // Initial velocity S delta(x - xS) / m: q_n'(0+) = 2 S sin(n pi xS/L) / (m L).
    m_velocity.resize(static_cast<std::size_t>(m_data.modes));
    SineSequence load(kPi * xImpulse / m_data.length);
    const double scale = 2.0 * m_impulse / (m_data.massPerLength * m_data.length);
    for (double& v : m_velocity) {
        v = scale * load.next();
    }
}

double Impulse::displacement(double x, double t) const {
    if (t <= 0.0 || !onString(m_data, x)) {
        return 0.0;
    }
    return freeSeries(m_data, m_velocity, false, x, t, false);
}

double Impulse::velocity(double x, double t) const {
    if (t < 0.0 || !onString(m_data, x)) {
        return 0.0;
    }
    return freeSeries(m_data, m_velocity, false, x, t, true);
}

// ---- Problem 3 ----

namespace {

// f_n(t) = (2F/(mL)) sin(n pi V t/L) while the force is on the string (0 <= t <= L/V); afterwards
// free vibration from the modal state reached at t = L/V.
double movingForceSeries(const StringData& data, double force, double speed, double x, double t,
                         bool wantVelocity) {
    const double w1 = fundamental(data);
    const double f1 = kPi * speed / data.length; // rad/s, n f1 = n pi V/L (equals omega_n if V == c)
    const double amp = 2.0 * force / (data.massPerLength * data.length);
    const double exit = data.length / speed;
    SineSequence shape(kPi * x / data.length);
    double sum = 0.0;
    for (int n = 1; n <= data.modes; ++n) {
        const double omega = static_cast<double>(n) * w1;
        const double freq = static_cast<double>(n) * f1;
        const double h = modeDecay(data, omega);
        ModeState s{};
        if (t <= exit) {
            s = forcedFromRest(omega, h, freq, amp, t);
        } else {
            const ModeState left = forcedFromRest(omega, h, freq, amp, exit);
            s = freeMotion(omega, h, left.q, left.v, t - exit);
        }
        sum += (wantVelocity ? s.v : s.q) * shape.next();
    }
    return sum;
}

} // namespace

MovingForce::MovingForce(StringData data, double force, double speed)
    : m_data(data), m_force(force), m_speed(speed) {
    checkData(m_data);
    require(std::isfinite(speed) && speed > 0.0, "speed must be > 0");
}

double MovingForce::displacement(double x, double t) const {
    if (t <= 0.0 || !onString(m_data, x)) {
        return 0.0;
    }
    return movingForceSeries(m_data, m_force, m_speed, x, t, false);
}

double MovingForce::velocity(double x, double t) const {
    if (t <= 0.0 || !onString(m_data, x)) {
        return 0.0;
    }
    return movingForceSeries(m_data, m_force, m_speed, x, t, true);
}

// ---- d'Alembert ----

double releasedForceDalembert(const StringData& data, double force, double xForce, double x, double t) {
    checkData(data);
    checkPosition(data, xForce);
    if (!onString(data, x)) {
        return 0.0;
    }
    if (t <= 0.0) {
        return pointForceShape(data, force, xForce, x);
    }
    // w = (W0(x - ct) + W0(x + ct)) / 2, W0 the odd 2L-periodic extension of the static shape.
    const double l = data.length;
    const auto extended = [&](double y) {
        double r = std::fmod(y, 2.0 * l);
        if (r < 0.0) {
            r += 2.0 * l;
        }
        return r <= l ? pointForceShape(data, force, xForce, r)
                      : -pointForceShape(data, force, xForce, 2.0 * l - r);
    };
    const double ct = data.waveSpeed() * t;
    return 0.5 * (extended(x - ct) + extended(x + ct));
}

double impulseDalembert(const StringData& data, double impulse, double xImpulse, double x, double t) {
    checkData(data);
    checkPosition(data, xImpulse);
    if (t <= 0.0 || !onString(data, x)) {
        return 0.0;
    }
    // w = (1/(2c)) int_{x-ct}^{x+ct} V0(y) dy with V0 the odd 2L-periodic extension of S delta(y - xS)/m:
    // S/(2 m c) times (images +xS + 2kL) - (images -xS + 2kL) inside [x - ct, x + ct].
    const double c = data.waveSpeed();
    const double period = 2.0 * data.length;
    const double a = x - c * t;
    const double b = x + c * t;
    const double count = (staircase(b, xImpulse, period) - staircase(a, xImpulse, period)) -
                         (staircase(b, -xImpulse, period) - staircase(a, -xImpulse, period));
    return impulse / (2.0 * data.massPerLength * c) * count;
}

} // namespace catenary::analytic
