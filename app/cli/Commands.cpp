#include "Commands.h"

#include "study/SpeedLadder.h"

#include "analytic/ModelProblemStudy.h"
#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "model/DiscretizationRule.h"
#include "post/Assessment.h"
#include "post/AssessmentCase.h"
#include "post/DesignCriteria.h"
#include "util/AtomicFile.h"
#include "util/Csv.h"
#include "run/Job.h"
#include "run/WorkEstimate.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <filesystem>
#include <unistd.h>

namespace catenary::cli {

namespace {

std::string g_phase = "starting";

// The phase of a core progress stage.
std::string phaseOf(std::string_view stage) {
    if (stage == "statics") {
        return "the static analysis";
    }
    if (stage == "dynamics") {
        return "the dynamic run";
    }
    return "the " + std::string(stage) + " stage";
}

// A bar with percentage and remaining time on a terminal, a line per 10 % otherwise.
class ConsoleProgress : public ProgressObserver {
public:
    explicit ConsoleProgress(bool quiet) : m_quiet(quiet), m_tty(::isatty(2) != 0) {}

    void progress(std::string_view stage, double fraction, double simulated) override {
        if (stage != m_phaseStage) {
            m_phaseStage = std::string(stage);
            setPhase(phaseOf(stage));
        }
        if (m_quiet) {
            return;
        }
        const auto now = std::chrono::steady_clock::now();
        if (stage != m_stage) {
            finishLine();
            m_stage = std::string(stage);
            m_start = now;
            m_lastDecile = -1;
        }
        const double elapsed = std::chrono::duration<double>(now - m_start).count();
        const double eta = fraction > 1e-6 ? elapsed * (1.0 - fraction) / fraction : 0.0;
        const int percent = static_cast<int>(std::floor(fraction * 100.0));
        if (m_tty) {
            constexpr int width = 30;
            const int filled = static_cast<int>(fraction * width);
            std::string bar(static_cast<std::size_t>(filled), '#');
            bar.resize(width, '.');
            std::fprintf(stderr, "\r%-9s [%s] %3d%%  t = %.3f s  ETA %.0f s   ", m_stage.c_str(), bar.c_str(),
                         percent, simulated, eta);
            m_open = true;
        } else if (percent / 10 != m_lastDecile) {
            m_lastDecile = percent / 10;
            // the statics have no simulated time, and a remaining time is only worth a word after a while
            char detail[1024] = "";
            if (simulated > 0.0 && elapsed >= 2.0 && fraction < 1.0) {
                std::snprintf(detail, sizeof detail, " (t = %.3f s, ETA %.0f s)", simulated, eta);
            } else if (simulated > 0.0) {
                std::snprintf(detail, sizeof detail, " (t = %.3f s)", simulated);
            } else if (elapsed >= 2.0 && fraction < 1.0) {
                std::snprintf(detail, sizeof detail, " (ETA %.0f s)", eta);
            }
            std::fprintf(stderr, "%s: %d%%%s\n", m_stage.c_str(), percent, detail);
        }
        std::fflush(stderr);
    }

