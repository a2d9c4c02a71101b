#pragma once
// A results folder reopened as the run showed it (docs/output-format.md, "Reopening a result
// folder"): the mesh and the statics recomputed from model.json (deterministic, a fraction of a
// second) and checked against static_nodes.csv, the dynamic result read from dynamics.bin, the
// contact analysis computed again from its pantograph histories (the same numbers as the run's,
// checked against summary.json), the warnings of summary.json. Nothing of the dynamics is run.

#include "run/Job.h"
#include "run/ResultReader.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace catenary {

// Largest difference (m) between a recomputed static node and static_nodes.csv that still counts
// as the same static state (the file holds every digit: a difference means another model or version).
inline constexpr double kStaticNodeTolerance_m = 1e-6;

struct ReopenedFolder {
    RunRecord record;                       // what the Compare tab shows
    std::shared_ptr<const JobResult> result; // null when the folder has no model.json
    std::vector<std::string> missing;       // what a folder of an earlier version lacks, one line each
};

// Throws IoError (the reader's refusals, a static state that differs from static_nodes.csv, a
// dynamics.bin whose statistics differ from summary.json), Error when the statics fail.
ReopenedFolder reopenResultFolder(const std::filesystem::path& dir, ProgressObserver* observer = nullptr,
                                  std::stop_token stop = {});

} // namespace catenary
