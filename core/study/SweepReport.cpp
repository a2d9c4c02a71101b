#include "study/SweepReport.h"

#include "study/ParameterLabel.h"
#include "study/TableCells.h"

#include "util/AtomicFile.h"
#include "util/Csv.h"
#include "util/Markdown.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

namespace catenary::study {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kMillimetresPerMetre = 1000.0;

// The statistics columns per pantograph, in the order of the CSV.
constexpr std::array<const char*, 7> kStatColumns = {"mean_N",  "std_N", "stat_max_N", "stat_min_N",
                                                     "max_N",   "min_N", "contact_loss_percent"};

std::array<double, 7> statValues(const PantographRow& p) {
    return {p.mean, p.std, p.statMax, p.statMin, p.max, p.min, p.contactLossPercent};
}

std::vector<const CaseResult*> byNumber(const std::vector<CaseResult>& results) {
    std::vector<const CaseResult*> sorted;
    for (const CaseResult& r : results) {
        sorted.push_back(&r);
    }
    std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->number < b->number; });
    return sorted;
}

const StudyCase& caseOf(const PreparedStudy& study, const CaseResult& r) {
    return study.cases.at(r.number - 1);
}

// Statistics of pantograph `name` in a result (nullptr when absent, e.g. a failed case).
const PantographRow* rowOf(const CaseResult& r, const std::string& name) {
    for (const PantographRow& p : r.pantographs) {
        if (p.name == name) {
            return &p;
        }
    }
    return nullptr;
}

std::string xmlEscaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

// Evenly spaced round ticks (steps 1, 2 or 5 times a power of ten) covering [lo, hi].
std::vector<double> niceTicks(double lo, double hi, double& axisLo, double& axisHi) {
    const double span = hi - lo;
    const double raw = span / 5.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        step = m * magnitude;
        if (span / step <= 6.0) {
            break;
        }
    }
    axisLo = std::floor(lo / step) * step;
    axisHi = std::ceil(hi / step) * step;
    std::vector<double> ticks;
    for (double t = axisLo; t <= axisHi + 0.5 * step; t += step) {
        ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
    }
    return ticks;
}

std::string tickLabel(double v) {
    std::array<char, 32> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "%g", v);
    return buffer.data();
}

// The line's elasticity uniformity: worst u, worst e_max/e_min, mean u (NaN: none).
constexpr std::array<const char*, 3> kUniformityColumns = {"worst_uniformity_u", "worst_elasticity_ratio",
                                                           "mean_uniformity_u"};

std::array<double, 3> uniformityValues(const CaseResult& r) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    if (!r.uniformity) {
        return {nan, nan, nan};
    }
    return {r.uniformity->worstU, r.uniformity->worstRatio, r.uniformity->meanU};
}

// "met", or "failed: <the failed criteria's labels with subject>".
std::string designCell(const CaseResult& r) {
    const std::string verdict = caseVerdict(r);
    if (verdict != "failed") {
        return verdict.empty() ? "-" : verdict;
    }
    std::string failed;
    for (const CriterionOutcome& c : r.criteria) {
        if (c.verdict == post::Verdict::Failed) {
            failed += (failed.empty() ? "" : "; ") + markdownCell(c.label + " (" + c.subject + ")");
        }
    }
    return "failed: " + failed;
}

std::string verdictCell(const CaseResult& r, const CriterionColumn& column) {
    const CriterionOutcome* c = outcomeOf(r, column);
    return c ? std::string(post::verdictName(c->verdict)) : std::string();
}

} // namespace

