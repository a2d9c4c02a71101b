// catenary-cli: batch runs of Catenary Studio models.
#include "Commands.h"
#include "ConvergeCommand.h"
#ifdef CATENARY_HAVE_REPORT
#include "ReportCommand.h"
#endif

#include "util/ThreadChoice.h"
#include "io/ModelError.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <string>

namespace {

// Every subcommand's options, filled by the parser and read by dispatch().
struct Cli {
    catenary::cli::RunOptions run;
    catenary::cli::RunOptions stat;
    catenary::cli::ValidateOptions val;
    catenary::cli::AssessOptions assess;
    std::string mpSamples, mpOut;
    bool mpQuick = false;
    catenary::cli::SweepOptions sweep;
    catenary::cli::BenchOptions bench;
    catenary::cli::ConvergeOptions converge;
#ifdef CATENARY_HAVE_REPORT
    catenary::cli::ReportCommandOptions report;
#endif
    CLI::App* runCmd = nullptr;
    CLI::App* staticCmd = nullptr;
    CLI::App* validateCmd = nullptr;
    CLI::App* assessCmd = nullptr;
    CLI::App* mpCmd = nullptr;
    CLI::App* sweepCmd = nullptr;
    CLI::App* benchCmd = nullptr;
    CLI::App* convergeCmd = nullptr;
    CLI::App* reportCmd = nullptr;
    CLI::Option* sweepRanges = nullptr;
    CLI::Option* spansOpt = nullptr;
    std::string stepThreads = "auto";
};

void addAllowLarge(CLI::App* cmd, bool& flag) {
    cmd->add_flag("--allow-large", flag,
                  "Lifts the memory limit of one job (2 GiB, or half the memory) to 80 % of the machine's memory");
}

// run, static and validate: one model, one run.
void addRunCommands(CLI::App& app, Cli& c) {
    auto& run = c.run;
    auto* runCmd = app.add_subcommand("run", "Static analysis, then the dynamic run; writes summary.json, "
                                             "probes.csv, snapshots.csv and the static results.\n"
                                             "Example: catenary-cli run samples/simple-catenary.json --out out/sc");
    runCmd->add_option("model", run.model, "Model file (JSON, docs/model-format.md)")->required();
    runCmd->add_option("--out,-o", run.outDir, "Output folder (created if missing)")->required();
    runCmd->add_flag("--quiet,-q", run.quiet, "No progress output");
    addAllowLarge(runCmd, run.allowLarge);
    runCmd->add_option("--accuracy", run.accuracy, "Relative tolerance: the element length and the time step "
                                                   "come from the accuracy rule (discretization.accuracy)")
        ->check(CLI::Range(1e-4, 0.5));
    runCmd->add_flag("--error-estimate", run.errorEstimate, "Runs a second solution with twice the element "
                                                            "length and time step and records the difference "
                                                            "of every statistic in summary.json (error_estimate)");

    auto& stat = c.stat;
    auto* staticCmd = app.add_subcommand("static", "Static analysis and form-finding only; writes summary.json "
                                                   "and the static results.\n"
                                                   "Example: catenary-cli static samples/simple-catenary.json "
                                                   "--out out/sc-static");
    staticCmd->add_option("model", stat.model, "Model file (JSON)")->required();
    staticCmd->add_option("--out,-o", stat.outDir, "Output folder (created if missing)")->required();
    staticCmd->add_flag("--quiet,-q", stat.quiet, "No progress output");
    addAllowLarge(staticCmd, stat.allowLarge);

    c.runCmd = runCmd;
    c.staticCmd = staticCmd;

    auto& val = c.val;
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
    addAllowLarge(validateCmd, val.run.allowLarge);

    c.validateCmd = validateCmd;
}

// assess: the design against acceptance criteria (EN 50367 / EN 50119 style).
void addAssessCommand(CLI::App& app, Cli& c) {
    auto& as = c.assess;
    auto* assessCmd = app.add_subcommand(
        "assess", "Runs the model and assesses the line design against acceptance criteria (mean contact force "
                  "limits, sigma, statistical minimum, contact loss, steady-arm uplift space, wave speed), each "
                  "with its source and confidence; prints the table and writes design_assessment.json and "
                  "design_assessment.csv beside the results (and design_criteria in summary.json). "
                  "Exit code 0: no criterion failed (those not assessed are listed), 3: some failed or none "
                  "could be assessed.\n"
                  "Example: catenary-cli assess samples/en50318-2002-250.json --criteria en50367-design "
                  "--uplift-allowance-m 0.2 --out out/design");
    assessCmd->add_option("model", as.run.model, "Model file (JSON) with a train")->required();
    assessCmd->add_option("--criteria", as.criteria,
                          "Criteria file (JSON), or a bundled one by name: en50367-design")
        ->required();
    assessCmd->add_option("--supply", as.supply, "Current system of the line: ac, dc-3kv or dc-1.5kv (default ac; "
                                                 "the model does not say)")
        ->check(CLI::IsMember({"ac", "dc-3kv", "dc-1.5kv"}));
    assessCmd->add_option("--variant", as.variant,
                          "Which of conflicting limits to use (DC in en50367-design: ocs or readme; dc-3kv also "
                          "two-ranges); without it such a criterion is not assessed");
    assessCmd->add_option("--uplift-allowance-m", as.upliftAllowance,
                          "The steady-arm uplift space of the design (m); without it that criterion is not assessed")
        ->check(CLI::PositiveNumber);
    assessCmd->add_flag("--uplift-limited", as.upliftLimited,
                        "The steady-arm uplift is limited mechanically (the allowance then needs 1.5 S0, not 2 S0)");
    assessCmd->add_option("--speeds", as.speedsKmh,
                          "Comma-separated increasing train speeds (km/h): run the line at each, the same stretch of "
                          "line as the model's own run, and stop at the first speed that fails a criterion; writes "
                          "speed_ladder.csv and speed_ladder.json (exit 0: every speed met, 3: one failed)")
        ->delimiter(',');
    assessCmd->add_option("--out,-o", as.run.outDir, "Output folder (created if missing)")->required();
    assessCmd->add_flag("--quiet,-q", as.run.quiet, "No progress output");
    addAllowLarge(assessCmd, as.run.allowLarge);

    c.assessCmd = assessCmd;
}

// The model problems and the parameter study: many runs.
void addStudyCommands(CLI::App& app, Cli& c) {
    auto& mpSamples = c.mpSamples;
    auto& mpOut = c.mpOut;
    auto& mpQuick = c.mpQuick;
    auto* mpCmd = app.add_subcommand(
        "model-problems", "Runs the seed paper's model problems 1-3 with the three schemes and both damping "
                          "models against the closed-form solutions; writes the error table and the curves.\n"
                          "Example: catenary-cli model-problems --out out/model-problems");
    mpCmd->add_option("--samples", mpSamples, "Folder with model-problem-N.json (default: the bundled samples)");
    mpCmd->add_option("--out,-o", mpOut, "Output folder (created if missing)")->required();
    mpCmd->add_flag("--quick", mpQuick, "Skip the finest refinement level");

    c.mpCmd = mpCmd;

    auto& sweep = c.sweep;
    auto* sweepCmd = app.add_subcommand(
        "sweep", "Parameter study: runs the model of a study file for every combination of parameter values "
                 "or for random samples of their distributions (Monte Carlo), in parallel (threads; processes "
                 "under mpirun); writes sweep.csv, sweep.json, sweep.md, sweep.svg, distribution.csv, "
                 "distribution.json, distribution.md and case-NNN/ per case. With --criteria (or the study "
                 "file's \"criteria\") every case is judged against design criteria. Up to which speed a line "
                 "meets the criteria: assess --speeds. Exit code 4: some case failed.\n"
                 "Example: catenary-cli sweep samples/studies/sweep-speeds.json --out out/speeds");
    sweepCmd->add_option("study", sweep.study, "Study file (JSON, docs/user-guide.md)")->required();
    sweepCmd->add_option("--out,-o", sweep.outDir, "Output folder (created if missing)")->required();
    sweepCmd->add_option("--jobs,-j", sweep.jobs, "Cases run at once per process (default: all cores)")
        ->check(CLI::PositiveNumber);
    sweepCmd->add_flag("--quiet,-q", sweep.quiet, "No progress output");
    auto* sweepRanges = sweepCmd->add_option("--ranges,-r", sweep.ranges,
                                             "Accepted ranges for the in-range shares of distribution.*: a file or "
                                             "a bundled name (default: en50318-2002; none: no ranges)");
    sweepCmd->add_option("--case,-c", sweep.caseName,
                         "Case of the ranges file (default: the case matching each case's train speed)");
    sweepCmd->add_flag("--resume", sweep.resume,
                       "Take the cases finished by an earlier run of the same study in --out from their "
                       "records and run only the others");
    sweepCmd->add_option("--criteria", sweep.criteria,
                         "Judge every case against design criteria: a file (JSON) or a bundled name "
                         "(en50367-design); the shares of cases meeting each criterion go to distribution.* "
                         "(default: the study file's \"criteria\", if any)");
    sweepCmd->add_option("--supply", sweep.supply, "With criteria: ac, dc-3kv or dc-1.5kv (default: the study "
                                                   "file's, else ac)")
        ->check(CLI::IsMember({"ac", "dc-3kv", "dc-1.5kv"}));
    sweepCmd->add_option("--variant", sweep.variant, "With criteria: which of conflicting limits to use");
    sweepCmd->add_option("--uplift-allowance-m", sweep.upliftAllowance,
                         "With criteria: the steady-arm uplift space of the design (m)")
        ->check(CLI::PositiveNumber);
    sweepCmd->add_flag("--uplift-limited", sweep.upliftLimited, "With criteria: the steady-arm uplift is limited "
                                                               "mechanically");

    c.sweepCmd = sweepCmd;
    c.sweepRanges = sweepRanges;
}

void addBenchCommand(CLI::App& app, Cli& c) {
    auto& bench = c.bench;
    auto* benchCmd = app.add_subcommand(
        "bench", "Measures the dynamic run on the etalon (samples/benchmark-ac-55m-320.json, optionally with "
                 "another span count): wall time, steps/s, real-time factor, peak memory, phase breakdown and "
                 "the leading pantograph's contact force, against the sparse LDL^T baseline and OpenMP-parallel products.\n"
                 "Example: catenary-cli bench --plane both --seconds 1 --out out/bench");
    benchCmd->add_option("--model", bench.model, "Etalon model (default: the bundled benchmark-ac-55m-320.json)");
    auto* spansOpt = benchCmd->add_option("--spans", bench.spans, "Span counts (default 22)")->expected(1, 16);
    benchCmd->add_option("--plane", bench.plane, "3d, vertical or both (default 3d; --scaling: vertical)")
        ->check(CLI::IsMember({"3d", "vertical", "both"}));
    benchCmd->add_option("--seconds", bench.seconds, "Simulated seconds per run (default 1.0)")
        ->check(CLI::PositiveNumber);
    benchCmd->add_flag("--scaling", bench.scaling, "Runs 10, 22, 50 and 100 spans (band solver only)");
    benchCmd->add_option("--scaling-seconds", bench.scalingSeconds, "Simulated seconds of the scaling runs "
                                                                     "(default 0.25)")
        ->check(CLI::PositiveNumber);
    benchCmd->add_flag("--no-baseline", bench.noBaseline, "Skip the sparse LDL^T run");
    benchCmd->add_flag("--no-serial", bench.noSerial, "Skip the run with the time step forced onto two threads");
    benchCmd->add_flag("--no-lumped", bench.noLumped, "Skip the run with the lumped (diagonal) mass matrix");
    benchCmd->add_flag("--answer", bench.answer, "Time to answer: the discretization ladder of the whole etalon run "
                                                 "(its own setting the finest level), full and transverse "
                                                 "formulation, per level wall time, real-time factor and the "
                                                 "largest difference of the statistics from the finest level");
    benchCmd->add_option("--answer-levels", bench.answerLevels, "Levels of that ladder (default 5)")
        ->check(CLI::Range(2, 8));
    benchCmd->add_option("--answer-accuracy", bench.answerAccuracy, "With --answer: a last row per table for the "
                                                                   "accuracy rule's own choice for this tolerance "
                                                                   "(e.g. 0.02)")
        ->check(CLI::Range(1e-4, 0.5));
    benchCmd->add_option("--integrator", bench.integrator, "A named scheme instead of the etalon's: trapezoidal, "
                                                           "newmark-0.3025-0.6, generalized-alpha-0.1");
    benchCmd->add_option("--mass-matrix", bench.massMatrix, "consistent, lumped or averaged instead of the etalon's")
        ->check(CLI::IsMember({"consistent", "lumped", "averaged"}));
    benchCmd->add_option("--out,-o", bench.outDir, "Folder for bench.json and bench.md (and time-to-answer.md)");

    c.benchCmd = benchCmd;
    c.spansOpt = spansOpt;
}

// The discretization ladder.
void addConvergeCommand(CLI::App& app, Cli& c) {
    auto& converge = c.converge;
    auto* convergeCmd = app.add_subcommand(
        "converge", "Discretization ladder: runs the model with the element size and the time step halved "
                    "level by level (finest: the model's own, or --finest-*), tabulates every contact statistic "
                    "and the uplift (without a train: the probe extremes) with estimated errors, and names the "
                    "coarsest level within the tolerance. Writes convergence.md, .json and .csv. Exit code 5: "
                    "no level is within it.\n"
                    "Example: catenary-cli converge samples/en50318-2002-250.json --tolerance 0.02 --out out/conv");
    convergeCmd->add_option("model", converge.model, "Model file (JSON)")->required();
    convergeCmd->add_option("--out,-o", converge.outDir, "Output folder (created if missing)")->required();
    convergeCmd->add_option("--tolerance,-t", converge.tolerance, "Relative tolerance (default 0.02)")
        ->check(CLI::Range(1e-6, 0.999));
    convergeCmd->add_option("--levels,-l", converge.levels, "Levels of the ladder, 2 to 8 (default 4)")
        ->check(CLI::Range(2, 8));
    convergeCmd->add_option("--finest-element-m", converge.finestElement_m,
                            "Element size of the finest level (default: the model's max_element_length_m)")
        ->check(CLI::PositiveNumber);
    convergeCmd->add_option("--finest-step-s", converge.finestTimeStep_s,
                            "Time step of the finest level (default: the model's)")
        ->check(CLI::PositiveNumber);
    convergeCmd->add_flag("--quiet,-q", converge.quiet, "No progress output");
    addAllowLarge(convergeCmd, converge.allowLarge);

    c.convergeCmd = convergeCmd;
}

void addReportCommand(CLI::App& app, Cli& c) {
#ifdef CATENARY_HAVE_REPORT
    auto& report = c.report;
    auto* reportCmd = app.add_subcommand(
        "report", "Runs the model and writes a PDF report (A4): model summary, static results, run summary, "
                  "the assessment when there is a train, the charts and, with a display, a 3D picture.\n"
                  "Example: catenary-cli report samples/simple-catenary.json --out report.pdf");
    reportCmd->add_option("model", report.model, "Model file (JSON)")->required();
    reportCmd->add_option("--out,-o", report.out, "PDF file to write")->required();
    reportCmd->add_option("--ranges,-r", report.ranges, "Ranges file (JSON) for the assessment (default: bundled "
                                                        "EN 50318:2002)");
    reportCmd->add_option("--case,-c", report.caseName, "Case of the ranges file (default: from the train speed)");
    reportCmd->add_option("--criteria", report.criteria,
                          "Add the design criteria section: a criteria file (JSON) or a bundled one by name "
                          "(en50367-design), with --supply, --variant, --uplift-allowance-m, --uplift-limited as for assess");
    reportCmd->add_option("--supply", report.supply, "With --criteria: ac, dc-3kv or dc-1.5kv (default ac)")
        ->check(CLI::IsMember({"ac", "dc-3kv", "dc-1.5kv"}));
    reportCmd->add_option("--variant", report.variant, "With --criteria: which of conflicting limits to use");
    reportCmd->add_option("--uplift-allowance-m", report.upliftAllowance,
                          "With --criteria: the steady-arm uplift space of the design (m)")
        ->check(CLI::PositiveNumber);
    reportCmd->add_flag("--uplift-limited", report.upliftLimited, "With --criteria: the uplift is limited mechanically");
    reportCmd->add_flag("--static", report.staticOnly, "Static analysis only");
    reportCmd->add_flag("--quiet,-q", report.quiet, "No progress output");
#else
    // Listed in every build, so that a build without the desktop application says why.
    auto* reportCmd = app.add_subcommand(
        "report", "PDF report: only in builds with the desktop application (cmake -DCATENARY_BUILD_GUI=ON; "
                  "scripts/test.sh builds one in build/test).\n"
                  "Example: catenary-cli report samples/simple-catenary.json --out report.pdf");
    reportCmd->allow_extras();
#endif

    c.reportCmd = reportCmd;
}

int dispatch(Cli& c, int argc, char** argv) {
    using catenary::StepThreads;
    catenary::setStepThreads(c.stepThreads == "1"   ? StepThreads::One
                             : c.stepThreads == "2" ? StepThreads::Two
                                                    : StepThreads::Auto);
    if (c.runCmd->parsed()) {
        return catenary::cli::runCommand(c.run, true);
    }
    if (c.mpCmd->parsed()) {
        return catenary::cli::modelProblemsCommand(c.mpSamples, c.mpOut, c.mpQuick);
    }
    if (c.sweepCmd->parsed()) {
        c.sweep.rangesGiven = c.sweepRanges->count() > 0;
        return catenary::cli::sweepCommand(c.sweep);
    }
    if (c.convergeCmd->parsed()) {
        return catenary::cli::convergeCommand(c.converge);
    }
    if (c.benchCmd->parsed()) {
        c.bench.spansGiven = c.spansOpt->count() > 0;
        if (c.bench.scaling && c.benchCmd->get_option("--plane")->count() == 0) {
            c.bench.plane = "vertical";
        }
        c.bench.commandLine = "catenary-cli";
        for (int i = 1; i < argc; ++i) {
            c.bench.commandLine += std::string(" ") + argv[i];
        }
        return catenary::cli::benchCommand(c.bench);
    }
    if (c.validateCmd->parsed()) {
        return catenary::cli::validateCommand(c.val);
    }
    if (c.assessCmd->parsed()) {
        return catenary::cli::assessCommand(c.assess);
    }
    if (c.reportCmd->parsed()) {
#ifdef CATENARY_HAVE_REPORT
        return catenary::cli::reportCommand(c.report, argc, argv);
#else
        std::fprintf(stderr, "catenary-cli: error: this catenary-cli was built without the desktop application, "
                             "so it has no report command: configure with -DCATENARY_BUILD_GUI=ON\n");
        return 1;
#endif
    }
    return catenary::cli::runCommand(c.stat, false);
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"catenary-cli " CATENARY_VERSION
                 " - static and dynamic analysis of railway overhead contact lines\n"
                 "Example: catenary-cli run samples/model-problem-1.json --out out/mp1"};
    app.set_version_flag("--version", "catenary-cli " CATENARY_VERSION);
    app.require_subcommand(1);

