#include "dynamics/Recorder.h"

#include "io/ModelError.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace catenary {

double hermite(double theta, double dt, double y0, double d0, double y1, double d1) {
    const double t2 = theta * theta, t3 = t2 * theta;
    return (2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + theta) * dt * d0 + (-2 * t3 + 3 * t2) * y1 +
           (t3 - t2) * dt * d1;
}

namespace {

std::vector<double> staticX(const StaticResult& statics) {
    std::vector<double> x;
    for (const Eigen::Vector3d& p : statics.positions) {
        x.push_back(p.x());
    }
    return x;
}

// Layers due in (tPrev, tNow]: index i of count at rate (1/s), and its theta in the step.
template <class Take>
void takeDue(std::int64_t& next, std::int64_t count, double rate, const StepView& s, double dt, Take take) {
    while (next < count) {
        const double t = static_cast<double>(next) / rate;
        if (t > s.tNow + 1e-12 * dt) {
            break;
        }
        take(t, std::min(1.0, (t - s.tPrev) / dt));
        ++next;
    }
}

} // namespace

StepHistory::StepHistory(const Model& model, const Mesh& mesh, const DofMap& dofs, const PenaltyContact& contact)
    : m_model(model), m_mesh(mesh), m_pantographs(contact.pantographs().size()),
      m_supportDof(mesh.supports.size(), -1), m_supportUplift(mesh.supports.size(), 0.0) {
    for (Pantograph& p : m_pantographs) {
        p.wireForce.resize(contact.contactWires().size());
    }
    for (std::size_t i = 0; i < mesh.supports.size(); ++i) {
        const MeshSupport& sp = mesh.supports[i];
        if (mesh.wires[static_cast<std::size_t>(mesh.nodes[static_cast<std::size_t>(sp.node)].wire)].role ==
            WireRole::Contact) {
            m_supportDof[i] = dofs.dof(sp.node, 2);
        }
    }
}

void StepHistory::record(double t, const std::vector<double>& u, const PenaltyContact& contact) {
    for (std::size_t k = 0; k < m_pantographs.size(); ++k) {
        const PantographOnLine& p = contact.pantographs()[k];
        Pantograph& h = m_pantographs[k];
        double total = 0.0, lateral = 0.0;
        std::vector<double> perWire(contact.contactWires().size(), 0.0);
        for (const ContactPoint& cp : p.points) {
            total += cp.force;
            lateral += cp.force * cp.yStatic;
            perWire[static_cast<std::size_t>(cp.wire)] += cp.force;
        }
        h.force.push_back(total);
        h.lateral.push_back(total > 0.0 ? lateral / total : std::numeric_limits<double>::quiet_NaN());
        h.head.push_back(p.zRef + p.dyn->headDisplacement());
        h.momentum.push_back(p.dyn->momentum());
        h.position.push_back(contact.position(p, t));
        for (std::size_t w = 0; w < perWire.size(); ++w) {
            h.wireForce[w].push_back(perWire[w]);
        }
    }
    for (std::size_t i = 0; i < m_supportDof.size(); ++i) {
        if (m_supportDof[i] >= 0) {
            m_supportUplift[i] = std::max(m_supportUplift[i], u[static_cast<std::size_t>(m_supportDof[i])]);
        }
    }
}

void StepHistory::copyContact(std::size_t from, double dt, const PenaltyContact& contact,
                              ProgressObserver::PartialContact& out) const {
    out.pantographs.resize(m_pantographs.size());
    for (std::size_t k = 0; k < m_pantographs.size(); ++k) {
        const Pantograph& h = m_pantographs[k];
        ProgressObserver::PartialContact::Pantograph& p = out.pantographs[k];
        p.name = contact.pantographs()[k].name;
        for (std::size_t j = from; j < h.force.size(); ++j) {
            p.time.push_back(static_cast<double>(j) * dt);
            p.position.push_back(h.position[j]);
            p.force.push_back(h.force[j]);
        }
    }
}

void StepHistory::finish(DynamicResult& result, const PenaltyContact& contact) {
    for (std::size_t k = 0; k < m_pantographs.size(); ++k) {
        const PantographOnLine& p = contact.pantographs()[k];
        Pantograph& from = m_pantographs[k];
        PantographHistory h;
        h.name = p.name;
        h.staticContactForce = p.dyn->staticContactForce();
        h.aerodynamicLift = p.dyn->aerodynamicLift();
        h.workingUplift = p.dyn->workingUplift();
        h.position = std::move(from.position);
        h.force = std::move(from.force);
        h.headHeight = std::move(from.head);
        h.lateral = std::move(from.lateral);
        h.momentum = std::move(from.momentum);
        for (int w : contact.contactWires()) {
            h.wireNames.push_back(m_mesh.wires[static_cast<std::size_t>(w)].name);
        }
        h.wireForce = std::move(from.wireForce);
        result.pantographs.push_back(std::move(h));
    }
    for (std::size_t i = 0; i < m_supportDof.size(); ++i) {
        if (m_supportDof[i] < 0) {
            continue;
        }
        const MeshSupport& sp = m_mesh.supports[i];
        SupportUplift u;
        u.wire = m_mesh.wires[static_cast<std::size_t>(m_mesh.nodes[static_cast<std::size_t>(sp.node)].wire)].name;
        u.section = m_model.sections[static_cast<std::size_t>(sp.section)].name;
        u.support = sp.index;
        u.x = sp.x;
        u.maxUplift = m_supportUplift[i];
        result.supportUplift.push_back(u);
    }
}

