// readResultFolder: the output contract read back as hostile input (docs/output-format.md,
// "Reading a result folder"): every file bounded before it is read, every key typed, every
// number finite, the files' sizes and rows those summary.json lists, model.json of the run.
#include "run/ResultReader.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "run/Job.h"
#include "run/ResultJson.h"
#include "util/CsvReader.h"
#include "util/NumberText.h"
#include "util/Units.h"

#include <charconv>
#include <cmath>
#include <limits>

namespace catenary {

namespace fs = std::filesystem;
using json::Json;
using json::Node;
using json::ObjectReader;

namespace {

[[noreturn]] void refuse(const fs::path& file, const std::string& problem) {
    throw IoError(file.string() + ": " + problem);
}

// A finite number in a CSV field; an empty field only where `emptyAllowed` (NaN then).
double finiteField(const std::string& field, const fs::path& file, std::size_t row, std::string_view column,
                   bool emptyAllowed = false) {
    const std::string where = "row " + std::to_string(row + 1) + ", column " + std::string(column) + ": ";
    if (field.empty()) {
        if (!emptyAllowed) {
            refuse(file, where + "empty field (a number is needed)");
        }
        return std::numeric_limits<double>::quiet_NaN();
    }
    double v = 0.0;
    const auto res = std::from_chars(field.data(), field.data() + field.size(), v);
    if (res.ec == std::errc::result_out_of_range) {
        refuse(file, where + json::inQuotes(field) + " is out of the range of a double");
    }
    if (res.ec != std::errc() || res.ptr != field.data() + field.size()) {
        refuse(file, where + json::inQuotes(field) + " is not a number");
    }
    if (!std::isfinite(v)) {
        refuse(file, where + json::inQuotes(field) + " is not finite");
    }
    return v;
}

// summary.json "files": the size (and for a CSV the data rows) of each file as written. The rows
// of the CSV files and the bytes of dynamics.bin are checked (a user may edit model.json).
struct FileSizes {
    const Json* files = nullptr; // absent in folders written before it
};

void checkSize(const FileSizes& sizes, const fs::path& file, std::size_t bytes) {
    if (!sizes.files || !sizes.files->contains(file.filename().string())) {
        return;
    }
    const std::string key = "/files/" + file.filename().string();
    const std::int64_t expected = readingFile(file.parent_path() / "summary.json", [&] {
        return wholeNumber(ObjectReader(Node(sizes.files->at(file.filename().string()), key)).require("bytes"), 0,
                           std::numeric_limits<std::int64_t>::max());
    });
    if (static_cast<std::int64_t>(bytes) != expected) {
        refuse(file, "the file has " + std::to_string(bytes) + " bytes, summary.json (" + key + ") says " +
                         std::to_string(expected) + ": truncated or changed since it was written");
    }
}

void checkRows(const FileSizes& sizes, const fs::path& file, std::size_t rows) {
    if (!sizes.files || !sizes.files->contains(file.filename().string())) {
        return;
    }
    const std::string key = "/files/" + file.filename().string();
    const ObjectReader entry(Node(sizes.files->at(file.filename().string()), key));
    const std::int64_t expected = readingFile(file.parent_path() / "summary.json", [&] {
        return wholeNumber(entry.require("rows"), 0, std::numeric_limits<std::int64_t>::max());
    });
    if (static_cast<std::int64_t>(rows) != expected) {
        refuse(file, std::to_string(rows) + " rows, summary.json (" + key + ") says " + std::to_string(expected) +
                         ": the file was cut or changed");
    }
}

CsvTable readCsv(const fs::path& dir, const char* name, const FileSizes& sizes) {
    const fs::path file = dir / name;
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(file, ec))) {
        throw IoError("not a complete result folder: " + dir.string() + " has no " + name);
    }
    CsvTable t = parseCsv(readResultFile(file), file.string());
    checkRows(sizes, file, t.rows.size()); // a file cut at a row boundary parses: the count tells
    return t;
}

