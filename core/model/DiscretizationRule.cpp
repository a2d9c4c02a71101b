#include "model/DiscretizationRule.h"

#include "io/ModelError.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

namespace catenary {

namespace {

// One step of the integrator (seed eq. 7 on u'' + omega^2 u = 0, dt = 1, omega = Omega) maps
// (u, v dt, a dt^2) to the next layer: the columns of this matrix.
Eigen::Matrix3d amplification(const IntegratorSpec& s, double omegaDt) {
    const double w2 = omegaDt * omegaDt;
    Eigen::Matrix3d A;
    for (int c = 0; c < 3; ++c) {
        const double u0 = c == 0, v0 = c == 1, a0 = c == 2;
        // (1 - am) a1 + am a0 + w2 ((1 - af) u1 + af u0) = 0 with u1 = u0 + v0 + (1/2 - b) a0 + b a1
        const double rhs = -s.alphaM * a0 - w2 * u0 - w2 * (1.0 - s.alphaF) * (v0 + (0.5 - s.beta) * a0);
        const double a1 = rhs / ((1.0 - s.alphaM) + w2 * (1.0 - s.alphaF) * s.beta);
        A(0, c) = u0 + v0 + (0.5 - s.beta) * a0 + s.beta * a1;
        A(1, c) = v0 + (1.0 - s.gamma) * a0 + s.gamma * a1;
        A(2, c) = a1;
    }
    return A;
}

// The wire with the slowest transverse wave sqrt(T/m); null without one.
const WireSpec* slowestWire(const Model& model) {
    const WireSpec* slowest = nullptr;
    for (const SectionSpec& section : model.sections) {
        for (const WireSpec& w : section.wires) {
            if (w.massPerLength > 0.0 && w.tension > 0.0 &&
                (!slowest || w.tension / w.massPerLength < slowest->tension / slowest->massPerLength)) {
                slowest = &w;
            }
        }
    }
    return slowest;
}

// The longest element whose dispersion error at the wavelength is within the accuracy: the
// error grows with h below half a wavelength (geometric scan, then bisection).
// The largest x in (0, top) for which within(x) holds from 0 up to it (geometric scan from
// 1e-4 top, then bisection).
template <class Within> double largestWithin(double top, Within within) {
    double lo = 1e-4 * top, hi = lo;
    while (hi < top && within(hi)) {
        lo = hi;
        hi *= 1.05;
    }
    hi = std::min(hi, top);
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (within(mid) ? lo : hi) = mid;
    }
    return lo;
}

double longestElement(const WireSpec& wire, MassMatrix mass, double wavelength_m, double allowed) {
    return largestWithin(0.5 * wavelength_m, [&](double h) {
        return dispersionError(wire.tension, wire.massPerLength, wire.bendingStiffness, mass, wavelength_m, h) <=
               allowed;
    });
}

} // namespace

double largestTimeStep(const Model& model) {
    double bound = model.dynamics.duration;
    if (model.dynamics.outputRate > 0.0) {
        bound = std::min(bound, 1.0 / model.dynamics.outputRate);
    }
    if (!model.train.pantographs.empty()) {
        bound = std::min(bound, 1.0 / model.analysis.sampleRate);
    }
    return bound;
}

double dispersionError(double tension_N, double massPerLength_kg_m, double bending_Nm2, MassMatrix mass,
                       double wavelength_m, double element_m) {
    return std::abs(frequencyShift(tension_N, massPerLength_kg_m, bending_Nm2, mass, wavelength_m, element_m));
}

double frequencyShift(double tension_N, double massPerLength_kg_m, double bending_Nm2, MassMatrix mass,
                      double wavelength_m, double element_m) {
    const double k = 2.0 * std::numbers::pi / wavelength_m; // 1/m
    const double theta = k * element_m;
    if (!(theta < std::numbers::pi)) {
        return std::numeric_limits<double>::infinity();
    }
    // Node row of the element mass m h [[d, o], [o, d]] (LinearSystem::addWireSegment).
    const double off = mass == MassMatrix::Lumped ? 0.0 : mass == MassMatrix::Averaged ? 1.0 / 12.0 : 1.0 / 6.0;
    const double massSymbol = 2.0 * (0.5 - off) + 2.0 * off * std::cos(theta);
    // Second difference: the string's k^2 and, squared, the rotation-free bending's k^4.
    const double k2h = 2.0 * (1.0 - std::cos(theta)) / (element_m * element_m);
    const double discrete = (tension_N * k2h + bending_Nm2 * k2h * k2h) / (massPerLength_kg_m * massSymbol);
    const double exact = (tension_N * k * k + bending_Nm2 * k * k * k * k) / massPerLength_kg_m;
    return std::sqrt(discrete / exact) - 1.0;
}

double integratorError(const IntegratorSpec& integrator, double omegaDt) {
    const StepError e = stepError(integrator, omegaDt);
    return std::max(2.0 * e.damping, std::abs(1.0 / (1.0 + e.frequencyShift) - 1.0));
}

double combinedError(const IntegratorSpec& integrator, double meshShift, double omegaDt) {
    const StepError e = stepError(integrator, omegaDt);
    return std::abs((1.0 + meshShift) * (1.0 + e.frequencyShift) - 1.0) + 2.0 * e.damping;
}