std::string sweepCsv(const PreparedStudy& study, const std::vector<CaseResult>& results) {
    CsvWriter csv;
    csv.field("case");
    for (const ParameterSpec& p : study.spec.parameters) {
        csv.field(p.path);
    }
    for (const std::string& name : study.pantographs) {
        for (const char* column : kStatColumns) {
            csv.field(name + ":" + column);
        }
    }
    csv.field("max_uplift_at_supports_mm");
    for (const char* column : kUniformityColumns) {
        csv.field(column);
    }
    const std::vector<CriterionColumn> criteria = criterionColumns(results);
    if (study.criteria) {
        csv.field("design_verdict");
        for (const CriterionColumn& k : criteria) {
            csv.field("criterion:" + k.criterion + ":" + k.subject);
        }
    }
    csv.field("wall_s").field("status").endRow();
    for (const CaseResult* r : byNumber(results)) {
        const StudyCase& c = caseOf(study, *r);
        csv.field(r->number);
        for (std::size_t p = 0; p < study.spec.parameters.size(); ++p) {
            csv.field(study.spec.parameters[p].values[c.valueIndex[p]].label());
        }
        for (const std::string& name : study.pantographs) {
            const PantographRow* row = rowOf(*r, name);
            for (std::size_t k = 0; k < kStatColumns.size(); ++k) {
                csv.rawField(row ? csvCell(statValues(*row)[k]) : std::string());
            }
        }
        csv.rawField(r->maxUpliftAtSupports ? csvCell(kMillimetresPerMetre * *r->maxUpliftAtSupports) : std::string());
        for (const double v : uniformityValues(*r)) {
            csv.rawField(csvCell(v));
        }
        if (study.criteria) {
            csv.field(caseVerdict(*r));
            for (const CriterionColumn& k : criteria) {
                csv.field(verdictCell(*r, k));
            }
        }
        csv.rawField(fixedCell(r->wallSeconds, 3)).field(r->status).endRow();
    }
    return csv.take();
}

