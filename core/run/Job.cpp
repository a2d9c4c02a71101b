#include "run/Job.h"

#include "dynamics/TransientSolver.h"

#include "io/ModelError.h"
#include "run/WorkEstimate.h"
#include "util/AtomicFile.h"
#include "util/Csv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace catenary {

JobResult runJob(const Model& model, bool withDynamics, ProgressObserver* observer, std::stop_token stop,
                 bool allowLarge) {
    JobResult result;
    checkWork(estimateWork(model, withDynamics), allowLarge); // before anything large is allocated
    if (withDynamics && model.dynamics.enabled) {
        post::checkAnalysisSection(model); // before minutes of computing, not after
        checkTrainOnLine(model);
    }
    result.warnings = modelWarnings(model, withDynamics && model.dynamics.enabled);
    result.mesh = buildMesh(model);
    result.statics = solveStatics(model, result.mesh, observer, stop);
    if (!result.statics.converged) {
        throw Error("static analysis failed: " + result.statics.message);
    }
    result.elasticity = staticElasticity(model, result.mesh, result.statics);
    if (withDynamics && model.dynamics.enabled) {
        TransientSolver solver(model, result.mesh, result.statics);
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
