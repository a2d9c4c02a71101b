#include "ReportSummary.h"

#include "AssessmentRun.h"
#include "ReportTables.h"
#include "ReportWriter.h"
#include "post/AssessmentCase.h"
#include "run/Job.h"
#include "util/Units.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <limits>

namespace catenary::ui::report {

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("ReportWriter", text);
}
QString qs(const std::string& text) {
    return QString::fromStdString(text).toHtmlEscaped();
}
QString num(double value, int decimals) {
    return QString::number(value, 'f', decimals);
}

// "250 km/h" on one line.
QString caseText(const std::string& name) {
    return qs(name).replace(QLatin1Char(' '), QChar(0x00a0));
}

// "a", "a and b", "a, b and c".
QString listed(const QStringList& items) {
    if (items.size() < 2) {
        return items.join(QString());
    }
    return tr("%1 and %2").arg(items.mid(0, items.size() - 1).join(QStringLiteral(", ")), items.back());
}

QString counted(std::size_t n, const char* one, const char* many) {
    return QStringLiteral("%1 %2").arg(n).arg(tr(n == 1 ? one : many));
}

// Why a run with a contact analysis has no case of the ranges, for a client.
QString noCase(const post::RangeSpec& ranges, const post::CaseChoice& choice, const QString& caseName) {
    if (choice.unknownCase) {
        return tr("Not assessed: the %1 have no case '%2'.").arg(qs(ranges.name), caseName.toHtmlEscaped());
    }
    QStringList cases;
    for (const auto& entry : ranges.cases) {
        cases << qs(entry.first);
    }
    return tr("Not assessed against the %1: they are given for %2; this run is at %3 km/h.")
        .arg(qs(ranges.name), listed(cases), num(choice.speedKmh, 1));
}

QString verdictText(const AssessmentOutcome& outcome) {
    if (!outcome.assessment) {
        return outcome.notAssessed;
    }
    const post::Assessment& a = *outcome.assessment;
    QStringList failed;
    for (const post::AssessmentRow& r : a.rows) {
        if (!r.pass) {
            failed << tr("%1 of %2: %3, accepted %4")
                          .arg(quantityName(r.quantity), qs(r.pantograph), formatAssessedValue(r),
                               formatRange(r));
        }
    }
    if (a.pass()) {
        return tr("Pass: all %1 assessed values are within their accepted ranges (case %2).")
            .arg(a.rows.size())
            .arg(caseText(a.caseName));
    }
    return tr("Fail: %1 of the %2 assessed values %3 outside %4 accepted range (case %5): %6.")
        .arg(failed.size())
        .arg(a.rows.size())
        .arg(failed.size() == 1 ? tr("is") : tr("are"), failed.size() == 1 ? tr("its") : tr("their"),
             caseText(a.caseName), failed.join(QStringLiteral("; ")));
}

QString trainText(const Model& model) {
    if (model.train.pantographs.empty()) {
        return tr("none");
    }
    QStringList pantographs;
    for (const PantographSpec& p : model.train.pantographs) {
        pantographs << tr("%1 (model %2, offset %3 m)")
                           .arg(qs(p.name), qs(p.model), QString::number(p.offset, 'g', 6));
    }
    return tr("%1 km/h; %2: %3")
        .arg(num(kmPerHourFromMetresPerSecond(model.train.speed), 1),
             counted(model.train.pantographs.size(), "pantograph", "pantographs"), listed(pantographs));
}

// Per pantograph: the statistics of the assessed band and the uplift at the supports.
QString contactText(const JobResult& result) {
    QStringList lines;
    for (const post::PantographAnalysis& p : result.contact->pantographs) {
        const post::ForceStatistics& s = p.statistics;
        lines << tr("%1: Fm %2 N, σ %3 N, Fm + 3σ %4 N, Fm − 3σ %5 N, loss of contact %6 %")
                     .arg(qs(p.name), num(s.mean, 1), num(s.std, 1), num(s.statMax, 1), num(s.statMin, 1),
                          num(p.contactLossPercent, 2));
    }
    lines << tr("largest uplift at a contact-wire support: %1 mm")
                 .arg(num(1000.0 * result.contact->maxUpliftAtSupports, 1));
    // a value and its unit, and a symbol and its value, on one line
    static const QRegularExpression unit(QStringLiteral("(\\d) (N|%|mm)(?!\\w)|(Fm|σ|3σ) (?=[-\\d])"));
    return lines.join(QStringLiteral("<br>")).replace(unit, QStringLiteral("\\1\\3\u00a0\\2"));
}