    void finishLine() {
        if (m_open) {
            std::fprintf(stderr, "\n");
            m_open = false;
        }
    }

private:
    bool m_quiet;
    bool m_tty;
    bool m_open = false;
    std::string m_stage;
    std::string m_phaseStage;
    int m_lastDecile = -1;
    std::chrono::steady_clock::time_point m_start;
};

} // namespace

namespace {

void printSummary(const Model& model, const JobResult& result, const RunOptions& options);

// One number in printf notation, for the model-problem tables (fixed precision, not round-trip).
std::string formatted(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

// One line per warning on stderr, from index `from` of the list.
void printWarnings(const std::vector<RunWarning>& warnings, std::size_t from = 0) {
    for (std::size_t i = from; i < warnings.size(); ++i) {
        std::fprintf(stderr, "warning: %s: %s\n", warnings[i].key.c_str(), warnings[i].message.c_str());
    }
    std::fflush(stderr);
}

// Runs the job with the model's warnings printed before it (so that they are read before a long
// run) and those of the results after it.
JobResult runWithWarnings(const Model& model, bool withDynamics, ConsoleProgress& progress, bool allowLarge) {
    const std::vector<RunWarning> before = modelWarnings(model, withDynamics && model.dynamics.enabled);
    printWarnings(before);
    JobResult result = runJob(model, withDynamics, &progress, {}, allowLarge);
    progress.finishLine();
    printWarnings(result.warnings, before.size());
    return result;
}

// The model as the command runs it; its animation frames go to dynamics.bin, so that the folder
// reopens in the desktop application with the animation.
Model loadJobModel(const std::string& file) {
    setPhase("reading the model");
    return loadModel(file);
}

// Refuses a job beyond the memory limit before anything else, then prints the estimate.
void checkAndPrintEstimate(const Model& model, bool withDynamics, const RunOptions& options) {
    setPhase("estimating the work");
    const WorkEstimate estimate = estimateWork(model, withDynamics);
    checkWork(estimate, options.allowLarge);
    std::printf("estimate   %s\n", describeWork(estimate).c_str());
    std::fflush(stdout);
}

} // namespace

const std::string& currentPhase() {
    return g_phase;
}

void setPhase(std::string phase) {
    g_phase = std::move(phase);
}

// Bundled data (ranges/, samples/): $CATENARY_DATA_DIR, <prefix>/share/catenary-studio next to
// the executable, or the source tree.
std::filesystem::path bundledData(const std::string& relative) {
    namespace fs = std::filesystem;
    std::vector<fs::path> roots;
    if (const char* env = std::getenv("CATENARY_DATA_DIR")) {
        roots.emplace_back(env);
    }
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        roots.push_back(exe.parent_path().parent_path() / "share" / "catenary-studio");
    }
    roots.emplace_back(CATENARY_SOURCE_ROOT);
    roots.push_back(fs::path(CATENARY_SOURCE_ROOT) / "resources");
    for (const fs::path& r : roots) {
        if (fs::exists(r / relative)) {
            return r / relative;
        }
    }
    return {};
}

bool prepareOutputFolder(const std::filesystem::path& dir) {
    namespace fs = std::filesystem;
    if (dir.empty()) {
        throw IoError("no output folder given (--out)");
    }
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    if (fs::exists(status) && !fs::is_directory(status)) {
        const std::string kind = specialFileKind(dir);
        throw IoError("output folder " + dir.string() + " exists and is not a folder (it is " +
                      (kind.empty() ? "a file" : kind) + "; left untouched)");
    }
    fs::create_directories(dir, ec);
    if (ec) {
        throw IoError("cannot create output folder " + dir.string() + ": " + ec.message());
    }
    if (::access(dir.c_str(), W_OK | X_OK) != 0) {
        throw IoError("cannot write to output folder " + dir.string() + ": " + std::strerror(errno));
    }
    return fs::exists(dir / "summary.json", ec);
}

void checkOutputFile(const std::filesystem::path& file) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(file, ec)) {
        throw IoError("output file " + file.string() + " is a folder");
    }
    const fs::path dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    if (!fs::is_directory(dir, ec)) {
        throw IoError("cannot write " + file.string() + ": the folder " + dir.string() + " does not exist");
    }
    if (::access(dir.c_str(), W_OK | X_OK) != 0) {
        throw IoError("cannot write " + file.string() + ": " + std::strerror(errno));
    }
    writableTarget(file); // a device or FIFO is refused before the run, not after it
}

namespace {

void printDiscretization(const Model& model) {
    const DiscretizationChoice c = chooseDiscretization(model, *model.discretization.accuracy);
    std::printf("accuracy   %g: elements of %.4g m, time step %.4g ms%s (the band's shortest wave, %.3g m "
                "ahead of the pantograph, %.3g Hz on the wire)\n",
                c.accuracy, c.element_m, 1e3 * c.timeStep_s, c.timeStepCapped ? " (held at the sampling bound)" : "",
                c.wavelength_m, c.wireFrequency_Hz);
}

void printErrorEstimate(const ErrorEstimate& e) {
    std::printf("error      from a second run at %.4g m / %.4g ms (%.2f s):\n", e.coarseElement_m,
                1e3 * e.coarseTimeStep_s, e.coarseWall_s);
    for (const PantographError& p : e.pantographs) {
        std::printf("  pantograph %s: Fm ±%.2f N, sigma ±%.2f N, max ±%.2f N, min ±%.2f N\n", p.name.c_str(),
                    p.error.mean, p.error.std, p.error.max, p.error.min);
    }
    std::printf("  uplift ±%.2f mm; largest %.2f %% (%s)\n", 1e3 * e.uplift_m, 100.0 * e.largestRelative,
                e.largestQuantity.c_str());
}

} // namespace

