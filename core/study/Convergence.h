#pragma once
// Discretization ladder: the same model at element sizes and time steps halved level by level,
// every contact statistic, the uplift and the probe extremes per level, and Richardson-style
// estimates of each level's discretization error. Theory: docs/theory.md, "Discretization
// error".

#include "model/Model.h"
#include "util/Progress.h"

#include <cstdint>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

namespace catenary::study {

struct LadderOptions {
    int levels = 4;                         // at least 2; level 0 is the coarsest
    std::optional<double> finestElement_m;  // default: the model's max_element_length_m
    std::optional<double> finestTimeStep_s; // default: the model's time step
    double tolerance = 0.02;                // relative, see ConvergenceQuantity::scaleName
    bool allowLarge = false;                // passed to runJob
};

// One quantity of the table. Its relative error is |error| / scale, where the scale is a
// property of the finest level: the mean contact force for Fm, Fm +- 3 sigma and the actual
// extremes (an extreme near zero has no useful relative error), sigma itself, the uplift
// itself, and a probe's largest |uz| for its extremes. Contact loss is tabulated, not judged.
struct ConvergenceQuantity {
    std::string key;        // "leading/std_N", "uplift_mm", "probe mid/max_mm"
    std::string label;      // "leading σ"
    std::string unit;       // "N", "mm", "%"
    std::string scaleName;  // "Fm", "σ", "uplift", "range"; empty: not judged
    std::vector<double> value;          // per level
    std::vector<double> estimatedError; // per level, estimate of |value - converged value|
    double extrapolated = 0.0;          // Richardson value from the two finest levels
    double order = 0.0;                 // observed order used (from the three finest levels)
    double scale = 0.0;                 // the denominator of the relative error
};

struct LadderLevel {
    double element_m = 0.0;   // max_element_length_m
    double timeStep_s = 0.0;
    bool timeStepCapped = false; // held at a bound (1 / output rate, 1 / sample rate, duration)
    int dofs = 0;
    std::int64_t steps = 0;
    double wall_s = 0.0;      // the whole job: mesh, statics, dynamics, contact analysis
    double dynamics_s = 0.0;  // the time integration alone
    double simulated_s = 0.0;
};

struct LadderResult {
    std::vector<LadderLevel> levels;
    std::vector<ConvergenceQuantity> quantities;
    double tolerance = 0.0;
    int chosenLevel = -1; // coarsest level whose every judged quantity is within the tolerance
    // The largest relative estimated error over the judged quantities, per level, and the
    // quantity that gives it.
    std::vector<double> worstRelativeError;
    std::vector<std::string> worstQuantity;
};

// Runs the ladder coarse to fine (each level is a complete job, statics included). Throws
// ModelError for a model or option that cannot be honoured, Cancelled when stop is requested.
LadderResult runLadder(const Model& model, const LadderOptions& options, ProgressObserver* observer = nullptr,
                       std::stop_token stop = {});

// A run of the model at the accuracy rule's discretization for `accuracy` (model/
// DiscretizationRule.h), with the values of the ladder's quantities: the time-to-answer
// table's row of the rule, judged against a ladder's finest level.
struct RuleLevel {
    double accuracy = 0.0;
    LadderLevel level;
    std::vector<double> values; // in the order of LadderResult::quantities
};
RuleLevel runRuleLevel(const Model& model, double accuracy, bool allowLarge = false);

// Fills estimatedError, extrapolated, order and scale of every quantity and the chosen level
// from the values (used by runLadder; separate so that it can be tested on known sequences).
void estimateErrors(LadderResult& result);

// Per level: the largest relative difference of a judged quantity from the finest level's value
// and the quantity that gives it (the time-to-answer table of `catenary-cli bench --answer`).
struct FinestDifference {
    double relative = 0.0;
    std::string quantity;
};
std::vector<FinestDifference> differencesToFinest(const LadderResult& result);
// Markdown: per level element, time step, DOFs, wall time, real-time factor and the largest
// relative difference from the finest level; with `rule`, a last row for the rule's run.
std::string timeToAnswerMarkdown(const LadderResult& result, const std::string& title,
                                 const RuleLevel* rule = nullptr);

// Markdown table of the ladder (one row per quantity, one column per level).
std::string ladderMarkdown(const LadderResult& result, const std::string& title);
// The same as JSON (docs/output-format.md, "convergence.json") and as CSV (one row per
// quantity and level).
std::string ladderJson(const LadderResult& result, const std::string& model);
std::string ladderCsv(const LadderResult& result);

} // namespace catenary::study
