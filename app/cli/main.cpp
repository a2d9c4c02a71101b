// catenary-cli: batch runs of Catenary Studio models.
#include "Commands.h"

#include "io/ModelError.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    CLI::App app{"catenary-cli " CATENARY_VERSION
                 " - static and dynamic analysis of railway overhead contact lines\n"
                 "Example: catenary-cli run samples/model-problem-1.json --out out/mp1"};
    app.set_version_flag("--version", "catenary-cli " CATENARY_VERSION);
    app.require_subcommand(1);

    catenary::cli::RunOptions run;
    auto* runCmd = app.add_subcommand("run", "Static analysis, then the dynamic run; writes summary.json, "
                                             "probes.csv, snapshots.csv and the static results.\n"
                                             "Example: catenary-cli run samples/simple-catenary.json --out out/sc");
    runCmd->add_option("model", run.model, "Model file (JSON, docs/model-format.md)")->required();
    runCmd->add_option("--out,-o", run.outDir, "Output folder (created if missing)")->required();
    runCmd->add_flag("--quiet,-q", run.quiet, "No progress output");

    catenary::cli::RunOptions stat;
    auto* staticCmd = app.add_subcommand("static", "Static analysis and form-finding only; writes summary.json "
                                                   "and the static results.\n"
                                                   "Example: catenary-cli static samples/simple-catenary.json "
                                                   "--out out/sc-static");
    staticCmd->add_option("model", stat.model, "Model file (JSON)")->required();
    staticCmd->add_option("--out,-o", stat.outDir, "Output folder (created if missing)")->required();
    staticCmd->add_flag("--quiet,-q", stat.quiet, "No progress output");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (runCmd->parsed()) {
            return catenary::cli::runCommand(run, true);
        }
        return catenary::cli::runCommand(stat, false);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "catenary-cli: error: %s\n", e.what());
        return 1;
    }
}
