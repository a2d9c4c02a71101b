#pragma once
// Performance measurement of the dynamic run: the etalon case (benchmark-ac-55m-320) with a
// chosen span count, plane and simulated time, run with the band solver and compared in the same
// process with the sparse LDL^T baseline and with OpenMP-parallel band products. Used by `catenary-cli bench`.

#include "dynamics/TransientSolver.h"
#include "model/Model.h"

#include <filesystem>
#include <string>
#include <vector>

namespace catenary::bench {

// The etalon with `spans` spans of its first span length, the given plane and `seconds`
// simulated; the analysis section becomes the stretch the leading pantograph travels, the probes
// move to the middle spans. Throws catenary::Error when the train does not fit.
Model benchmarkCase(const Model& etalon, int spans, Plane plane, double seconds);

// OpenMP threads of the core (1 without OpenMP).
int threadCount();
void setThreadCount(int threads);
long peakMemoryKiB(); // getrusage ru_maxrss of the process

struct RunMeasurement {
    // "band" (the default: serial products, split solves on the threads their timing picks),
    // "band-1-thread", "band-lumped", "band-omp-N" (parallel products and solves), "sparse-ldlt"
    std::string label;
    int threads = 1;                 // OpenMP threads the run could use
    double twoThreadSolves = 0.0;    // share of the solves split over two threads
    double wallSeconds = 0.0;        // s, the time loop (TransientSolver::run)
    double cpuSeconds = 0.0;         // s, CPU time of the process during the time loop (all threads)
    double setupSeconds = 0.0;       // s, constructor: assembly and the first factorization
    PhaseTimes phases;               // s
    long peakMemoryKiB = 0;          // process peak after the run
    double contactMean = 0.0;        // N, leading pantograph over the whole run
    double contactStd = 0.0;         // N
    int factorizations = 0;
};

struct CaseMeasurement {
    std::string name;
    int spans = 0;
    std::string plane;               // "3d" or "vertical"
    int dofs = 0;
    int bandwidth = 0;
    int massBandwidth = 0;
    double productBytes = 0.0;       // B, K and M storage a product reads (the blocks' nonzero diagonals)
    int steps = 0;
    double timeStep = 0.0;           // s
    double simulated = 0.0;          // s
    double staticSeconds = 0.0;      // s, mesh and statics (not part of the runs)
    double bytesPerStep = 0.0;       // B, data a band step must stream at least (see stepTraffic)
    std::vector<RunMeasurement> runs; // runs[0] is the reference ("band", the default configuration)
};

struct BenchOptions {
    bool baseline = true;            // also the sparse LDL^T run
    bool serial = true;              // also a run with parallel products (when OpenMP has > 1 thread)
    bool lumped = true;              // also a run with the lumped (diagonal) mass matrix
    bool progress = true;            // one line per run on stderr
};

// Bytes one time step of the band path reads or writes at least: the bands of K and M once
// (right-hand side), the factor twice (forward and backward solve) and about 12 vectors of n
// doubles. Cache reuse across steps aside, this over the machine's streaming bandwidth is the
// floor of the time per step.
double stepTraffic(int dofs, int bandwidth, int massBandwidth);
// Sustained read bandwidth of one core, B/s: the best of a few sums over a 256 MiB buffer.
double streamReadBandwidth();

CaseMeasurement measureCase(const Model& model, int spans, const BenchOptions& options);

// Text table for the terminal, Markdown and JSON of a set of measurements.
std::string formatTable(const std::vector<CaseMeasurement>& cases);
std::string formatScaling(const std::vector<CaseMeasurement>& cases);
// Time per step against the floor stepTraffic / bandwidth.
std::string formatTraffic(const std::vector<CaseMeasurement>& cases, double bandwidth);
void writeReports(const std::vector<CaseMeasurement>& cases, const std::vector<CaseMeasurement>& scaling,
                  const std::string& command, const std::filesystem::path& dir, double bandwidth = 0.0);

} // namespace catenary::bench