std::size_t requireColumn(const CsvTable& t, const std::string& name, const fs::path& file) {
    const int c = t.column(name);
    if (c < 0) {
        refuse(file, "no column " + json::inQuotes(name));
    }
    return static_cast<std::size_t>(c);
}

void readContact(const fs::path& dir, const FileSizes& sizes, RunRecord& record) {
    const CsvTable t = readCsv(dir, "contact.csv", sizes);
    const fs::path file = dir / "contact.csv";
    for (RunPantograph& p : record.pantographs) {
        const std::size_t cx = requireColumn(t, p.name + ".x", file);
        const std::size_t craw = requireColumn(t, p.name + ".F_raw", file);
        const std::size_t cf = requireColumn(t, p.name + ".F_filtered", file);
        p.position.reserve(t.rows.size());
        p.rawForce.reserve(t.rows.size());
        p.filteredForce.reserve(t.rows.size());
        for (std::size_t r = 0; r < t.rows.size(); ++r) {
            const auto& row = t.rows[r];
            p.position.push_back(finiteField(row[cx], file, r, t.header[cx]));
            p.rawForce.push_back(finiteField(row[craw], file, r, t.header[craw]));
            p.filteredForce.push_back(finiteField(row[cf], file, r, t.header[cf]));
        }
    }
}

void readUplift(const fs::path& dir, const FileSizes& sizes, RunRecord& record) {
    const CsvTable t = readCsv(dir, "uplift.csv", sizes);
    const fs::path file = dir / "uplift.csv";
    const std::size_t cs = requireColumn(t, "section", file), cn = requireColumn(t, "support", file);
    const std::size_t cx = requireColumn(t, "x", file), cw = requireColumn(t, "wire", file);
    const std::size_t cu = requireColumn(t, "max_uplift_mm", file);
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const auto& row = t.rows[r];
        RunUplift u;
        u.section = row[cs];
        u.wire = row[cw];
        const double support = finiteField(row[cn], file, r, "support");
        if (support != std::floor(support) || support < 1 || support > 1e9) {
            refuse(file, "row " + std::to_string(r + 1) + ", column support: " + json::inQuotes(row[cn]) +
                             " is not a support number (1, 2, ...)");
        }
        u.support = static_cast<int>(support);
        u.x = finiteField(row[cx], file, r, "x");
        u.maxUplift = 1e-3 * finiteField(row[cu], file, r, "max_uplift_mm");
        record.uplift.push_back(std::move(u));
    }
}

void readEnvelope(const fs::path& dir, const FileSizes& sizes, RunRecord& record) {
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(dir / "uplift_envelope.csv", ec))) {
        return;
    }
    const CsvTable t = readCsv(dir, "uplift_envelope.csv", sizes);
    const fs::path file = dir / "uplift_envelope.csv";
    const std::size_t cw = requireColumn(t, "wire", file), cx = requireColumn(t, "x", file);
    const std::size_t cmax = requireColumn(t, "max_uz_m", file), cmin = requireColumn(t, "min_uz_m", file);
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const auto& row = t.rows[r];
        record.envelope.push_back({row[cw], finiteField(row[cx], file, r, "x"),
                                   finiteField(row[cmax], file, r, "max_uz_m"),
                                   finiteField(row[cmin], file, r, "min_uz_m")});
    }
    record.hasEnvelope = true;
}

void readStaticNodes(const fs::path& dir, const FileSizes& sizes, RunRecord& record) {
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(dir / "static_nodes.csv", ec))) {
        return;
    }
    const CsvTable t = readCsv(dir, "static_nodes.csv", sizes);
    const fs::path file = dir / "static_nodes.csv";
    const std::size_t cw = requireColumn(t, "wire", file), cx = requireColumn(t, "x", file);
    const std::size_t cy = requireColumn(t, "y", file), cz = requireColumn(t, "z", file);
    record.staticNodes.reserve(t.rows.size());
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const auto& row = t.rows[r];
        record.staticNodes.push_back({row[cw], finiteField(row[cx], file, r, "x"), finiteField(row[cy], file, r, "y"),
                                      finiteField(row[cz], file, r, "z")});
    }
}

