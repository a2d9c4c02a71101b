#pragma once
// A point on a wire in the dynamic model, and the clock of the run's phases.

#include "fem/Assembly.h"
#include "fem/Mesh.h"

#include <chrono>
#include <vector>

namespace catenary {

// A point on a wire: the vertical DOFs of the two nodes of its segment and their linear shape
// function weights (dof -1: held, or the point is off the wire).
struct WirePoint {
    int dof1 = -1, dof2 = -1;
    double w1 = 0.0, w2 = 0.0;

    // Interpolated value of a vector in equation order.
    template <class V> double value(const V& u) const {
        double s = 0.0;
        if (dof1 >= 0) {
            s += w1 * u[static_cast<std::size_t>(dof1)];
        }
        if (dof2 >= 0) {
            s += w2 * u[static_cast<std::size_t>(dof2)];
        }
        return s;
    }
    // Spreads a vertical force (N) to the two nodes.
    void add(std::vector<double>& f, double force) const {
        if (dof1 >= 0) {
            f[static_cast<std::size_t>(dof1)] += w1 * force;
        }
        if (dof2 >= 0) {
            f[static_cast<std::size_t>(dof2)] += w2 * force;
        }
    }
};

// The point at x (m) on mesh wire `wire`; an empty point when x is off the wire.
WirePoint wirePoint(const Mesh& mesh, const DofMap& dofs, int wire, double x);

// Accumulates the wall time of a scope into a phase counter (s).
class PhaseClock {
public:
    explicit PhaseClock(double& total) : m_total(total), m_start(std::chrono::steady_clock::now()) {}
    ~PhaseClock() { m_total += std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count(); }
    PhaseClock(const PhaseClock&) = delete;
    PhaseClock& operator=(const PhaseClock&) = delete;

private:
    double& m_total;
    std::chrono::steady_clock::time_point m_start;
};

} // namespace catenary
