#include "dynamics/ExternalLoads.h"

#include "io/ModelError.h"

#include <algorithm>
#include <string>

namespace catenary {

ExternalLoads::ExternalLoads(const Model& model, const Mesh& mesh, const DofMap& dofs, double timeStep)
    : m_mesh(mesh), m_dofs(dofs), m_dt(timeStep) {
    for (std::size_t i = 0; i < model.loads.size(); ++i) {
        const LoadSpec& l = model.loads[i];
        const int w = mesh.findWire(l.wire, l.x);
        if (w < 0) {
            throw ModelError("/loads/" + std::to_string(i) + "/wire", "unknown wire '" + l.wire + "'");
        }
        switch (l.kind) {
        case LoadKind::StaticPoint: break; // part of the static state
        case LoadKind::Released: m_released.push_back({wirePoint(mesh, dofs, w, l.x), l.force, l.time}); break;
        case LoadKind::Impulse: m_impulses.push_back({wirePoint(mesh, dofs, w, l.x), l.impulse, l.time}); break;
        case LoadKind::Moving: m_moving.push_back({w, l.x, l.speed, l.time, l.force}); break;
        }
    }
}

void ExternalLoads::force(double t, std::vector<double>& f) const {
    std::fill(f.begin(), f.end(), 0.0);
    for (const ReleasedLoad& r : m_released) {
        if (t < r.time) {
            r.point.add(f, r.force);
        }
    }
    for (const MovingLoad& m : m_moving) {
        if (t < m.t0) {
            continue;
        }
        const double x = m.x0 + m.speed * (t - m.t0);
        const MeshWire& w = m_mesh.wires[static_cast<std::size_t>(m.wire)];
        if (x < w.xStart || x > w.xEnd) {
            continue;
        }
        wirePoint(m_mesh, m_dofs, m.wire, x).add(f, m.force);
    }
    // Impulses at t > 0 are spread over the step that ends at or after them.
    for (const ImpulseLoad& im : m_impulses) {
        if (im.time > 0.0 && im.time > t - m_dt && im.time <= t) {
            im.point.add(f, im.impulse / m_dt);
        }
    }
}

bool ExternalLoads::addHeldForces(std::vector<double>& f) const {
    for (const ReleasedLoad& r : m_released) {
        r.point.add(f, r.force);
    }
    return !m_released.empty();
}

void ExternalLoads::addInitialImpulses(std::vector<double>& momentum) const {
    for (const ImpulseLoad& im : m_impulses) {
        if (im.time <= 0.0) {
            im.point.add(momentum, im.impulse);
        }
    }
}

} // namespace catenary