int runCommand(const RunOptions& options, bool withDynamics) {
    Model model = loadJobModel(options.model);
    if (options.accuracy) {
        model.discretization.accuracy = options.accuracy;
        validateModel(model);
        printDiscretization(model);
    }
    setPhase("preparing the output folder");
    prepareOutputFolder(options.outDir);
    checkResultFolder(options.outDir); // a folder that is not of results: refused before computing
    checkAndPrintEstimate(model, withDynamics, options);
    ConsoleProgress progress(options.quiet);
    JobResult result = runWithWarnings(model, withDynamics, progress, options.allowLarge);
    if (options.errorEstimate && withDynamics) {
        setPhase("the coarser run of the error estimate");
        estimateDiscretizationError(model, result, &progress, {}, options.allowLarge);
        printErrorEstimate(*result.errorEstimate);
    }
    setPhase("writing the results");
    writeResults(model, result, options.outDir); // assessment.* of an earlier `validate` go with the old folder
    printSummary(model, result, options);
    return 0;
}

std::filesystem::path dataFile(const std::string& kind, const std::string& nameOrFile) {
    std::filesystem::path file = nameOrFile;
    if (!std::filesystem::exists(file)) {
        file = bundledData(kind + "/" + nameOrFile + (nameOrFile.ends_with(".json") ? "" : ".json"));
        if (file.empty()) {
            throw IoError("cannot find the " + kind + " file '" + nameOrFile + "'");
        }
    }
    return file;
}

int validateCommand(const ValidateOptions& options) {
    const std::filesystem::path rangesFile = dataFile("ranges", options.ranges);
    setPhase("reading the ranges");
    const post::RangeSpec ranges = post::loadRanges(rangesFile);
    const Model model = loadJobModel(options.run.model);
    if (model.train.pantographs.empty()) {
        throw Error("the model has no pantographs to assess (train.pantographs)");
    }
    const post::CaseChoice choice = post::chooseCase(ranges, model, options.caseName);
    if (choice.unknownCase) {
        throw Error("the ranges file has no case '" + options.caseName + "'");
    }
    if (choice.name.empty()) {
        throw Error("no case of " + rangesFile.string() + " matches the train speed " +
                    std::to_string(choice.speedKmh) + " km/h; choose one with --case");
    }
    const std::string& caseName = choice.name;
    setPhase("preparing the output folder");
    prepareOutputFolder(options.run.outDir);
    checkResultFolder(options.run.outDir);
    checkAndPrintEstimate(model, true, options.run);
    ConsoleProgress progress(options.run.quiet);
    const JobResult result = runWithWarnings(model, true, progress, options.run.allowLarge);
    const post::Assessment assessment = post::assess(ranges, caseName, post::assessedValues(*result.contact));
    // the assessment is part of the result folder, replaced with it in one step
    setPhase("writing the results");
    writeResults(model, result, options.run.outDir,
                 {{"assessment.json", post::toJson(assessment)}, {"assessment.md", post::toMarkdown(assessment)}});
    printSummary(model, result, options.run);
    std::printf("\nassessment against %s, case %s\n%s\n", ranges.name.c_str(), caseName.c_str(),
                post::toMarkdown(assessment).c_str());
    std::printf("result     %s\n", assessment.pass() ? "PASS: every quantity within its range" : "FAIL: see the table");
    return assessment.pass() ? 0 : 3;
}

