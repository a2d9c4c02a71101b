#pragma once
// What a job will cost, estimated from the model alone before any work: mesh size, DOFs, band
// width, time steps, stored samples and frames, and the memory they need. runJob refuses a
// job whose estimate exceeds the memory limit (docs/user-guide.md "Work estimate and limits");
// the CLI prints the estimate before a run and the GUI shows it next to Run.

#include "model/Model.h"

#include <cstdint>
#include <string>
#include <vector>

namespace catenary {

struct WorkEstimate {
    // One part of the memory, with the key that sets its size.
    struct Part {
        std::string key;  // JSON pointer, e.g. "/dynamics/output_rate_Hz"
        std::string what; // "3.0e+08 probe samples"
        double bytes = 0.0;
    };
    double nodes = 0.0;
    double dofs = 0.0;
    double bandwidth = 0.0;       // superdiagonals of the system matrices
    bool dynamics = false;        // the estimate includes the dynamic run
    double timeStep = 0.0;        // s
    std::int64_t steps = 0;       // time steps (0 without dynamics)
    double probeSamples = 0.0;    // rows of probes.csv
    double snapshotValues = 0.0;  // node values of all snapshots
    double frames = 0.0;          // animation frames (each holds every node)
    double analysisSamples = 0.0; // contact-force samples per pantograph
    double bytes = 0.0;           // total memory of the job
    std::vector<Part> parts;

    const Part& largestPart() const;
};

// Expects a validated model (validateModel); withDynamics as for runJob (and the model's
// dynamics enabled).
WorkEstimate estimateWork(const Model& model, bool withDynamics);

// Bytes of physical memory of this machine (sysconf), 0 if unknown.
double physicalMemoryBytes();
// The limit for one job: 2 GiB, or half the physical memory if that is less; allowLarge lifts
// it to 80 % of the physical memory.
double memoryLimitBytes(bool allowLarge);

// Throws ModelError naming the key of the largest part, the estimate and the limit when the
// estimate exceeds memoryLimitBytes(allowLarge).
void checkWork(const WorkEstimate& estimate, bool allowLarge);

// "45 120 DOFs, 31 680 steps, about 120 MB" (one line for the CLI and the GUI).
std::string describeWork(const WorkEstimate& estimate);
// "1.5 GB", "120 MB", "12 kB"
std::string formatBytes(double bytes);

} // namespace catenary
