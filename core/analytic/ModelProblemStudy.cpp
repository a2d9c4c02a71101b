#include "analytic/ModelProblemStudy.h"

#include "analytic/StringSolutions.h"
#include "io/ModelError.h"
#include "run/Job.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace catenary::analytic {

double relativeL2(const std::vector<double>& a, const std::vector<double>& b) {
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
        num += (a[i] - b[i]) * (a[i] - b[i]);
        den += b[i] * b[i];
    }
    return den > 0.0 ? std::sqrt(num / den) : std::sqrt(num);
}

double rmsDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double num = 0.0;
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) {
        num += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return n > 0 ? std::sqrt(num / static_cast<double>(n)) : 0.0;
}

namespace {

// Refuses a model that is not one of the three model problems.
void checkModelProblem(const Model& base, int problem) {
    if (base.sections.size() != 1 || base.sections[0].wires.size() != 1 || base.sections[0].spanLengths.size() != 1 ||
        base.loads.size() != 1) {
        throw Error("a model problem has one section with one wire, one span and one load");
    }
    const LoadSpec& load = base.loads[0];
    const LoadKind expected[] = {LoadKind::Released, LoadKind::Impulse, LoadKind::Moving};
    if (problem < 1 || problem > 3 || load.kind != expected[problem - 1]) {
        throw Error("model problem " + std::to_string(problem) + " needs a " +
                    toString(expected[std::clamp(problem, 1, 3) - 1]) + " load");
    }
    if (load.kind == LoadKind::Moving &&
        (std::abs(load.x - base.sections[0].start) > 1e-9 || std::abs(load.time) > 1e-12)) {
        throw Error("model problem 3: the force must enter the wire at its start at t = 0");
    }
}

// The string of the closed forms, with the study's damping set on both it and the model.
StringData stringData(Model& model, const StudySettings& settings) {
    const WireSpec& wire = model.sections[0].wires[0];
    StringData data;
    data.length = model.sections[0].spanLengths[0];
    data.tension = wire.tension;
    data.massPerLength = wire.massPerLength;
    model.damping.model = settings.damping;
    if (settings.damping == DampingModel::Rayleigh) {
        data.damping = Damping::Rayleigh;
        data.alpha = model.damping.alpha = settings.rayleighAlpha;
        data.beta = model.damping.beta = settings.rayleighBeta;
    } else if (settings.damping == DampingModel::Viscous) {
        data.damping = Damping::Viscous;
        data.viscousRate = wire.viscousDamping;
    }
    return data;
}

// The study's discretization, a probe at mid-span and the snapshot the problem compares.
void setUpRun(Model& model, const StudySettings& settings, StudyResult& out) {
    const double length = model.sections[0].spanLengths[0];
    const LoadSpec& load = model.loads[0];
    model.dynamics.integrator = settings.integrator;
    model.dynamics.timeStep = settings.timeStep;
    model.dynamics.courant.reset();
    if (settings.duration > 0.0) {
        model.dynamics.duration = settings.duration;
    }
    model.dynamics.outputRate = 1.0 / std::max(settings.timeStep, 1e-3);
    model.discretization.maxElementLength = settings.elementLength;
    model.probes = {{"mid", model.sections[0].wires[0].name, model.sections[0].start + 0.5 * length}};
    if (settings.problem == 2) {
        out.shapeTime = 0.1;
    } else if (settings.problem == 3) {
        out.shapeTime = (0.5 * length - (load.x - model.sections[0].start)) / load.speed + load.time;
    }
    model.snapshots.times.clear();
    model.snapshots.wires.clear();
    if (out.shapeTime > 0.0) {
        model.snapshots.times = {out.shapeTime};
    }
    model.dynamics.duration = std::max(model.dynamics.duration, out.shapeTime);
}

// The closed form of the problem at (x from the wire's start, t).
class ExactSolution {
public:
    ExactSolution(const StringData& data, const LoadSpec& load, double x0, int problem) {
        switch (problem) {
        case 1: m_released.emplace(data, load.force, load.x - x0); break;
        case 2: m_impulse.emplace(data, load.impulse, load.x - x0); break;
        default: m_moving.emplace(data, load.force, load.speed); break;
        }
    }
    double operator()(double xs, double t, bool velocity) const {
        if (m_released) {
            return velocity ? m_released->velocity(xs, t) : m_released->displacement(xs, t);
        }
        if (m_impulse) {
            return velocity ? m_impulse->velocity(xs, t) : m_impulse->displacement(xs, t);
        }
        return velocity ? m_moving->velocity(xs, t) : m_moving->displacement(xs, t);
    }

private:
    std::optional<ReleasedForce> m_released;
    std::optional<Impulse> m_impulse;
    std::optional<MovingForce> m_moving;
};

// The exact mid-span velocity of problem 2 is a train of delta pulses at t = k L / c and zero
// in between; compare away from the pulses (10 ms either side), where any FE velocity is
// spurious oscillation.
double velocityRmsBetweenPulses(const StudyResult& out, const StringData& data) {
    const double period = data.length / data.waveSpeed();
    std::vector<double> fe, ex;
    for (std::size_t i = 0; i < out.times.size(); ++i) {
        const double phase = std::fmod(out.times[i], period);
        if (phase > 0.01 && phase < period - 0.01) {
            fe.push_back(out.velocity[i]);
            ex.push_back(out.exactVelocity[i]);
        }
    }
    return rmsDifference(fe, ex);
}

} // namespace

StudyResult runModelProblem(const Model& base, const StudySettings& settings) {
    checkModelProblem(base, settings.problem);
    Model model = base;
    const StringData data = stringData(model, settings);
    StudyResult out;
    setUpRun(model, settings, out);
    const LoadSpec load = model.loads[0];
    const double x0 = model.sections[0].start;
    const double xMid = x0 + 0.5 * data.length;

    const JobResult job = runJob(model, true);
    const DynamicResult& d = *job.dynamics;
    out.dofs = d.dofs;
    out.steps = static_cast<int>(d.steps); // at most kMaxTimeSteps
    out.wallSeconds = d.wallSeconds;
    out.times = d.sampleTimes;
    out.displacement = d.probes[0].displacement;
    out.velocity = d.probes[0].velocity;

    const ExactSolution exact(data, load, x0, settings.problem);
    for (double t : out.times) {
        out.exactDisplacement.push_back(exact(xMid - x0, t, false));
        out.exactVelocity.push_back(exact(xMid - x0, t, true));
    }
    out.displacementError = relativeL2(out.displacement, out.exactDisplacement);
    out.velocityError = relativeL2(out.velocity, out.exactVelocity);
    out.velocityRmsError =
        settings.problem == 2 ? velocityRmsBetweenPulses(out, data) : rmsDifference(out.velocity, out.exactVelocity);
    if (!d.snapshots.empty()) {
        const Snapshot& snap = d.snapshots[0];
        out.shapeX = snap.x;
        out.shape = snap.uz;
        for (double x : snap.x) {
            out.exactShape.push_back(exact(x - x0, out.shapeTime, false));
        }
        out.shapeError = relativeL2(out.shape, out.exactShape);
    }
    return out;
}

} // namespace catenary::analytic
