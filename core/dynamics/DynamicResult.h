#pragma once
// What a dynamic run returns (TransientSolver::run): the sampled probes, snapshots, animation
// frames, the step-rate pantograph histories, the uplift of the supports and of the contact
// wires, the dropper clearance, counters and the wall time of the phases. Readers of results
// (run/, post/, ui/) include this header, not the solver.

#include "dynamics/Integrator.h"
#include "dynamics/UpliftEnvelope.h"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace catenary {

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
    double workingUplift = 0.0;       // m, where the static contact force acts, above the start height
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

struct DynamicResult {
    int dofs = 0;
    int bandwidth = 0;                // superdiagonals of K and of the effective matrix
    int massBandwidth = 0;            // superdiagonals of M (0: lumped)
    double productBytes = 0.0;        // B, storage of K and M a right-hand-side product reads, at the start
    std::int64_t steps = 0;           // at most kMaxTimeSteps
    double timeStep = 0.0;            // s
    double simulated = 0.0;           // s
    double wallSeconds = 0.0;
    std::string integrator;
    IntegratorCoefficients coefficients;
    int factorizations = 0;           // of the effective matrix, including the first
    std::int64_t solves = 0;          // with the effective matrix
    std::int64_t parallelSolves = 0;  // of those, split over two threads (SplitBandSolver)
    int dropperStateChanges = 0;      // slack/taut transitions
    int unsettledSteps = 0;           // steps whose dropper states still changed at the iteration limit
    int heldSlack = 0;                // re-tautening refused within a step (DropperSlack::settle)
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

} // namespace catenary
