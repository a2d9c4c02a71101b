#include "Commands.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "run/Job.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <unistd.h>

namespace catenary::cli {

namespace {

// A bar with percentage and remaining time on a terminal, a line per 10 % otherwise.
class ConsoleProgress : public ProgressObserver {
public:
    explicit ConsoleProgress(bool quiet) : m_quiet(quiet), m_tty(::isatty(2) != 0) {}

    void progress(std::string_view stage, double fraction, double simulated) override {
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
            std::fprintf(stderr, "%s: %d%% (t = %.3f s, ETA %.0f s)\n", m_stage.c_str(), percent, simulated, eta);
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
    int m_lastDecile = -1;
    std::chrono::steady_clock::time_point m_start;
};

} // namespace

int runCommand(const RunOptions& options, bool withDynamics) {
    const Model model = loadModel(options.model);
    ConsoleProgress progress(options.quiet);
    const JobResult result = runJob(model, withDynamics, &progress);
    progress.finishLine();
    writeResults(model, result, options.outDir);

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
        std::printf("dynamic    %d DOFs (bandwidth %d), %d steps of %.3g s, %s, %.2f s wall (%.2fx real time)\n",
                    d.dofs, d.bandwidth, d.steps, d.timeStep, d.integrator.c_str(), d.wallSeconds,
                    d.wallSeconds > 0 ? d.simulated / d.wallSeconds : 0.0);
        if (d.dropperStateChanges > 0) {
            std::printf("  dropper slack/taut changes %d, most slack at once %d, refactorizations %d\n",
                        d.dropperStateChanges, d.maxSlackDroppers, d.factorizations);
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
    return 0;
}

} // namespace catenary::cli
