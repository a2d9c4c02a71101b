#include "study/Convergence.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "io/RunBounds.h"
#include "model/DiscretizationRule.h"
#include "run/ErrorEstimate.h"
#include "run/Job.h"
#include "util/Csv.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace catenary::study {

namespace {

// Observed orders are clamped to this range: below 1 an estimate from two levels is not to be
// trusted, above 4 no part of the discretization converges (linear elements, second-order
// time integration: 2 is the asymptotic order of a smooth solution).
constexpr double kMinOrder = 1.0;
constexpr double kMaxOrder = 4.0;

void addQuantity(LadderResult& r, std::string key, std::string label, std::string unit, std::string scale) {
    ConvergenceQuantity q;
    q.key = std::move(key);
    q.label = std::move(label);
    q.unit = std::move(unit);
    q.scaleName = std::move(scale);
    r.quantities.push_back(std::move(q));
}

// The quantities of a model: contact statistics and uplift with a train, probe extremes without.
void defineQuantities(LadderResult& r, const Model& model) {
    if (!model.train.pantographs.empty()) {
        for (const PantographSpec& p : model.train.pantographs) {
            const std::string& n = p.name;
            addQuantity(r, n + "/mean_N", n + " Fm", "N", "Fm");
            addQuantity(r, n + "/std_N", n + " σ", "N", "σ");
            addQuantity(r, n + "/stat_max_N", n + " Fm+3σ", "N", "Fm");
            addQuantity(r, n + "/stat_min_N", n + " Fm−3σ", "N", "Fm");
            addQuantity(r, n + "/max_N", n + " max", "N", "Fm");
            addQuantity(r, n + "/min_N", n + " min", "N", "Fm");
            addQuantity(r, n + "/contact_loss_percent", n + " contact loss", "%", "");
        }
        addQuantity(r, "uplift_mm", "uplift at supports", "mm", "uplift");
        return;
    }
    for (const ProbeSpec& p : model.probes) {
        addQuantity(r, "probe " + p.name + "/max_mm", p.name + " max uz", "mm", "range " + p.name);
        addQuantity(r, "probe " + p.name + "/min_mm", p.name + " min uz", "mm", "range " + p.name);
    }
}

// The values of one level, in the order of defineQuantities.
std::vector<double> levelValues(const Model& model, const JobResult& job) {
    std::vector<double> v;
    if (!model.train.pantographs.empty()) {
        for (const post::PantographAnalysis& p : job.contact->pantographs) {
            const post::ForceStatistics& s = p.statistics;
            v.insert(v.end(), {s.mean, s.std, s.statMax, s.statMin, s.max, s.min, p.contactLossPercent});
        }
        v.push_back(1e3 * job.contact->maxUpliftAtSupports);
        return v;
    }
    for (const ProbeSeries& p : job.dynamics->probes) {
        const auto [lo, hi] = std::minmax_element(p.displacement.begin(), p.displacement.end());
        v.push_back(p.displacement.empty() ? 0.0 : 1e3 * *hi);
        v.push_back(p.displacement.empty() ? 0.0 : 1e3 * *lo);
    }
    return v;
}

double scaleOf(const LadderResult& r, const ConvergenceQuantity& q, std::size_t finest) {
    const auto valueOf = [&](const std::string& key) {
        for (const ConvergenceQuantity& other : r.quantities) {
            if (other.key == key) {
                return std::abs(other.value[finest]);
            }
        }
        return 0.0;
    };
    const std::string prefix = q.key.substr(0, q.key.rfind('/') + 1);
    if (q.scaleName == "Fm") {
        return valueOf(prefix + "mean_N");
    }
    if (q.scaleName == "σ" || q.scaleName == "uplift") {
        return std::abs(q.value[finest]);
    }
    if (q.scaleName.rfind("range", 0) == 0) {
        return std::max(valueOf(prefix + "max_mm"), valueOf(prefix + "min_mm"));
    }
    return 0.0;
}

void estimateQuantity(ConvergenceQuantity& q) {
    const std::size_t n = q.value.size();
    const double d1 = q.value[n - 1] - q.value[n - 2];
    q.order = kMinOrder;
    if (n >= 3) {
        const double d2 = q.value[n - 2] - q.value[n - 3];
        // Monotone and contracting differences give the observed order; otherwise the
        // conservative first order.
        if (d1 * d2 > 0.0 && std::abs(d2) > std::abs(d1)) {
            q.order = std::clamp(std::log2(std::abs(d2) / std::abs(d1)), kMinOrder, kMaxOrder);
        }
    }
    q.extrapolated = q.value[n - 1] + d1 / (std::exp2(q.order) - 1.0);
    const double finestError = std::abs(q.value[n - 1] - q.extrapolated);
    q.estimatedError.assign(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
        // |S_k - S_true| <= |S_k - S*| + |S* - S_true|, the second bounded by the finest
        // level's own correction.
        q.estimatedError[k] = std::abs(q.value[k] - q.extrapolated) + (k + 1 < n ? finestError : 0.0);
    }
}

} // namespace

