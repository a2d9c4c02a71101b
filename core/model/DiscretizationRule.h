#pragma once
// The element size and time step that `discretization.accuracy` asks for (docs/theory.md,
// "Accuracy-controlled discretization"): both come from the shortest wave of the analysis band
// that a pantograph meets, and the time step from the integrator's own error at the frequency
// that wave has on the wire.

#include "model/Model.h"

namespace catenary {

struct DiscretizationChoice {
    double accuracy = 0.0;       // relative tolerance asked for
    double element_m = 0.0;      // max_element_length_m
    double timeStep_s = 0.0;
    bool timeStepCapped = false; // held at 1/output rate, 1/analysis sample rate or the duration
    double waveSpeed_m_s = 0.0;  // slowest transverse wave sqrt(T/m) over the wires
    double speed_m_s = 0.0;      // train speed (0 without a train)
    double bandTop_Hz = 0.0;     // top of the first analysis band
    double wavelength_m = 0.0;   // (c - v) / f: the band's shortest wave ahead of a pantograph
    double wireFrequency_Hz = 0.0; // c / wavelength: the frequency of that wave on the wire
    double integratorError = 0.0;  // the integrator's error measure at the chosen step (<= accuracy)
};

// s, the longest time step the model's sampling allows: 1/output rate, 1/analysis sample rate
// with a train, the duration (the validator's bounds, io/RunBounds).
double largestTimeStep(const Model& model);

// Relative error of one step of the integrator at Omega = omega dt on an undamped oscillator:
// the larger of twice the algorithmic damping ratio and the relative period error, from the
// eigenvalues of its amplification matrix. Infinity when the principal roots are not complex.
double integratorError(const IntegratorSpec& integrator, double omegaDt);

// Throws ModelError at /discretization/accuracy when the rule cannot be applied (no wire, a
// train at or above the slowest wave speed).
DiscretizationChoice chooseDiscretization(const Model& model, double accuracy);

// The element length of the run: the rule's when `discretization.accuracy` is set, else
// max_element_length_m.
double elementLength(const Model& model);

} // namespace catenary
