// A case's result as text (records, MPI transfer) and its judgement against the study's design
// criteria (study/Study.h).
#include "study/Study.h"

#include "io/ModelError.h"
#include "post/ContactAnalysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace catenary::study {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Json optionalNumber(std::optional<double> value) {
    return value && std::isfinite(*value) ? Json(*value) : Json(nullptr);
}

// The decoding is strict: a record edited by hand or damaged on disk is refused with the key of
// the problem (catenary::Error), never read as a default.
[[noreturn]] void badKey(const std::string& key, const std::string& problem) {
    throw Error(key + ": " + problem);
}

const Json& member(const Json& j, const std::string& where, const char* key) {
    if (!j.is_object()) {
        badKey(where, "expected an object (got " + std::string(j.type_name()) + ")");
    }
    const auto it = j.find(key);
    if (it == j.end()) {
        badKey(where + "/" + key, "missing");
    }
    return *it;
}

// A number, or null for a value that was not computed (NaN).
double numberOrNull(const Json& j, const std::string& where, const char* key) {
    const Json& v = member(j, where, key);
    if (v.is_null()) {
        return kNaN;
    }
    if (!v.is_number()) {
        badKey(where + "/" + key, "expected a number or null (got " + std::string(v.type_name()) + " " + v.dump() + ")");
    }
    const double x = v.get<double>();
    if (!std::isfinite(x)) {
        badKey(where + "/" + key, "not a finite number");
    }
    return x;
}

std::string text(const Json& j, const std::string& where, const char* key) {
    const Json& v = member(j, where, key);
    if (!v.is_string()) {
        badKey(where + "/" + key, "expected a string (got " + std::string(v.type_name()) + ")");
    }
    return v.get<std::string>();
}

post::Verdict verdictOf(const std::string& name, const std::string& where) {
    for (const post::Verdict v : {post::Verdict::Passed, post::Verdict::Failed, post::Verdict::NotAssessed}) {
        if (post::verdictName(v) == name) {
            return v;
        }
    }
    badKey(where, "unknown verdict \"" + name + "\"");
}

Json encodeUniformity(const LineUniformity& u) {
    return {{"worst_u", optionalNumber(u.worstU)},
            {"worst_ratio", optionalNumber(u.worstRatio)},
            {"mean_u", optionalNumber(u.meanU)},
            {"spans", u.spans}};
}

LineUniformity decodeUniformity(const Json& j, const std::string& where) {
    LineUniformity u;
    u.worstU = numberOrNull(j, where, "worst_u");
    u.worstRatio = numberOrNull(j, where, "worst_ratio");
    if (std::isnan(u.worstRatio)) {
        u.worstRatio = std::numeric_limits<double>::infinity(); // written as null: some e_min was 0
    }
    u.meanU = numberOrNull(j, where, "mean_u");
    const Json& spans = member(j, where, "spans");
    if (!spans.is_number_integer()) {
        badKey(where + "/spans", "expected an integer");
    }
    u.spans = spans.get<int>();
    return u;
}

Json encodeOutcome(const CriterionOutcome& c) {
    return {{"criterion", c.criterion}, {"subject", c.subject},   {"label", c.label},
            {"verdict", std::string(post::verdictName(c.verdict))},
            {"value", optionalNumber(c.value)}, {"limit", optionalNumber(c.limit)},
            {"relation", c.relation},   {"unit", c.unit},         {"quantity", c.quantity}};
}

CriterionOutcome decodeOutcome(const Json& j, const std::string& where) {
    CriterionOutcome c;
    c.criterion = text(j, where, "criterion");
    c.subject = text(j, where, "subject");
    c.label = text(j, where, "label");
    c.verdict = verdictOf(text(j, where, "verdict"), where + "/verdict");
    c.value = numberOrNull(j, where, "value");
    c.limit = numberOrNull(j, where, "limit");
    c.relation = text(j, where, "relation");
    c.unit = text(j, where, "unit");
    c.quantity = text(j, where, "quantity");
    return c;
}

} // namespace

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
    j["uniformity"] = result.uniformity ? encodeUniformity(*result.uniformity) : Json(nullptr);
    Json criteria = Json::array();
    for (const CriterionOutcome& c : result.criteria) {
        criteria.push_back(encodeOutcome(c));
    }
    j["criteria"] = criteria;
    // Invalid UTF-8 in an error message must not stop the transfer.
    return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

