#pragma once
// Reading a result folder back (the output contract, docs/output-format.md): the summary, the
// contact force and the uplift at supports, the uplift envelope when the folder has one, and the
// model it was computed from (model.json). A run held in memory (a JobResult) gives the same
// record, so that saved and fresh runs can be compared side by side.

#include "model/Model.h"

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

struct RunRecord {
    std::string label;     // short, for legends: the folder name, or what the caller named a run in memory
    std::string name;      // "model name (label)"
    std::string folder;    // the folder read, empty for a run held in memory
    std::string modelName; // summary.json "model"
    std::optional<Model> model; // from model.json (folders written before it: none)
    bool dynamic = false;  // the folder holds a dynamic run
    std::vector<RunPantograph> pantographs;
    std::vector<RunUplift> uplift;
    double maxUpliftAtSupports = 0.0; // m
    bool hasEnvelope = false;
    std::vector<RunEnvelopePoint> envelope; // uplift_envelope.csv, when the folder has it
};

// Throws IoError naming the problem: not a folder, a missing file (summary.json, and for a run
// with a train contact.csv and uplift.csv), a summary of a newer format, a truncated or malformed
// file; ModelError for an invalid model.json.
RunRecord readResultFolder(const std::filesystem::path& dir);

// The same record from a run in memory; `label` names it in legends ("run at 10:02:11").
RunRecord makeRunRecord(const Model& model, const JobResult& result, const std::string& label);

} // namespace catenary
