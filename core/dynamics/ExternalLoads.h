#pragma once
// The external forces of the dynamic run (docs/theory.md, "Time integration"): a released force
// is held until its release time (the initial state is its static response), an impulse at
// t = 0 sets the initial velocity and a later one acts as S/tau during the step ending after
// it, and a moving force is spread to the two nodes under it. Static point loads are part of
// the static state and do not appear here.

#include "dynamics/WirePoint.h"
#include "model/Model.h"

#include <vector>

namespace catenary {

class ExternalLoads {
public:
    ExternalLoads(const Model& model, const Mesh& mesh, const DofMap& dofs, double timeStep);

    // External force vector F(t) (N, equation order) at time t (s).
    void force(double t, std::vector<double>& f) const;
    // No load acts during the run: F(t) = 0 throughout (a pantograph run), so a caller that
    // keeps F may skip rewriting its zeros every step.
    bool none() const { return m_released.empty() && m_moving.empty() && m_impulses.empty(); }
    // Adds the forces held at t = 0 (the released loads) to f (N); false when there are none.
    bool addHeldForces(std::vector<double>& f) const;
    // Adds the impulses at t <= 0 (N s) to momentum.
    void addInitialImpulses(std::vector<double>& momentum) const;

private:
    struct MovingLoad {
        int wire;
        double x0, speed, t0, force; // m, m/s, s, N
    };
    struct ReleasedLoad {
        WirePoint point;
        double force, time; // N, s
    };
    struct ImpulseLoad {
        WirePoint point;
        double impulse, time; // N s, s
    };
    const Mesh& m_mesh;
    const DofMap& m_dofs;
    double m_dt = 0.0; // s
    std::vector<MovingLoad> m_moving;
    std::vector<ReleasedLoad> m_released;
    std::vector<ImpulseLoad> m_impulses;
};

} // namespace catenary
