#include "run/WorkEstimate.h"

#include "fem/MeshSize.h"
#include "fem/SplitBandSolver.h"
#include "io/ModelError.h"
#include "io/RunBounds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace catenary {

namespace {

constexpr double kDouble = 8.0;         // bytes
constexpr double kFloat = 4.0;          // bytes
constexpr double kCsvNumber = 24.0;     // bytes of one number in a CSV text, with its separator
constexpr double kBytesPerNode = 400.0; // mesh node, its segment, static positions, forces, residuals
constexpr double kVectorsPerDof = 40.0; // state and work vectors of the statics and dynamics
constexpr double kDefaultLimit = 2.0 * 1024 * 1024 * 1024; // bytes
constexpr double kLargeFraction = 0.8;                     // of the physical memory, with allowLarge

std::string scientific(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, value < 1e6 ? "%.0f" : "%.2g", value);
    return buffer;
}

// Digits in groups of three: "45 120".
std::string grouped(double value) {
    if (!(value < 1e15)) {
        return scientific(value);
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.0f", std::round(value));
    std::string digits = buffer;
    for (int i = static_cast<int>(digits.size()) - 3; i > 0; i -= 3) {
        digits.insert(static_cast<std::size_t>(i), " ");
    }
    return digits;
}

double samplesOver(double duration, double rate) {
    return rate > 0.0 ? std::floor(duration * rate + 1e-9) + 1.0 : 0.0;
}

void addDynamics(const Model& model, const MeshSize& mesh, WorkEstimate& e) {
    const DynamicsSpec& d = model.dynamics;
    e.dynamics = true;
    e.timeStep = dynamicTimeStep(model);
    e.steps = dynamicStepCount(model); // refuses beyond kMaxTimeSteps
    const double steps = static_cast<double>(e.steps);
    const double band = e.dofs * (e.bandwidth + 1.0) * kDouble;
    // M, K, the effective matrix, its Cholesky factor and the unit factor the solves read; for
    // a split solve (fem/SplitBandSolver) also the second half's flipped matrix and its two factors
    const double bands = SplitBandSolver::worthSplitting(static_cast<int>(e.dofs), static_cast<int>(e.bandwidth)) ? 6.5 : 5.0;
    e.parts.push_back({"/discretization/max_element_length_m",
                       grouped(e.dofs) + " DOFs in the dynamic matrices",
                       bands * band + kVectorsPerDof * kDouble * e.dofs});

    const double probes = static_cast<double>(model.probes.size());
    e.probeSamples = samplesOver(d.duration, d.outputRate);
    e.parts.push_back({"/dynamics/output_rate_Hz", scientific(e.probeSamples) + " probe samples",
                       e.probeSamples * (kDouble + probes * 2.0 * (kDouble + kCsvNumber) + kCsvNumber)});

    double snapshotNodes = mesh.nodes;
    if (!model.snapshots.wires.empty()) {
        int wires = 0;
        for (const SectionSpec& s : model.sections) {
            wires += static_cast<int>(s.wires.size());
        }
        snapshotNodes *= static_cast<double>(model.snapshots.wires.size()) / std::max(1, wires);
    }
    e.snapshotValues = static_cast<double>(model.snapshots.times.size()) * snapshotNodes;
    e.parts.push_back({"/snapshots/times_s", scientific(e.snapshotValues) + " snapshot values",
                       e.snapshotValues * (2.0 * kDouble + 3.0 * kCsvNumber)});

    e.frames = samplesOver(d.duration, d.frameRate);
    e.parts.push_back({"/dynamics/frame_rate_Hz",
                       scientific(e.frames) + " animation frames of " + grouped(mesh.nodes) + " nodes",
                       e.frames * (mesh.nodes * kFloat + mesh.droppers + kDouble)}); // + a slack byte per dropper

    const double pantographs = static_cast<double>(model.train.pantographs.size());
    const double perLayer = 5.0 + mesh.contactWires; // position, force, head, lateral, momentum, per wire
    e.parts.push_back({d.timeStep ? "/dynamics/time_step_s" : "/dynamics/courant",
                       scientific(steps) + " time steps of pantograph histories",
                       (steps + 1.0) * pantographs * perLayer * kDouble});

    if (pantographs > 0.0) {
        e.analysisSamples = samplesOver(d.duration, model.analysis.sampleRate);
        const double signals = perLayer + static_cast<double>(model.analysis.filters.size());
        e.parts.push_back({"/analysis/sample_rate_Hz",
                           scientific(e.analysisSamples) + " contact-force samples",
                           e.analysisSamples * (kDouble + pantographs * signals * (kDouble + kCsvNumber))});
    }
}

} // namespace

