// reopenResultFolder: a JobResult rebuilt from a results folder without running the dynamics.
#include "run/ResultReopen.h"

#include "io/ModelError.h"
#include "run/DynamicsFile.h"
#include "util/NumberText.h"

#include <algorithm>
#include <cmath>

namespace catenary {

namespace fs = std::filesystem;

namespace {

// The recomputed static state must be the saved one (static_nodes.csv, every digit written).
void checkStaticNodes(const JobResult& r, const RunRecord& record, const fs::path& dir) {
    const fs::path file = dir / "static_nodes.csv";
    std::size_t row = 0;
    for (const MeshWire& w : r.mesh.wires) {
        for (int n : w.nodes) {
            if (row >= record.staticNodes.size()) {
                throw IoError(file.string() + ": " + std::to_string(record.staticNodes.size()) +
                              " nodes, the mesh of model.json has more: not the static state of this model");
            }
            const RunNode& saved = record.staticNodes[row++];
            const auto& p = r.statics.positions[static_cast<std::size_t>(n)];
            const double d = std::max({std::abs(p.x() - saved.x), std::abs(p.y() - saved.y), std::abs(p.z() - saved.z)});
            if (saved.wire != w.name || d > kStaticNodeTolerance_m) {
                throw IoError(file.string() + ": row " + std::to_string(row) + " (wire " + saved.wire +
                              "): the static state computed again from model.json " +
                              (saved.wire != w.name ? "has wire " + w.name + " there"
                                                    : "differs by " + formatNumber(d) + " m") +
                              ", more than " + formatNumber(kStaticNodeTolerance_m) +
                              " m: the folder was changed or written by another version; run the model again");
            }
        }
    }
    if (row != record.staticNodes.size()) {
        throw IoError(file.string() + ": " + std::to_string(record.staticNodes.size()) + " nodes, the mesh of model.json has " +
                      std::to_string(row) + ": not the static state of this model");
    }
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

// The contact analysis of the saved histories must give the statistics summary.json holds.
void checkStatistics(const post::ContactAnalysis& c, const RunRecord& record, const fs::path& dir) {
    if (c.pantographs.size() != record.pantographs.size()) {
        throw IoError((dir / kDynamicsFileName).string() + ": " + std::to_string(c.pantographs.size()) +
                      " pantographs, summary.json has " + std::to_string(record.pantographs.size()));
    }
    for (std::size_t i = 0; i < c.pantographs.size(); ++i) {
        const post::ForceStatistics& s = c.pantographs[i].statistics;
        const RunPantograph& p = record.pantographs[i];
        const std::pair<const char*, std::pair<double, double>> values[] = {
            {"mean_N", {s.mean, p.mean}}, {"std_N", {s.std, p.std}}, {"max_N", {s.max, p.max}}, {"min_N", {s.min, p.min}}};
        for (const auto& [key, v] : values) {
            if (!same(v.first, v.second)) {
                throw IoError((dir / kDynamicsFileName).string() + ": the pantograph histories give " + key + " " +
                              formatNumber(v.first) + " for " + p.name + ", summary.json /pantographs/" +
                              std::to_string(i) + "/" + key + " says " + formatNumber(v.second) +
                              ": the files are not of the same run");
            }
        }
    }
}

} // namespace

ReopenedFolder reopenResultFolder(const fs::path& dir, ProgressObserver* observer, std::stop_token stop) {
    ReopenedFolder out;
    out.record = readResultFolder(dir);
    const RunRecord& record = out.record;
    if (!record.model) {
        out.missing.push_back("model.json (the folder was written by an earlier version): only the Compare tab "
                              "shows it; open its model and use File > Compare with results folder");
        return out;
    }
    const Model& model = *record.model;
    auto result = std::make_shared<JobResult>(runJob(model, false, observer, stop)); // mesh, statics, elasticity
    if (record.staticNodes.empty()) {
        out.missing.push_back("static_nodes.csv: the recomputed static state is not checked against the saved one");
    } else {
        checkStaticNodes(*result, record, dir);
    }
    if (record.dynamic) {
        if (!record.hasDynamicsFile) {
            out.missing.push_back(std::string(kDynamicsFileName) +
                                  " (written by an earlier version): the contact force, the statistics, the "
                                  "assessment and the animation need the run again (Run > Run); the Compare tab "
                                  "shows the saved contact force");
        } else {
            const fs::path file = dir / kDynamicsFileName;
            result->dynamics = readDynamicsFile(file, {result->mesh.nodes.size(), result->mesh.droppers.size()});
            if (!result->dynamics->pantographs.empty()) {
                result->contact = post::analyseContact(model, *result->dynamics);
                checkStatistics(*result->contact, record, dir);
            }
        }
    }
    result->warnings = record.warnings; // as the run reported them
    out.result = std::move(result);
    return out;
}

} // namespace catenary
