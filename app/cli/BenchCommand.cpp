// catenary-cli bench: wall time, phases and memory of the dynamic run on the etalon case.
#include "Commands.h"

#include "bench/Bench.h"
#include "io/FieldTable.h"
#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "study/Convergence.h"
#include "util/AtomicFile.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace catenary::cli {

namespace {

std::filesystem::path etalonPath(const std::string& given) {
    if (!given.empty()) {
        return given;
    }
    const std::filesystem::path found = bundledData("samples/benchmark-ac-55m-320.json");
    if (found.empty()) {
        throw IoError("cannot find samples/benchmark-ac-55m-320.json (give it with --model)");
    }
    return found;
}

// The ladder of the whole etalon run per plane and formulation; the statistics of every level
// against the finest (the etalon's own element size and time step).
std::string timeToAnswer(const Model& etalon, const std::vector<Plane>& planes, int levels,
                         std::optional<double> accuracy) {
    std::string md = "## Time to answer\n\n";
    for (Plane plane : planes) {
        for (Formulation f : {Formulation::Full, Formulation::Transverse}) {
            Model m = etalon;
            m.dynamics.plane = plane;
            m.dynamics.formulation = f;
            study::LadderOptions lo;
            lo.levels = levels;
            const study::LadderResult r = study::runLadder(m, lo);
            std::optional<study::RuleLevel> rule;
            if (accuracy) {
                rule = study::runRuleLevel(m, *accuracy);
            }
            const std::string mass(json::nameOf(m.discretization.mass, modelformat::kMassMatrices));
            const std::string title = std::string(plane == Plane::Vertical ? "vertical plane" : "3D") + ", " +
                                      (f == Formulation::Transverse ? "transverse" : "full") + " formulation, " +
                                      m.dynamics.integrator.name + ", " + mass + " mass";
            const std::string table = study::timeToAnswerMarkdown(r, title, rule ? &*rule : nullptr);
            std::printf("%s\n", table.c_str());
            std::fflush(stdout);
            md += table + "\n";
        }
    }
    return md;
}

// The etalon with the scheme and mass matrix of --integrator and --mass-matrix.
Model benchModel(const BenchOptions& options) {
    Model etalon = loadModel(etalonPath(options.model));
    if (!options.integrator.empty()) {
        const std::optional<IntegratorSpec> spec = namedIntegrator(options.integrator);
        if (!spec) {
            throw ModelError("--integrator", "unknown scheme '" + options.integrator +
                                                 "' (trapezoidal, newmark-0.3025-0.6, generalized-alpha-0.1)");
        }
        etalon.dynamics.integrator = *spec;
    }
    if (!options.massMatrix.empty()) {
        const auto named = std::find_if(modelformat::kMassMatrices.begin(), modelformat::kMassMatrices.end(),
                                        [&](const auto& n) { return n.name == options.massMatrix; });
        if (named == modelformat::kMassMatrices.end()) {
            throw ModelError("--mass-matrix", "unknown mass matrix '" + options.massMatrix +
                                                  "' (consistent, lumped, averaged)");
        }
        etalon.discretization.mass = named->value;
    }
    return etalon;
}

} // namespace

int benchCommand(const BenchOptions& options) {
    const Model etalon = benchModel(options);
    if (!options.outDir.empty()) {
        prepareOutputFolder(options.outDir);
    }
    bench::BenchOptions bo;
    bo.baseline = !options.noBaseline;
    bo.serial = !options.noSerial;
    bo.lumped = !options.noLumped;
    std::vector<Plane> planes;
    if (options.plane == "3d" || options.plane == "both") {
        planes.push_back(Plane::Full3D);
    }
    if (options.plane == "vertical" || options.plane == "both") {
        planes.push_back(Plane::Vertical);
    }
    if (options.answer) {
        const std::string md = timeToAnswer(etalon, planes, options.answerLevels, options.answerAccuracy);
        if (!options.outDir.empty()) {
            writeFileAtomically(std::filesystem::path(options.outDir) / "time-to-answer.md", md);
            std::printf("results    %s/time-to-answer.md\n", options.outDir.c_str());
        }
        return 0;
    }
    std::vector<bench::CaseMeasurement> cases, scaling;
    double bandwidth = 0.0; // B/s, streaming read bandwidth (the floor of the memory-traffic table)
    if (!options.scaling || options.spansGiven) {
        for (int spans : options.spans) {
            for (Plane plane : planes) {
                const Model m = bench::benchmarkCase(etalon, spans, plane, options.seconds);
                cases.push_back(bench::measureCase(m, spans, bo));
            }
        }
        std::printf("%s\n", bench::formatTable(cases).c_str());
        bandwidth = bench::streamReadBandwidth();
        std::printf("%s\n", bench::formatTraffic(cases, bandwidth).c_str());
    }
    if (options.scaling) {
        // Only the band solver: the growth of the time per step with the line's length.
        bench::BenchOptions so;
        so.baseline = false;
        so.serial = false;
        so.lumped = false;
        const Plane plane = options.plane == "3d" ? Plane::Full3D : Plane::Vertical;
        for (int spans : {10, 22, 50, 100}) {
            const Model m = bench::benchmarkCase(etalon, spans, plane, options.scalingSeconds);
            scaling.push_back(bench::measureCase(m, spans, so));
        }
        std::printf("%s\n", bench::formatScaling(scaling).c_str());
    }
    if (!options.outDir.empty()) {
        bench::writeReports(cases, scaling, options.commandLine, options.outDir, bandwidth);
        std::printf("results    %s/bench.json, bench.md\n", options.outDir.c_str());
    }
    return 0;
}

} // namespace catenary::cli