const WorkEstimate::Part& WorkEstimate::largestPart() const {
    return *std::max_element(parts.begin(), parts.end(),
                             [](const Part& a, const Part& b) { return a.bytes < b.bytes; });
}

WorkEstimate estimateWork(const Model& model, bool withDynamics) {
    WorkEstimate e;
    const MeshSize mesh = estimateMeshSize(model);
    const bool vertical = withDynamics && model.dynamics.enabled && model.dynamics.plane == Plane::Vertical;
    const bool transverse = withDynamics && model.dynamics.enabled &&
                            model.dynamics.formulation == Formulation::Transverse;
    const double dofsPerNode = (vertical ? 2.0 : 3.0) - (transverse ? 1.0 : 0.0);
    e.nodes = mesh.nodes;
    e.dofs = 3.0 * std::max(0.0, mesh.nodes - mesh.fixedNodes); // the statics are always 3D
    // Nodes are numbered along the track: a segment couples over the nodes of the other wires
    // beside it, a bending stencil (three nodes) over twice as many.
    e.bandwidth = 3.0 * (2.0 * std::max(1, mesh.parallelWires) + 1.0) - 1.0;
    const double band = e.dofs * (e.bandwidth + 1.0) * kDouble;
    // the tangent and its factor, the mesh and the static results
    e.parts.push_back({"/discretization/max_element_length_m", grouped(mesh.nodes) + " mesh nodes",
                       2.0 * band + kVectorsPerDof * kDouble * e.dofs + kBytesPerNode * mesh.nodes});
    if (withDynamics && model.dynamics.enabled) {
        e.dofs = dofsPerNode * std::max(0.0, mesh.nodes - mesh.fixedNodes);
        e.bandwidth = dofsPerNode * (2.0 * std::max(1, mesh.parallelWires) + 1.0) - 1.0;
        addDynamics(model, mesh, e);
    }
    for (const WorkEstimate::Part& part : e.parts) {
        e.bytes += part.bytes;
    }
    return e;
}

double physicalMemoryBytes() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long pageSize = ::sysconf(_SC_PAGESIZE);
    return pages > 0 && pageSize > 0 ? static_cast<double>(pages) * static_cast<double>(pageSize) : 0.0;
}

double memoryLimitBytes(bool allowLarge) {
    const double physical = physicalMemoryBytes();
    if (physical <= 0.0) {
        return allowLarge ? 4.0 * kDefaultLimit : kDefaultLimit;
    }
    return allowLarge ? kLargeFraction * physical : std::min(kDefaultLimit, 0.5 * physical);
}

void checkWork(const WorkEstimate& estimate, bool allowLarge) {
    const double limit = memoryLimitBytes(allowLarge);
    if (estimate.bytes <= limit) {
        return;
    }
    const WorkEstimate::Part& part = estimate.largestPart();
    std::string problem = "the job would need about " + formatBytes(estimate.bytes) + " of memory (" +
                          formatBytes(part.bytes) + " for " + part.what + "), more than the limit of " +
                          formatBytes(limit);
    if (allowLarge) {
        problem += " (80 % of this machine's memory)";
    } else {
        problem += " for one job (--allow-large lifts it to 80 % of this machine's " +
                   formatBytes(physicalMemoryBytes()) + ")";
    }
    throw ModelError(part.key, problem);
}

std::string formatBytes(double bytes) {
    const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB"};
    std::size_t unit = 0;
    while (bytes >= 1000.0 && unit + 1 < std::size(units)) {
        bytes /= 1000.0;
        ++unit;
    }
    char buffer[32];
    if (bytes >= 1000.0) {
        std::snprintf(buffer, sizeof buffer, "%.3g %s", bytes, units[unit]);
    } else {
        std::snprintf(buffer, sizeof buffer, bytes < 10.0 && unit > 0 ? "%.1f %s" : "%.0f %s", bytes,
                      units[unit]);
    }
    return buffer;
}

std::string describeWork(const WorkEstimate& estimate) {
    std::string text = grouped(estimate.dofs) + " DOFs";
    if (estimate.dynamics) {
        text += ", " + grouped(static_cast<double>(estimate.steps)) + " steps";
    }
    return text + ", about " + formatBytes(estimate.bytes);
}

} // namespace catenary
