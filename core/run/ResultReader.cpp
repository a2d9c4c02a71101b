// readResultFolder: the output contract read back (docs/output-format.md).
#include "run/ResultReader.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "run/Job.h"
#include "util/CsvReader.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace catenary {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string readText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw IoError("cannot read " + file.string());
    }
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

double number(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

CsvTable readCsv(const fs::path& dir, const char* name) {
    const fs::path file = dir / name;
    if (!fs::is_regular_file(file)) {
        throw IoError("not a complete result folder: " + dir.string() + " has no " + name);
    }
    return parseCsv(readText(file), file.string());
}

int requireColumn(const CsvTable& t, const std::string& name, const fs::path& file) {
    const int c = t.column(name);
    if (c < 0) {
        throw IoError(file.string() + ": no column '" + name + "'");
    }
    return c;
}

void readContact(const fs::path& dir, RunRecord& record) {
    const CsvTable t = readCsv(dir, "contact.csv");
    const fs::path file = dir / "contact.csv";
    for (RunPantograph& p : record.pantographs) {
        const int cx = requireColumn(t, p.name + ".x", file);
        const int craw = requireColumn(t, p.name + ".F_raw", file);
        const int cf = requireColumn(t, p.name + ".F_filtered", file);
        p.position.reserve(t.rows.size());
        p.rawForce.reserve(t.rows.size());
        p.filteredForce.reserve(t.rows.size());
        for (std::size_t r = 0; r < t.rows.size(); ++r) {
            const auto& row = t.rows[r];
            p.position.push_back(csvNumber(row[static_cast<std::size_t>(cx)], file.string(), r, t.header[cx]));
            p.rawForce.push_back(csvNumber(row[static_cast<std::size_t>(craw)], file.string(), r, t.header[craw]));
            p.filteredForce.push_back(csvNumber(row[static_cast<std::size_t>(cf)], file.string(), r, t.header[cf]));
        }
    }
}

void readUplift(const fs::path& dir, RunRecord& record) {
    const CsvTable t = readCsv(dir, "uplift.csv");
    const fs::path file = dir / "uplift.csv";
    const int cs = requireColumn(t, "section", file), cn = requireColumn(t, "support", file);
    const int cx = requireColumn(t, "x", file), cw = requireColumn(t, "wire", file);
    const int cu = requireColumn(t, "max_uplift_mm", file);
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const auto& row = t.rows[r];
        RunUplift u;
        u.section = row[static_cast<std::size_t>(cs)];
        u.wire = row[static_cast<std::size_t>(cw)];
        u.support = static_cast<int>(csvNumber(row[static_cast<std::size_t>(cn)], file.string(), r, "support"));
        u.x = csvNumber(row[static_cast<std::size_t>(cx)], file.string(), r, "x");
        u.maxUplift = 1e-3 * csvNumber(row[static_cast<std::size_t>(cu)], file.string(), r, "max_uplift_mm");
        record.uplift.push_back(std::move(u));
    }
}

void readEnvelope(const fs::path& dir, RunRecord& record) {
    if (!fs::exists(dir / "uplift_envelope.csv")) {
        return;
    }
    const CsvTable t = readCsv(dir, "uplift_envelope.csv");
    const fs::path file = dir / "uplift_envelope.csv";
    const int cw = requireColumn(t, "wire", file), cx = requireColumn(t, "x", file);
    const int cmax = requireColumn(t, "max_uz_m", file), cmin = requireColumn(t, "min_uz_m", file);
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const auto& row = t.rows[r];
        record.envelope.push_back({row[static_cast<std::size_t>(cw)],
                                   csvNumber(row[static_cast<std::size_t>(cx)], file.string(), r, "x"),
                                   csvNumber(row[static_cast<std::size_t>(cmax)], file.string(), r, "max_uz_m"),
                                   csvNumber(row[static_cast<std::size_t>(cmin)], file.string(), r, "min_uz_m")});
    }
    record.hasEnvelope = true;
}

