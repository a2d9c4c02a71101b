#pragma once
// One analysis job on a model: mesh, static analysis, optional dynamic run. Used by the
// command-line tool and the desktop application alike.

#include "dynamics/DynamicResult.h"
#include "fem/Mesh.h"
#include "post/ContactAnalysis.h"
#include "post/ElasticityUniformity.h"
#include "run/ErrorEstimate.h"
#include "run/Warnings.h"
#include "statics/StaticSolver.h"
#include "util/ResultFolder.h"

#include <filesystem>
#include <optional>
#include <stop_token>
#include <string_view>
#include <vector>

namespace catenary {

struct JobResult {
    Mesh mesh;
    StaticResult statics;
    std::optional<DynamicResult> dynamics;
    std::optional<post::ContactAnalysis> contact; // when the run has pantographs
    std::vector<ElasticityCurve> elasticity;      // static uplift per unit force of the contact wires
    // Per span of the contact wires, over the model's analysis section (post/ElasticityUniformity);
    // none when the curves could not be sampled in every span.
    std::optional<post::ElasticityUniformity> uniformity;
    std::vector<RunWarning> warnings;             // modelWarnings, then resultWarnings (run/Warnings.h)
    std::optional<ErrorEstimate> errorEstimate;   // when asked for (estimateDiscretizationError)
    std::string staticKey;                        // staticKey(model) of the model it was run on
    bool staticsReused = false;                   // mesh and statics taken from an earlier result
};

// The part of a model that the mesh and the static analysis depend on (the canonical JSON
// without the dynamic settings, the train, the pantographs, the analysis, probes, snapshots and
// texts, plus the element length the run uses): equal keys give equal meshes and statics.
// Throws ModelError when the model does not validate.
std::string staticKey(const Model& model);

// Throws ModelError for bad input (also a train that never reaches the line), Error when the
// statics do not converge or the dynamics diverge (the message says why); Cancelled when `stop`
// is requested. Fills `warnings`. Before any work, the work estimate (run/WorkEstimate) must fit
// the memory limit, which `allowLarge` lifts to 80 % of the machine.
// `earlier`, when given and of a model with the same staticKey, lends its mesh, statics and
// elasticity (a re-run after an edit of the dynamic settings starts at the dynamics).
JobResult runJob(const Model& model, bool withDynamics, ProgressObserver* observer = nullptr,
                 std::stop_token stop = {}, bool allowLarge = false, const JobResult* earlier = nullptr);

// Runs the model again with twice the element length and time step (the time step held at the
// sampling bounds) and fills result.errorEstimate from the differences of the statistics.
// Needs a run with pantographs (ModelError at /train/pantographs otherwise).
void estimateDiscretizationError(const Model& model, JobResult& result, ProgressObserver* observer = nullptr,
                                 std::stop_token stop = {}, bool allowLarge = false);

// Output contract (docs/output-format.md, run/ResultWriter.cpp): summary.json, model.json (the
// canonical text of `model`, read back by run/ResultReader), probes.csv,
// snapshots.csv, with pantographs contact.csv, uplift.csv and psd.csv, and the static results
// (static_nodes.csv, static_droppers.csv, static_spans.csv, static_supports.csv,
// static_elasticity.csv), plus `extraFiles` (assessment.json, assessment.md of `validate`).
// The folder is replaced as a whole (util/ResultFolder.h): a reader sees the old results or the
// new ones, never a mix; files in it that are not results are kept. Throws IoError when `dir`
// holds files and none of them is a result (checkResultFolder) or cannot be written.
void writeResults(const Model& model, const JobResult& result, const std::filesystem::path& dir,
                  const std::vector<FolderFile>& extraFiles = {});

// True for the names of the output contract's files (which a new write replaces or removes).
bool isResultFile(std::string_view name);

// Throws IoError when writeResults would refuse `dir`: not a folder, or a folder holding files
// none of which is a result (such as the home folder). Missing and empty folders are fine.
void checkResultFolder(const std::filesystem::path& dir);

} // namespace catenary
