#include "study/Study.h"

#include "study/CaseRecord.h"
#include "study/Sampling.h"

#include "io/InputFile.h"
#include "io/JsonNode.h"
#include "io/JsonParse.h"
#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "run/Job.h"
#include "util/JsonText.h"
#include "util/NumberText.h"
#include "util/Progress.h"

#include <algorithm>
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

StudyMode modeOf(const Node& node) {
    const Json& j = node.json();
    const std::string mode = j.is_string() ? j.get<std::string>() : j.dump();
    if (mode == "grid") {
        return StudyMode::Grid;
    }
    if (mode == "zip") {
        return StudyMode::Zip;
    }
    if (mode == "random") {
        return StudyMode::Random;
    }
    node.fail("unknown value \"" + mode + "\" (expected \"grid\", \"zip\" or \"random\")");
}

double positive(const Node& node) {
    const double value = finiteNumber(node);
    if (value <= 0.0) {
        node.fail("must be greater than 0 (got " + formatNumber(value) + ")");
    }
    return value;
}

// Reads "from" and "to" of a distribution; "to" must exceed "from".
void readBounds(const ObjectReader& d, Distribution& dist) {
    dist.from = finiteNumber(require(d, "from"));
    const Node to = require(d, "to");
    dist.to = finiteNumber(to);
    if (dist.to <= dist.from) {
        to.fail("must be greater than from = " + formatNumber(dist.from) + " (got " + formatNumber(dist.to) + ")");
    }
}

Distribution readDistribution(const Node& node) {
    if (!node.json().is_object()) {
        node.fail("expected an object {\"kind\", ...} (got " + typeName(node.json()) + ")");
    }
    const ObjectReader d(node);
    const Node kind = require(d, "kind");
    const std::string name = kind.json().is_string() ? kind.string() : kind.json().dump();
    Distribution dist;
    dist.json = node.json().dump();
    if (name == "normal" || name == "truncated_normal") {
        dist.kind = name == "normal" ? DistributionKind::Normal : DistributionKind::TruncatedNormal;
        if (dist.kind == DistributionKind::Normal) {
            d.checkKeys({"kind", "mean", "sd"});
        } else {
            d.checkKeys({"kind", "mean", "sd", "from", "to"});
            readBounds(d, dist);
        }
        dist.mean = finiteNumber(require(d, "mean"));
        dist.sd = positive(require(d, "sd"));
    } else if (name == "uniform") {
        dist.kind = DistributionKind::Uniform;
        d.checkKeys({"kind", "from", "to"});
        readBounds(d, dist);
    } else if (name == "lognormal") {
        dist.kind = DistributionKind::Lognormal;
        d.checkKeys({"kind", "mu", "sigma"});
        dist.mu = finiteNumber(require(d, "mu"));
        dist.sigma = positive(require(d, "sigma"));
    } else if (name == "seed") {
        dist.kind = DistributionKind::Seed;
        d.checkKeys({"kind"});
    } else {
        kind.fail("unknown distribution \"" + name +
                  "\" (expected \"normal\", \"uniform\", \"lognormal\", \"truncated_normal\" or \"seed\")");
    }
    return dist;
}

// A non-negative JSON integer up to `max`.
std::uint64_t countOf(const Node& node, std::uint64_t min, std::uint64_t max) {
    const Json& j = node.json();
    if (!j.is_number_unsigned() || j.get<std::uint64_t>() < min || j.get<std::uint64_t>() > max) {
        node.fail("expected an integer from " + std::to_string(min) + " to " + std::to_string(max) + " (got " +
                  j.dump() + ")");
    }
    return j.get<std::uint64_t>();
}