// dynamics.bin: its presence and size here; run/ResultReopen reads it against the mesh.
void checkDynamicsFile(const fs::path& dir, const FileSizes& sizes, RunRecord& record) {
    const fs::path file = dir / "dynamics.bin";
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(file, ec))) {
        if (sizes.files && sizes.files->contains("dynamics.bin")) {
            throw IoError("not a complete result folder: " + dir.string() +
                          " has no dynamics.bin, which summary.json lists (/files/dynamics.bin)");
        }
        return;
    }
    const fs::file_status status = fs::status(file, ec);
    if (ec || !fs::is_regular_file(status)) {
        throw IoError("cannot read result file '" + file.string() + "': " +
                      (ec ? ec.message() : std::string("not a regular file")));
    }
    checkSize(sizes, file, static_cast<std::size_t>(fs::file_size(file, ec)));
    record.hasDynamicsFile = true;
}

void checkFormat(const ObjectReader& s, const fs::path& file) {
    const auto format = s.find("format");
    if (!format) {
        return; // folders written before it: format 1
    }
    const std::int64_t f = wholeNumber(*format, 1, std::numeric_limits<int>::max());
    if (f > kResultFormat) {
        std::string version = "a newer version";
        if (const auto program = s.find("program"); program && program->json().is_object() &&
                                                    program->json().contains("version")) {
            version = "version " + json::inQuotes(program->json()["version"].dump());
        }
        refuse(file, "result format " + std::to_string(f) + " (written by " + version +
                         ") is newer than this version reads (" + std::to_string(kResultFormat) + ")");
    }
}

double number(const ObjectReader& o, std::string_view key) { return o.require(key).number(json::kAnyValue); }

RunPantograph pantographOf(const Node& n) {
    const ObjectReader p(n);
    RunPantograph rp;
    rp.name = p.require("name").string();
    rp.mean = number(p, "mean_N");
    rp.std = p.require("std_N").number({0.0});
    rp.statMax = number(p, "stat_max_N");
    rp.statMin = number(p, "stat_min_N");
    rp.max = number(p, "max_N");
    rp.min = number(p, "min_N");
    rp.contactLossPercent = p.require("contact_loss_percent").number({0.0, 100.0});
    rp.contactLosses = static_cast<int>(wholeNumber(p.require("contact_losses"), 0, std::numeric_limits<int>::max()));
    rp.samples = wholeNumber(p.require("samples"), 0, std::numeric_limits<std::int64_t>::max());
    rp.from = number(p, "analysis_from_m");
    rp.to = number(p, "analysis_to_m");
    return rp;
}

// The typed part of summary.json a record needs; IoError "FILE: /key: problem" otherwise.
void readSummaryKeys(const Json& summary, const fs::path& file, RunRecord& record, FileSizes& sizes) {
    readingFile(file, [&] {
        const ObjectReader s(Node(summary, ""));
        (void)ObjectReader(s.require("static")); // the summary of a run has it, always
        checkFormat(s, file);
        if (const auto model = s.find("model")) {
            record.modelName = model->string();
        }
        record.dynamic = s.find("run").has_value();
        if (const auto files = s.find("files")) {
            (void)ObjectReader(*files);
            sizes.files = &files->json();
        }
        if (const auto pantographs = s.find("pantographs")) {
            for (const Node& p : pantographs->items()) {
                record.pantographs.push_back(pantographOf(p));
            }
            record.maxUpliftAtSupports = 1e-3 * s.require("max_uplift_at_supports_mm").number(json::kAnyValue);
            if (const auto train = s.find("train")) { // older folders: none
                record.speed = metresPerSecondFromKmPerHour(ObjectReader(*train).require("speed_km_h").number({0.0}));
            }
        }
        if (const auto warnings = s.find("warnings")) {
            for (const Node& w : warnings->items()) {
                const ObjectReader o(w);
                record.warnings.push_back({o.require("key").string(), o.require("message").string()});
            }
        }
        return 0;
    });
}

