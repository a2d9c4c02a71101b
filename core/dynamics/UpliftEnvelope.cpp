#include "dynamics/UpliftEnvelope.h"

#include <algorithm>

namespace catenary {

UpliftEnvelope::UpliftEnvelope(const Mesh& mesh, const DofMap& dofs, const std::vector<double>& staticX) {
    for (const MeshWire& wire : mesh.wires) {
        if (wire.role != WireRole::Contact) {
            continue;
        }
        Wire w;
        w.name = wire.name;
        for (int node : wire.nodes) {
            w.x.push_back(staticX[static_cast<std::size_t>(node)]);
            w.dof.push_back(dofs.dof(node, 2));
        }
        w.maxUz.assign(w.x.size(), 0.0); // the static state (uz = 0) is the first layer
        w.minUz.assign(w.x.size(), 0.0);
        m_wires.push_back(std::move(w));
    }
}

void UpliftEnvelope::update(const std::vector<double>& u) {
    for (Wire& w : m_wires) {
        for (std::size_t i = 0; i < w.dof.size(); ++i) {
            if (w.dof[i] >= 0) {
                const double uz = u[static_cast<std::size_t>(w.dof[i])];
                w.maxUz[i] = std::max(w.maxUz[i], uz);
                w.minUz[i] = std::min(w.minUz[i], uz);
            }
        }
    }
}

std::vector<WireEnvelope> UpliftEnvelope::result() const {
    std::vector<WireEnvelope> out;
    out.reserve(m_wires.size());
    for (const Wire& w : m_wires) {
        out.push_back({w.name, w.x, w.maxUz, w.minUz});
    }
    return out;
}

} // namespace catenary