json readSummary(const fs::path& dir) {
    const fs::path file = dir / "summary.json";
    if (!fs::is_regular_file(file)) {
        throw IoError("not a result folder: " + dir.string() + " has no summary.json");
    }
    json summary;
    try {
        summary = json::parse(readText(file));
    } catch (const json::exception& e) {
        throw IoError(file.string() + ": not valid JSON (" + e.what() + ")");
    }
    if (!summary.is_object() || !summary.contains("static")) {
        throw IoError(file.string() + ": not the summary of a run (no \"static\")");
    }
    const int format = summary.contains("format") && summary["format"].is_number_integer()
                           ? summary["format"].get<int>() : 1;
    if (format > kResultFormat) {
        std::string version = "a newer version";
        if (summary.contains("program") && summary["program"].contains("version")) {
            version = "version " + summary["program"]["version"].dump();
        }
        throw IoError(file.string() + ": result format " + std::to_string(format) + " (written by " + version +
                      ") is newer than this version reads (" + std::to_string(kResultFormat) + ")");
    }
    return summary;
}

} // namespace

RunRecord readResultFolder(const fs::path& dir) {
    if (!fs::is_directory(dir)) {
        throw IoError("not a result folder: " + dir.string() + (fs::exists(dir) ? " is not a folder" : " does not exist"));
    }
    const json summary = readSummary(dir);
    RunRecord record;
    record.folder = fs::absolute(dir).lexically_normal().string();
    record.modelName = summary.value("model", std::string());
    const std::string folderName = fs::absolute(dir).lexically_normal().filename().string();
    record.label = folderName;
    record.name = record.modelName.empty() ? folderName : record.modelName + " (" + folderName + ")";
    record.dynamic = summary.contains("run");
    if (fs::exists(dir / "model.json")) {
        record.model = parseModel(readText(dir / "model.json"));
    }
    if (summary.contains("pantographs") && summary["pantographs"].is_array()) {
        for (const json& p : summary["pantographs"]) {
            RunPantograph rp;
            rp.name = p.value("name", std::string());
            rp.mean = number(p, "mean_N");
            rp.std = number(p, "std_N");
            rp.statMax = number(p, "stat_max_N");
            rp.statMin = number(p, "stat_min_N");
            rp.max = number(p, "max_N");
            rp.min = number(p, "min_N");
            rp.contactLossPercent = number(p, "contact_loss_percent");
            rp.contactLosses = static_cast<int>(number(p, "contact_losses"));
            rp.samples = static_cast<long long>(number(p, "samples"));
            rp.from = number(p, "analysis_from_m");
            rp.to = number(p, "analysis_to_m");
            record.pantographs.push_back(std::move(rp));
        }
        record.maxUpliftAtSupports = 1e-3 * number(summary, "max_uplift_at_supports_mm");
        readContact(dir, record);
        readUplift(dir, record);
        readEnvelope(dir, record);
    }
    return record;
}

RunRecord makeRunRecord(const Model& model, const JobResult& result, const std::string& label) {
    RunRecord record;
    record.label = label;
    record.name = model.name.empty() ? label : model.name + " (" + label + ")";
    record.modelName = model.name;
    record.model = model;
    record.dynamic = result.dynamics.has_value();
    if (!result.contact) {
        return record;
    }
    const post::ContactAnalysis& c = *result.contact;
    for (const post::PantographAnalysis& p : c.pantographs) {
        RunPantograph rp;
        rp.name = p.name;
        const post::ForceStatistics& s = p.statistics;
        rp.mean = s.mean;
        rp.std = s.std;
        rp.statMax = s.statMax;
        rp.statMin = s.statMin;
        rp.max = s.max;
        rp.min = s.min;
        rp.contactLossPercent = p.contactLossPercent;
        rp.contactLosses = p.contactLosses;
        rp.samples = static_cast<long long>(s.samples);
        rp.from = p.from;
        rp.to = p.to;
        rp.position = p.position;
        rp.rawForce = p.rawForce;
        rp.filteredForce = p.bands.empty() ? p.meanForce : p.bands.front().force;
        record.pantographs.push_back(std::move(rp));
    }
    for (const SupportUplift& u : c.supportUplift) {
        record.uplift.push_back({u.section, u.wire, u.support + 1, u.x, u.maxUplift});
    }
    record.maxUpliftAtSupports = c.maxUpliftAtSupports;
    return record;
}

} // namespace catenary
