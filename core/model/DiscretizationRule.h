#pragma once
// The element size and time step that `discretization.accuracy` asks for (docs/theory.md,
// "Accuracy-controlled discretization"): both come from the shortest wave of the analysis band
// that a pantograph meets: the element takes half the accuracy in the mesh's frequency error
// at that wave, and the time step the rest, with the mesh's and the integrator's errors
// compounded at the frequency that wave has on the wire.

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
    double meshError = 0.0;        // |frequency shift| of the mesh at the shortest waves (<= accuracy / 2)
    double integratorError = 0.0;  // the integrator's own measure at the chosen step, as integratorError()
    double combinedError = 0.0;    // mesh and integrator together, as combinedError() (<= accuracy)
};

// s, the longest time step the model's sampling allows: 1/output rate, 1/analysis sample rate
// with a train, the duration (the validator's bounds, io/RunBounds).
double largestTimeStep(const Model& model);

// Relative frequency error of a free wave of the wavelength on a uniform mesh of the element
// length, for a wire of tension T, mass m and bending stiffness EI (the linear elements and the
// rotation-free bending of dynamics/LinearSystem) with the mass matrix: consistent and lumped
// about (k h)^2 / 24, averaged about (k h)^4 / 480 on a string. Infinity from half a wavelength.
double dispersionError(double tension_N, double massPerLength_kg_m, double bending_Nm2, MassMatrix mass,
                       double wavelength_m, double element_m);

// Signed relative frequency shift omega_h / omega - 1 of the same wave (dispersionError is its
// magnitude): positive with the consistent mass, negative with the lumped and averaged mass.
double frequencyShift(double tension_N, double massPerLength_kg_m, double bending_Nm2, MassMatrix mass,
                      double wavelength_m, double element_m);

// One step of the integrator on an undamped oscillator at Omega = omega dt: its algorithmic
// damping ratio and the signed relative shift of its frequency (negative: period elongation),
// from the principal eigenvalues of the amplification matrix; infinite when they are not complex.
struct StepError {
    double damping = 0.0;
    double frequencyShift = 0.0;
};
StepError stepError(const IntegratorSpec& integrator, double omegaDt);

// The error measure of a mesh and a step together: |(1 + mesh shift)(1 + step shift) - 1| +
// 2 x damping ratio, where Omega is the wave's frequency on the mesh times dt.
double combinedError(const IntegratorSpec& integrator, double meshShift, double omegaDt);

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