// assess --speeds: the line at increasing speeds up to the first that fails the criteria; the
// table on the console, speed_ladder.csv and speed_ladder.json in the output folder.
int speedLadderCommand(const Model& model, const post::CriteriaSpec& criteria, const post::DesignChoice& choice,
                       const AssessOptions& options) {
    setPhase("preparing the output folder");
    prepareOutputFolder(options.run.outDir);
    ConsoleProgress progress(options.run.quiet);
    const study::SpeedLadder ladder = study::runSpeedLadder(model, options.speedsKmh, criteria, choice, &progress);
    setPhase("writing the results");
    writeFileAtomically(std::filesystem::path(options.run.outDir) / "speed_ladder.csv", study::speedLadderCsv(ladder));
    writeFileAtomically(std::filesystem::path(options.run.outDir) / "speed_ladder.json", study::speedLadderJson(ladder));
    std::printf("\nspeed ladder against %s\n\n| speed [km/h] | result | failed criteria |\n|---:|---|---|\n",
                criteria.name.c_str());
    for (const study::SpeedStep& s : ladder.steps) {
        std::string failed;
        for (const std::string& f : s.failed) {
            failed += (failed.empty() ? "" : "; ") + f;
        }
        std::printf("| %.1f | %s | %s |\n", s.speedKmh, s.failed.empty() ? "met" : "failed",
                    failed.empty() ? "-" : failed.c_str());
    }
    if (!ladder.firstFailureKmh) {
        std::printf("\nresult     every speed up to %.1f km/h meets the assessed criteria\n", ladder.steps.back().speedKmh);
        return 0;
    }
    if (ladder.fitUpToKmh) {
        std::printf("\nresult     fit up to %.1f km/h; first failure at %.1f km/h\n", *ladder.fitUpToKmh,
                    *ladder.firstFailureKmh);
    } else {
        std::printf("\nresult     already the lowest speed, %.1f km/h, fails\n", *ladder.firstFailureKmh);
    }
    return 3;
}

int assessCommand(const AssessOptions& options) {
    const std::filesystem::path file = dataFile("criteria", options.criteria);
    setPhase("reading the criteria");
    const post::CriteriaSpec criteria = post::loadCriteria(file);
    post::DesignChoice choice;
    choice.supply = options.supply;
    choice.variant = options.variant;
    choice.upliftAllowance = options.upliftAllowance;
    choice.upliftLimited = options.upliftLimited;
    post::checkDesignChoice(criteria, choice); // a bad supply or variant is refused before the run
    const Model model = loadJobModel(options.run.model);
    if (model.train.pantographs.empty()) {
        throw Error("the model has no pantographs to assess (train.pantographs)");
    }
    if (!options.speedsKmh.empty()) {
        return speedLadderCommand(model, criteria, choice, options);
    }
    setPhase("preparing the output folder");
    prepareOutputFolder(options.run.outDir);
    checkResultFolder(options.run.outDir);
    checkAndPrintEstimate(model, true, options.run);
    ConsoleProgress progress(options.run.quiet);
    const JobResult result = runWithWarnings(model, true, progress, options.run.allowLarge);
    const post::DesignAssessment assessment =
        post::assessDesign(criteria, post::designInputs(model, *result.contact), choice);
    // the assessment is part of the result folder, replaced with it in one step (and in summary.json)
    setPhase("writing the results");
    writeResults(model, result, options.run.outDir,
                 {{"design_assessment.json", post::toJson(assessment)},
                  {"design_assessment.csv", post::toCsv(assessment)}});
    printSummary(model, result, options.run);
    std::printf("\ndesign assessment against %s\n%s\n", criteria.name.c_str(), post::toMarkdown(assessment).c_str());
    const int notAssessed = assessment.count(post::Verdict::NotAssessed);
    const std::string open = notAssessed > 0 ? "; " + std::to_string(notAssessed) + " not assessed (see the table)" : "";
    if (assessment.passed()) {
        std::printf("result     PASS: every assessed criterion met%s\n", open.c_str());
    } else if (assessment.count(post::Verdict::Failed) > 0) {
        std::printf("result     FAIL: see the table%s\n", open.c_str());
    } else {
        std::printf("result     FAIL: no criterion could be assessed (see the table)\n");
    }
    return assessment.passed() ? 0 : 3;
}

