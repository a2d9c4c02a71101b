#include "bench/Bench.h"

#include "fem/BandMatrix.h"
#include "fem/Mesh.h"
#include "io/ModelError.h"
#include "statics/StaticSolver.h"
#include "util/ThreadChoice.h"
#include "util/AtomicFile.h"

#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#ifdef CATENARY_HAVE_OPENMP
#include <omp.h>
#endif

namespace catenary::bench {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string format(const char* fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

double processCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double percent(double part, double whole) { return whole > 0.0 ? 100.0 * part / whole : 0.0; }

RunMeasurement measureRun(const Model& model, const Mesh& mesh, const StaticResult& statics, LinearSolverKind kind,
                          const std::string& label, CaseMeasurement& c) {
    RunMeasurement r;
    r.label = label;
    r.threads = threadCount();
    const auto t0 = Clock::now();
    TransientSolver solver(model, mesh, statics, kind);
    r.setupSeconds = secondsSince(t0);
    const double cpu0 = processCpuSeconds();
    const DynamicResult d = solver.run();
    r.cpuSeconds = processCpuSeconds() - cpu0;
    r.wallSeconds = d.wallSeconds;
    r.phases = d.phases;
    r.peakMemoryKiB = peakMemoryKiB();
    r.factorizations = d.factorizations;
    r.twoThreadSolves = d.solves > 0 ? static_cast<double>(d.parallelSolves) / static_cast<double>(d.solves) : 0.0;
    if (!d.pantographs.empty() && !d.pantographs.front().force.empty()) {
        const std::vector<double>& f = d.pantographs.front().force;
        double sum = 0.0;
        for (double v : f) {
            sum += v;
        }
        const double count = static_cast<double>(f.size());
        r.contactMean = sum / count;
        double sq = 0.0;
        for (double v : f) {
            sq += (v - r.contactMean) * (v - r.contactMean);
        }
        r.contactStd = std::sqrt(sq / count);
    }
    c.dofs = d.dofs;
    c.bandwidth = d.bandwidth;
    if (label == "band") {
        c.massBandwidth = d.massBandwidth;
        c.productBytes = d.productBytes;
    }
    c.steps = static_cast<int>(d.steps); // at most kMaxTimeSteps
    c.timeStep = d.timeStep;
    c.simulated = d.simulated;
    return r;
}

} // namespace

Model benchmarkCase(const Model& etalon, int spans, Plane plane, double seconds) {
    if (etalon.sections.empty() || etalon.sections.front().spanLengths.empty()) {
        throw Error("benchmark: the etalon has no spans");
    }
    if (spans < 2 || !(seconds > 0.0)) {
        throw Error("benchmark: needs at least 2 spans and a positive duration");
    }
    Model m = etalon;
    SectionSpec& section = m.sections.front();
    const double span = section.spanLengths.front(); // m
    section.spanLengths.assign(static_cast<std::size_t>(spans), span);
    const double length = span * spans;              // m
    const double speed = m.train.speed;              // m/s
    const double from = m.train.start;               // m, leading pantograph at t = 0
    const double to = from + speed * seconds;
    if (to > section.start + length) {
        throw Error("benchmark: with " + std::to_string(spans) + " spans the line ends at " +
                    format("%.1f", section.start + length) + " m, but the leading pantograph starts at " +
                    format("%.1f", from) + " m and reaches " + format("%.1f", to) + " m within " +
                    format("%.3g", seconds) + " s; use more spans or fewer seconds");
    }
    m.dynamics.duration = seconds;
    m.dynamics.plane = plane;
    m.analysis.from = from;
    m.analysis.to = to;
    const double middle = section.start + 0.5 * length;
    for (std::size_t i = 0; i < m.probes.size(); ++i) {
        // Mid-span of the two middle spans, as in the etalon.
        m.probes[i].x = middle + (i % 2 == 0 ? -0.5 : 0.5) * span;
    }
    m.name = "etalon " + std::to_string(spans) + " spans, " + (plane == Plane::Vertical ? "vertical" : "3d") + ", " +
             format("%g", seconds) + " s";
    return m;
}

// The product reads K's and M's nonzero diagonals, the two solves the factor each.
double stepTraffic(int dofs, int bandwidth, double productBytes) {
    const double n = dofs, band = 8.0 * n * (bandwidth + 1); // B
    constexpr double kVectorPasses = 12.0; // predictors, effective load, update, in and out
    return productBytes + 2.0 * band + kVectorPasses * 8.0 * n;
}

double streamReadBandwidth() {
    const std::size_t count = std::size_t{256} << 17; // 256 MiB of doubles
    std::vector<double> buffer(count, 1.0);
    double best = 0.0, sink = 0.0;
    for (int pass = 0; pass < 4; ++pass) {
        const auto t0 = Clock::now();
        double s[8] = {0, 0, 0, 0, 0, 0, 0, 0}; // independent sums: bound by memory, not by add latency
        for (std::size_t i = 0; i + 8 <= count; i += 8) {
            for (int k = 0; k < 8; ++k) {
                s[k] += buffer[i + static_cast<std::size_t>(k)];
            }
        }
        const double t = secondsSince(t0);
        for (double v : s) {
            sink += v;
        }
        best = std::max(best, 8.0 * static_cast<double>(count) / t);
    }
    if (sink != 4.0 * static_cast<double>(count)) {
        throw std::logic_error("streamReadBandwidth: wrong sum");
    }
    return best;
}

int threadCount() {
#ifdef CATENARY_HAVE_OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

void setThreadCount(int threads) {
#ifdef CATENARY_HAVE_OPENMP
    omp_set_num_threads(std::max(1, threads));
#else
    (void)threads;
#endif
}

long peakMemoryKiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss; // KiB on Linux
}

CaseMeasurement measureCase(const Model& model, int spans, const BenchOptions& options) {
    CaseMeasurement c;
    c.name = model.name;
    c.spans = spans;
    c.plane = model.dynamics.plane == Plane::Vertical ? "vertical" : "3d";
    const auto t0 = Clock::now();
    Mesh mesh = buildMesh(model);
    const StaticResult statics = solveStatics(model, mesh);
    if (!statics.converged) {
        throw std::runtime_error("benchmark: static analysis failed: " + statics.message);
    }
    c.staticSeconds = secondsSince(t0);
    auto note = [&](const RunMeasurement& r) {
        if (options.progress) {
            std::fprintf(stderr, "  %-28s %-14s %2d thread(s) %8.2f s\n", c.name.c_str(), r.label.c_str(), r.threads,
                         r.wallSeconds);
        }
    };
    // Reference: the default configuration (the step on one or two threads as its own timing
    // finds faster, unless --step-threads says otherwise), then the same on one thread.
    const int threads = threadCount();
    const StepThreads ownThreads = stepThreads();
    c.runs.push_back(measureRun(model, mesh, statics, LinearSolverKind::Band, "band", c));
    c.bytesPerStep = stepTraffic(c.dofs, c.bandwidth, c.productBytes);
    note(c.runs.back());
    setThreadCount(1);
    if (threads > 1) {
        c.runs.push_back(measureRun(model, mesh, statics, LinearSolverKind::Band, "band-1-thread", c));
        note(c.runs.back());
    }
    setThreadCount(threads);
    if (options.lumped && model.discretization.mass != MassMatrix::Lumped) {
        // Same run with a diagonal mass matrix: less to stream per step, a slightly different model.
        Model lumped = model;
        lumped.discretization.mass = MassMatrix::Lumped;
        c.runs.push_back(measureRun(lumped, mesh, statics, LinearSolverKind::Band, "band-lumped", c));
        note(c.runs.back());
    }
    if (options.serial && threads > 1) {
        setStepThreads(StepThreads::Two);
        c.runs.push_back(measureRun(model, mesh, statics, LinearSolverKind::Band,
                                    "band-omp-" + std::to_string(threads), c));
        note(c.runs.back());
    }
    setStepThreads(ownThreads);
    setThreadCount(1);
    if (options.baseline) {
        c.runs.push_back(measureRun(model, mesh, statics, LinearSolverKind::SparseLdlt, "sparse-ldlt", c));
        note(c.runs.back());
    }
    setThreadCount(threads);
    return c;
}

std::string formatTable(const std::vector<CaseMeasurement>& cases) {
    std::string out = "| case | run | thr | 2-thread solves % | DOFs | kd | steps | wall s | cpu s | steps/s | real time | "
                      "peak MiB | rhs % | solve % | droppers % | contact % | output % | Fm N | std N | wall / band |\n"
                      "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
    for (const CaseMeasurement& c : cases) {
        const double ref = c.runs.empty() ? 0.0 : c.runs.front().wallSeconds;
        for (const RunMeasurement& r : c.runs) {
            const double w = r.wallSeconds;
            out += "| " + c.name + " | " + r.label + " | " + std::to_string(r.threads) + " | " +
                   format("%.0f", 100.0 * r.twoThreadSolves) + " | " + std::to_string(c.dofs) + " | " + std::to_string(c.bandwidth) + " | " + std::to_string(c.steps) +
                   " | " + format("%.2f", w) + " | " + format("%.2f", r.cpuSeconds) + " | " +
                   format("%.0f", w > 0 ? c.steps / w : 0.0) + " | " +
                   format("%.3fx", w > 0 ? c.simulated / w : 0.0) + " | " +
                   format("%.0f", static_cast<double>(r.peakMemoryKiB) / 1024.0) + " | " +
                   format("%.1f", percent(r.phases.rightHandSide, w)) + " | " +
                   format("%.1f", percent(r.phases.solve, w)) + " | " + format("%.1f", percent(r.phases.droppers, w)) +
                   " | " + format("%.1f", percent(r.phases.contact, w)) + " | " +
                   format("%.1f", percent(r.phases.output, w)) + " | " + format("%.4f", r.contactMean) + " | " +
                   format("%.4f", r.contactStd) + " | " + format("%.2f", ref > 0 ? w / ref : 0.0) + " |\n";
        }
    }
    return out;
}

std::string formatScaling(const std::vector<CaseMeasurement>& cases) {
    std::string out = "| spans | plane | DOFs | kd | steps | wall s | ms/step | ns/(DOF step) | real time |\n"
                      "|--:|---|--:|--:|--:|--:|--:|--:|--:|\n";
    for (const CaseMeasurement& c : cases) {
        if (c.runs.empty() || c.steps == 0) {
            continue;
        }
        const double w = c.runs.front().wallSeconds;
        const double perStep = w / c.steps; // s
        out += "| " + std::to_string(c.spans) + " | " + c.plane + " | " + std::to_string(c.dofs) + " | " +
               std::to_string(c.bandwidth) + " | " + std::to_string(c.steps) + " | " + format("%.2f", w) + " | " +
               format("%.3f", 1e3 * perStep) + " | " + format("%.1f", 1e9 * perStep / c.dofs) + " | " +
               format("%.3fx", c.simulated / w) + " |\n";
    }
    return out;
}

std::string formatTraffic(const std::vector<CaseMeasurement>& cases, double bandwidth) {
    std::string out = "| case | MB/step | ms/step (band) | GB/s achieved | stream GB/s | floor ms/step | "
                      "floor real time |\n|---|--:|--:|--:|--:|--:|--:|\n";
    for (const CaseMeasurement& c : cases) {
        if (c.runs.empty() || c.steps == 0 || bandwidth <= 0.0) {
            continue;
        }
        const double perStep = c.runs.front().wallSeconds / c.steps; // s
        const double floor = c.bytesPerStep / bandwidth;             // s
        out += "| " + c.name + " | " + format("%.1f", c.bytesPerStep / 1e6) + " | " + format("%.3f", 1e3 * perStep) +
               " | " + format("%.1f", c.bytesPerStep / perStep / 1e9) + " | " + format("%.1f", bandwidth / 1e9) +
               " | " + format("%.3f", 1e3 * floor) + " | " + format("%.2fx", c.timeStep / floor) + " |\n";
    }
    return out;
}

void writeReports(const std::vector<CaseMeasurement>& cases, const std::vector<CaseMeasurement>& scaling,
                  const std::string& command, const std::filesystem::path& dir, double bandwidth) {
    using nlohmann::json;
    auto caseJson = [](const CaseMeasurement& c) {
        json runs = json::array();
        for (const RunMeasurement& r : c.runs) {
            runs.push_back({{"label", r.label},
                            {"threads", r.threads},
                            {"two_thread_solves", r.twoThreadSolves},
                            {"wall_s", r.wallSeconds},
                            {"cpu_s", r.cpuSeconds},
                            {"setup_s", r.setupSeconds},
                            {"steps_per_s", r.wallSeconds > 0 ? c.steps / r.wallSeconds : 0.0},
                            {"real_time_factor", r.wallSeconds > 0 ? c.simulated / r.wallSeconds : 0.0},
                            {"peak_memory_KiB", r.peakMemoryKiB},
                            {"factorizations", r.factorizations},
                            {"phases_s", {{"assembly", r.phases.assembly},
                                          {"right_hand_side", r.phases.rightHandSide},
                                          {"solve", r.phases.solve},
                                          {"droppers", r.phases.droppers},
                                          {"contact", r.phases.contact},
                                          {"output", r.phases.output}}},
                            {"leading_contact_force_N", {{"mean", r.contactMean}, {"std", r.contactStd}}}});
        }
        return json{{"case", c.name},   {"spans", c.spans},         {"plane", c.plane},
                    {"dofs", c.dofs},   {"bandwidth", c.bandwidth}, {"mass_bandwidth", c.massBandwidth},
                    {"steps", c.steps},
                    {"time_step_s", c.timeStep}, {"simulated_s", c.simulated}, {"static_s", c.staticSeconds},
                    {"bytes_per_step", c.bytesPerStep},
                    {"runs", runs}};
    };
    json j = {{"command", command},          {"threads", threadCount()},
              {"cases", json::array()},      {"scaling", json::array()},
              {"stream_read_B_per_s", bandwidth}};
    for (const CaseMeasurement& c : cases) {
        j["cases"].push_back(caseJson(c));
    }
    for (const CaseMeasurement& c : scaling) {
        j["scaling"].push_back(caseJson(c));
    }
    std::filesystem::create_directories(dir);
    writeFileAtomically(dir / "bench.json", j.dump(2) + "\n");
    std::string md = "# catenary-cli bench\n\n`" + command + "`\n\n";
    if (!cases.empty()) {
        md += "Wall time of the time loop; phases in % of it; Fm and std: contact force of the leading "
              "pantograph over the whole run; wall / band: against the first run of the case (the default "
              "configuration); 2-thread solves: share of the solves split over two threads.\n\n" +
              formatTable(cases) + "\n";
    }
    if (!cases.empty() && bandwidth > 0.0) {
        md += "## Memory traffic\n\nMB/step: data a band step streams at least (the nonzero diagonals of K and M, the factor "
              "twice, 12 vectors); floor: that over the measured streaming read bandwidth of one core.\n\n" +
              formatTraffic(cases, bandwidth) + "\n";
    }
    if (!scaling.empty()) {
        md += "## Scaling\n\n" + formatScaling(scaling) + "\n";
    }
    writeFileAtomically(dir / "bench.md", md);
}

} // namespace catenary::bench
