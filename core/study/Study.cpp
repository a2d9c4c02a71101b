#include "study/Study.h"

#include "io/InputFile.h"
#include "io/JsonNode.h"
#include "io/JsonParse.h"
#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "run/Job.h"
#include "util/JsonText.h"
#include "util/NumberText.h"
#include "util/Progress.h"

#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

namespace catenary::study {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kMaxCases = 100000; // guards against a mistyped step or an absurd grid
constexpr double kRangeSlack = 1e-9;      // relative: "to" counts as reached despite rounding

using json::Node;
using json::ObjectReader;

std::string typeName(const Json& j) {
    return json::describeType(j);
}

// Study files name a missing key by its own pointer ("/parameters/0/range/to: missing key 'to'").
Node require(const ObjectReader& object, std::string_view key) {
    if (const std::optional<Node> node = object.find(key)) {
        return *node;
    }
    throw ModelError(json::child(object.path(), key), "missing key " + json::inQuotes(key));
}

double finiteNumber(const Node& node) {
    return node.number(json::kAnyValue); // "must be a finite number (got inf)"
}

ParameterValue valueOf(const Node& node) {
    const Json& j = node.json();
    if (!j.is_number() && !j.is_string() && !j.is_boolean()) {
        node.fail("expected a number, a string or a boolean (got " + typeName(j) + ")");
    }
    ParameterValue v;
    if (j.is_number()) {
        v.number = finiteNumber(node);
    }
    v.json = j.dump();
    return v;
}

// from, from + step, ... up to `to` (included when reached within rounding).
std::vector<ParameterValue> rangeValues(const Node& node) {
    const std::string& path = node.path();
    if (!node.json().is_object()) {
        node.fail("expected an object {\"from\", \"to\", \"step\"} (got " + typeName(node.json()) + ")");
    }
    const ObjectReader range(node);
    range.checkKeys({"from", "to", "step"});
    const double from = finiteNumber(require(range, "from"));
    const double to = finiteNumber(require(range, "to"));
    const double step = finiteNumber(require(range, "step"));
    if (step <= 0.0) {
        throw ModelError(path + "/step", "must be greater than 0 (got " + formatNumber(step) + ")");
    }
    if (to < from) {
        throw ModelError(path + "/to", "must not be less than from = " + formatNumber(from) + " (got " +
                                           formatNumber(to) + ")");
    }
    const double steps = (to - from) / step;
    if (steps + 1.0 > static_cast<double>(kMaxCases)) {
        throw ModelError(path + "/step", "gives more than " + std::to_string(kMaxCases) + " values");
    }
    const auto count = static_cast<std::size_t>(std::floor(steps * (1.0 + kRangeSlack) + kRangeSlack)) + 1;
    std::vector<ParameterValue> values;
    for (std::size_t i = 0; i < count; ++i) {
        // Multiplying (not accumulating) keeps 250 + 7 * 10 exact; 12 digits drop the rounding
        // of fractional steps (0.1 + 2 * 0.1 -> 0.3).
        double value = from + static_cast<double>(i) * step;
        std::array<char, 32> buffer{};
        const auto written = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                           std::chars_format::general, 12);
        std::from_chars(buffer.data(), written.ptr, value);
        values.push_back(ParameterValue{formatNumber(value), value});
    }
    return values;
}

std::string describeCase(const PreparedStudy& study, const StudyCase& c) {
    std::string text = "case " + std::to_string(c.number) + " (";
    for (std::size_t p = 0; p < study.spec.parameters.size(); ++p) {
        const ParameterSpec& param = study.spec.parameters[p];
        text += (p > 0 ? ", " : "") + param.path + " = " + param.values[c.valueIndex[p]].json;
    }
    return text + ")";
}

Json optionalNumber(std::optional<double> value) {
    return value && std::isfinite(*value) ? Json(*value) : Json(nullptr);
}

