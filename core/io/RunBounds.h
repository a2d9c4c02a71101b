#pragma once
// The time step of the dynamic run and its bounds, computed from the model alone (no mesh):
// the validator refuses a time step longer than the duration or than the output and analysis
// sampling intervals, and step counts beyond kMaxTimeSteps, before any computing.

#include "model/Model.h"

#include <cstdint>

namespace catenary {

// Most time steps of one dynamic run: 100 s at 1 us. Beyond any real contact-line run, and the
// step-rate pantograph histories alone would then hold gigabytes.
inline constexpr std::int64_t kMaxTimeSteps = 100'000'000;

// m/s, the fastest transverse wave sqrt(T / m) over all wires (0 without wires).
double fastestWaveSpeed(const Model& model);

// s, the time step of the run: time_step_s, or courant * max_element_length_m / fastest wave speed.
double dynamicTimeStep(const Model& model);

// Steps that cover duration_s, counted in 64 bits as a real number (may be huge or infinite for
// an invalid model). dynamicStepCount rounds it for a checked model (at least 1).
double dynamicStepCountReal(const Model& model);
std::int64_t dynamicStepCount(const Model& model);

// Throws ModelError at /dynamics/time_step_s (or /dynamics/courant when the step comes from it)
// when the time step exceeds duration_s, 1/output_rate_Hz or, with a train, 1/analysis
// sample_rate_Hz, or when the run would take more than kMaxTimeSteps steps. Assumes the single
// fields have been checked (finite, positive). No check when the dynamics are disabled.
void checkTimeStep(const Model& model);

// Throws ModelError at the wire's tension_N when the design tension cannot hold the wire above
// the rail: the parabolic sag w l^2 / (8 T) of its longest free length l (a span, or the
// longest gap between the droppers that carry it) under its weight and that of the wires it
// carries is not less than its height at the supports. A static analysis of such a model can
// only fail ("stiffness matrix is singular"). Implemented in io/SagBounds.cpp.
void checkWireSag(const Model& model);

} // namespace catenary
