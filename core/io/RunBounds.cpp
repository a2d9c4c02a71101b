#include "io/RunBounds.h"

#include "model/DiscretizationRule.h"

#include "io/ModelError.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace catenary {

namespace {

constexpr double kRelativeSlack = 1e-9; // rounding allowance of the step-count and interval checks

std::string number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

std::string count(double steps) {
    if (!std::isfinite(steps)) {
        return "an unbounded number of";
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, steps < 1e15 ? "%.0f" : "%.3g", steps);
    return buffer;
}

// The key the time step comes from, and how it was obtained (for the messages).
struct StepSource {
    const char* path;
    std::string description;
};

StepSource sourceOf(const Model& model, double dt) {
    const DynamicsSpec& d = model.dynamics;
    if (model.discretization.accuracy) {
        return {"/discretization/accuracy", "accuracy " + number(*model.discretization.accuracy) +
                                                " gives a time step of " + number(dt) + " s, which"};
    }
    if (d.timeStep) {
        return {"/dynamics/time_step_s", "the time step " + number(dt) + " s"};
    }
    return {"/dynamics/courant", "courant = " + number(d.courant.value_or(0.5)) + " gives a time step of " +
                                     number(dt) + " s (courant * max_element_length_m " +
                                     number(model.discretization.maxElementLength) + " m / wave speed " +
                                     number(fastestWaveSpeed(model)) + " m/s), which"};
}

} // namespace

double fastestWaveSpeed(const Model& model) {
    double c = 0.0;
    for (const SectionSpec& section : model.sections) {
        for (const WireSpec& wire : section.wires) {
            c = std::max(c, std::sqrt(wire.tension / wire.massPerLength));
        }
    }
    return c;
}

double dynamicTimeStep(const Model& model) {
    const DynamicsSpec& d = model.dynamics;
    if (model.discretization.accuracy) {
        return chooseDiscretization(model, *model.discretization.accuracy).timeStep_s;
    }
    if (d.timeStep) {
        return *d.timeStep;
    }
    return d.courant.value_or(0.5) * model.discretization.maxElementLength / fastestWaveSpeed(model);
}

double dynamicStepCountReal(const Model& model) {
    const double ratio = model.dynamics.duration / dynamicTimeStep(model);
    if (!std::isfinite(ratio)) {
        return ratio; // a step so short that the count overflows: refused by the callers
    }
    // the rounding of the division grows with the ratio: 8.64 s / 1e-11 s is 8.64e11 steps, not one more
    return std::max(1.0, std::ceil(ratio - std::max(kRelativeSlack, 1e-12 * ratio)));
}

std::int64_t dynamicStepCount(const Model& model) {
    const double steps = dynamicStepCountReal(model);
    if (!(steps <= static_cast<double>(kMaxTimeSteps))) {
        throw ModelError(sourceOf(model, dynamicTimeStep(model)).path,
                         count(steps) + " time steps, more than the limit of " +
                             count(double(kMaxTimeSteps)));
    }
    return static_cast<std::int64_t>(steps);
}

void checkTimeStep(const Model& model) {
    const DynamicsSpec& d = model.dynamics;
    if (!d.enabled) {
        return;
    }
    const double dt = dynamicTimeStep(model);
    const StepSource source = sourceOf(model, dt);
    const double allowed = 1.0 + kRelativeSlack;
    if (!(dt <= d.duration * allowed)) {
        throw ModelError(source.path, source.description +
                                          " is longer than duration_s = " + number(d.duration) +
                                          " s (the run would simulate beyond the duration asked)");
    }
    if (!(dt * d.outputRate <= allowed)) {
        throw ModelError(source.path, source.description +
                                          " is longer than the output interval 1/output_rate_Hz = " +
                                          number(1.0 / d.outputRate) +
                                          " s (shorten the step or lower /dynamics/output_rate_Hz)");
    }
    const double sampleRate = model.analysis.sampleRate;
    if (!model.train.pantographs.empty() && !(dt * sampleRate <= allowed)) {
        throw ModelError(source.path, source.description +
                                          " is longer than the contact-force sampling interval "
                                          "1/sample_rate_Hz = " +
                                          number(1.0 / sampleRate) +
                                          " s (shorten the step or lower /analysis/sample_rate_Hz)");
    }
    const double steps = dynamicStepCountReal(model);
    if (!(steps <= static_cast<double>(kMaxTimeSteps))) {
        throw ModelError(source.path, "duration_s = " + number(d.duration) + " s in steps of " + number(dt) +
                                          " s takes " + count(steps) + " steps, more than the limit of " +
                                          count(double(kMaxTimeSteps)) + " per run");
    }
}

} // namespace catenary