double numberOr(const Json& j, const char* key, double fallback) {
    const auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}

StudyMode modeOf(const Node& node) {
    const Json& j = node.json();
    const std::string mode = j.is_string() ? j.get<std::string>() : j.dump();
    if (mode == "grid") {
        return StudyMode::Grid;
    }
    if (mode == "zip") {
        return StudyMode::Zip;
    }
    node.fail("unknown value \"" + mode + "\" (expected \"grid\" or \"zip\")");
}

ParameterSpec readParameter(const Node& node, const std::vector<ParameterSpec>& earlier) {
    if (!node.json().is_object()) {
        node.fail("expected an object {\"path\", \"values\" or \"range\"} (got " + typeName(node.json()) + ")");
    }
    const ObjectReader p(node);
    p.checkKeys({"path", "values", "range"});
    ParameterSpec param;
    const Node pointer = require(p, "path");
    if (!pointer.json().is_string() || pointer.string().empty() || pointer.string().front() != '/') {
        pointer.fail("expected a JSON pointer into the model such as \"/train/speed_km_h\"");
    }
    param.path = pointer.string();
    for (const ParameterSpec& other : earlier) {
        if (other.path == param.path) {
            pointer.fail("\"" + param.path + "\" is already a parameter");
        }
    }
    const std::optional<Node> values = p.find("values");
    const std::optional<Node> range = p.find("range");
    if (values.has_value() == range.has_value()) {
        node.fail("needs exactly one of \"values\" and \"range\"");
    }
    if (values) {
        if (!values->json().is_array() || values->json().empty()) {
            values->fail("expected a non-empty array");
        }
        for (const Node& value : values->items()) {
            param.values.push_back(valueOf(value));
        }
    } else {
        param.values = rangeValues(*range);
    }
    return param;
}

} // namespace

std::string ParameterValue::label() const {
    if (json.size() >= 2 && json.front() == '"') {
        return Json::parse(json).get<std::string>();
    }
    return json;
}

StudySpec parseStudy(const std::string& jsonText, const std::filesystem::path& baseDir) {
    const Json root = parseStrictJson(jsonText); // a parameter given twice is an error, not the last one
    const ObjectReader r(Node(root, ""));
    const Node format = require(r, "format");
    if (!format.json().is_string() || format.json().get<std::string>() != kStudyFormatName) {
        format.fail("unknown format " + format.json().dump() + " (expected \"" + kStudyFormatName + "\")");
    }
    const Node version = require(r, "version");
    if (!version.json().is_number_integer() || version.json().get<long long>() != kStudyFormatVersion) {
        version.fail("unsupported study format version " + version.json().dump() + " (this program reads " +
                     std::to_string(kStudyFormatVersion) + ")");
    }
    r.checkKeys({"format", "version", "name", "description", "model", "parameters", "mode"});

    StudySpec spec;
    const Node model = require(r, "model");
    if (!model.json().is_string() || model.string().empty()) {
        model.fail("expected the path of a model file (a non-empty string)");
    }
    spec.model = std::filesystem::path(model.string());
    if (spec.model.is_relative()) {
        spec.model = baseDir / spec.model;
    }
    if (const auto mode = r.find("mode")) {
        spec.mode = modeOf(*mode);
    }
    const Node parameters = require(r, "parameters");
    if (!parameters.json().is_array() || parameters.json().empty()) {
        parameters.fail("expected a non-empty array of parameters");
    }
    for (const Node& item : parameters.items()) {
        spec.parameters.push_back(readParameter(item, spec.parameters));
    }
    expandCases(spec); // the counts are part of the validation
    return spec;
}

StudySpec loadStudy(const std::filesystem::path& file) {
    checkInputFile(file, "study file"); // no device, FIFO or huge file
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw IoError("cannot open study file '" + file.string() + "'");
    }
    std::stringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        throw IoError("cannot read study file '" + file.string() + "'");
    }
    try {
        return parseStudy(text.str(), file.parent_path());
    } catch (const ModelError& e) {
        throw ModelError(e.path(), e.problem() + " (in study file '" + file.string() + "')");
    }
}