ParameterSpec readParameter(const Node& node, const std::vector<ParameterSpec>& earlier, StudyMode mode) {
    if (!node.json().is_object()) {
        node.fail("expected an object {\"path\", \"values\" or \"range\"} (got " + typeName(node.json()) + ")");
    }
    const ObjectReader p(node);
    p.checkKeys({"path", "values", "range", "distribution"});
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
    const std::optional<Node> distribution = p.find("distribution");
    if (mode == StudyMode::Random) {
        if (values || range) {
            (values ? *values : *range).fail("mode \"random\" draws the values from a \"distribution\"");
        }
        if (!distribution) {
            node.fail("needs a \"distribution\" (mode \"random\")");
        }
        param.distribution = readDistribution(*distribution);
        return param;
    }
    if (distribution) {
        distribution->fail("a distribution needs \"mode\": \"random\"");
    }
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

// "samples" and "seed": required by mode "random", refused by the others.
void readSampling(const ObjectReader& r, StudySpec& spec) {
    if (spec.mode != StudyMode::Random) {
        for (const char* key : {"samples", "seed"}) {
            if (const auto node = r.find(key)) {
                node->fail(std::string("only used with \"mode\": \"random\""));
            }
        }
        return;
    }
    spec.samples = static_cast<std::size_t>(countOf(require(r, "samples"), 1, kMaxCases));
    spec.seed = countOf(require(r, "seed"), 0, std::numeric_limits<std::uint64_t>::max());
}

// "criteria": a criteria file or bundled name, or {"file", "supply", "variant",
// "uplift_allowance_m", "uplift_limited"}.
StudyCriteria readStudyCriteria(const Node& node) {
    StudyCriteria c;
    if (node.json().is_string()) {
        c.file = node.string();
    } else if (node.json().is_object()) {
        const ObjectReader r(node);
        r.checkKeys({"file", "supply", "variant", "uplift_allowance_m", "uplift_limited"});
        c.file = require(r, "file").string();
        if (const auto supply = r.find("supply")) {
            c.choice.supply = supply->string();
            if (std::find(post::kSupplies.begin(), post::kSupplies.end(), c.choice.supply) == post::kSupplies.end()) {
                supply->fail("unknown supply \"" + c.choice.supply + "\" (expected \"ac\", \"dc-3kv\" or \"dc-1.5kv\")");
            }
        }
        if (const auto variant = r.find("variant")) {
            c.choice.variant = variant->string();
        }
        if (const auto allowance = r.find("uplift_allowance_m")) {
            c.choice.upliftAllowance = positive(*allowance);
        }
        if (const auto limited = r.find("uplift_limited")) {
            c.choice.upliftLimited = limited->boolean();
        }
    } else {
        node.fail("expected a criteria file or bundled name, or an object {\"file\", \"supply\", ...} (got " +
                  typeName(node.json()) + ")");
    }
    if (c.file.empty()) {
        node.fail("expected the path of a criteria file or a bundled name such as \"en50367-design\"");
    }
    return c;
}

} // namespace

std::uint64_t hashOfText(std::string_view text, std::uint64_t hash) {
    for (const char c : text) {
        hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
    }
    return hash;
}

std::string modeName(StudyMode mode) {
    switch (mode) {
    case StudyMode::Grid: return "grid";
    case StudyMode::Zip: return "zip";
    case StudyMode::Random: return "random";
    }
    return "grid";
}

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
    r.checkKeys({"format", "version", "name", "description", "model", "parameters", "mode", "samples", "seed",
                 "criteria"});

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
    readSampling(r, spec);
    if (const auto criteria = r.find("criteria")) {
        spec.criteria = readStudyCriteria(*criteria);
        const std::filesystem::path file = baseDir / spec.criteria->file;
        std::error_code ec;
        if (std::filesystem::path(spec.criteria->file).is_relative() && std::filesystem::is_regular_file(file, ec)) {
            spec.criteria->file = file.string(); // a file beside the study; otherwise a bundled name
        }
    }
    const Node parameters = require(r, "parameters");
    if (!parameters.json().is_array() || parameters.json().empty()) {
        parameters.fail("expected a non-empty array of parameters");
    }
    for (const Node& item : parameters.items()) {
        spec.parameters.push_back(readParameter(item, spec.parameters, spec.mode));
    }
    expandCases(spec); // the counts are part of the validation
    return spec;
}