    Cli c;
    app.add_option("--step-threads", c.stepThreads,
                   "Threads of a large model's time step (the split solve and the band products): 1, 2, or auto "
                   "(default: whichever the run's own timing finds faster; the results are the same bits "
                   "either way)")
        ->check(CLI::IsMember({"1", "2", "auto"}));
    app.fallthrough(); // the option may follow the subcommand
    addRunCommands(app, c);
    addAssessCommand(app, c);
    addStudyCommands(app, c);
    addBenchCommand(app, c);
    addConvergeCommand(app, c);
    addReportCommand(app, c);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        return dispatch(c, argc, argv);
    } catch (const catenary::Error& e) {
        std::fprintf(stderr, "catenary-cli: error: %s\n", e.what());
        return 1;
    } catch (const std::filesystem::filesystem_error& e) {
        std::fprintf(stderr, "catenary-cli: error: %s\n", e.what());
        return 1;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "catenary-cli: error: out of memory during %s (the model needs more memory than "
                             "this machine has; use longer elements, lower rates or a shorter duration)\n",
                     catenary::cli::currentPhase().c_str());
        return 1;
    } catch (const std::exception& e) {
        // an internal message ("vector::reserve") means nothing to the user; name the phase
        std::fprintf(stderr, "catenary-cli: error: unexpected internal failure during %s; please report it "
                             "with the model file\n",
                     catenary::cli::currentPhase().c_str());
        return 1;
    }
}
