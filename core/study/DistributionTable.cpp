#include "study/DistributionTable.h"

#include "post/AssessmentCase.h"
#include "study/TableCells.h"
#include "util/AtomicFile.h"
#include "util/Csv.h"
#include "util/Markdown.h"
#include "util/NumberText.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace catenary::study {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kUplift = "max_uplift_at_supports_mm";
// The line's elasticity uniformity, in the order of sweep.csv.
constexpr std::array<const char*, 3> kUniformity = {"worst_uniformity_u", "worst_elasticity_ratio",
                                                    "mean_uniformity_u"};

std::string rowLabel(const std::string& quantity) {
    if (quantity == kUniformity[0]) {
        return "Worst elasticity uniformity u of a span";
    }
    if (quantity == kUniformity[1]) {
        return "Worst e_max/e_min of a span";
    }
    if (quantity == kUniformity[2]) {
        return "Mean elasticity uniformity u";
    }
    return post::quantityLabel(quantity);
}

bool isUniformity(const std::string& quantity) {
    return std::find(kUniformity.begin(), kUniformity.end(), quantity) != kUniformity.end();
}

// Counts, per criterion and subject, the judged cases that pass, fail or could not be judged.
void addCriteriaShares(DistributionTable& table, const PreparedStudy& study, const std::vector<const CaseResult*>& ok) {
    std::vector<CaseResult> judged;
    for (const CaseResult* r : ok) {
        if (!r->criteria.empty()) {
            judged.push_back(*r);
        }
    }
    table.criteriaName = study.criteria->name;
    table.caseWord = study.spec.mode == StudyMode::Random ? "samples" : "cases";
    table.judged = judged.size();
    for (const CaseResult& r : judged) {
        table.met += caseVerdict(r) == "met" ? 1 : 0;
    }
    for (const CriterionColumn& column : criterionColumns(judged)) {
        CriterionShare share;
        share.criterion = column.criterion;
        share.subject = column.subject;
        share.label = column.label;
        for (const CaseResult& r : judged) {
            const CriterionOutcome* c = outcomeOf(r, column);
            if (!c || c->verdict == post::Verdict::NotAssessed) {
                ++share.notAssessed;
                continue;
            }
            (c->verdict == post::Verdict::Passed ? share.passed : share.failed) += 1;
            share.quantity = c->quantity;
            share.relation = c->relation;
            share.unit = c->unit;
            if (std::isfinite(c->limit)) {
                share.limitMin = std::isnan(share.limitMin) ? c->limit : std::min(share.limitMin, c->limit);
                share.limitMax = std::isnan(share.limitMax) ? c->limit : std::max(share.limitMax, c->limit);
            }
        }
        table.criteria.push_back(std::move(share));
    }
}

double sharePercent(std::size_t part, std::size_t whole) {
    return whole > 0 ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : kNaN;
}

// "Fm <= 200 N" or "sigma <= 27.1 to 31.4 N" (the limit of each case may differ).
std::string limitText(const CriterionShare& s) {
    if (std::isnan(s.limitMin)) {
        return "-";
    }
    const std::string unit = s.unit.empty() ? "" : " " + s.unit;
    const auto shown = [](double v) {
        std::array<char, 32> buffer{};
        std::snprintf(buffer.data(), buffer.size(), "%.4g", v);
        return std::string(buffer.data());
    };
    const std::string range =
        s.limitMin == s.limitMax ? shown(s.limitMin) : shown(s.limitMin) + " to " + shown(s.limitMax);
    return s.quantity + " " + s.relation + " " + range + unit;
}

// The pantograph statistics in the order of sweep.csv.
constexpr std::array<const char*, 7> kPantographQuantities = {"mean_N", "std_N", "stat_max_N", "stat_min_N",
                                                              "max_N",  "min_N", "contact_loss_percent"};

double quantityOf(const PantographRow& p, std::size_t k) {
    const std::array<double, 7> values{p.mean, p.std, p.statMax, p.statMin, p.max, p.min, p.contactLossPercent};
    return values[k];
}

const PantographRow* rowOf(const CaseResult& r, const std::string& name) {
    for (const PantographRow& p : r.pantographs) {
        if (p.name == name) {
            return &p;
        }
    }
    return nullptr;
}