Recorder::Recorder(const Model& model, const Mesh& mesh, const StaticResult& statics, const DofMap& dofs,
                   double timeStep)
    : m_model(model), m_mesh(mesh), m_statics(statics), m_dofs(dofs), m_dt(timeStep),
      m_envelope(mesh, dofs, staticX(statics)) {
    for (const ProbeSpec& p : model.probes) {
        const int w = mesh.findWire(p.wire, p.x);
        if (w < 0) {
            throw ModelError("/probes", "unknown wire '" + p.wire + "'");
        }
        m_probes.push_back(wirePoint(mesh, dofs, w, p.x));
        m_out.probes.push_back({p.name, {}, {}});
    }
    const double duration = model.dynamics.duration;
    // 64-bit counts; the work estimate (run/WorkEstimate) has bounded them before the run
    m_samples = static_cast<std::int64_t>(std::floor(duration * model.dynamics.outputRate + 1e-9)) + 1;
    m_out.sampleTimes.reserve(static_cast<std::size_t>(m_samples));
    m_snapTimes = model.snapshots.times;
    std::sort(m_snapTimes.begin(), m_snapTimes.end());
    const auto& names = model.snapshots.wires;
    for (std::size_t w = 0; w < mesh.wires.size(); ++w) {
        if (names.empty() || std::find(names.begin(), names.end(), mesh.wires[w].name) != names.end()) {
            m_snapWires.push_back(static_cast<int>(w));
        }
    }
    const double frameRate = model.dynamics.frameRate;
    m_frames = frameRate > 0.0 ? static_cast<std::int64_t>(std::floor(duration * frameRate + 1e-9)) + 1 : 0;
    m_out.frameNodes = m_frames > 0 ? static_cast<int>(mesh.nodes.size()) : 0;
    m_out.frameUz.reserve(static_cast<std::size_t>(m_frames) * static_cast<std::size_t>(m_out.frameNodes));
    m_zDof.resize(mesh.nodes.size());
    for (std::size_t node = 0; node < m_zDof.size(); ++node) {
        m_zDof[node] = dofs.dof(static_cast<int>(node), 2);
    }
}

double Recorder::displacementAt(int d, double theta, const StepView& s) const {
    if (d < 0) {
        return 0.0;
    }
    const auto k = static_cast<std::size_t>(d);
    return theta >= 1.0 ? s.u[k] : hermite(theta, m_dt, s.uPrev[k], s.vPrev[k], s.u[k], s.v[k]);
}

void Recorder::sample(double t, double theta, const StepView& s) {
    m_out.sampleTimes.push_back(t);
    for (std::size_t i = 0; i < m_probes.size(); ++i) {
        const WirePoint& p = m_probes[i];
        ProbeSeries& out = m_out.probes[i];
        if (theta >= 1.0) {
            out.displacement.push_back(p.value(s.u));
            out.velocity.push_back(p.value(s.v));
        } else {
            out.displacement.push_back(hermite(theta, m_dt, p.value(s.uPrev), p.value(s.vPrev), p.value(s.u), p.value(s.v)));
            out.velocity.push_back(hermite(theta, m_dt, p.value(s.vPrev), p.value(s.aPrev), p.value(s.v), p.value(s.a)));
        }
    }
}

void Recorder::snapshot(double t, double theta, const StepView& s) {
    for (int w : m_snapWires) {
        const MeshWire& wire = m_mesh.wires[static_cast<std::size_t>(w)];
        Snapshot snap;
        snap.time = t;
        snap.wire = wire.name;
        for (int node : wire.nodes) {
            snap.x.push_back(m_statics.positions[static_cast<std::size_t>(node)].x());
            snap.uz.push_back(displacementAt(m_dofs.dof(node, 2), theta, s));
        }
        m_out.snapshots.push_back(std::move(snap));
    }
}

void Recorder::frame(double t, double theta, const StepView& s) {
    m_out.frameTimes.push_back(t);
    for (int d : m_zDof) {
        m_out.frameUz.push_back(static_cast<float>(displacementAt(d, theta, s)));
    }
    for (char slack : s.slack) {
        m_out.frameSlack.push_back(slack ? 1 : 0);
    }
}

void Recorder::begin(const StepView& initial) {
    sample(0.0, 1.0, initial);
    m_nextSample = 1;
    while (m_nextSnap < m_snapTimes.size() && m_snapTimes[m_nextSnap] <= 0.0) {
        snapshot(m_snapTimes[m_nextSnap++], 1.0, initial);
    }
    if (m_frames > 0) {
        frame(0.0, 1.0, initial);
        m_nextFrame = 1;
    }
}

void Recorder::afterStep(const StepView& s) {
    m_envelope.update(s.u);
    takeDue(m_nextSample, m_samples, m_model.dynamics.outputRate, s, m_dt,
            [&](double t, double theta) { sample(t, theta, s); });
    takeDue(m_nextFrame, m_frames, m_model.dynamics.frameRate, s, m_dt,
            [&](double t, double theta) { frame(t, theta, s); });
    while (m_nextSnap < m_snapTimes.size() && m_snapTimes[m_nextSnap] <= s.tNow + 1e-12) {
        const double t = m_snapTimes[m_nextSnap++];
        snapshot(t, std::min(1.0, (t - s.tPrev) / m_dt), s);
    }
}

void Recorder::finish(DynamicResult& result) {
    result.sampleTimes = std::move(m_out.sampleTimes);
    result.probes = std::move(m_out.probes);
    result.snapshots = std::move(m_out.snapshots);
    result.frameNodes = m_out.frameNodes;
    result.frameTimes = std::move(m_out.frameTimes);
    result.frameUz = std::move(m_out.frameUz);
    result.frameSlack = std::move(m_out.frameSlack);
    result.envelopes = m_envelope.result();
}

} // namespace catenary