StepError stepError(const IntegratorSpec& integrator, double omegaDt) {
    const Eigen::EigenSolver<Eigen::Matrix3d> es(amplification(integrator, omegaDt), false);
    // The principal roots are the complex pair; the third (spurious) root is real.
    std::complex<double> principal(0.0, 0.0);
    for (int i = 0; i < 3; ++i) {
        const std::complex<double> l = es.eigenvalues()[i];
        if (l.imag() > principal.imag()) {
            principal = l;
        }
    }
    if (!(principal.imag() > 1e-14)) {
        const double inf = std::numeric_limits<double>::infinity();
        return {inf, inf};
    }
    const std::complex<double> logL = std::log(principal); // -xi W + i W sqrt(1 - xi^2)
    return {-logL.real() / std::abs(logL), logL.imag() / omegaDt - 1.0};
}

DiscretizationChoice chooseDiscretization(const Model& model, double accuracy) {
    DiscretizationChoice c;
    c.accuracy = accuracy;
    const WireSpec* wire = slowestWire(model);
    if (!wire) {
        throw ModelError("/discretization/accuracy", "needs a wire with a tension and a mass");
    }
    c.waveSpeed_m_s = std::sqrt(wire->tension / wire->massPerLength);
    c.speed_m_s = model.train.pantographs.empty() ? 0.0 : model.train.speed;
    c.bandTop_Hz = model.analysis.filters.empty() ? 20.0 : model.analysis.filters.front().high;
    if (c.speed_m_s >= 0.95 * c.waveSpeed_m_s) {
        char share[32];
        std::snprintf(share, sizeof share, "%.0f %%", 100.0 * c.speed_m_s / c.waveSpeed_m_s);
        throw ModelError("/discretization/accuracy",
                         std::string("the train runs at ") + share +
                             " of the slowest wave speed; the rule needs less than 95 % (give "
                             "max_element_length_m and time_step_s and check them with catenary-cli converge)");
    }
    // The band's shortest wave ahead of a pantograph, which travels at c - v relative to it, and
    // the longest element whose frequency error at that wave is within the accuracy.
    c.wavelength_m = (c.waveSpeed_m_s - c.speed_m_s) / c.bandTop_Hz;
    // Space and time share the accuracy: the element takes half of it, and the step what the
    // sum of the mesh's and the integrator's frequency shifts (with their signs, as they
    // compound) and twice the integrator's damping ratio leaves. Every wire's own shortest wave
    // counts (their bending differs; the EN 50318 wires share one c).
    struct WireWave {
        const WireSpec* wire;
        double wavelength_m;
    };
    std::vector<WireWave> waves;
    c.element_m = std::numeric_limits<double>::infinity();
    for (const SectionSpec& section : model.sections) {
        for (const WireSpec& w : section.wires) {
            if (w.massPerLength > 0.0 && w.tension > 0.0) {
                waves.push_back({&w, (std::sqrt(w.tension / w.massPerLength) - c.speed_m_s) / c.bandTop_Hz});
                c.element_m = std::min(c.element_m, longestElement(w, model.discretization.mass,
                                                                   waves.back().wavelength_m, 0.5 * accuracy));
            }
        }
    }
    // Each wave passes a point of its wire at c_w / wavelength, on the mesh at (1 + shift) of it.
    c.wireFrequency_Hz = c.waveSpeed_m_s / c.wavelength_m;
    c.timeStep_s = std::numeric_limits<double>::infinity();
    std::vector<std::pair<double, double>> shifted; // (mesh shift, omega on the mesh, rad/s)
    for (const WireWave& v : waves) {
        const WireSpec& w = *v.wire;
        const double shift =
            frequencyShift(w.tension, w.massPerLength, w.bendingStiffness, model.discretization.mass, v.wavelength_m,
                           c.element_m);
        const double omega = 2.0 * std::numbers::pi * std::sqrt(w.tension / w.massPerLength) / v.wavelength_m *
                             (1.0 + shift);
        shifted.emplace_back(shift, omega);
        const double omegaDt = largestWithin(
            3.0, [&](double x) { return combinedError(model.dynamics.integrator, shift, x) <= accuracy; });
        c.timeStep_s = std::min(c.timeStep_s, omegaDt / omega);
    }
    const double bound = largestTimeStep(model);
    c.timeStepCapped = c.timeStep_s > bound;
    c.timeStep_s = std::min(c.timeStep_s, bound);
    for (const auto& [shift, omega] : shifted) {
        c.meshError = std::max(c.meshError, std::abs(shift));
        c.integratorError = std::max(c.integratorError, integratorError(model.dynamics.integrator, omega * c.timeStep_s));
        c.combinedError =
            std::max(c.combinedError, combinedError(model.dynamics.integrator, shift, omega * c.timeStep_s));
    }
    return c;
}

double elementLength(const Model& model) {
    return model.discretization.accuracy ? chooseDiscretization(model, *model.discretization.accuracy).element_m
                                         : model.discretization.maxElementLength;
}

} // namespace catenary
