#pragma once
// Linear dynamics about the static configuration (seed eq. 3-4):
//     M U'' + B U' + K U = F(t),   U measured from the static state,
// integrated with the generalized-alpha family (Newmark when alpha_m = alpha_f = 0), in the form
// of the seed's eq. 7 with F standing for the whole right-hand side. Droppers that would go into
// compression go slack: their stiffness leaves K, their static force is released, and the step
// is repeated until the dropper states no longer change. See docs/theory.md.

#include "dynamics/UpliftEnvelope.h"
#include "fem/Assembly.h"
#include "statics/StaticSolver.h"

#include <cstdint>
#include <limits>
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

namespace catenary {

struct IntegratorCoefficients {
    double alphaM = 0.0, alphaF = 0.0, beta = 0.25, gamma = 0.5;
};

struct ProbeSeries {
    std::string name;
    std::vector<double> displacement; // m, vertical, up positive, from the static state
    std::vector<double> velocity;     // m/s
};

struct Snapshot {
    double time = 0.0;                // s
    std::string wire;
    std::vector<double> x;            // m, static x of the wire's nodes
    std::vector<double> uz;           // m, vertical displacement from the static state
};

// Step-rate history of a pantograph: layer j is at t = j * timeStep.
struct PantographHistory {
    std::string name;
    double staticContactForce = 0.0;  // N, F0 + aerodynamic lift
    double aerodynamicLift = 0.0;     // N
    std::vector<double> position;     // m, x of the pantograph
    std::vector<double> force;        // N, total contact force (0 = contact lost)
    std::vector<double> headHeight;   // m, absolute height of the head
    std::vector<double> lateral;      // m, force-weighted lateral position of the contact on the strip (NaN: none)
    std::vector<double> momentum;     // N s, total momentum of the pantograph's masses
    std::vector<std::string> wireNames;          // contact wires
    std::vector<std::vector<double>> wireForce;  // N, force on each contact wire
};

struct SupportUplift {
    std::string wire;
    std::string section;
    int support = 0;        // support number within the section (0 = first end)
    double x = 0.0;         // m
    double maxUplift = 0.0; // m, largest upward displacement from the static state during the run
};

// Smallest vertical height of a dropper's upper end above its lower end during the run
// (StateCheck). Negative: the droppers there are compressed past their length, the contact
// wire above the messenger.
struct DropperClearance {
    double minimum = std::numeric_limits<double>::infinity(); // m (infinity: no droppers)
    double staticGap = 0.0; // m, the same height in the static state
    double x = 0.0;         // m, the dropper
    double time = 0.0;      // s
};

// Wall-clock seconds spent in the phases of a run (steady clock, accumulated over the steps).
struct PhaseTimes {
    double assembly = 0.0;      // s, matrices, initial state and the first factorization
    double rightHandSide = 0.0; // s, external/internal forces, predictors and layer updates
    double solve = 0.0;         // s, solves with the effective matrix (contact-free trial)
    double droppers = 0.0;      // s, dropper slack checks and re-factorizations
    double contact = 0.0;       // s, pantograph contact incl. the influence columns
    double output = 0.0;        // s, probes, snapshots, frames and pantograph records
};

// Factorization of the effective matrix: the band Cholesky (default) or, as a baseline for
// measurements, Eigen's sparse LDL^T of the same matrix.
enum class LinearSolverKind { Band, SparseLdlt };

struct DynamicResult {
    int dofs = 0;
    int bandwidth = 0;                // superdiagonals of K and of the effective matrix
    int massBandwidth = 0;            // superdiagonals of M (0: lumped)
    std::int64_t steps = 0;           // at most kMaxTimeSteps
    double timeStep = 0.0;            // s
    double simulated = 0.0;           // s
    double wallSeconds = 0.0;
    std::string integrator;
    IntegratorCoefficients coefficients;
    int factorizations = 0;           // of the effective matrix, including the first
    int dropperStateChanges = 0;      // slack/taut transitions
    int unsettledSteps = 0;           // steps whose dropper states still changed at the iteration limit
    int heldSlack = 0;                // re-tautening refused within a step (see TransientSolver::step)
    int maxSlackDroppers = 0;         // most droppers slack at once
    std::vector<double> sampleTimes;  // s
    std::vector<ProbeSeries> probes;
    std::vector<Snapshot> snapshots;
    std::vector<PantographHistory> pantographs;
    std::vector<SupportUplift> supportUplift; // contact-wire supports
    DropperClearance dropperClearance;
    // Animation frames at the model's frame rate: vertical displacement (m, from the static
    // state) of every mesh node, frame after frame (frameTimes.size() x frameNodes values).
    int frameNodes = 0;
    std::vector<double> frameTimes;   // s
    std::vector<float> frameUz;
    // Dropper states at the frames: 1 = slack, frameTimes.size() x Mesh::droppers values, the
    // solver's state of the step that ends at or after the frame time.
    std::vector<std::uint8_t> frameSlack;
    // Largest and smallest uz of every contact-wire node over every time step (UpliftEnvelope).
    std::vector<WireEnvelope> envelopes;
    PhaseTimes phases;
    std::string linearSolver;         // "band" or "sparse-ldlt"
};

class TransientSolver {
public:
    TransientSolver(const Model& model, const Mesh& mesh, const StaticResult& statics,
                    LinearSolverKind solver = LinearSolverKind::Band);
    ~TransientSolver();
    TransientSolver(const TransientSolver&) = delete;
    TransientSolver& operator=(const TransientSolver&) = delete;

    int dofCount() const;
    int bandwidth() const;
    double timeStep() const;
    std::int64_t stepCount() const; // steps needed for the model's duration (<= kMaxTimeSteps)
    double time() const;    // s, time of the current layer
    void step();            // advances one time step
    // Switches the factorization of the effective matrix (refactorizes the current matrix).
    void setLinearSolver(LinearSolverKind kind);
    LinearSolverKind linearSolver() const;
    const PhaseTimes& phaseTimes() const;

    // Vertical displacement/velocity at x on a wire (m, m/s), current layer.
    double verticalDisplacement(int wire, double x) const;
    double verticalVelocity(int wire, double x) const;
    // Current displacement vector (equation order) and the DOF map.
    const std::vector<double>& displacement() const;
    const DofMap& dofs() const;
    // System matrices about the static state (K with the current dropper states) and the
    // diagonal viscous damping (N s/m); B = alpha M + beta K + diag(C).
    const BandMatrix& massMatrix() const;
    const BandMatrix& stiffnessMatrix() const;
    const std::vector<double>& dampingDiagonal() const;
    int slackDropperCount() const;
    // Axial force of every dropper (N, Mesh::droppers order) at the current layer; 0 when slack.
    std::vector<double> dropperForces() const;

    // Runs the whole duration, sampling probes at the output rate and taking snapshots.
    DynamicResult run(ProgressObserver* observer = nullptr, std::stop_token stop = {});

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

IntegratorCoefficients coefficientsOf(const IntegratorSpec& spec);

} // namespace catenary
