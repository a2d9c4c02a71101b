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

} // namespace catenary::cli