// " (file ranges.json)" for ranges given in a file; nothing for the program's own.
QString fromFile(const AssessmentOutcome& outcome) {
    return outcome.source.isEmpty() ? QString() : tr(" (file %1)").arg(outcome.source);
}

QString keyRow(const QString& key, const QString& value, const QString& colour = QString()) {
    return QStringLiteral("<tr><td width=\"22%\" bgcolor=\"#e8e8e8\"><b>%1</b></td><td%3>%2</td></tr>")
        .arg(key, value, colour.isEmpty() ? QString() : QStringLiteral(" bgcolor=\"%1\"").arg(colour));
}

} // namespace

QString quantityName(const std::string& quantity) {
    static const std::pair<const char*, const char*> names[] = {
        {"mean_N", "Mean contact force Fm [N]"},
        {"std_N", "Standard deviation σ [N]"},
        {"stat_max_N", "Statistical maximum Fm + 3σ [N]"},
        {"stat_min_N", "Statistical minimum Fm − 3σ [N]"},
        {"max_N", "Actual maximum [N]"},
        {"min_N", "Actual minimum [N]"},
        {"max_uplift_at_supports_mm", "Largest uplift at the supports [mm]"},
        {"contact_loss_percent", "Loss of contact [%]"}};
    for (const auto& [key, name] : names) {
        if (quantity == key) {
            return tr(name);
        }
    }
    return qs(post::quantityLabel(quantity));
}

QString lineExtent(const Model& model) {
    double start = std::numeric_limits<double>::max(), end = -start;
    std::size_t spans = 0;
    for (const SectionSpec& section : model.sections) {
        double x = section.start;
        for (double length : section.spanLengths) {
            x += length;
        }
        spans += section.spanLengths.size();
        start = std::min(start, section.start);
        end = std::max(end, x);
    }
    if (model.sections.empty()) {
        return tr("no sections");
    }
    return tr("%1, %2, %3 m of line (x = %4 to %5 m)")
        .arg(counted(model.sections.size(), "section", "sections"), counted(spans, "span", "spans"),
             num(end - start, 1), num(start, 1), num(end, 1));
}

AssessmentOutcome assessForReport(const Model& model, const JobResult& result, const ReportOptions& options) {
    AssessmentOutcome outcome;
    outcome.source =
        options.rangesFile.isEmpty() ? QString() : QFileInfo(options.rangesFile).fileName().toHtmlEscaped();
    if (!result.contact || result.contact->pantographs.empty()) {
        outcome.notAssessed = model.train.pantographs.empty() || !result.dynamics
                                  ? tr("Not assessed: the run is a static analysis without a train passing.")
                                  : tr("Not assessed: the run has no contact analysis.");
        return outcome;
    }
    post::RangeSpec ranges;
    try {
        ranges = loadRangesFile(options.rangesFile);
    } catch (const std::exception&) { // its message names the file with its folder
        outcome.notAssessed = tr("Not assessed: the ranges file %1 cannot be read.").arg(outcome.source);
        return outcome;
    }
    outcome.ranges = qs(ranges.name);
    outcome.signal = qs(ranges.signal);
    const post::CaseChoice choice = post::chooseCase(ranges, model, options.caseName.toStdString());
    if (choice.name.empty()) {
        outcome.notAssessed = noCase(ranges, choice, options.caseName);
        return outcome;
    }
    try {
        outcome.assessment = post::assess(ranges, choice.name, post::assessedValues(*result.contact));
    } catch (const std::exception& e) {
        outcome.notAssessed = tr("Not assessed: %1").arg(QString::fromUtf8(e.what()).toHtmlEscaped());
    }
    return outcome;
}