void estimateErrors(LadderResult& r) {
    const std::size_t levels = r.levels.size();
    r.worstRelativeError.assign(levels, 0.0);
    r.worstQuantity.assign(levels, std::string());
    r.chosenLevel = -1;
    if (levels < 2) {
        return;
    }
    for (ConvergenceQuantity& q : r.quantities) {
        estimateQuantity(q);
    }
    for (ConvergenceQuantity& q : r.quantities) {
        q.scale = scaleOf(r, q, levels - 1);
        if (q.scaleName.empty()) {
            continue;
        }
        for (std::size_t k = 0; k < levels; ++k) {
            // A quantity whose scale is zero (no uplift, a probe at rest) is judged absolutely
            // by its error in its unit being zero.
            const double rel = q.scale > 0.0 ? q.estimatedError[k] / q.scale : q.estimatedError[k];
            if (rel > r.worstRelativeError[k] || r.worstQuantity[k].empty()) {
                r.worstRelativeError[k] = rel;
                r.worstQuantity[k] = q.label;
            }
        }
    }
    for (std::size_t k = 0; k < levels; ++k) {
        if (r.worstRelativeError[k] <= r.tolerance) {
            r.chosenLevel = static_cast<int>(k);
            break;
        }
    }
}

namespace {

// One complete job of a discretized model: its level record and the values of the quantities.
LadderLevel runLevel(const Model& m, std::vector<double>& values, ProgressObserver* observer, std::stop_token stop,
                     bool allowLarge) {
    LadderLevel level;
    level.element_m = elementLength(m);
    level.timeStep_s = dynamicTimeStep(m);
    const auto start = std::chrono::steady_clock::now();
    const JobResult job = runJob(m, true, observer, stop, allowLarge);
    level.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    level.dofs = job.dynamics->dofs;
    level.steps = job.dynamics->steps;
    level.dynamics_s = job.dynamics->wallSeconds;
    level.simulated_s = job.dynamics->simulated;
    values = levelValues(m, job);
    return level;
}

} // namespace

RuleLevel runRuleLevel(const Model& model, double accuracy, bool allowLarge) {
    Model m = model;
    m.discretization.accuracy = accuracy;
    m.dynamics.courant.reset();
    m.dynamics.timeStep.reset();
    RuleLevel r;
    r.accuracy = accuracy;
    r.level = runLevel(m, r.values, nullptr, {}, allowLarge);
    r.level.timeStepCapped = chooseDiscretization(m, accuracy).timeStepCapped;
    return r;
}

