#pragma once
// catenary-cli converge: the discretization ladder of a model (study/Convergence.h).

#include <optional>
#include <string>

namespace catenary::cli {

struct ConvergeOptions {
    std::string model;
    std::string outDir;
    double tolerance = 0.02;
    int levels = 4;
    std::optional<double> finestElement_m;
    std::optional<double> finestTimeStep_s;
    bool quiet = false;
    bool allowLarge = false;
};

// Exit code 0: a level is within the tolerance, 5: none is.
int convergeCommand(const ConvergeOptions& options);

} // namespace catenary::cli
