#include "fem/SupportConstraints.h"

namespace catenary {

std::vector<std::array<bool, 3>> supportConstraints(const Mesh& mesh, const SupportRules& rules) {
    std::vector<std::array<bool, 3>> fixed(mesh.nodes.size(), {false, false, false});
    for (const MeshSupport& s : mesh.supports) {
        auto& f = fixed[static_cast<std::size_t>(s.node)];
        switch (s.spec.kind) {
        case SupportKind::Fixed: f = {true, true, true}; break;
        case SupportKind::Spring:
            f[1] = true;
            f[2] = f[2] || rules.springsHeldVertically;
            break;
        case SupportKind::Truss: break;
        }
    }
    if (rules.dropLateral || rules.dropAlongTrack) {
        for (auto& f : fixed) {
            f[0] = f[0] || rules.dropAlongTrack;
            f[1] = f[1] || rules.dropLateral;
        }
    }
    return fixed;
}

} // namespace catenary
