#include "run/Job.h"

#include "dynamics/TransientSolver.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "model/DiscretizationRule.h"
#include "run/WorkEstimate.h"
#include "util/AtomicFile.h"
#include "util/Csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace catenary {

std::string staticKey(const Model& model) {
    nlohmann::json j = nlohmann::json::parse(serializeModel(model));
    for (const char* key : {"name", "description", "project", "dynamics", "train", "pantograph_models", "analysis",
                            "probes", "snapshots", "damping"}) {
        j.erase(key);
    }
    j["element_m"] = elementLength(model); // the accuracy rule's length depends on the train speed
    return j.dump();
}

JobResult runJob(const Model& model, bool withDynamics, ProgressObserver* observer, std::stop_token stop,
                 bool allowLarge, const JobResult* earlier) {
    JobResult result;
    checkWork(estimateWork(model, withDynamics), allowLarge); // before anything large is allocated
    if (withDynamics && model.dynamics.enabled) {
        post::checkAnalysisSection(model); // before minutes of computing, not after
        checkTrainOnLine(model);
    }
    result.warnings = modelWarnings(model, withDynamics && model.dynamics.enabled);
    try {
        result.staticKey = staticKey(model);
    } catch (const ModelError&) {
        // A model that does not validate (built in code) is never reused, and never lends.
    }
    if (earlier && !result.staticKey.empty() && earlier->staticKey == result.staticKey && earlier->statics.converged) {
        result.mesh = earlier->mesh;
        result.statics = earlier->statics;
        result.elasticity = earlier->elasticity;
        result.staticsReused = true;
    } else {
        result.mesh = buildMesh(model);
        result.statics = solveStatics(model, result.mesh, observer, stop);
        if (!result.statics.converged) {
            std::string why; // a span too long for its messenger is the usual cause: say so with the failure
            for (const RunWarning& w : spanWarnings(model)) {
                why += (why.empty() ? " (" : "; ") + w.message;
            }
            throw Error("static analysis failed: " + result.statics.message + (why.empty() ? "" : why + ")"));
        }
        result.elasticity = staticElasticity(model, result.mesh, result.statics);
    }
    try { // after a reuse too: the analysis section, which selects the spans, may have changed
        result.uniformity = post::uniformityOfStatics(model, result.mesh, result.statics, result.elasticity);
    } catch (const Error&) {
        result.uniformity.reset(); // a span without a sample: the writer says why
    }
    if (withDynamics && model.dynamics.enabled) {
        TransientSolver solver(model, result.mesh, result.statics, LinearSolverKind::Band, &result.elasticity);
        result.dynamics = solver.run(observer, stop);
        if (!result.dynamics->pantographs.empty()) {
            result.contact = post::analyseContact(model, *result.dynamics);
        }
    }
    const std::vector<RunWarning> after = resultWarnings(model, result);
    result.warnings.insert(result.warnings.end(), after.begin(), after.end());
    return result;
}

} // namespace catenary
