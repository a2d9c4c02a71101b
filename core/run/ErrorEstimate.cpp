#include "run/ErrorEstimate.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "io/RunBounds.h"
#include "model/DiscretizationRule.h"
#include "run/Job.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace catenary {

Model withDiscretization(const Model& model, double element_m, double timeStep_s) {
    Model m = model;
    m.discretization.maxElementLength = element_m;
    m.discretization.accuracy.reset();
    m.dynamics.timeStep = timeStep_s;
    m.dynamics.courant.reset();
    validateModel(m);
    return m;
}

void estimateDiscretizationError(const Model& model, JobResult& result, ProgressObserver* observer,
                                 std::stop_token stop, bool allowLarge) {
    if (!result.contact || !result.dynamics) {
        throw ModelError("/train/pantographs", "the error estimate compares contact statistics; the run has none");
    }
    ErrorEstimate e;
    e.coarseElement_m = 2.0 * elementLength(model);
    e.coarseTimeStep_s = std::min(2.0 * result.dynamics->timeStep, largestTimeStep(model));
    const Model coarse = withDiscretization(model, e.coarseElement_m, e.coarseTimeStep_s);
    const auto start = std::chrono::steady_clock::now();
    const JobResult other = runJob(coarse, true, observer, stop, allowLarge);
    e.coarseWall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto judge = [&](double error, double scale, const std::string& what) {
        const double rel = scale > 0.0 ? error / scale : error;
        if (rel > e.largestRelative || e.largestQuantity.empty()) {
            e.largestRelative = rel;
            e.largestQuantity = what;
        }
    };
    for (std::size_t i = 0; i < result.contact->pantographs.size() && i < other.contact->pantographs.size(); ++i) {
        const post::PantographAnalysis& f = result.contact->pantographs[i];
        const post::ForceStatistics& a = f.statistics;
        const post::ForceStatistics& b = other.contact->pantographs[i].statistics;
        PantographError p;
        p.name = f.name;
        p.error.mean = std::abs(a.mean - b.mean);
        p.error.std = std::abs(a.std - b.std);
        p.error.statMax = std::abs(a.statMax - b.statMax);
        p.error.statMin = std::abs(a.statMin - b.statMin);
        p.error.max = std::abs(a.max - b.max);
        p.error.min = std::abs(a.min - b.min);
        p.error.contactLossPercent = std::abs(f.contactLossPercent - other.contact->pantographs[i].contactLossPercent);
        judge(p.error.std, a.std, p.name + " σ");
        for (const auto& [v, label] : {std::pair{p.error.mean, "Fm"}, std::pair{p.error.statMax, "Fm+3σ"},
                                       std::pair{p.error.statMin, "Fm−3σ"}, std::pair{p.error.max, "max"},
                                       std::pair{p.error.min, "min"}}) {
            judge(v, std::abs(a.mean), p.name + " " + label);
        }
        e.pantographs.push_back(p);
    }
    e.uplift_m = std::abs(result.contact->maxUpliftAtSupports - other.contact->maxUpliftAtSupports);
    judge(e.uplift_m, result.contact->maxUpliftAtSupports, "uplift at supports");
    result.errorEstimate = e;
}

} // namespace catenary