std::string sweepJson(const PreparedStudy& study, const std::vector<CaseResult>& results) {
    Json root;
    root["format"] = "catenary-studio-sweep";
    root["version"] = 1;
    root["model"] = study.spec.model.string();
    root["model_name"] = study.base.name;
    root["mode"] = modeName(study.spec.mode);
    if (study.spec.mode == StudyMode::Random) {
        root["samples"] = study.spec.samples;
        root["seed"] = study.spec.seed;
    }
    Json params = Json::array();
    for (const ParameterSpec& p : study.spec.parameters) {
        if (p.distribution) { // the samples are in the cases
            params.push_back({{"path", p.path}, {"distribution", Json::parse(p.distribution->json)}});
            continue;
        }
        Json values = Json::array();
        for (const ParameterValue& v : p.values) {
            values.push_back(Json::parse(v.json));
        }
        params.push_back({{"path", p.path}, {"values", values}});
    }
    root["parameters"] = params;
    if (study.criteria) {
        root["criteria"] = {{"name", study.criteria->name}, {"supply", study.choice.supply},
                            {"variant", study.choice.variant}};
    }
    Json cases = Json::array();
    for (const CaseResult* r : byNumber(results)) {
        const StudyCase& c = caseOf(study, *r);
        Json item;
        item["case"] = r->number;
        item["folder"] = caseFolder(study, r->number);
        Json values = Json::object();
        for (std::size_t p = 0; p < study.spec.parameters.size(); ++p) {
            values[study.spec.parameters[p].path] = Json::parse(study.spec.parameters[p].values[c.valueIndex[p]].json);
        }
        item["values"] = values;
        Json rows = Json::array();
        for (const PantographRow& p : r->pantographs) {
            Json row;
            row["name"] = p.name;
            const auto stats = statValues(p);
            for (std::size_t k = 0; k < kStatColumns.size(); ++k) {
                row[kStatColumns[k]] = jsonCell(stats[k]);
            }
            rows.push_back(row);
        }
        item["pantographs"] = rows;
        item["max_uplift_at_supports_mm"] =
            r->maxUpliftAtSupports ? jsonCell(kMillimetresPerMetre * *r->maxUpliftAtSupports) : Json(nullptr);
        const auto uniformity = uniformityValues(*r);
        for (std::size_t k = 0; k < kUniformityColumns.size(); ++k) {
            item[kUniformityColumns[k]] = jsonCell(uniformity[k]);
        }
        if (study.criteria) {
            item["design_verdict"] = r->criteria.empty() ? Json(nullptr) : Json(caseVerdict(*r));
            Json outcomes = Json::array();
            for (const CriterionOutcome& o : r->criteria) {
                outcomes.push_back({{"criterion", o.criterion}, {"subject", o.subject},
                                    {"verdict", std::string(post::verdictName(o.verdict))},
                                    {"value", jsonCell(o.value)}, {"limit", jsonCell(o.limit)}, {"unit", o.unit}});
            }
            item["criteria"] = outcomes;
        }
        item["wall_s"] = r->wallSeconds;
        item["status"] = r->status;
        cases.push_back(item);
    }
    root["cases"] = cases;
    return root.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string sweepMarkdown(const PreparedStudy& study, const std::vector<CaseResult>& results) {
    std::string header = "| Case |";
    std::string rule = "|---:|";
    for (const ParameterSpec& p : study.spec.parameters) {
        header += " " + markdownCell(p.path) + " |";
        rule += "---:|";
    }
    const bool several = study.pantographs.size() > 1;
    for (const std::string& name : study.pantographs) {
        const std::string prefix = several ? markdownCell(name) + " " : "";
        for (const char* column : {"Fm (N)", "σ (N)", "Fm+3σ (N)", "Fm−3σ (N)", "max (N)", "min (N)", "loss (%)"}) {
            header += " " + prefix + column + " |";
            rule += "---:|";
        }
    }
    header += " Uplift (mm) | Worst u | Worst e_max/e_min | Mean u |";
    rule += "---:|---:|---:|---:|";
    if (study.criteria) {
        header += " Design |";
        rule += "---|";
    }
    header += " Wall (s) | Status |\n";
    rule += "---:|---|\n";
    std::string md = "Parameter study of " + markdownCell(study.base.name) + " (" + study.spec.model.filename().string() +
                     ", mode " + modeName(study.spec.mode) + ")\n\n" + header + rule;
    for (const CaseResult* r : byNumber(results)) {
        const StudyCase& c = caseOf(study, *r);
        md += "| " + std::to_string(r->number) + " |";
        for (std::size_t p = 0; p < study.spec.parameters.size(); ++p) {
            md += " " + markdownCell(study.spec.parameters[p].values[c.valueIndex[p]].label()) + " |";
        }
        for (const std::string& name : study.pantographs) {
            const PantographRow* row = rowOf(*r, name);
            for (std::size_t k = 0; k < kStatColumns.size(); ++k) {
                md += " " + (row ? fixedCell(statValues(*row)[k], k + 1 == kStatColumns.size() ? 2 : 1) : "-") + " |";
            }
        }
        md += " " + (r->maxUpliftAtSupports ? fixedCell(kMillimetresPerMetre * *r->maxUpliftAtSupports, 1) : "-") + " |";
        const auto uniformity = uniformityValues(*r);
        md += " " + fixedCell(uniformity[0], 3) + " | " + fixedCell(uniformity[1], 2) + " | " +
              fixedCell(uniformity[2], 3) + " |";
        if (study.criteria) {
            md += " " + designCell(*r) + " |";
        }
        md += " " + fixedCell(r->wallSeconds, 2) + " | " + markdownCell(r->status) + " |\n";
    }
    return md;
}

namespace {

constexpr double kSvgWidth = 640.0, kSvgHeight = 400.0;
constexpr double kLeft = 70.0, kRight = 20.0, kTop = 40.0, kBottom = 60.0;
constexpr double kPlotW = kSvgWidth - kLeft - kRight, kPlotH = kSvgHeight - kTop - kBottom;

struct SweepPoint {
    double x, mean, std;
};

// An SVG document being written, with one format buffer.
struct Svg {
    std::string out;
    char buf[256];
    void text(double x, double y, const std::string& s, const char* anchor, const char* extra = "") {
        std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\"%s>", x, y, anchor, extra);
        out += buf + xmlEscaped(s) + "</text>\n";
    }
};

// The plot's axes: ranges with round ticks, and the maps to SVG coordinates.
struct PlotAxes {
    double xLo = 0.0, xHi = 0.0, yLo = 0.0, yHi = 0.0;
    std::vector<double> xTicks, yTicks;
    double px(double x) const { return kLeft + (x - xLo) / (xHi - xLo) * kPlotW; }
    double py(double y) const { return kTop + kPlotH - (y - yLo) / (yHi - yLo) * kPlotH; }
};

// The cases along the first parameter, the others held at the values of case 1, sorted by x.
std::vector<SweepPoint> sweepPoints(const PreparedStudy& study, const std::vector<CaseResult>& results, bool numeric,
                                    const std::string& pantograph) {
    const ParameterSpec& param = study.spec.parameters.front();
    std::vector<SweepPoint> points;
    for (const CaseResult& r : results) {
        const StudyCase& c = caseOf(study, r);
        bool onLine = true; // random cases differ in every parameter: all are drawn
        for (std::size_t p = 1; p < c.valueIndex.size() && study.spec.mode != StudyMode::Random; ++p) {
            onLine = onLine && c.valueIndex[p] == study.cases.front().valueIndex[p];
        }
        const PantographRow* row = r.ok ? rowOf(r, pantograph) : nullptr;
        if (onLine && row && std::isfinite(row->mean) && std::isfinite(row->std)) {
            const std::size_t k = c.valueIndex[0];
            points.push_back({numeric ? *param.values[k].number : static_cast<double>(k), row->mean, row->std});
        }
    }
    std::sort(points.begin(), points.end(), [](const SweepPoint& a, const SweepPoint& b) { return a.x < b.x; });
    return points;
}

// x over the points (or the value indices of a non-numeric parameter), y over Fm +- 3 sigma.
PlotAxes plotAxes(const std::vector<SweepPoint>& points, const ParameterSpec& param, bool numeric) {
    double xLo = points.front().x, xHi = points.back().x;
    if (!numeric) {
        xLo = 0.0;
        xHi = static_cast<double>(param.values.size() - 1);
    }
    double yLo = std::numeric_limits<double>::infinity(), yHi = -yLo;
    for (const SweepPoint& p : points) {
        yLo = std::min(yLo, p.mean - 3.0 * p.std);
        yHi = std::max(yHi, p.mean + 3.0 * p.std);
    }
    // A single value or a flat line still needs an axis of some extent.
    const auto widen = [](double& lo, double& hi) {
        if (hi - lo <= 1e-9 * std::max(1.0, std::abs(hi))) {
            const double pad = std::max(1.0, 0.1 * std::abs(hi));
            lo -= pad;
            hi += pad;
        }
    };
    widen(xLo, xHi);
    widen(yLo, yHi);
    PlotAxes axes;
    axes.xLo = xLo;
    axes.xHi = xHi;
    if (numeric) {
        axes.xTicks = niceTicks(xLo, xHi, axes.xLo, axes.xHi);
    } else {
        axes.xLo = -0.5;
        axes.xHi = static_cast<double>(param.values.size()) - 0.5;
        for (std::size_t k = 0; k < param.values.size(); ++k) {
            axes.xTicks.push_back(static_cast<double>(k));
        }
    }
    axes.yTicks = niceTicks(yLo, yHi, axes.yLo, axes.yHi);
    return axes;
}

// Grid, ticks, tick labels, frame and axis titles.
void drawFrame(Svg& svg, const PlotAxes& axes, const ParameterSpec& param, bool numeric, const std::string& axisName) {
    for (double t : axes.yTicks) {
        std::snprintf(svg.buf, sizeof svg.buf,
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#dddddd\"/>\n"
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n",
                      kLeft, axes.py(t), kLeft + kPlotW, axes.py(t), kLeft - 5, axes.py(t), kLeft, axes.py(t));
        svg.out += svg.buf;
        svg.text(kLeft - 8, axes.py(t) + 4, tickLabel(t), "end");
    }
    for (std::size_t k = 0; k < axes.xTicks.size(); ++k) {
        const double x = axes.px(axes.xTicks[k]);
        std::snprintf(svg.buf, sizeof svg.buf,
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#dddddd\"/>\n"
                      "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\"/>\n",
                      x, kTop, x, kTop + kPlotH, x, kTop + kPlotH, x, kTop + kPlotH + 5);
        svg.out += svg.buf;
        svg.text(x, kTop + kPlotH + 18, numeric ? tickLabel(axes.xTicks[k]) : param.values[k].label(), "middle");
    }
    std::snprintf(svg.buf, sizeof svg.buf, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
                                           "stroke=\"black\"/>\n", kLeft, kTop, kPlotW, kPlotH);
    svg.out += svg.buf;
    svg.text(kLeft + kPlotW / 2, kSvgHeight - 15, axisName, "middle");
    // text() formats into buf itself: the rotation needs its own storage.
    const std::string rotation = " transform=\"rotate(-90 18 " + tickLabel(kTop + kPlotH / 2) + ")\"";
    svg.text(18, kTop + kPlotH / 2, "contact force (N)", "middle", rotation.c_str());
}

// Curves (mean solid, statistical extremes dashed) and their legend, top right in the plot.
void drawCurves(Svg& svg, const PlotAxes& axes, const std::vector<SweepPoint>& points) {
    struct Curve {
        double sigmas;
        const char* colour;
        const char* dash;
        const char* label;
    };
    const std::array<Curve, 3> curves = {{{3.0, "#c0392b", "6 4", "Fm + 3σ"},
                                          {0.0, "#1f5fa8", "", "Fm"},
                                          {-3.0, "#c0392b", "2 3", "Fm − 3σ"}}};
    for (const Curve& c : curves) {
        std::string pts;
        for (const SweepPoint& p : points) {
            std::snprintf(svg.buf, sizeof svg.buf, "%s%.1f,%.1f", pts.empty() ? "" : " ", axes.px(p.x),
                          axes.py(p.mean + c.sigmas * p.std));
            pts += svg.buf;
        }
        svg.out += std::string("<polyline fill=\"none\" stroke=\"") + c.colour + "\" stroke-width=\"2\"" +
                   (*c.dash ? std::string(" stroke-dasharray=\"") + c.dash + "\"" : std::string()) + " points=\"" +
                   pts + "\"/>\n";
        for (const SweepPoint& p : points) {
            std::snprintf(svg.buf, sizeof svg.buf, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"%s\"/>\n",
                          axes.px(p.x), axes.py(p.mean + c.sigmas * p.std), c.colour);
            svg.out += svg.buf;
        }
    }
    for (std::size_t k = 0; k < curves.size(); ++k) {
        const double y = kTop + 16 + 16 * static_cast<double>(k);
        const double x = kLeft + kPlotW - 110;
        std::snprintf(svg.buf, sizeof svg.buf, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                                               "stroke-width=\"2\"%s/>\n", x, y - 4, x + 24, y - 4, curves[k].colour,
                      *curves[k].dash ? (std::string(" stroke-dasharray=\"") + curves[k].dash + "\"").c_str() : "");
        svg.out += svg.buf;
        svg.text(x + 30, y, curves[k].label, "start");
    }
}

} // namespace