LadderResult runLadder(const Model& model, const LadderOptions& options, ProgressObserver* observer,
                       std::stop_token stop) {
    if (options.levels < 2 || options.levels > 8) {
        throw ModelError("--levels", "the ladder needs 2 to 8 levels, not " + std::to_string(options.levels));
    }
    if (!(options.tolerance > 0.0 && options.tolerance < 1.0)) {
        throw ModelError("--tolerance", "must lie between 0 and 1 (a relative error such as 0.02)");
    }
    if (!model.dynamics.enabled) {
        throw ModelError("/dynamics/enabled", "the ladder compares dynamic runs; the model has none");
    }
    if (model.train.pantographs.empty() && model.probes.empty()) {
        throw ModelError("/probes", "without a train the ladder compares probe extremes; the model has no probe");
    }
    const double h = options.finestElement_m.value_or(elementLength(model));
    const double dt = options.finestTimeStep_s.value_or(dynamicTimeStep(model));
    const double dtBound = largestTimeStep(model);
    LadderResult r;
    r.tolerance = options.tolerance;
    defineQuantities(r, model);
    for (int k = 0; k < options.levels; ++k) {
        const double factor = std::exp2(options.levels - 1 - k);
        const Model m = withDiscretization(model, h * factor, std::min(dt * factor, dtBound));
        std::vector<double> values;
        LadderLevel level = runLevel(m, values, observer, stop, options.allowLarge);
        level.element_m = h * factor;
        level.timeStep_s = std::min(dt * factor, dtBound);
        level.timeStepCapped = dt * factor > dtBound;
        for (std::size_t i = 0; i < r.quantities.size() && i < values.size(); ++i) {
            r.quantities[i].value.push_back(values[i]);
        }
        r.levels.push_back(level);
    }
    estimateErrors(r);
    return r;
}

std::string ladderMarkdown(const LadderResult& r, const std::string& title) {
    std::ostringstream out;
    char buf[128];
    out << "# " << title << "\n\n";
    out << "| level | element m | time step s | DOFs | steps | wall s | real-time factor | largest relative error |\n";
    out << "|--:|--:|--:|--:|--:|--:|--:|--|\n";
    for (std::size_t k = 0; k < r.levels.size(); ++k) {
        const LadderLevel& l = r.levels[k];
        std::snprintf(buf, sizeof buf, "| %zu%s | %.4g | %.4g%s | %d | %lld | %.2f | %.2f |", k,
                      static_cast<int>(k) == r.chosenLevel ? " ✔" : "", l.element_m, l.timeStep_s,
                      l.timeStepCapped ? " (capped)" : "", l.dofs, static_cast<long long>(l.steps), l.wall_s,
                      l.wall_s > 0 ? l.simulated_s / l.wall_s : 0.0);
        out << buf << " " << (r.worstRelativeError.empty() ? 0.0 : 100.0 * r.worstRelativeError[k]) << " % ("
            << (r.worstQuantity.empty() ? "" : r.worstQuantity[k]) << ") |\n";
    }
    out << "\nValues per level (estimated error in brackets), the Richardson value and the observed order:\n\n";
    out << "| quantity |";
    for (std::size_t k = 0; k < r.levels.size(); ++k) {
        out << " level " << k << " |";
    }
    out << " extrapolated | order | judged against |\n|---|";
    for (std::size_t k = 0; k <= r.levels.size() + 2; ++k) {
        out << (k + 1 == r.levels.size() + 3 ? "---|" : "--:|");
    }
    out << "\n";
    for (const ConvergenceQuantity& q : r.quantities) {
        out << "| " << q.label << " " << q.unit << " |";
        for (std::size_t k = 0; k < q.value.size(); ++k) {
            std::snprintf(buf, sizeof buf, " %.2f (%.2f) |", q.value[k],
                          k < q.estimatedError.size() ? q.estimatedError[k] : 0.0);
            out << buf;
        }
        std::snprintf(buf, sizeof buf, " %.2f | %.2f |", q.extrapolated, q.order);
        out << buf << " " << (q.scaleName.empty() ? "not judged" : q.scaleName) << " |\n";
    }
    out << "\nTolerance " << 100.0 * r.tolerance << " %: ";
    if (r.chosenLevel >= 0) {
        const LadderLevel& l = r.levels[static_cast<std::size_t>(r.chosenLevel)];
        std::snprintf(buf, sizeof buf, "level %d (element %.4g m, time step %.4g s) is the coarsest within it.\n",
                      r.chosenLevel, l.element_m, l.timeStep_s);
        out << buf;
    } else {
        out << "no level is within it; refine further (--finest-element-m, --finest-step-s).\n";
    }
    return out.str();
}

