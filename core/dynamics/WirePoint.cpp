#include "dynamics/WirePoint.h"

namespace catenary {

WirePoint wirePoint(const Mesh& mesh, const DofMap& dofs, int wire, double x) {
    WirePoint p;
    int seg = 0;
    double w2 = 0.0;
    if (!mesh.locate(wire, x, seg, w2)) {
        return p;
    }
    const MeshWire& w = mesh.wires[static_cast<std::size_t>(wire)];
    p.dof1 = dofs.dof(w.nodes[static_cast<std::size_t>(seg)], 2);
    p.dof2 = dofs.dof(w.nodes[static_cast<std::size_t>(seg) + 1], 2);
    p.w1 = 1.0 - w2;
    p.w2 = w2;
    return p;
}

} // namespace catenary