// Counts the cases inside the range of the row's quantity; `rangeCases[i]` is the ranges case of
// the i-th value's study case (empty: none).
void assessRow(DistributionRow& row, const std::vector<std::string>& rangeCases, const post::RangeSpec& ranges) {
    bool first = true;
    for (std::size_t i = 0; i < row.values.size(); ++i) {
        if (rangeCases[i].empty()) {
            continue;
        }
        const auto& quantities = ranges.cases.at(rangeCases[i]);
        const auto range = quantities.find(row.quantity);
        if (range == quantities.end()) {
            continue;
        }
        const auto [lo, hi] = range->second;
        ++row.assessed;
        row.inRange += row.values[i] >= lo && row.values[i] <= hi ? 1 : 0;
        if (first) {
            row.rangeCase = rangeCases[i];
            row.lo = lo;
            row.hi = hi;
            first = false;
        } else if (row.rangeCase != rangeCases[i]) {
            row.rangeCase = "several";
            row.lo = row.hi = kNaN;
        }
    }
}

double inRangePercent(const DistributionRow& row) {
    return row.assessed > 0 ? 100.0 * static_cast<double>(row.inRange) / static_cast<double>(row.assessed) : kNaN;
}

std::array<double, 7> summaryValues(const SampleSummary& s) {
    return {s.mean, s.std, s.min, s.p5, s.p50, s.p95, s.max};
}

constexpr std::array<const char*, 7> kSummaryColumns = {"mean", "std", "min", "p5", "p50", "p95", "max"};

} // namespace

