#pragma once
// Helpers shared by the model reader, validator and writer (internal to core/io).

#include "io/FieldTable.h"

#include <string>
#include <vector>

namespace catenary::modelformat {

inline constexpr double kDefaultCourant = 0.5;

// A computed value (a height difference, a section end) in a message: 12 digits hide the
// rounding of the arithmetic (6.5 - 5.3 = 1.2000000000000002).
std::string formatDerived(double value);

// Speeds: km/h in the file, m/s in memory.
double metresPerSecond(double kilometresPerHour);
// The km/h value written for a speed in m/s: the shortest decimal that converts back to exactly
// `speed`, so that a model read from text round-trips (250 km/h stays "250").
double kilometresPerHour(double speed);

// Equal consecutive span lengths as the format's {"length_m", "count"} groups.
std::vector<SpanGroup> groupSpans(const std::vector<double>& lengths);

// Inline: the compiler then sees every member of the parameter structs set (no false
// maybe-uninitialized warnings where a field table reads them).
inline Scheme schemeOf(const IntegratorSpec& spec) {
    return spec.rhoInf ? Scheme::GeneralizedAlpha : Scheme::Newmark;
}

inline IntegratorParams paramsOf(const IntegratorSpec& spec) {
    return {spec.beta, spec.gamma, spec.rhoInf.value_or(1.0)};
}

inline LiftPointParams paramsOf(const LiftTablePoint& point) {
    return {kilometresPerHour(point.speed), point.force};
}

inline TrainParams paramsOf(const TrainSpec& train) {
    return {kilometresPerHour(train.speed), train.start};
}

bool sameParameters(const IntegratorSpec& a, const IntegratorSpec& b, double tolerance);

} // namespace catenary::modelformat
