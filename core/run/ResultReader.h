#pragma once
// Reading a result folder back (the output contract, docs/output-format.md): the summary, the
// contact force and the uplift at supports, the uplift envelope when the folder has one, and the
// model it was computed from (model.json). A run held in memory (a JobResult) gives the same
// record, so that saved and fresh runs can be compared side by side.

#include "model/Model.h"
#include "run/Warnings.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace catenary {

struct JobResult;

// The newest summary.json format this reader understands ("format" in summary.json; absent: 1).
inline constexpr int kResultFormat = 1;

struct RunPantograph {
    std::string name;
    // Statistics over the analysis section on the first filter (summary.json "pantographs").
    double mean = 0.0, std = 0.0, statMax = 0.0, statMin = 0.0, max = 0.0, min = 0.0; // N
    double contactLossPercent = 0.0;
    int contactLosses = 0;
    long long samples = 0;
    double from = 0.0, to = 0.0; // m, the analysis section
    // contact.csv: the contact force over the pantograph's position.
    std::vector<double> position; // m
    std::vector<double> rawForce; // N
    std::vector<double> filteredForce; // N, first filter
};

struct RunUplift {
    std::string section, wire;
    int support = 0; // 1 = the first end, as in uplift.csv
    double x = 0.0;  // m
    double maxUplift = 0.0; // m
};

struct RunEnvelopePoint {
    std::string wire;
    double x = 0.0;                // m
    double maxUz = 0.0, minUz = 0.0; // m, from the static state
};

struct RunNode {
    std::string wire;
    double x = 0.0, y = 0.0, z = 0.0; // m, static position (static_nodes.csv)
};

struct RunRecord {
    std::string label;     // short, for legends: the folder name, or what the caller named a run in memory
    std::string name;      // "model name (label)"
    std::string folder;    // the folder read, empty for a run held in memory
    std::string modelName; // summary.json "model"
    std::optional<Model> model; // from model.json (folders written before it: none)
    std::optional<double> speed; // m/s, summary.json "train" (a run with a train)
    std::vector<RunWarning> warnings; // summary.json "warnings"
    bool dynamic = false;  // the folder holds a dynamic run
    std::vector<RunPantograph> pantographs;
    std::vector<RunUplift> uplift;
    double maxUpliftAtSupports = 0.0; // m
    bool hasEnvelope = false;
    std::vector<RunEnvelopePoint> envelope; // uplift_envelope.csv, when the folder has it
    std::vector<RunNode> staticNodes;      // static_nodes.csv, when the folder has it
    bool hasDynamicsFile = false;          // dynamics.bin is there (its size that of summary.json "files")
};

// Throws IoError naming the folder or the file and the key, row and column: not a folder (also a
// symbolic link loop), a missing file (summary.json, and for a run with a train contact.csv and
// uplift.csv), a file above its size limit (before it is read), a summary of a newer format or
// whose `format` is not an integer, a key of the wrong type, a number that is not finite, a file
// whose size or row count differs from summary.json "files" (cut or changed), a damaged
// model.json or one that is not the model of the results (name, train speed, pantographs).
RunRecord readResultFolder(const std::filesystem::path& dir);

// Throws the IoError of readResultFolder for a path that is not an existing folder.
void checkResultFolderPath(const std::filesystem::path& dir);

// The same record from a run in memory; `label` names it in legends ("run at 10:02:11").
RunRecord makeRunRecord(const Model& model, const JobResult& result, const std::string& label);

} // namespace catenary