double percentile(const std::vector<double>& sorted, double p) {
    if (sorted.empty()) {
        return kNaN;
    }
    const double h = (static_cast<double>(sorted.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
    const auto below = static_cast<std::size_t>(std::floor(h));
    if (below + 1 >= sorted.size()) {
        return sorted.back();
    }
    return sorted[below] + (h - static_cast<double>(below)) * (sorted[below + 1] - sorted[below]);
}

SampleSummary summarize(std::vector<double> values) {
    std::erase_if(values, [](double v) { return std::isnan(v); });
    SampleSummary s;
    s.count = values.size();
    if (values.empty()) {
        return s;
    }
    std::sort(values.begin(), values.end());
    double sum = 0.0;
    for (const double v : values) {
        sum += v;
    }
    s.mean = sum / static_cast<double>(values.size());
    if (values.size() > 1) {
        double squares = 0.0; // about the mean: no cancellation for large, close values
        for (const double v : values) {
            squares += (v - s.mean) * (v - s.mean);
        }
        s.std = std::sqrt(squares / static_cast<double>(values.size() - 1));
    }
    s.min = values.front();
    s.max = values.back();
    s.p5 = percentile(values, 0.05);
    s.p50 = percentile(values, 0.50);
    s.p95 = percentile(values, 0.95);
    return s;
}

DistributionTable distributionTable(const PreparedStudy& study, const std::vector<CaseResult>& results,
                                    const RangesChoice& ranges) {
    std::vector<const CaseResult*> ok;
    for (const CaseResult& r : results) {
        if (r.ok) {
            ok.push_back(&r);
        }
    }
    std::sort(ok.begin(), ok.end(), [](const auto* a, const auto* b) { return a->number < b->number; });
    DistributionTable table;
    table.cases = study.cases.size();
    table.succeeded = ok.size();
    table.rangesName = ranges.ranges ? ranges.ranges->name : std::string();
    table.title = "Distribution over " + std::to_string(ok.size()) + " of " + std::to_string(table.cases) +
                  " cases of " + study.base.name + " (mode " + modeName(study.spec.mode) + ")";

    // Every row gathers its values with the ranges case of the study case they come from.
    const auto addRow = [&](const std::string& pantograph, const std::string& quantity, auto valueOf) {
        DistributionRow row;
        row.pantograph = pantograph;
        row.quantity = quantity;
        std::vector<std::string> rangeCases;
        for (const CaseResult* r : ok) {
            const double v = valueOf(*r);
            if (std::isnan(v)) {
                continue;
            }
            row.values.push_back(v);
            rangeCases.push_back(ranges.ranges ? post::chooseCase(*ranges.ranges, study.cases.at(r->number - 1).model,
                                                                   ranges.caseName).name
                                               : std::string());
        }
        row.summary = summarize(row.values);
        if (ranges.ranges) {
            assessRow(row, rangeCases, *ranges.ranges);
        }
        table.rows.push_back(std::move(row));
    };
    for (const std::string& name : study.pantographs) {
        for (std::size_t k = 0; k < kPantographQuantities.size(); ++k) {
            addRow(name, kPantographQuantities[k], [&](const CaseResult& r) {
                const PantographRow* p = rowOf(r, name);
                return p ? quantityOf(*p, k) : kNaN;
            });
        }
    }
    if (!study.pantographs.empty()) {
        addRow("", kUplift, [](const CaseResult& r) {
            return r.maxUpliftAtSupports ? 1000.0 * *r.maxUpliftAtSupports : kNaN; // mm
        });
    }
    addRow("", kUniformity[0], [](const CaseResult& r) { return r.uniformity ? r.uniformity->worstU : kNaN; });
    addRow("", kUniformity[1], [](const CaseResult& r) {
        return r.uniformity && std::isfinite(r.uniformity->worstRatio) ? r.uniformity->worstRatio : kNaN;
    });
    addRow("", kUniformity[2], [](const CaseResult& r) { return r.uniformity ? r.uniformity->meanU : kNaN; });
    if (study.criteria) {
        addCriteriaShares(table, study, ok);
    }
    return table;
}

std::string distributionCsv(const DistributionTable& table) {
    CsvWriter csv({"pantograph", "quantity", "cases", "mean", "std", "min", "p5", "p50", "p95", "max", "range_case",
                   "range_lo", "range_hi", "assessed", "in_range_percent"});
    for (const DistributionRow& row : table.rows) {
        csv.field(row.pantograph).field(row.quantity).field(row.summary.count);
        for (const double v : summaryValues(row.summary)) {
            csv.rawField(csvCell(v));
        }
        csv.field(row.rangeCase).rawField(csvCell(row.lo)).rawField(csvCell(row.hi));
        if (table.rangesName.empty()) {
            csv.emptyField().emptyField();
        } else {
            csv.field(row.assessed).rawField(csvCell(inRangePercent(row)));
        }
        csv.endRow();
    }
    return csv.take();
}

std::string distributionJson(const DistributionTable& table) {
    Json root;
    root["format"] = "catenary-studio-distribution";
    root["version"] = 1;
    root["title"] = table.title;
    root["cases"] = table.cases;
    root["succeeded"] = table.succeeded;
    root["percentiles"] = "linear interpolation between order statistics (type 7)";
    root["ranges"] = table.rangesName.empty() ? Json(nullptr) : Json(table.rangesName);
    Json rows = Json::array();
    for (const DistributionRow& row : table.rows) {
        Json item;
        item["pantograph"] = row.pantograph.empty() ? Json(nullptr) : Json(row.pantograph);
        item["quantity"] = row.quantity;
        item["cases"] = row.summary.count;
        const auto values = summaryValues(row.summary);
        for (std::size_t k = 0; k < values.size(); ++k) {
            item[kSummaryColumns[k]] = jsonCell(values[k]);
        }
        if (!table.rangesName.empty()) {
            item["range"] = {{"case", row.rangeCase.empty() ? Json(nullptr) : Json(row.rangeCase)},
                             {"lo", jsonCell(row.lo)},
                             {"hi", jsonCell(row.hi)},
                             {"assessed", row.assessed},
                             {"in_range", row.inRange},
                             {"in_range_percent", jsonCell(inRangePercent(row))}};
        }
        rows.push_back(item);
    }
    root["rows"] = rows;
    if (!table.criteriaName.empty()) {
        Json criteria = Json::array();
        for (const CriterionShare& s : table.criteria) {
            criteria.push_back({{"criterion", s.criterion}, {"subject", s.subject}, {"label", s.label},
                                {"quantity", s.quantity}, {"relation", s.relation}, {"unit", s.unit},
                                {"limit_min", jsonCell(s.limitMin)}, {"limit_max", jsonCell(s.limitMax)},
                                {"passed", s.passed}, {"failed", s.failed}, {"not_assessed", s.notAssessed},
                                {"passed_percent", jsonCell(sharePercent(s.passed, s.assessed()))}});
        }
        root["design_criteria"] = {{"name", table.criteriaName}, {"judged", table.judged}, {"met", table.met},
                                   {"met_percent", jsonCell(sharePercent(table.met, table.judged))},
                                   {"criteria", criteria}};
    }
    return root.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string distributionMarkdown(const DistributionTable& table) {
    const bool withRanges = !table.rangesName.empty();
    std::string md = markdownCell(table.title) + (withRanges ? ", accepted ranges " + markdownCell(table.rangesName) : "") +
                     "\n\n| Pantograph | Quantity | n | Mean | Std | Min | P5 | P50 | P95 | Max |" +
                     (withRanges ? " Range | In range |" : "") + "\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|" +
                     (withRanges ? "---|---:|" : "") + "\n";
    for (const DistributionRow& row : table.rows) {
        const int decimals = isUniformity(row.quantity) ? 3 : row.quantity == "contact_loss_percent" ? 2 : 1;
        const std::string subject = isUniformity(row.quantity) ? "(line)" : "(supports)";
        md += "| " + (row.pantograph.empty() ? subject : markdownCell(row.pantograph)) + " | " +
              markdownCell(rowLabel(row.quantity)) + " | " + std::to_string(row.summary.count) + " |";
        for (const double v : summaryValues(row.summary)) {
            md += " " + fixedCell(v, decimals) + " |";
        }
        if (withRanges) {
            const std::string range = std::isfinite(row.lo) ? "[" + formatNumber(row.lo) + ", " + formatNumber(row.hi) + "]"
                                                             : row.rangeCase.empty() ? "-" : row.rangeCase;
            md += " " + markdownCell(range) + " | " +
                  (row.assessed > 0 ? fixedCell(inRangePercent(row), 1) + " % of " + std::to_string(row.assessed) : "-") +
                  " |";
        }
        md += "\n";
    }
    return md + criteriaMarkdown(table);
}

std::string criteriaMarkdown(const DistributionTable& table) {
    if (table.criteriaName.empty()) {
        return {};
    }
    const std::string& word = table.caseWord;
    std::string md = "\nDesign criteria " + markdownCell(table.criteriaName) + ": every assessed criterion met in " +
                     std::to_string(table.met) + " of " + std::to_string(table.judged) + " " + word + " (" +
                     fixedCell(sharePercent(table.met, table.judged), 1) + " %)\n\n"
                     "| Criterion | Subject | Limit | Met | Failed | Not assessed |\n|---|---|---|---|---:|---:|\n";
    for (const CriterionShare& s : table.criteria) {
        const std::string met = s.assessed() > 0 ? std::to_string(s.passed) + " of " + std::to_string(s.assessed()) +
                                                       " " + word + " (" +
                                                       fixedCell(sharePercent(s.passed, s.assessed()), 1) + " %)"
                                                 : "-";
        md += "| " + markdownCell(s.label) + " | " + markdownCell(s.subject) + " | " + markdownCell(limitText(s)) +
              " | " + met + " | " + std::to_string(s.failed) + " | " + std::to_string(s.notAssessed) + " |\n";
    }
    return md;
}

std::string criteriaCsv(const DistributionTable& table) {
    CsvWriter csv({"criterion", "subject", "label", "quantity", "relation", "limit_min", "limit_max", "unit", "passed",
                   "failed", "not_assessed", "passed_percent"});
    for (const CriterionShare& s : table.criteria) {
        csv.field(s.criterion).field(s.subject).field(s.label).field(s.quantity).field(s.relation);
        csv.rawField(csvCell(s.limitMin)).rawField(csvCell(s.limitMax)).field(s.unit);
        csv.field(s.passed).field(s.failed).field(s.notAssessed);
        csv.rawField(csvCell(sharePercent(s.passed, s.assessed()))).endRow();
    }
    return csv.take();
}

void writeDistributionOutputs(const DistributionTable& table, const std::filesystem::path& outDir) {
    std::filesystem::create_directories(outDir);
    writeFileAtomically(outDir / "distribution.csv", distributionCsv(table));
    writeFileAtomically(outDir / "distribution.json", distributionJson(table));
    writeFileAtomically(outDir / "distribution.md", distributionMarkdown(table));
    if (!table.criteriaName.empty()) {
        writeFileAtomically(outDir / "distribution_criteria.csv", criteriaCsv(table));
    } else {
        std::error_code ec; // an earlier judged study's shares would not describe this one
        std::filesystem::remove(outDir / "distribution_criteria.csv", ec);
    }
}

} // namespace catenary::study
