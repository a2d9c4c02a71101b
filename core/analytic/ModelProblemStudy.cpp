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

StudyResult runModelProblem(const Model& base, const StudySettings& settings) {
    if (base.sections.size() != 1 || base.sections[0].wires.size() != 1 || base.sections[0].spanLengths.size() != 1 ||
        base.loads.size() != 1) {
        throw Error("a model problem has one section with one wire, one span and one load");
    }
    Model model = base;
    const WireSpec& wire = model.sections[0].wires[0];
    const double length = model.sections[0].spanLengths[0];
    const LoadSpec load = model.loads[0];
    const LoadKind expected[] = {LoadKind::Released, LoadKind::Impulse, LoadKind::Moving};
    if (settings.problem < 1 || settings.problem > 3 || load.kind != expected[settings.problem - 1]) {
        throw Error("model problem " + std::to_string(settings.problem) + " needs a " +
                    toString(expected[std::clamp(settings.problem, 1, 3) - 1]) + " load");
    }
    if (load.kind == LoadKind::Moving &&
        (std::abs(load.x - model.sections[0].start) > 1e-9 || std::abs(load.time) > 1e-12)) {
        throw Error("model problem 3: the force must enter the wire at its start at t = 0");
    }

    StringData data;
    data.length = length;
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
    model.dynamics.integrator = settings.integrator;
    model.dynamics.timeStep = settings.timeStep;
    model.dynamics.courant.reset();
    if (settings.duration > 0.0) {
        model.dynamics.duration = settings.duration;
    }
    model.dynamics.outputRate = 1.0 / std::max(settings.timeStep, 1e-3);
    model.discretization.maxElementLength = settings.elementLength;
    const double xMid = model.sections[0].start + 0.5 * length;
    model.probes = {{"mid", wire.name, xMid}};
    StudyResult out;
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

    const JobResult job = runJob(model, true);
    const DynamicResult& d = *job.dynamics;
    out.dofs = d.dofs;
    out.steps = static_cast<int>(d.steps); // at most kMaxTimeSteps
    out.wallSeconds = d.wallSeconds;
    out.times = d.sampleTimes;
    out.displacement = d.probes[0].displacement;
    out.velocity = d.probes[0].velocity;

    const double x0 = model.sections[0].start;
    std::optional<ReleasedForce> released;
    std::optional<Impulse> impulse;
    std::optional<MovingForce> movingForce;
    switch (settings.problem) {
    case 1: released.emplace(data, load.force, load.x - x0); break;
    case 2: impulse.emplace(data, load.impulse, load.x - x0); break;
    default: movingForce.emplace(data, load.force, load.speed); break;
    }
    auto exact = [&](double x, double t, bool velocity) -> double {
        const double xs = x - x0;
        if (released) {
            return velocity ? released->velocity(xs, t) : released->displacement(xs, t);
        }
        if (impulse) {
            return velocity ? impulse->velocity(xs, t) : impulse->displacement(xs, t);
        }
        return velocity ? movingForce->velocity(xs, t) : movingForce->displacement(xs, t);
    };
    for (double t : out.times) {
        out.exactDisplacement.push_back(exact(xMid, t, false));
        out.exactVelocity.push_back(exact(xMid, t, true));
    }
    out.displacementError = relativeL2(out.displacement, out.exactDisplacement);
    out.velocityError = relativeL2(out.velocity, out.exactVelocity);
    out.velocityRmsError = rmsDifference(out.velocity, out.exactVelocity);
    if (settings.problem == 2) {
        // The exact mid-span velocity is a train of delta pulses at t = k L / c and zero in
        // between; compare away from the pulses (10 ms either side), where any FE velocity is
        // spurious oscillation.
        const double period = length / data.waveSpeed();
        std::vector<double> fe, ex;
        for (std::size_t i = 0; i < out.times.size(); ++i) {
            const double phase = std::fmod(out.times[i], period);
            if (phase > 0.01 && phase < period - 0.01) {
                fe.push_back(out.velocity[i]);
                ex.push_back(out.exactVelocity[i]);
            }
        }
        out.velocityRmsError = rmsDifference(fe, ex);
    }
    if (!d.snapshots.empty()) {
        const Snapshot& snap = d.snapshots[0];
        out.shapeX = snap.x;
        out.shape = snap.uz;
        for (double x : snap.x) {
            out.exactShape.push_back(exact(x, out.shapeTime, false));
        }
        out.shapeError = relativeL2(out.shape, out.exactShape);
    }
    return out;
}

} // namespace catenary::analytic
