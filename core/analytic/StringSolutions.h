#pragma once
// Closed-form modal-series solutions of the seed paper's model problems (section 3): small
// transverse oscillations of a taut string of length L fixed at both ends,
//     m w_tt + c(w_t) - T w_xx = p(x, t),
// with modes sin(n pi x / L), omega_n = n pi c / L, c = sqrt(T / m). Displacement w is
// vertical, up positive, measured from the static configuration. Forces and impulses act
// upwards when positive.
//
// Damping per mode n enters as  q_n'' + 2 h_n q_n' + omega_n^2 q_n = f_n(t):
//   None:      h_n = 0
//   Viscous:   h_n = (2D/m) / 2              (same decay for every mode)
//   Rayleigh:  h_n = (alpha + beta omega_n^2) / 2
// Every regime (under-, critically and over-damped) is handled in closed form.

#include <vector>

namespace catenary::analytic {

enum class Damping { None, Viscous, Rayleigh };

struct StringData {
    double length = 50.0;        // m
    double tension = 20000.0;    // N
    double massPerLength = 1.0;  // kg/m
    Damping damping = Damping::None;
    double viscousRate = 0.0;    // 2D/m, 1/s (Viscous)
    double alpha = 0.0;          // 1/s (Rayleigh)
    double beta = 0.0;           // s (Rayleigh)
    int modes = 2000;            // number of modes summed

    double waveSpeed() const;             // m/s
    double omega(int n) const;            // rad/s, n >= 1
    double decay(int n) const;            // h_n, 1/s
};

// Problem 1: a force F at xF applied quasi-statically, released at t = 0.
class ReleasedForce {
public:
    ReleasedForce(StringData data, double force, double xForce);
    double displacement(double x, double t) const; // m
    double velocity(double x, double t) const;     // m/s
    double staticDisplacement(double x) const;     // m, exact (piecewise linear) shape at t <= 0
private:
    StringData m_data;
    double m_force;
    double m_xForce;
    std::vector<double> m_amplitude; // initial modal amplitudes q_n(0), m
};

// Problem 2: an impulse S at xS at t = 0, string at rest before.
class Impulse {
public:
    Impulse(StringData data, double impulse, double xImpulse);
    double displacement(double x, double t) const; // m
    double velocity(double x, double t) const;     // m/s
private:
    StringData m_data;
    double m_impulse;
    double m_xImpulse;
    std::vector<double> m_velocity; // initial modal velocities q_n'(0+), m/s
};

// Problem 3: a constant force F moving at speed V from x = 0 at t = 0, string at rest before.
// Valid while the force is on the string (0 <= V t <= L).
class MovingForce {
public:
    MovingForce(StringData data, double force, double speed);
    double displacement(double x, double t) const; // m
    double velocity(double x, double t) const;     // m/s
private:
    StringData m_data;
    double m_force;
    double m_speed;
};

// d'Alembert solutions of the undamped problems (exact, no series), used to check the series.
double releasedForceDalembert(const StringData& data, double force, double xForce, double x, double t);
double impulseDalembert(const StringData& data, double impulse, double xImpulse, double x, double t);

} // namespace catenary::analytic