int modelProblemsCommand(const std::string& samplesDir, const std::string& outDir, bool quick) {
    namespace fs = std::filesystem;
    const fs::path dir = samplesDir.empty() ? bundledData("samples/model-problem-1.json").parent_path() : fs::path(samplesDir);
    if (dir.empty() || !fs::exists(dir / "model-problem-1.json")) {
        throw IoError("cannot find model-problem-1.json (give the folder with --samples)");
    }
    prepareOutputFolder(outDir);
    const char* schemes[] = {"generalized-alpha-0.1", "newmark-0.3025-0.6", "trapezoidal"};
    const DampingModel dampings[] = {DampingModel::Viscous, DampingModel::Rayleigh};
    std::string md = "| Problem | Damping | Scheme | Displacement error | Velocity error | Shape error |\n"
                     "|---|---|---|---|---|---|\n";
    CsvWriter csv({"problem", "damping", "scheme", "element_m", "time_step_s", "displacement_error", "velocity_error",
                   "velocity_rms_m_per_s", "shape_error", "dofs", "steps", "wall_s"});
    char buf[512];
    for (int problem = 1; problem <= 3; ++problem) {
        const Model base = loadModel(dir / ("model-problem-" + std::to_string(problem) + ".json"));
        for (DampingModel damping : dampings) {
            for (const char* scheme : schemes) {
                analytic::StudySettings settings;
                settings.problem = problem;
                settings.integrator = *namedIntegrator(scheme);
                settings.damping = damping;
                const analytic::StudyResult r = analytic::runModelProblem(base, settings);
                const char* dname = damping == DampingModel::Viscous ? "viscous" : "Rayleigh";
                std::snprintf(buf, sizeof buf, "| %d | %s | %s | %.4f | %s | %s |\n", problem, dname, scheme,
                              r.displacementError,
                              problem == 2 ? (std::to_string(r.velocityRmsError).substr(0, 6) + " m/s rms").c_str()
                                           : std::to_string(r.velocityError).substr(0, 6).c_str(),
                              problem == 1 ? "-" : std::to_string(r.shapeError).substr(0, 6).c_str());
                md += buf;
                csv.field(problem).field(dname).field(scheme);
                csv.rawField(formatted("%g", settings.elementLength)).rawField(formatted("%g", settings.timeStep));
                for (double e : {r.displacementError, r.velocityError, r.velocityRmsError, r.shapeError}) {
                    csv.rawField(formatted("%.6g", e));
                }
                csv.field(r.dofs).field(r.steps).rawField(formatted("%.3f", r.wallSeconds)).endRow();
                CsvWriter curve({"t", "u_fe", "u_exact", "v_fe", "v_exact"});
                for (std::size_t i = 0; i < r.times.size(); ++i) {
                    curve.rawField(formatted("%.6g", r.times[i]));
                    for (double v : {r.displacement[i], r.exactDisplacement[i], r.velocity[i], r.exactVelocity[i]}) {
                        curve.rawField(formatted("%.9g", v));
                    }
                    curve.endRow();
                }
                const std::string stem = "mp" + std::to_string(problem) + "-" + dname + "-" + scheme;
                writeFileAtomically(fs::path(outDir) / (stem + "-history.csv"), curve.text());
                if (!r.shape.empty()) {
                    CsvWriter shape({"x", "u_fe", "u_exact"});
                    for (std::size_t i = 0; i < r.shape.size(); ++i) {
                        shape.rawField(formatted("%.6g", r.shapeX[i])).rawField(formatted("%.9g", r.shape[i]));
                        shape.rawField(formatted("%.9g", r.exactShape[i])).endRow();
                    }
                    writeFileAtomically(fs::path(outDir) / (stem + "-shape.csv"), shape.text());
                }
            }
        }
    }
    // Refinement at Courant number 0.5 (Rayleigh damping): problem 1 displacement, problem 3 shape.
    md += "\nRefinement at Courant number 0.5, Rayleigh damping (relative L2 errors, observed order):\n\n"
          "| Problem | Scheme | h = 0.25 m | h = 0.125 m | h = 0.0625 m | order |\n|---|---|---|---|---|---|\n";
    const std::vector<double> hs = quick ? std::vector<double>{0.25, 0.125} : std::vector<double>{0.25, 0.125, 0.0625};
    for (int problem : {1, 3}) {
        const Model base = loadModel(dir / ("model-problem-" + std::to_string(problem) + ".json"));
        for (const char* scheme : schemes) {
            std::vector<double> errors;
            for (double h : hs) {
                analytic::StudySettings settings;
                settings.problem = problem;
                settings.integrator = *namedIntegrator(scheme);
                settings.damping = DampingModel::Rayleigh;
                settings.elementLength = h;
                settings.timeStep = 0.5 * h / std::sqrt(base.sections[0].wires[0].tension /
                                                        base.sections[0].wires[0].massPerLength);
                if (problem == 1) {
                    settings.duration = 0.5;
                }
                const analytic::StudyResult r = analytic::runModelProblem(base, settings);
                errors.push_back(problem == 1 ? r.displacementError : r.shapeError);
            }
            std::string row = "| " + std::to_string(problem) + " | " + scheme + " |";
            for (std::size_t i = 0; i < 3; ++i) {
                if (i < errors.size()) {
                    std::snprintf(buf, sizeof buf, " %.5f |", errors[i]);
                    row += buf;
                } else {
                    row += " - |";
                }
            }
            std::snprintf(buf, sizeof buf, " %.2f |\n", std::log2(errors[errors.size() - 2] / errors.back()));
            md += row + buf;
        }
    }
    writeFileAtomically(fs::path(outDir) / "model-problems.md", md);
    writeFileAtomically(fs::path(outDir) / "model-problems.csv", csv.text());
    std::printf("%s", md.c_str());
    return 0;
}