CaseResult decodeResult(const std::string& encoded) {
    Json j;
    try {
        j = Json::parse(encoded);
    } catch (const Json::exception&) {
        throw Error("result: not valid JSON");
    }
    CaseResult r;
    const Json& number = member(j, "result", "number");
    if (!number.is_number_unsigned()) {
        badKey("result/number", "expected a case number");
    }
    r.number = number.get<std::size_t>();
    const Json& ok = member(j, "result", "ok");
    if (!ok.is_boolean()) {
        badKey("result/ok", "expected true or false");
    }
    r.ok = ok.get<bool>();
    r.status = text(j, "result", "status");
    r.wallSeconds = numberOrNull(j, "result", "wall_s");
    if (const double uplift = numberOrNull(j, "result", "max_uplift_m"); !std::isnan(uplift)) {
        r.maxUpliftAtSupports = uplift;
    }
    const Json& rows = member(j, "result", "pantographs");
    if (!rows.is_array()) {
        badKey("result/pantographs", "expected an array");
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const std::string where = "result/pantographs/" + std::to_string(i);
        const Json& p = rows[i];
        r.pantographs.push_back({text(p, where, "name"), numberOrNull(p, where, "mean"), numberOrNull(p, where, "std"),
                                 numberOrNull(p, where, "stat_max"), numberOrNull(p, where, "stat_min"),
                                 numberOrNull(p, where, "max"), numberOrNull(p, where, "min"),
                                 numberOrNull(p, where, "loss")});
    }
    // Records of version 1 written before the uniformity and the criteria have neither key.
    if (const auto u = j.find("uniformity"); u != j.end() && !u->is_null()) {
        r.uniformity = decodeUniformity(*u, "result/uniformity");
    }
    if (const auto c = j.find("criteria"); c != j.end()) {
        if (!c->is_array()) {
            badKey("result/criteria", "expected an array");
        }
        for (std::size_t i = 0; i < c->size(); ++i) {
            r.criteria.push_back(decodeOutcome((*c)[i], "result/criteria/" + std::to_string(i)));
        }
    }
    return r;
}

void setStudyCriteria(PreparedStudy& study, const post::CriteriaSpec& criteria, const post::DesignChoice& choice) {
    post::checkDesignChoice(criteria, choice);
    study.criteria = std::make_shared<const post::CriteriaSpec>(criteria);
    study.choice = choice;
}

void judgeCase(const PreparedStudy& study, CaseResult& result) {
    result.criteria.clear();
    if (!study.criteria || !result.ok || result.pantographs.empty() || result.number == 0 ||
        result.number > study.cases.size()) {
        return;
    }
    // The assessment reads the statistics of a contact analysis; the case's own are those.
    post::ContactAnalysis contact;
    for (const PantographRow& p : result.pantographs) {
        post::PantographAnalysis a;
        a.name = p.name;
        a.statistics.mean = p.mean;
        a.statistics.std = p.std;
        a.statistics.statMax = p.statMax;
        a.statistics.statMin = p.statMin;
        a.statistics.max = p.max;
        a.statistics.min = p.min;
        a.contactLossPercent = p.contactLossPercent;
        contact.pantographs.push_back(std::move(a));
    }
    contact.maxUpliftAtSupports = result.maxUpliftAtSupports.value_or(kNaN);
    const Model& model = study.cases[result.number - 1].model;
    const post::DesignAssessment a = post::assessDesign(*study.criteria, post::designInputs(model, contact), study.choice);
    for (const post::CriterionResult& row : a.rows) {
        result.criteria.push_back({row.criterion, row.subject, row.label, row.verdict, row.value, row.limit,
                                   row.relation, row.unit, row.quantity});
    }
}

std::vector<CriterionColumn> criterionColumns(const std::vector<CaseResult>& results) {
    std::vector<const CaseResult*> sorted;
    for (const CaseResult& r : results) {
        sorted.push_back(&r);
    }
    std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->number < b->number; });
    std::vector<CriterionColumn> columns;
    for (const CaseResult* r : sorted) {
        for (const CriterionOutcome& c : r->criteria) {
            const bool known = std::any_of(columns.begin(), columns.end(), [&](const CriterionColumn& k) {
                return k.criterion == c.criterion && k.subject == c.subject;
            });
            if (!known) {
                columns.push_back({c.criterion, c.subject, c.label});
            }
        }
    }
    return columns;
}

const CriterionOutcome* outcomeOf(const CaseResult& result, const CriterionColumn& column) {
    for (const CriterionOutcome& c : result.criteria) {
        if (c.criterion == column.criterion && c.subject == column.subject) {
            return &c;
        }
    }
    return nullptr;
}

std::string caseVerdict(const CaseResult& result) {
    if (result.criteria.empty()) {
        return {};
    }
    bool passed = false;
    for (const CriterionOutcome& c : result.criteria) {
        if (c.verdict == post::Verdict::Failed) {
            return "failed";
        }
        passed = passed || c.verdict == post::Verdict::Passed;
    }
    return passed ? "met" : "not assessed";
}

} // namespace catenary::study
