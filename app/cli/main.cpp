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

    catenary::cli::ValidateOptions val;
    auto* validateCmd = app.add_subcommand(
        "validate", "Runs the model and assesses each pantograph's contact force against accepted ranges; "
                    "prints the table and writes assessment.json and assessment.md beside the results. "
                    "Exit code 0: all in range, 3: some out of range.\n"
                    "Example: catenary-cli validate samples/en50318-2002-250.json --ranges en50318-2002 "
                    "--out out/en250");
    validateCmd->add_option("model", val.run.model, "Model file (JSON) with a train")->required();
    validateCmd->add_option("--ranges,-r", val.ranges,
                            "Ranges file (JSON), or a bundled one by name: en50318-2002")
        ->required();
    validateCmd->add_option("--case,-c", val.caseName, "Case of the ranges file (default: from the train speed)");
    validateCmd->add_option("--out,-o", val.run.outDir, "Output folder (created if missing)")->required();
    validateCmd->add_flag("--quiet,-q", val.run.quiet, "No progress output");

    std::string mpSamples, mpOut;
    bool mpQuick = false;
    auto* mpCmd = app.add_subcommand(
        "model-problems", "Runs the seed paper's model problems 1-3 with the three schemes and both damping "
                          "models against the closed-form solutions; writes the error table and the curves.\n"
                          "Example: catenary-cli model-problems --out out/model-problems");
    mpCmd->add_option("--samples", mpSamples, "Folder with model-problem-N.json (default: the bundled samples)");
    mpCmd->add_option("--out,-o", mpOut, "Output folder (created if missing)")->required();
    mpCmd->add_flag("--quick", mpQuick, "Skip the finest refinement level");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        if (runCmd->parsed()) {
            return catenary::cli::runCommand(run, true);
        }
        if (mpCmd->parsed()) {
            return catenary::cli::modelProblemsCommand(mpSamples, mpOut, mpQuick);
        }
        if (validateCmd->parsed()) {
            return catenary::cli::validateCommand(val);
        }
        return catenary::cli::runCommand(stat, false);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "catenary-cli: error: %s\n", e.what());
        return 1;
    }
}