Json readSummary(const fs::path& dir, FileSizes& sizes, RunRecord& record) {
    const fs::path file = dir / "summary.json";
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(file, ec))) {
        throw IoError("not a result folder: " + dir.string() + " has no summary.json");
    }
    Json summary = parseResultJson(readResultFile(file), file);
    if (!summary.is_object() || !summary.contains("static")) {
        refuse(file, "not the summary of a run (no \"static\")");
    }
    readSummaryKeys(summary, file, record, sizes);
    return summary;
}

// model.json must be the model of these results: its name, train speed and pantographs.
void checkModelMatches(const Model& model, const RunRecord& record, const fs::path& file) {
    const auto mismatch = [&](const std::string& what) {
        refuse(file, "not the model of these results: " + what);
    };
    if (model.name != record.modelName) {
        mismatch("its name is " + json::inQuotes(model.name) + ", summary.json says " + json::inQuotes(record.modelName));
    }
    if (record.pantographs.empty()) {
        return;
    }
    if (record.speed && std::abs(model.train.speed - *record.speed) > 1e-9 * std::max(1.0, *record.speed)) {
        mismatch("its train speed is " + formatNumber(kmPerHourFromMetresPerSecond(model.train.speed)) +
                 " km/h, summary.json says " + formatNumber(kmPerHourFromMetresPerSecond(*record.speed)) + " km/h");
    }
    std::string names, summaryNames;
    for (const auto& p : model.train.pantographs) {
        names += (names.empty() ? "" : ", ") + json::inQuotes(p.name);
    }
    for (const RunPantograph& p : record.pantographs) {
        summaryNames += (summaryNames.empty() ? "" : ", ") + json::inQuotes(p.name);
    }
    if (names != summaryNames) {
        mismatch("its pantographs are " + names + ", summary.json has " + summaryNames);
    }
}

void readModel(const fs::path& dir, RunRecord& record) {
    const fs::path file = dir / "model.json";
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(file, ec))) {
        return; // written before model.json existed
    }
    const std::string text = readResultFile(file);
    try {
        record.model = parseModel(text, dir); // a survey file beside it is read from the folder
    } catch (const ModelError& e) {
        throw IoError("the model of the results folder " + dir.string() + " (model.json) is damaged: " + e.what());
    }
    checkModelMatches(*record.model, record, file);
}

} // namespace

void checkResultFolderPath(const fs::path& dir) {
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    if (ec && ec != std::errc::no_such_file_or_directory) {
        const bool loop = ec == std::errc::too_many_symbolic_link_levels;
        throw IoError("not a result folder: the folder " + dir.string() + " cannot be opened: " +
                      (loop ? std::string("it is a symbolic link that leads back to itself") : ec.message()));
    }
    if (!fs::is_directory(status)) {
        throw IoError("not a result folder: " + dir.string() + (fs::exists(status) ? " is not a folder" : " does not exist"));
    }
}

RunRecord readResultFolder(const fs::path& dir) {
    checkResultFolderPath(dir);
    RunRecord record;
    FileSizes sizes;
    const Json summary = readSummary(dir, sizes, record);
    record.folder = fs::absolute(dir).lexically_normal().string();
    std::string folderName = fs::absolute(dir).lexically_normal().filename().string();
    if (folderName.empty()) { // "out/" names the folder "out"
        folderName = fs::absolute(dir).lexically_normal().parent_path().filename().string();
    }
    record.label = folderName;
    record.name = record.modelName.empty() ? folderName : record.modelName + " (" + folderName + ")";
    readModel(dir, record);
    if (!record.pantographs.empty()) {
        readContact(dir, sizes, record);
        readUplift(dir, sizes, record);
    }
    if (record.dynamic) {
        readEnvelope(dir, sizes, record);
        checkDynamicsFile(dir, sizes, record);
    }
    readStaticNodes(dir, sizes, record);
    return record;
}

RunRecord makeRunRecord(const Model& model, const JobResult& result, const std::string& label) {
    RunRecord record;
    record.label = label;
    record.name = model.name.empty() ? label : model.name + " (" + label + ")";
    record.modelName = model.name;
    record.model = model;
    record.speed = model.train.speed;
    record.dynamic = result.dynamics.has_value();
    record.warnings = result.warnings;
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
