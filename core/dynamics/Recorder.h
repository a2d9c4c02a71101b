#pragma once
// What a run keeps of its steps. StepHistory takes every layer from the solver's construction
// on (pantograph histories, support uplift); Recorder observes the steps of run() and samples
// probes, snapshots and animation frames between layers by cubic Hermite interpolation
// (displacements with velocities, velocities with accelerations), and takes every layer into
// the uplift envelope.

#include "dynamics/DynamicResult.h"
#include "dynamics/PenaltyContact.h"
#include "dynamics/UpliftEnvelope.h"
#include "dynamics/WirePoint.h"
#include "util/Progress.h"

#include <cstdint>
#include <vector>

namespace catenary {

// The two layers of the step that just ended, in equation order: n (prev) and n+1.
struct StepView {
    double tPrev = 0.0, tNow = 0.0; // s
    const std::vector<double>& uPrev;
    const std::vector<double>& vPrev;
    const std::vector<double>& aPrev;
    const std::vector<double>& u;
    const std::vector<double>& v;
    const std::vector<double>& a;
    const std::vector<char>& slack; // dropper states, Mesh::droppers order
};

// Cubic Hermite interpolation at theta in [0, 1] of a step dt (s) between y0 and y1 with the
// derivatives d0 and d1.
double hermite(double theta, double dt, double y0, double d0, double y1, double d1);

class StepHistory {
public:
    StepHistory(const Model& model, const Mesh& mesh, const DofMap& dofs, const PenaltyContact& contact);
    // Takes the layer at t (s) with displacement u.
    void record(double t, const std::vector<double>& u, const PenaltyContact& contact);
    // Moves the histories into the result (once, at the end of run()).
    void finish(DynamicResult& result, const PenaltyContact& contact);
    // Layers taken so far.
    std::size_t layers() const { return m_pantographs.empty() ? 0 : m_pantographs.front().force.size(); }
    // Appends layers [from, layers()) of time (layer j at j * dt), position and total force of
    // every pantograph to `out` (one entry per pantograph, named after the contact's).
    void copyContact(std::size_t from, double dt, const PenaltyContact& contact,
                     ProgressObserver::PartialContact& out) const;

private:
    struct Pantograph {
        std::vector<double> force, head, lateral, position, momentum; // N, m, m, m, N s
        std::vector<std::vector<double>> wireForce; // N, per contact wire
    };
    const Model& m_model;
    const Mesh& m_mesh;
    std::vector<Pantograph> m_pantographs;
    std::vector<int> m_supportDof;         // vertical DOF per Mesh::supports entry on a contact wire, else -1
    std::vector<double> m_supportUplift;   // m, largest vertical displacement so far
};

class Recorder {
public:
    // Throws ModelError for a probe on an unknown wire.
    Recorder(const Model& model, const Mesh& mesh, const StaticResult& statics, const DofMap& dofs, double timeStep);
    // The initial layer (t = 0; the view's both layers are the initial one).
    void begin(const StepView& initial);
    // Everything due within the step that just ended.
    void afterStep(const StepView& s);
    // Moves probes, snapshots, frames and the envelope into the result.
    void finish(DynamicResult& result);

private:
    void sample(double t, double theta, const StepView& s);
    void snapshot(double t, double theta, const StepView& s);
    void frame(double t, double theta, const StepView& s);
    // Vertical displacement of DOF d (m) at theta within the step (d < 0: held, 0).
    double displacementAt(int d, double theta, const StepView& s) const;

    const Model& m_model;
    const Mesh& m_mesh;
    const StaticResult& m_statics;
    const DofMap& m_dofs;
    double m_dt = 0.0;        // s
    DynamicResult m_out;      // probes, snapshots, frames and sample times
    std::vector<WirePoint> m_probes;
    std::int64_t m_samples = 0, m_nextSample = 0;
    std::vector<double> m_snapTimes; // s, sorted
    std::size_t m_nextSnap = 0;
    std::vector<int> m_snapWires;
    std::int64_t m_frames = 0, m_nextFrame = 0;
    std::vector<int> m_zDof; // vertical DOF of every mesh node (-1: held)
    UpliftEnvelope m_envelope;
};

} // namespace catenary