std::string sweepSvg(const PreparedStudy& study, const std::vector<CaseResult>& results) {
    Svg svg;
    svg.out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"400\" viewBox=\"0 0 640 400\" "
              "font-family=\"sans-serif\" font-size=\"12\">\n"
              "<rect width=\"640\" height=\"400\" fill=\"white\"/>\n";
    const ParameterSpec& param = study.spec.parameters.front();
    const bool numeric = std::all_of(param.values.begin(), param.values.end(),
                                     [](const ParameterValue& v) { return v.number.has_value(); });
    const std::string pantograph = study.pantographs.empty() ? std::string() : study.pantographs.front();
    const std::vector<SweepPoint> points = sweepPoints(study, results, numeric, pantograph);
    const std::string axisName = parameterLabel(param.path); // "train speed [km/h]", not the pointer
    svg.text(kSvgWidth / 2, 22, "Contact force of " + (pantograph.empty() ? std::string("-") : pantograph) +
                                    " against " + axisName.substr(0, axisName.find(" [")), "middle",
             " font-size=\"14\"");
    if (points.empty()) {
        svg.text(kSvgWidth / 2, kSvgHeight / 2, "no finished case with a pantograph to plot", "middle");
        return svg.out + "</svg>\n";
    }
    const PlotAxes axes = plotAxes(points, param, numeric);
    drawFrame(svg, axes, param, numeric, axisName);
    drawCurves(svg, axes, points);
    return svg.out + "</svg>\n";
}

void writeSweepOutputs(const PreparedStudy& study, const std::vector<CaseResult>& results,
                       const std::filesystem::path& outDir) {
    std::filesystem::create_directories(outDir);
    writeFileAtomically(outDir / "sweep.csv", sweepCsv(study, results));
    writeFileAtomically(outDir / "sweep.json", sweepJson(study, results));
    writeFileAtomically(outDir / "sweep.md", sweepMarkdown(study, results));
    writeFileAtomically(outDir / "sweep.svg", sweepSvg(study, results));
}

} // namespace catenary::study