std::vector<std::vector<std::size_t>> expandCases(const StudySpec& spec) {
    std::vector<std::vector<std::size_t>> cases;
    const std::size_t n = spec.parameters.size();
    if (n == 0) {
        return cases;
    }
    if (spec.mode == StudyMode::Zip) {
        const std::size_t count = spec.parameters[0].values.size();
        for (std::size_t p = 1; p < n; ++p) {
            if (spec.parameters[p].values.size() != count) {
                throw ModelError("/parameters/" + std::to_string(p) + "/values",
                                 "has " + std::to_string(spec.parameters[p].values.size()) +
                                     " values, parameter 0 has " + std::to_string(count) +
                                     " (mode \"zip\" pairs the values element-wise)");
            }
        }
        for (std::size_t k = 0; k < count; ++k) {
            cases.emplace_back(n, k);
        }
        return cases;
    }
    std::size_t total = 1;
    for (const ParameterSpec& p : spec.parameters) {
        total *= p.values.size();
        if (total > kMaxCases) {
            throw ModelError("/parameters", "the grid has more than " + std::to_string(kMaxCases) + " cases");
        }
    }
    std::vector<std::size_t> index(n, 0);
    for (std::size_t c = 0; c < total; ++c) {
        cases.push_back(index);
        // Odometer: the last parameter varies fastest.
        for (std::size_t p = n; p-- > 0;) {
            if (++index[p] < spec.parameters[p].values.size()) {
                break;
            }
            index[p] = 0;
        }
    }
    return cases;
}

std::string applyParameters(const std::string& canonicalModel, const std::vector<std::string>& paths,
                            const std::vector<std::string>& jsonValues) {
    Json doc = Json::parse(canonicalModel);
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const std::string where = "/parameters/" + std::to_string(i) + "/path";
        Json::json_pointer pointer;
        try {
            pointer = Json::json_pointer(paths[i]);
        } catch (const Json::exception& e) {
            throw ModelError(where, "invalid JSON pointer \"" + paths[i] + "\": " + withoutJsonExceptionId(e.what()));
        }
        // contains() is false for a missing key and for an array index out of range; a
        // non-numeric index into an array throws.
        bool exists = false;
        try {
            exists = doc.contains(pointer);
        } catch (const Json::exception&) {
            exists = false;
        }
        if (!exists) {
            throw ModelError(where, "\"" + paths[i] + "\" names no field of the model (the pointer must exist in "
                                    "the canonical JSON of the model, as the application saves it)");
        }
        Json& target = doc[pointer];
        if (target.is_object() || target.is_array()) {
            throw ModelError(where, "\"" + paths[i] + "\" names " + typeName(target) +
                                        "; a parameter sets a single number, string or boolean");
        }
        target = Json::parse(jsonValues[i]);
    }
    return doc.dump();
}

PreparedStudy prepareStudy(const StudySpec& spec) { return prepareStudy(spec, loadModel(spec.model)); }

PreparedStudy prepareStudy(const StudySpec& spec, const Model& base) {
    PreparedStudy study;
    study.spec = spec;
    study.base = base;
    for (const PantographSpec& p : study.base.train.pantographs) {
        study.pantographs.push_back(p.name);
    }
    const std::string canonical = serializeModel(study.base);
    std::vector<std::string> paths;
    for (const ParameterSpec& p : spec.parameters) {
        paths.push_back(p.path);
    }
    const auto cases = expandCases(spec);
    study.folderDigits = std::max<std::size_t>(3, std::to_string(cases.size()).size());
    for (std::size_t c = 0; c < cases.size(); ++c) {
        StudyCase sc;
        sc.number = c + 1;
        sc.valueIndex = cases[c];
        std::vector<std::string> values;
        for (std::size_t p = 0; p < paths.size(); ++p) {
            values.push_back(spec.parameters[p].values[cases[c][p]].json);
        }
        const std::string text = applyParameters(canonical, paths, values); // pointer errors: study paths
        try {
            sc.model = parseModel(text);
        } catch (const ModelError& e) {
            throw ModelError(e.path(), e.problem() + " [" + describeCase(study, sc) + "]");
        }
        study.cases.push_back(std::move(sc));
    }
    return study;
}