std::string ladderJson(const LadderResult& r, const std::string& model) {
    using nlohmann::json;
    json levels = json::array();
    for (std::size_t k = 0; k < r.levels.size(); ++k) {
        const LadderLevel& l = r.levels[k];
        levels.push_back({{"element_m", l.element_m},
                          {"time_step_s", l.timeStep_s},
                          {"time_step_capped", l.timeStepCapped},
                          {"dofs", l.dofs},
                          {"steps", l.steps},
                          {"wall_s", l.wall_s},
                          {"dynamics_s", l.dynamics_s},
                          {"real_time_factor", l.wall_s > 0 ? l.simulated_s / l.wall_s : 0.0},
                          {"largest_relative_error", r.worstRelativeError.empty() ? 0.0 : r.worstRelativeError[k]},
                          {"largest_error_quantity", r.worstQuantity.empty() ? "" : r.worstQuantity[k]}});
    }
    json quantities = json::array();
    for (const ConvergenceQuantity& q : r.quantities) {
        quantities.push_back({{"key", q.key},
                              {"label", q.label},
                              {"unit", q.unit},
                              {"judged_against", q.scaleName},
                              {"scale", q.scale},
                              {"values", q.value},
                              {"estimated_errors", q.estimatedError},
                              {"extrapolated", q.extrapolated},
                              {"order", q.order}});
    }
    json j = {{"format", "catenary-studio-convergence"}, {"version", 1},        {"model", model},
              {"tolerance", r.tolerance},                {"levels", levels},    {"quantities", quantities},
              {"chosen_level", r.chosenLevel}};
    return j.dump(2) + "\n";
}

std::string ladderCsv(const LadderResult& r) {
    CsvWriter csv({"quantity", "unit", "level", "element_m", "time_step_s", "value", "estimated_error",
                   "relative_error", "judged_against"});
    for (const ConvergenceQuantity& q : r.quantities) {
        for (std::size_t k = 0; k < q.value.size() && k < r.levels.size(); ++k) {
            const double err = k < q.estimatedError.size() ? q.estimatedError[k] : 0.0;
            csv.field(q.label).field(q.unit).field(static_cast<int>(k)).field(r.levels[k].element_m);
            csv.field(r.levels[k].timeStep_s).field(q.value[k]).field(err);
            csv.field(q.scale > 0.0 ? err / q.scale : 0.0).field(q.scaleName).endRow();
        }
    }
    return csv.text();
}

std::vector<FinestDifference> differencesToFinest(const LadderResult& r) {
    std::vector<FinestDifference> out(r.levels.size());
    for (const ConvergenceQuantity& q : r.quantities) {
        if (q.scaleName.empty() || q.value.size() != r.levels.size()) {
            continue;
        }
        for (std::size_t k = 0; k < q.value.size(); ++k) {
            const double d = std::abs(q.value[k] - q.value.back());
            const double rel = q.scale > 0.0 ? d / q.scale : d;
            if (rel > out[k].relative || out[k].quantity.empty()) {
                out[k] = {rel, q.label};
            }
        }
    }
    return out;
}

// Per pantograph (or the uplift) and level: the largest relative difference from the finest level.
std::vector<std::pair<std::string, std::vector<double>>> differencesByOwner(const LadderResult& r) {
    std::vector<std::pair<std::string, std::vector<double>>> out;
    for (const ConvergenceQuantity& q : r.quantities) {
        if (q.scaleName.empty() || q.value.size() != r.levels.size()) {
            continue;
        }
        const std::size_t slash = q.key.find('/');
        const std::string owner = slash == std::string::npos ? q.label : q.key.substr(0, slash);
        auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == owner; });
        if (it == out.end()) {
            out.emplace_back(owner, std::vector<double>(r.levels.size(), 0.0));
            it = out.end() - 1;
        }
        for (std::size_t k = 0; k < q.value.size(); ++k) {
            const double d = std::abs(q.value[k] - q.value.back());
            it->second[k] = std::max(it->second[k], q.scale > 0.0 ? d / q.scale : d);
        }
    }
    return out;
}