QString summaryHtml(const Model& model, const JobResult& result, const AssessmentOutcome& outcome,
                    const QString& modelFile, const std::optional<DesignVerdict>& design) {
    QString html = QStringLiteral("<h2>%1</h2>").arg(tr("Summary"));
    html += tableStart();
    html += keyRow(tr("Model"),
                   qs(model.name) +
                       (modelFile.isEmpty() ? QString() : tr(" (file %1)").arg(modelFile.toHtmlEscaped())));
    html += keyRow(tr("Line"), lineExtent(model));
    html += keyRow(tr("Train"), trainText(model));
    if (result.contact && !result.contact->pantographs.empty()) {
        const post::PantographAnalysis& first = result.contact->pantographs.front();
        const QString band = model.analysis.filters.empty() ? tr("unfiltered")
                                                            : tr("filtered %1–%2 Hz")
                                                                  .arg(model.analysis.filters.front().low)
                                                                  .arg(model.analysis.filters.front().high);
        html +=
            keyRow(tr("Analysis section"),
                   tr("x = %1 to %2 m; contact force %3").arg(num(first.from, 1), num(first.to, 1), band));
        html += keyRow(tr("Contact force"), contactText(result));
    }
    if (outcome.assessment) {
        html +=
            keyRow(tr("Assessed against"), tr("%1%2, case %3; %4")
                                               .arg(outcome.ranges, fromFile(outcome),
                                                    caseText(outcome.assessment->caseName), outcome.signal));
    }
    const QString colour = !outcome.assessment          ? QStringLiteral("#f0f0f0")
                           : outcome.assessment->pass() ? QStringLiteral("#c8f0c8")
                                                        : QStringLiteral("#ffc8c8");
    if (design) {
        html += keyRow(tr("Design criteria"), tr("%1: <b>%2</b>").arg(design->criteria, design->text),
                       design->failed ? QStringLiteral("#ffc8c8") : QStringLiteral("#c8f0c8"));
        html += keyRow(tr("Simulation check (EN 50318 ranges, made for the reference model)"),
                       verdictText(outcome), colour);
    } else {
        html += keyRow(tr("Verdict"), QStringLiteral("<b>%1</b>").arg(verdictText(outcome)), colour);
    }
    return html + QStringLiteral("</table>");
}

QString assessmentHtml(const AssessmentOutcome& outcome, int& tables) {
    QString html = QStringLiteral("<h2>%1</h2>").arg(tr("Assessment"));
    if (!outcome.assessment) {
        return html + QStringLiteral("<p>%1</p>").arg(outcome.notAssessed);
    }
    html += QStringLiteral("<p>%1</p>")
                .arg(tr("Ranges: %1%2, case %3. Signal: %4.")
                         .arg(outcome.ranges, fromFile(outcome), caseText(outcome.assessment->caseName),
                              outcome.signal));
    html += tableCaption(tables, tr("Assessment of the contact force against the accepted ranges"));
    html +=
        tableStart() +
        tableRow({tr("Pantograph"), tr("Quantity"), tr("Value"), tr("Accepted range"), tr("Result")}, true);
    for (const post::AssessmentRow& r : outcome.assessment->rows) {
        html +=
            QStringLiteral("<tr><td>%1</td><td>%2</td><td align=\"right\">%3</td><td align=\"right\">%4</td>"
                           "<td align=\"center\" bgcolor=\"%5\"><b>%6</b></td></tr>")
                .arg(qs(r.pantograph), quantityName(r.quantity), formatAssessedValue(r), formatRange(r),
                     r.pass ? QStringLiteral("#c8f0c8") : QStringLiteral("#ffc8c8"),
                     r.pass ? tr("pass") : tr("fail"));
    }
    return html + QStringLiteral("</table><p><b>%1</b></p>").arg(verdictText(outcome));
}

} // namespace catenary::ui::report
