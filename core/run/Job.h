#pragma once
// One analysis job on a model: mesh, static analysis, optional dynamic run. Used by the
// command-line tool and the desktop application alike.

#include "dynamics/TransientSolver.h"
#include "fem/Mesh.h"
#include "post/ContactAnalysis.h"
#include "statics/StaticSolver.h"

#include <filesystem>
#include <optional>
#include <stop_token>

namespace catenary {

struct JobResult {
    Mesh mesh;
    StaticResult statics;
    std::optional<DynamicResult> dynamics;
    std::optional<post::ContactAnalysis> contact; // when the run has pantographs
    std::vector<ElasticityCurve> elasticity;      // static uplift per unit force of the contact wires
};

// Throws ModelError for bad input and Error when the statics do not converge (the message
// says why); Cancelled when `stop` is requested. Before any work, the work estimate
// (run/WorkEstimate) must fit the memory limit, which `allowLarge` lifts to 80 % of the machine.
JobResult runJob(const Model& model, bool withDynamics, ProgressObserver* observer = nullptr,
                 std::stop_token stop = {}, bool allowLarge = false);

// Output contract (docs/output-format.md): summary.json, probes.csv, snapshots.csv, with
// pantographs contact.csv, uplift.csv and psd.csv, and the static results (static_nodes.csv,
// static_droppers.csv, static_spans.csv, static_supports.csv), each written atomically.
void writeResults(const Model& model, const JobResult& result, const std::filesystem::path& dir);

} // namespace catenary
