#pragma once
// The uplift envelope of the contact wires: for every contact-wire node the largest and the
// smallest vertical displacement from the static state over every time step of a run (not only
// at the animation frames or output samples).

#include "fem/Assembly.h"
#include "fem/Mesh.h"

#include <string>
#include <vector>

namespace catenary {

struct WireEnvelope {
    std::string wire;
    std::vector<double> x;     // m, static x of the wire's nodes, increasing
    std::vector<double> maxUz; // m, largest vertical displacement (up positive) during the run
    std::vector<double> minUz; // m, smallest vertical displacement during the run
};

class UpliftEnvelope {
public:
    // Contact wires of `mesh`; `staticX` is the static x of every mesh node (m).
    UpliftEnvelope(const Mesh& mesh, const DofMap& dofs, const std::vector<double>& staticX);

    // Takes the displacement vector `u` (equation order) of one time step into the envelope.
    void update(const std::vector<double>& u);
    // The envelope so far (a fixed node: 0 and 0).
    std::vector<WireEnvelope> result() const;

private:
    struct Wire {
        std::string name;
        std::vector<double> x;
        std::vector<int> dof; // vertical DOF per node, -1 when fixed
        std::vector<double> maxUz, minUz;
    };
    std::vector<Wire> m_wires;
};

} // namespace catenary
