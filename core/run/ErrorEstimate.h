#pragma once
// The discretization error of a run's statistics, estimated from a second solution with twice
// the element length and twice the time step (docs/theory.md, "Discretization error"). With
// the first-order assumption the difference between the two is the estimate of the finer
// solution's error: |S(h, dt) - S_exact| ~ |S(h, dt) - S(2h, 2dt)| / (2^p - 1), p = 1.

#include "model/Model.h"
#include "post/Statistics.h"

#include <string>
#include <vector>

namespace catenary {

struct PantographError {
    std::string name;
    post::ForceStatistics error; // N (contactLossPercent: percentage points), each |fine - coarse|
};

struct ErrorEstimate {
    double coarseElement_m = 0.0;
    double coarseTimeStep_s = 0.0;
    double coarseWall_s = 0.0;
    std::vector<PantographError> pantographs;
    double uplift_m = 0.0;       // estimated error of the largest uplift at the supports
    double largestRelative = 0.0; // over sigma (relative to itself), Fm and the extremes (relative to Fm) and the uplift
    std::string largestQuantity;
};

// The model with element length h and time step dt (accuracy and courant cleared). Throws
// ModelError when the result does not validate.
Model withDiscretization(const Model& model, double element_m, double timeStep_s);

} // namespace catenary