std::string caseFolder(const PreparedStudy& study, std::size_t number) {
    std::string digits = std::to_string(number);
    if (digits.size() < study.folderDigits) {
        digits.insert(0, study.folderDigits - digits.size(), '0');
    }
    return "case-" + digits;
}

CaseResult runCase(const PreparedStudy& study, const StudyCase& studyCase, const std::filesystem::path& outDir,
                   std::stop_token stop) {
    CaseResult r;
    r.number = studyCase.number;
    const auto start = std::chrono::steady_clock::now();
    try {
        const JobResult job = runJob(studyCase.model, true, nullptr, stop);
        if (!outDir.empty()) {
            writeResults(studyCase.model, job, outDir / caseFolder(study, studyCase.number));
        }
        if (job.contact) {
            for (const post::PantographAnalysis& p : job.contact->pantographs) {
                const post::ForceStatistics& s = p.statistics;
                r.pantographs.push_back({p.name, s.mean, s.std, s.statMax, s.statMin, s.max, s.min,
                                         p.contactLossPercent});
            }
            r.maxUpliftAtSupports = job.contact->maxUpliftAtSupports;
        }
        r.ok = true;
        r.status = "ok";
    } catch (const Cancelled&) {
        r.ok = false;
        r.status = kCancelledStatus;
        r.pantographs.clear();
        r.maxUpliftAtSupports.reset();
    } catch (const std::exception& e) {
        r.ok = false;
        r.status = e.what();
        r.pantographs.clear();
        r.maxUpliftAtSupports.reset();
    }
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

std::string encodeResult(const CaseResult& result) {
    Json j;
    j["number"] = result.number;
    j["ok"] = result.ok;
    j["status"] = result.status;
    j["wall_s"] = result.wallSeconds;
    j["max_uplift_m"] = optionalNumber(result.maxUpliftAtSupports);
    Json rows = Json::array();
    for (const PantographRow& p : result.pantographs) {
        rows.push_back({{"name", p.name}, {"mean", optionalNumber(p.mean)}, {"std", optionalNumber(p.std)},
                        {"stat_max", optionalNumber(p.statMax)}, {"stat_min", optionalNumber(p.statMin)},
                        {"max", optionalNumber(p.max)}, {"min", optionalNumber(p.min)},
                        {"loss", optionalNumber(p.contactLossPercent)}});
    }
    j["pantographs"] = rows;
    // Invalid UTF-8 in an error message must not stop the transfer.
    return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

CaseResult decodeResult(const std::string& text) {
    const Json j = Json::parse(text);
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    CaseResult r;
    r.number = j.at("number").get<std::size_t>();
    r.ok = j.at("ok").get<bool>();
    r.status = j.at("status").get<std::string>();
    r.wallSeconds = j.at("wall_s").get<double>();
    if (j.at("max_uplift_m").is_number()) {
        r.maxUpliftAtSupports = j.at("max_uplift_m").get<double>();
    }
    for (const Json& p : j.at("pantographs")) {
        r.pantographs.push_back({p.at("name").get<std::string>(), numberOr(p, "mean", nan), numberOr(p, "std", nan),
                                 numberOr(p, "stat_max", nan), numberOr(p, "stat_min", nan), numberOr(p, "max", nan),
                                 numberOr(p, "min", nan), numberOr(p, "loss", nan)});
    }
    return r;
}

} // namespace catenary::study
