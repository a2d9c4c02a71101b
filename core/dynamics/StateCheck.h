#pragma once
// Checks of the dynamic state, step by step (docs/theory.md, "Checks of the state"):
// - divergence: a non-finite value or a displacement beyond kDivergedDisplacement_m anywhere,
//   or a non-finite contact force or head position, stops the run at once with the time, the
//   place (wire, x) and the likely cause;
// - the small-displacement range: the smallest height of a dropper's upper end above its lower
//   end during the run (negative: the contact wire above the messenger there).
// And the stability of the time integrator's parameters, checked before the run.

#include "dynamics/DynamicResult.h"
#include "fem/Assembly.h"
#include "statics/StaticSolver.h"

#include <limits>
#include <string>
#include <vector>

namespace catenary {

// m: a displacement of this size in the linear dynamics about the static state is divergence
// or a load far beyond what the model represents. No overhead line measures 100 m across the
// track; its heights and encumbrances are a few metres. Chosen once, not per case.
constexpr double kDivergedDisplacement_m = 100.0;

// Empty when the generalized-alpha/Newmark parameters are unconditionally stable for linear
// problems (Chung and Hulbert 1993: alpha_m <= alpha_f <= 1/2, gamma >= 1/2 - alpha_m + alpha_f,
// beta >= gamma/2, i.e. Newmark's gamma >= 1/2, beta >= gamma/2); otherwise the violated
// condition with the values, e.g. "beta = 0 < gamma/2 = 0.25".
std::string conditionalStability(const IntegratorCoefficients& c);

// The JSON key of the integrator's parameter named by conditionalStability (for messages).
std::string integratorKey(const Model& model);

// Largest circular frequency (rad/s) of K phi = omega^2 M phi by power iteration on M^-1 K:
// an estimate from below (the top of the spectrum is dense), within a few per cent.
double largestFrequency(const BandMatrix& M, const BandMatrix& K, int iterations = 60);

class StateCheck {
public:
    StateCheck(const Model& model, const Mesh& mesh, const StaticResult& statics, const DofMap& dofs,
               double timeStep);

    // For a conditionally stable Newmark scheme (beta < gamma/2): estimates the critical time
    // step Omega_crit / omega_max, Omega_crit = 1/sqrt(gamma/2 - beta) (undamped), for the
    // message when the run stops. Does nothing for unconditionally stable schemes.
    void estimateCriticalTimeStep(const BandMatrix& M, const BandMatrix& K);
    double criticalTimeStep() const { return m_criticalTimeStep; } // s; 0 = not estimated

    // Checks the layer at time t (s): u is the displacement (equation order), pantograph the
    // contact force (N) and head displacement (m) of every pantograph. Throws Error when the
    // state diverged; records the dropper clearance otherwise. uBounded: every entry of u is
    // finite and within kDivergedDisplacement_m, as the time step's corrector pass finds on the
    // vectors it writes (a pass of its own would read u again).
    void check(double t, const std::vector<double>& u, bool uBounded, const std::vector<double>& pantograph);

    const DropperClearance& clearance() const { return m_clearance; }

private:
    [[noreturn]] void diverged(double t, const std::vector<double>& u, std::size_t worst) const;
    std::string likelyCause() const;

    struct DropperEnds {
        int upperDof = -1, lowerDof = -1; // vertical DOFs (-1: held)
        double staticGap = 0.0;           // m, static height of the upper end above the lower end
        double x = 0.0;                   // m
    };
    const Model& m_model;
    const Mesh& m_mesh;
    const DofMap& m_dofs;
    double m_timeStep = 0.0;         // s
    double m_criticalTimeStep = 0.0; // s, 0 = not estimated
    std::vector<DropperEnds> m_droppers;
    DropperClearance m_clearance;
};

} // namespace catenary