namespace {

// The rule's run against the ladder's finest level: the largest relative difference over the
// judged quantities with its label, and the largest per owner (in the order of `owners`).
std::pair<FinestDifference, std::vector<double>>
ruleDifferences(const LadderResult& r, const RuleLevel& rule,
                const std::vector<std::pair<std::string, std::vector<double>>>& owners) {
    FinestDifference worst;
    std::vector<double> byOwner(owners.size(), 0.0);
    for (std::size_t i = 0; i < r.quantities.size() && i < rule.values.size(); ++i) {
        const ConvergenceQuantity& q = r.quantities[i];
        if (q.scaleName.empty() || q.value.empty()) {
            continue;
        }
        const double d = std::abs(rule.values[i] - q.value.back());
        const double rel = q.scale > 0.0 ? d / q.scale : d;
        if (rel > worst.relative || worst.quantity.empty()) {
            worst = {rel, q.label};
        }
        const std::size_t slash = q.key.find('/');
        const std::string owner = slash == std::string::npos ? q.label : q.key.substr(0, slash);
        for (std::size_t o = 0; o < owners.size(); ++o) {
            if (owners[o].first == owner) {
                byOwner[o] = std::max(byOwner[o], rel);
            }
        }
    }
    return {worst, byOwner};
}

} // namespace

std::string timeToAnswerMarkdown(const LadderResult& r, const std::string& title, const RuleLevel* rule) {
    const std::vector<FinestDifference> diff = differencesToFinest(r);
    const auto owners = differencesByOwner(r);
    std::ostringstream out;
    char buf[256];
    out << "### " << title << "\n\n";
    out << "| element m | time step s | DOFs | wall s | real-time factor | speed-up | largest difference from "
           "the finest |";
    for (const auto& owner : owners) {
        out << " " << owner.first << " |";
    }
    out << "\n|--:|--:|--:|--:|--:|--:|---|";
    for (std::size_t i = 0; i < owners.size(); ++i) {
        out << "--:|";
    }
    out << "\n";
    const double finestWall = r.levels.empty() ? 0.0 : r.levels.back().wall_s;
    const auto row = [&](const LadderLevel& l, const std::string& prefix, const FinestDifference& d,
                         const std::vector<double>& perOwner) {
        std::snprintf(buf, sizeof buf, "| %s%.4g | %.4g%s | %d | %.2f | %.2f | %.1f× | %.2f %% (%s) |", prefix.c_str(),
                      l.element_m, l.timeStep_s, l.timeStepCapped ? " (capped)" : "", l.dofs, l.wall_s,
                      l.wall_s > 0 ? l.simulated_s / l.wall_s : 0.0, l.wall_s > 0 ? finestWall / l.wall_s : 0.0,
                      100.0 * d.relative, d.quantity.c_str());
        out << buf;
        for (const double v : perOwner) {
            std::snprintf(buf, sizeof buf, " %.2f %% |", 100.0 * v);
            out << buf;
        }
        out << "\n";
    };
    for (std::size_t k = 0; k < r.levels.size(); ++k) {
        std::vector<double> perOwner;
        for (const auto& owner : owners) {
            perOwner.push_back(owner.second[k]);
        }
        row(r.levels[k], "", diff[k], perOwner);
    }
    if (rule) {
        const auto [worst, perOwner] = ruleDifferences(r, *rule, owners);
        std::snprintf(buf, sizeof buf, "rule for %g %%: ", 100.0 * rule->accuracy);
        row(rule->level, buf, worst, perOwner);
    }
    out << "\nσ and the uplift relative to themselves; Fm, Fm ± 3σ and the actual extremes relative to Fm. "
           "The last columns: the largest difference of each pantograph's statistics, and of the uplift.";
    if (rule) {
        out << " The last row: the accuracy rule's own choice of element and step (docs/theory.md).";
    }
    out << "\n";
    return out.str();
}

} // namespace catenary::study
