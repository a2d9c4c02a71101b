// Assessment of a run against design criteria (post/DesignCriteria.h) and its tables.
#include "io/ModelError.h"
#include "model/Model.h"
#include "post/ContactAnalysis.h"
#include "post/DesignCriteria.h"
#include "util/Csv.h"
#include "util/Markdown.h"
#include "util/NumberText.h"
#include "util/Units.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

namespace catenary::post {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The branches of a criterion for the chosen supply and variant, or why there are none.
struct Selection {
    const std::vector<CriterionBranch>* branches = nullptr;
    std::string variant;
    std::string reason;
};

std::string joined(const std::vector<std::string>& names) {
    std::string text;
    for (std::size_t i = 0; i < names.size(); ++i) {
        text += (i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ")) + names[i];
    }
    return text;
}

Selection select(const CriterionSpec& c, const DesignChoice& choice) {
    Selection s;
    auto limits = c.supplies.find("*");
    if (limits == c.supplies.end()) {
        limits = c.supplies.find(choice.supply);
    }
    if (limits == c.supplies.end()) {
        s.reason = "the criteria file has no limit for " + choice.supply;
        return s;
    }
    const auto& variants = limits->second.variants;
    if (variants.size() == 1) {
        s.branches = &variants.begin()->second;
        s.variant = variants.begin()->first;
        return s;
    }
    if (const auto chosen = variants.find(choice.variant);
        chosen != variants.end() && !choice.variant.empty()) {
        s.branches = &chosen->second;
        s.variant = chosen->first;
        return s;
    }
    std::vector<std::string> names;
    for (const auto& [name, branches] : variants) {
        names.push_back(name);
    }
    s.reason = "conflicting limits (" + limits->second.conflict + "); choose a variant: " + joined(names);
    return s;
}

// The branch for the speed, or null with the reason.
const CriterionBranch* branchFor(const std::vector<CriterionBranch>& branches, double speedKmh,
                                 std::string& reason) {
    for (const CriterionBranch& b : branches) {
        const bool inside = b.upToKmh ? speedKmh <= *b.upToKmh : (b.belowKmh ? speedKmh < *b.belowKmh : true);
        if (!inside) {
            continue;
        }
        if (!b.missing.empty()) {
            reason = b.missing;
            return nullptr;
        }
        return &b;
    }
    reason = "the criteria file has no limit for " + formatNumber(speedKmh) + " km/h";
    return nullptr;
}

bool holds(double value, const std::string& relation, double limit) {
    // NaN compares false: a value that was not computed fails, as in the EN 50318 assessment
    if (relation == "<=") {
        return value <= limit;
    }
    if (relation == ">=") {
        return value >= limit;
    }
    if (relation == "<") {
        return value < limit;
    }
    return value > limit;
}

// A row of a criterion: `limitOf` gives the limit from the branch's parameters.
template <class LimitOf>
CriterionResult row(const CriterionSpec& c, const Selection& s, double speedKmh, std::string subject,
                    std::string quantity, std::string unit, std::string relation, double value,
                    LimitOf limitOf) {
    CriterionResult r;
    r.criterion = c.id;
    r.label = c.label;
    r.subject = std::move(subject);
    r.quantity = std::move(quantity);
    r.unit = std::move(unit);
    r.relation = std::move(relation);
    r.value = value;
    r.limit = kNaN;
    r.variant = s.variant;
    r.reason = s.reason;
    const CriterionBranch* b = s.branches ? branchFor(*s.branches, speedKmh, r.reason) : nullptr;
    if (!b) {
        return r;
    }
    r.source = b->source;
    r.confidence = b->confidence;
    r.limit = limitOf(*b);
    r.verdict = holds(r.value, r.relation, r.limit) ? Verdict::Passed : Verdict::Failed;
    return r;
}

void pantographRows(const CriterionSpec& c, const Selection& s, const DesignInputs& in,
                    std::vector<CriterionResult>& rows) {
    const double v = in.speedKmh;
    for (const PantographForces& p : in.pantographs) {
        if (c.id == "mean_force_upper") {
            rows.push_back(row(c, s, v, p.name, "Fm", "N", "<=", p.meanN, [v](const CriterionBranch& b) {
                return b.parameters.at("a") * v * v + b.parameters.at("b_N");
            }));
        } else if (c.id == "mean_force_lower") {
            rows.push_back(row(c, s, v, p.name, "Fm", "N", ">=", p.meanN,
                               [](const CriterionBranch& b) { return b.parameters.at("value_N"); }));
        } else if (c.id == "std_max") {
            rows.push_back(row(c, s, v, p.name, "sigma", "N", "<=", p.stdN, [&p](const CriterionBranch& b) {
                return b.parameters.at("fraction_of_mean") * p.meanN;
            }));
        } else if (c.id == "statistical_minimum") {
            rows.push_back(row(c, s, v, p.name, "Fm - 3 sigma", "N", ">", p.statMinN,
                               [](const CriterionBranch& b) { return b.parameters.at("value_N"); }));
        } else if (c.id == "contact_loss") {
            rows.push_back(row(c, s, v, p.name, "time without contact", "%", "<=", p.contactLossPercent,
                               [](const CriterionBranch& b) { return b.parameters.at("value_percent"); }));
        }
    }
}

CriterionResult upliftRow(const CriterionSpec& c, const Selection& s, const DesignInputs& in,
                          const DesignChoice& choice) {
    const double value = choice.upliftAllowance.value_or(kNaN);
    CriterionResult r =
        row(c, s, in.speedKmh, "line", "uplift allowance", "m", ">=", value, [&](const CriterionBranch& b) {
            return b.parameters.at(choice.upliftLimited ? "limited_factor" : "factor") * in.supportUplift;
        });
    if (!choice.upliftAllowance && r.reason.empty()) {
        r.verdict = Verdict::NotAssessed;
        r.reason =
            "give the steady-arm uplift allowance (S0 = " + formatNumber(1000.0 * in.supportUplift, 1) +
            " mm)";
    }
    return r;
}

} // namespace

std::string_view verdictName(Verdict v) {
    return v == Verdict::Passed ? "passed" : (v == Verdict::Failed ? "failed" : "not assessed");
}

int DesignAssessment::count(Verdict v) const {
    return static_cast<int>(
        std::count_if(rows.begin(), rows.end(), [v](const CriterionResult& r) { return r.verdict == v; }));
}

bool DesignAssessment::passed() const {
    return count(Verdict::Failed) == 0 && count(Verdict::Passed) > 0;
}

DesignInputs designInputs(const Model& model, const ContactAnalysis& contact) {
    DesignInputs in;
    in.speedKmh = kmPerHourFromMetresPerSecond(model.train.speed);
    for (const PantographAnalysis& p : contact.pantographs) {
        in.pantographs.push_back(
            {p.name, p.statistics.mean, p.statistics.std, p.statistics.statMin, p.contactLossPercent});
    }
    in.supportUplift = contact.maxUpliftAtSupports;
    for (const SectionSpec& section : model.sections) {
        for (const WireSpec& w : section.wires) {
            if (w.role == WireRole::Contact) {
                const std::string name = model.sections.size() > 1 ? section.name + "/" + w.name : w.name;
                in.contactWires.push_back({name, w.tension, w.massPerLength});
            }
        }
    }
    return in;
}

void checkDesignChoice(const CriteriaSpec& spec, const DesignChoice& choice) {
    if (std::find(kSupplies.begin(), kSupplies.end(), choice.supply) == kSupplies.end()) {
        throw Error("unknown supply '" + choice.supply + "' (known: ac, dc-3kv, dc-1.5kv)");
    }
    const std::vector<std::string> variants = variantsOf(spec, choice.supply);
    if (!choice.variant.empty() &&
        std::find(variants.begin(), variants.end(), choice.variant) == variants.end()) {
        throw Error(
            "the criteria file has no variant '" + choice.variant + "' for " + choice.supply +
            (variants.empty() ? std::string(" (it has none)") : " (variants: " + joined(variants) + ")"));
    }
}

DesignAssessment assessDesign(const CriteriaSpec& spec, const DesignInputs& in, const DesignChoice& choice) {
    checkDesignChoice(spec, choice);
    DesignAssessment a;
    a.criteriaName = spec.name;
    a.supply = choice.supply;
    a.variant = choice.variant;
    a.speedKmh = in.speedKmh;
    for (const CriterionSpec& c : spec.criteria) {
        const Selection s = select(c, choice);
        if (c.id == "steady_arm_uplift") {
            a.rows.push_back(upliftRow(c, s, in, choice));
        } else if (c.id == "wave_speed") {
            for (const ContactWireWave& w : in.contactWires) {
                const double cKmh = kmPerHourFromMetresPerSecond(std::sqrt(w.tension / w.massPerLength));
                a.rows.push_back(row(c, s, in.speedKmh, w.name, "train speed", "km/h", "<", in.speedKmh,
                                     [cKmh](const CriterionBranch& b) {
                                         return b.parameters.at("fraction_of_wave_speed") * cKmh;
                                     }));
            }
        } else {
            pantographRows(c, s, in, a.rows);
        }
    }
    return a;
}

namespace {

int decimalsOf(const std::string& unit) {
    return unit == "m" ? 3 : (unit == "%" ? 3 : 1);
}

// A number with its unit, "-" when there is none.
std::string shown(double v, const std::string& unit) {
    return std::isfinite(v) ? formatNumber(v, decimalsOf(unit)) + " " + unit : std::string("-");
}

std::string verdictText(const CriterionResult& r) {
    return r.reason.empty() || r.verdict != Verdict::NotAssessed ? std::string(verdictName(r.verdict))
                                                                 : "not assessed: " + r.reason;
}

} // namespace

std::string toMarkdown(const DesignAssessment& a) {
    std::ostringstream md;
    md << "Criteria: " << markdownCell(a.criteriaName) << "; supply " << a.supply
       << (a.variant.empty() ? "" : ", variant " + a.variant) << "; " << formatNumber(a.speedKmh, 1)
       << " km/h - " << (a.passed() ? "PASS" : "FAIL") << " (" << a.count(Verdict::Passed) << " passed, "
       << a.count(Verdict::Failed) << " failed, " << a.count(Verdict::NotAssessed) << " not assessed)\n\n";
    md << "| Criterion | Subject | Value | Limit | Result | Confidence | Source |\n";
    md << "|---|---|---:|---|---|---|---|\n";
    for (const CriterionResult& r : a.rows) {
        md << "| " << markdownCell(r.label) << (r.variant.empty() ? "" : " [" + r.variant + "]") << " | "
           << markdownCell(r.subject) << " | " << r.quantity << " = " << shown(r.value, r.unit) << " | "
           << (std::isfinite(r.limit) ? r.relation + " " + shown(r.limit, r.unit) : std::string("-")) << " | "
           << markdownCell(verdictText(r)) << " | " << (r.confidence.empty() ? "-" : r.confidence) << " | "
           << markdownCell(r.source.empty() ? "-" : r.source) << " |\n";
    }
    return md.str();
}

std::string toJson(const DesignAssessment& a) {
    using Json = nlohmann::ordered_json;
    Json rows = Json::array();
    for (const CriterionResult& r : a.rows) {
        Json row = {{"criterion", r.criterion}, {"label", r.label}, {"subject", r.subject},
                    {"quantity", r.quantity},   {"unit", r.unit},   {"relation", r.relation}};
        // absent when there is none: the block goes into summary.json, which holds no null
        if (std::isfinite(r.value)) {
            row["value"] = r.value;
        }
        if (std::isfinite(r.limit)) {
            row["limit"] = r.limit;
        }
        row["verdict"] = verdictName(r.verdict);
        row["reason"] = r.reason;
        row["variant"] = r.variant;
        row["confidence"] = r.confidence;
        row["source"] = r.source;
        rows.push_back(std::move(row));
    }
    const Json out = {{"criteria", a.criteriaName},
                      {"supply", a.supply},
                      {"variant", a.variant},
                      {"speed_km_h", a.speedKmh},
                      {"passed", a.passed()},
                      {"counts",
                       {{"passed", a.count(Verdict::Passed)},
                        {"failed", a.count(Verdict::Failed)},
                        {"not_assessed", a.count(Verdict::NotAssessed)}}},
                      {"rows", rows}};
    return out.dump(2) + "\n";
}

std::string toCsv(const DesignAssessment& a) {
    CsvWriter csv({"criterion", "subject", "quantity", "unit", "value", "relation", "limit", "verdict",
                   "reason", "variant", "confidence", "source"});
    for (const CriterionResult& r : a.rows) {
        csv.field(r.criterion).field(r.subject).field(r.quantity).field(r.unit);
        std::isfinite(r.value) ? csv.field(r.value) : csv.emptyField();
        csv.field(r.relation);
        std::isfinite(r.limit) ? csv.field(r.limit) : csv.emptyField();
        csv.field(std::string(verdictName(r.verdict))).field(r.reason).field(r.variant);
        csv.field(r.confidence).field(r.source).endRow();
    }
    return csv.take();
}

} // namespace catenary::post
