#include "model/DiscretizationRule.h"

#include "io/ModelError.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>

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

double slowestWaveSpeed(const Model& model) {
    double c = std::numeric_limits<double>::infinity();
    for (const SectionSpec& section : model.sections) {
        for (const WireSpec& w : section.wires) {
            if (w.massPerLength > 0.0 && w.tension > 0.0) {
                c = std::min(c, std::sqrt(w.tension / w.massPerLength));
            }
        }
    }
    return c;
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

double integratorError(const IntegratorSpec& integrator, double omegaDt) {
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
        return std::numeric_limits<double>::infinity();
    }
    const std::complex<double> logL = std::log(principal);  // -xi W + i W sqrt(1 - xi^2)
    const double w = std::abs(logL);                         // numerical undamped frequency * dt
    const double damping = -logL.real() / w;                 // algorithmic damping ratio
    const double periodError = std::abs(omegaDt / logL.imag() - 1.0);
    return std::max(2.0 * damping, periodError);
}

DiscretizationChoice chooseDiscretization(const Model& model, double accuracy) {
    DiscretizationChoice c;
    c.accuracy = accuracy;
    c.waveSpeed_m_s = slowestWaveSpeed(model);
    if (!std::isfinite(c.waveSpeed_m_s)) {
        throw ModelError("/discretization/accuracy", "needs a wire with a tension and a mass");
    }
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
    // Linear elements (either mass matrix): relative frequency error (k h)^2 / 24 at the band's
    // shortest wave ahead of a pantograph, which travels at c - v relative to it.
    c.wavelength_m = (c.waveSpeed_m_s - c.speed_m_s) / c.bandTop_Hz;
    c.element_m = c.wavelength_m * std::sqrt(24.0 * accuracy) / (2.0 * std::numbers::pi);
    // That wave passes a point of the wire at c / wavelength: the largest omega dt whose
    // integrator error is within the accuracy (bisection; the error grows with omega dt).
    c.wireFrequency_Hz = c.waveSpeed_m_s / c.wavelength_m;
    const double omega = 2.0 * std::numbers::pi * c.wireFrequency_Hz;
    double lo = 0.0, hi = 3.0;
    for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (integratorError(model.dynamics.integrator, mid) <= accuracy ? lo : hi) = mid;
    }
    c.timeStep_s = lo / omega;
    const double bound = largestTimeStep(model);
    c.timeStepCapped = c.timeStep_s > bound;
    c.timeStep_s = std::min(c.timeStep_s, bound);
    c.integratorError = integratorError(model.dynamics.integrator, omega * c.timeStep_s);
    return c;
}

double elementLength(const Model& model) {
    return model.discretization.accuracy ? chooseDiscretization(model, *model.discretization.accuracy).element_m
                                         : model.discretization.maxElementLength;
}

} // namespace catenary