namespace {

void printSummary(const Model& model, const JobResult& result, const RunOptions& options) {

    const StaticResult& s = result.statics;
    std::printf("model      %s\n", model.name.c_str());
    std::printf("mesh       %zu nodes, %zu elements, %zu droppers\n", result.mesh.nodes.size(),
                result.mesh.elements.size(), result.mesh.droppers.size());
    std::printf("static     converged in %d iterations (%d outer), residual %.2e N, %.2f s\n", s.iterations,
                s.formIterations, s.residual, s.wallSeconds);
    for (const WireTensionSummary& w : s.wires) {
        std::printf("  wire %-8s H = %.1f N (design %.1f N), segment force %.1f..%.1f N\n", w.wire.c_str(),
                    w.horizontalTension, w.designTension, w.minForce, w.maxForce);
    }
    if (!result.mesh.droppers.empty()) {
        std::printf("  droppers: %zu, max contact-wire height error %.2e m, slack %d\n", result.mesh.droppers.size(),
                    s.maxHeightError, s.slackDroppers);
    }
    if (result.dynamics) {
        const DynamicResult& d = *result.dynamics;
        std::printf("dynamic    %d DOFs (bandwidth %d), %lld steps of %.3g s, %s, %.2f s wall (%.2fx real time)\n",
                    d.dofs, d.bandwidth, static_cast<long long>(d.steps), d.timeStep, d.integrator.c_str(), d.wallSeconds,
                    d.wallSeconds > 0 ? d.simulated / d.wallSeconds : 0.0);
        if (d.dropperStateChanges > 0) {
            std::printf("  dropper slack/taut changes %d, most slack at once %d, refactorizations %d\n",
                        d.dropperStateChanges, d.maxSlackDroppers, d.factorizations);
        }
        if (result.contact) {
            for (const post::PantographAnalysis& p : result.contact->pantographs) {
                const post::ForceStatistics& st = p.statistics;
                std::printf("  pantograph %-6s %.0f..%.0f m: Fm %.1f N, sigma %.1f N, Fm+3s %.1f N, Fm-3s %.1f N, "
                            "max %.1f N, min %.1f N, contact loss %.2f %%\n",
                            p.name.c_str(), p.from, p.to, st.mean, st.std, st.statMax, st.statMin, st.max, st.min,
                            p.contactLossPercent);
            }
            std::printf("  max uplift at supports %.1f mm\n", 1000.0 * result.contact->maxUpliftAtSupports);
        }
        for (const ProbeSeries& p : d.probes) {
            double mn = 0, mx = 0;
            for (double v : p.displacement) {
                mn = std::min(mn, v);
                mx = std::max(mx, v);
            }
            std::printf("  probe %-12s uz %+.4f .. %+.4f m\n", p.name.c_str(), mn, mx);
        }
    }
    std::printf("results    %s\n", options.outDir.c_str());
}

} // namespace

} // namespace catenary::cli
