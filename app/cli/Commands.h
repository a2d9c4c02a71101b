#pragma once
// The subcommands of catenary-cli. Each returns the process exit code.

#include <string>

namespace catenary::cli {

struct RunOptions {
    std::string model;
    std::string outDir;
    bool quiet = false;
};

int runCommand(const RunOptions& options, bool withDynamics);

struct ValidateOptions {
    RunOptions run;
    std::string ranges;   // ranges file, or the name of a bundled one ("en50318-2002")
    std::string caseName; // case of the ranges file; empty = chosen from the train speed
};

// Runs the model and assesses it against the ranges. Exit code 0 when every quantity is in
// range, 3 when some is not, 1 on error.
int validateCommand(const ValidateOptions& options);

// Runs the seed paper's model problems 1-3 for the three schemes and both damping models and
// the refinement study; writes model-problems.md, model-problems.csv and the curves per case.
int modelProblemsCommand(const std::string& samplesDir, const std::string& outDir, bool quick);

} // namespace catenary::cli
