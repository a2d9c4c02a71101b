#pragma once
// The subcommands of catenary-cli. Each returns the process exit code.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace catenary::cli {

struct RunOptions {
    std::string model;
    std::string outDir;
    bool quiet = false;
    bool allowLarge = false; // lifts the memory limit of one job to 80 % of the machine
    std::optional<double> accuracy; // sets discretization.accuracy
    bool errorEstimate = false;     // a second, coarser solution estimates the statistics' error
};

// What the command is doing ("reading the model", "the dynamic run", ...), for the message of
// an unexpected failure.
const std::string& currentPhase();
void setPhase(std::string phase);

int runCommand(const RunOptions& options, bool withDynamics);

// Bundled data (ranges/, samples/): $CATENARY_DATA_DIR, <prefix>/share/catenary-studio next to the
// executable, or the source tree. Empty when not found.
std::filesystem::path bundledData(const std::string& relative);

// Creates the output folder when it is missing and checks that files can be written in it, so
// that a bad --out fails at once and not after the computation. An existing folder is reused.
// Throws IoError naming the folder and the reason. True when the folder holds the results of an
// earlier run (a summary.json).
bool prepareOutputFolder(const std::filesystem::path& dir);

// The same for an output file (the report's PDF): its folder must exist and be writable, and the
// file must not be a folder.
void checkOutputFile(const std::filesystem::path& file);

// A data file given by its path or as the name of a bundled one of `kind` ("ranges":
// "en50318-2002", "criteria": "en50367-design", looked up in <bundled data>/<kind>/); IoError
// naming the kind when neither exists.
std::filesystem::path dataFile(const std::string& kind, const std::string& nameOrFile);

struct ValidateOptions {
    RunOptions run;
    std::string ranges;   // ranges file, or the name of a bundled one ("en50318-2002")
    std::string caseName; // case of the ranges file; empty = chosen from the train speed
};

// Runs the model and assesses it against the ranges. Exit code 0 when every quantity is in
// range, 3 when some is not, 1 on error.
int validateCommand(const ValidateOptions& options);

struct AssessOptions {
    RunOptions run;
    std::string criteria;                  // criteria file, or the name of a bundled one ("en50367-design")
    std::string supply = "ac";             // "ac", "dc-3kv" or "dc-1.5kv" (the model has no such key)
    std::string variant;                   // for a supply whose limits conflict; empty = none chosen
    std::optional<double> upliftAllowance; // m, the designer's steady-arm uplift space
    bool upliftLimited = false;            // the uplift is limited mechanically
    // km/h, increasing: the speed ladder (study/SpeedLadder) up to the first failing speed
    // instead of one run at the model's speed.
    std::vector<double> speedsKmh;
};

// Runs the model and assesses the design against the criteria. Exit code 0 when no criterion
// fails (criteria not assessed are listed, they do not fail), 3 when some fails, 1 on error.
int assessCommand(const AssessOptions& options);

// Runs the seed paper's model problems 1-3 for the three schemes and both damping models and
// the refinement study; writes model-problems.md, model-problems.csv and the curves per case.
int modelProblemsCommand(const std::string& samplesDir, const std::string& outDir, bool quick);

struct SweepOptions {
    std::string study;  // study file (JSON, docs/user-guide.md "Parameter studies")
    std::string outDir;
    int jobs = 0;       // threads per process; 0 = the hardware concurrency (shared among local MPI ranks)
    bool quiet = false;
    std::string ranges = "en50318-2002"; // for the in-range shares of distribution.*; "none": no ranges
    bool rangesGiven = false;            // a missing bundled file is then an error, not a silent skip
    std::string caseName;                // case of the ranges; empty = the case of each train speed
    bool resume = false;                 // take finished cases from their records in outDir
    // Design criteria (file or bundled name) every case is judged against; empty: the study
    // file's "criteria", if any. The choice overrides the study file's when given.
    std::string criteria;
    std::optional<std::string> supply, variant;
    std::optional<double> upliftAllowance; // m
    bool upliftLimited = false;
};

// Runs every case of a parameter study (threads, and processes under mpirun); writes sweep.csv,
// sweep.json, sweep.md, sweep.svg, distribution.csv/json/md, sweep-study.json and case-NNN/.
// Exit code 0, 4 when some case failed, 1 on error.
int sweepCommand(const SweepOptions& options);

struct BenchOptions {
    std::string model;               // etalon file; empty = bundled samples/benchmark-ac-55m-320.json
    std::vector<int> spans{22};
    bool spansGiven = false;
    std::string plane = "3d";        // "3d", "vertical" or "both"
    double seconds = 1.0;            // s simulated per run
    bool scaling = false;            // 10, 22, 50, 100 spans
    double scalingSeconds = 0.25;    // s simulated per scaling run
    bool noBaseline = false;         // skip the sparse LDL^T run
    bool noSerial = false;           // skip the single-thread run
    bool noLumped = false;           // skip the lumped-mass run
    bool answer = false;             // the time-to-answer ladder on the whole etalon run
    int answerLevels = 5;            // levels of that ladder (finest: the etalon's own setting)
    std::optional<double> answerAccuracy; // with --answer: a row for the accuracy rule's choice
    std::string integrator;          // a named scheme instead of the etalon's ("trapezoidal", ...)
    std::string massMatrix;          // "consistent", "lumped" or "averaged" instead of the etalon's
    std::string outDir;
    std::string commandLine;         // recorded in bench.json/bench.md
};

// Measures the dynamic run of the etalon (band solver, single thread, sparse LDL^T baseline)
// and prints the table; writes bench.json and bench.md to outDir when given.
int benchCommand(const BenchOptions& options);

} // namespace catenary::cli