Distribution parseDistribution(const std::string& jsonText, const std::string& path) {
    const Json j = parseStrictJson(jsonText);
    return readDistribution(Node(j, path));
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
    if (spec.mode == StudyMode::Random) {
        for (std::size_t k = 0; k < spec.samples; ++k) {
            cases.emplace_back(n, k);
        }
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

namespace {

// The field a parameter names in the canonical model JSON. Throws ModelError at
// /parameters/i/path when the pointer is malformed, names nothing or names an object or array.
Json& fieldAt(Json& doc, const std::string& path, std::size_t index) {
    const std::string where = "/parameters/" + std::to_string(index) + "/path";
    Json::json_pointer pointer;
    try {
        pointer = Json::json_pointer(path);
    } catch (const Json::exception& e) {
        throw ModelError(where, "invalid JSON pointer \"" + path + "\": " + withoutJsonExceptionId(e.what()));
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
        throw ModelError(where, "\"" + path + "\" names no field of the model (the pointer must exist in "
                                "the canonical JSON of the model, as the application saves it)");
    }
    Json& target = doc[pointer];
    if (target.is_object() || target.is_array()) {
        throw ModelError(where, "\"" + path + "\" names " + typeName(target) +
                                    "; a parameter sets a single number, string or boolean");
    }
    return target;
}

std::uint64_t fnv1a(std::string_view text, std::uint64_t hash = 0xcbf29ce484222325ULL) {
    return hashOfText(text, hash);
}

// Random mode: the values of every parameter, one per sample, drawn from its distribution; the
// field's type in the model decides between integers and numbers.
void drawSamples(StudySpec& spec, const std::string& canonical) {
    Json doc = Json::parse(canonical);
    for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
        ParameterSpec& param = spec.parameters[p];
        const Json& field = fieldAt(doc, param.path, p);
        if (!field.is_number()) {
            throw ModelError("/parameters/" + std::to_string(p) + "/path",
                             "\"" + param.path + "\" names " + typeName(field) + "; a distribution needs a number");
        }
        const bool integer = field.is_number_integer();
        const Distribution& dist = *param.distribution;
        if (integer && dist.kind == DistributionKind::Uniform && std::ceil(dist.from) > std::floor(dist.to)) {
            throw ModelError("/parameters/" + std::to_string(p) + "/distribution",
                             "no integer between from and to for the integer field \"" + param.path + "\"");
        }
        param.values.clear();
        for (std::size_t k = 0; k < spec.samples; ++k) {
            param.values.push_back(drawValue(dist, spec.seed, k, p, integer));
        }
    }
}

std::uint64_t studyHashOf(const StudySpec& spec, const std::string& canonical) {
    std::string identity = modeName(spec.mode) + "\n" + std::to_string(spec.seed) + "\n";
    for (const ParameterSpec& p : spec.parameters) {
        identity += p.path + "\n";
        if (p.distribution) {
            identity += p.distribution->json + "\n";
        } else {
            for (const ParameterValue& v : p.values) {
                identity += v.json + ",";
            }
            identity += "\n";
        }
    }
    return fnv1a(canonical, fnv1a(identity));
}

} // namespace

std::string applyParameters(const std::string& canonicalModel, const std::vector<std::string>& paths,
                            const std::vector<std::string>& jsonValues) {
    Json doc = Json::parse(canonicalModel);
    for (std::size_t i = 0; i < paths.size(); ++i) {
        fieldAt(doc, paths[i], i) = Json::parse(jsonValues[i]);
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
    study.studyHash = studyHashOf(spec, canonical); // before drawing: the distributions, not the samples
    if (spec.mode == StudyMode::Random) {
        drawSamples(study.spec, canonical);
    }
    std::vector<std::string> paths;
    for (const ParameterSpec& p : spec.parameters) {
        paths.push_back(p.path);
    }
    const auto cases = expandCases(study.spec);
    study.folderDigits = std::max<std::size_t>(3, std::to_string(cases.size()).size());
    for (std::size_t c = 0; c < cases.size(); ++c) {
        StudyCase sc;
        sc.number = c + 1;
        sc.valueIndex = cases[c];
        std::vector<std::string> values;
        for (std::size_t p = 0; p < paths.size(); ++p) {
            values.push_back(study.spec.parameters[p].values[cases[c][p]].json);
        }
        const std::string text = applyParameters(canonical, paths, values); // pointer errors: study paths
        sc.modelHash = fnv1a(text);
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
        if (!outDir.empty()) {
            removeCaseRecord(study, studyCase, outDir); // a record never outlives the results it describes
        }
        // A case keeps no animation frames: its dynamics.bin would hold them (about 9 MB per case of
        // the 2002 model, 10 GB for a 1000-sample study); the statistics do not depend on them.
        Model caseModel = studyCase.model;
        caseModel.dynamics.frameRate = 0.0;
        const JobResult job = runJob(caseModel, true, nullptr, stop);
        if (!outDir.empty()) {
            writeResults(caseModel, job, outDir / caseFolder(study, studyCase.number));
        }
        if (job.contact) {
            for (const post::PantographAnalysis& p : job.contact->pantographs) {
                const post::ForceStatistics& s = p.statistics;
                r.pantographs.push_back({p.name, s.mean, s.std, s.statMax, s.statMin, s.max, s.min,
                                         p.contactLossPercent});
            }
            r.maxUpliftAtSupports = job.contact->maxUpliftAtSupports;
        }
        if (job.uniformity && job.uniformity->assessedSpans > 0) {
            const post::ElasticityUniformity& u = *job.uniformity;
            r.uniformity = LineUniformity{u.worstU, u.worstRatio, u.meanU, u.assessedSpans};
        }
        r.ok = true;
        r.status = "ok";
        judgeCase(study, r);
    } catch (const Cancelled&) {
        r.ok = false;
        r.status = kCancelledStatus;
        r.pantographs.clear();
        r.maxUpliftAtSupports.reset();
        r.uniformity.reset();
        r.criteria.clear();
    } catch (const std::exception& e) {
        r.ok = false;
        r.status = e.what();
        r.pantographs.clear();
        r.maxUpliftAtSupports.reset();
        r.uniformity.reset();
        r.criteria.clear();
    }
    r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r.ok && !outDir.empty()) {
        try {
            writeCaseRecord(study, studyCase, r, outDir); // the last step: a record means a complete case
        } catch (const std::exception&) {
            // No record only means that a resumed run computes this case again.
        }
    }
    return r;
}

} // namespace catenary::study
