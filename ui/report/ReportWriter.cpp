#include "ReportWriter.h"

#include "AssessmentRun.h"
#include "ChartView.h"
#include "LineView3D.h"
#include "ReportPages.h"
#include "ReportSummary.h"
#include "ReportTables.h"
#include "ResultCharts.h"
#include "StatisticsTable.h"

#include "run/Job.h"
#include "util/AtomicFile.h"
#include "util/Units.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QDateTime>
#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>
#include <QPageLayout>
#include <QPageSize>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QTextDocument>
#include <QTimer>
#include <QUrl>

#include <algorithm>
#include <cmath>
#include <limits>

namespace catenary::ui {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("ReportWriter", text); }

// "1 span", "10 spans".
QString counted(std::size_t n, const char* one, const char* many) {
    return QStringLiteral("%1 %2").arg(n).arg(tr(n == 1 ? one : many));
}
QString qs(const std::string& text) { return QString::fromStdString(text).toHtmlEscaped(); }
QString num(double value, int decimals) { return QString::number(value, 'f', decimals); }

QString row(const QStringList& cells, bool header = false) { return report::tableRow(cells, header); }
using report::tableStart;

// One sentence per stitch wire: its length, the supports that carry it (counted from 1, as the
// charts count them) and its tension.
QString stitchText(const Model& model, const JobResult& result) {
    QString html;
    for (std::size_t s = 0; s < model.sections.size(); ++s) {
        for (const WireSpec& wire : model.sections[s].wires) {
            if (wire.role != WireRole::Stitch) {
                continue;
            }
            QStringList supports;
            for (const MeshWire& w : result.mesh.wires) {
                if (w.section == static_cast<int>(s) && w.name == wire.name && w.stitchSupport >= 0) {
                    supports << QString::number(w.stitchSupport + 1);
                }
            }
            html += QStringLiteral("<p>%1</p>")
                        .arg(tr("Stitch wire %1 in section %2: %3 m from clamp to clamp on the messenger, at %4 "
                                "(supports counted from 1 at the section start), cut to carry %5 N in the design "
                                "state.")
                                 .arg(qs(wire.name), qs(model.sections[s].name), num(wire.stitchLength.value_or(0.0), 1),
                                      supports.isEmpty() ? tr("no support")
                                                         : tr("supports %1").arg(supports.join(QStringLiteral(", "))),
                                      num(wire.tension, 0)));
        }
    }
    return html;
}

QString modelSummary(const Model& model, const JobResult& result, int& tables) {
    QString html = QStringLiteral("<h2>%1</h2>").arg(tr("Model"));
    html += report::tableCaption(tables, tr("Tension sections"));
    html += tableStart() + row({tr("Section"), tr("Start [m]"), tr("Spans"), tr("Span lengths [m]"),
                                tr("Contact height [m]"), tr("Encumbrance [m]")}, true);
    for (const SectionSpec& section : model.sections) {
        QStringList lengths;
        for (double length : section.spanLengths) {
            lengths << QString::number(length, 'g', 6);
        }
        lengths.removeDuplicates();
        html += row({qs(section.name), num(section.start, 1), QString::number(section.spanLengths.size()),
                     lengths.join(QStringLiteral(", ")), num(section.contactHeight, 3), num(section.encumbrance, 3)});
    }
    html += QStringLiteral("</table><p>%1.</p>").arg(report::lineExtent(model));
    html += report::tableCaption(tables, tr("Wires"));
    html += tableStart() + row({tr("Section"), tr("Wire"), tr("Role"), tr("Design tension [N]"),
                                tr("Static horizontal tension [N]"), tr("Mass [kg/m]"), tr("EA [N]"),
                                tr("EI [N m²]"), tr("Tensioning")}, true);
    for (const SectionSpec& section : model.sections) {
        for (const WireSpec& wire : section.wires) {
            QString horizontal = QStringLiteral("–");
            for (const WireTensionSummary& summary : result.statics.wires) {
                if (summary.wire == wire.name) {
                    horizontal = num(summary.horizontalTension, 0);
                }
            }
            html += row({qs(section.name), qs(wire.name), QString::fromLatin1(toString(wire.role)),
                         num(wire.tension, 0), horizontal, QString::number(wire.massPerLength, 'g', 4),
                         QString::number(wire.axialStiffness, 'g', 4), QString::number(wire.bendingStiffness, 'g', 4),
                         wire.tensioning == Tensioning::Fixed ? tr("fixed") : tr("automatic")});
        }
    }
    html += QStringLiteral("</table>");
    html += stitchText(model, result);
    int patterns = 0;
    for (const SectionSpec& section : model.sections) {
        patterns += static_cast<int>(section.droppers.size());
    }
    html += QStringLiteral("<p>%1</p>")
                .arg(tr("Droppers: %1 in %2. Pantograph models: %3. Train: %4.")
                         .arg(result.mesh.droppers.size())
                         .arg(counted(static_cast<std::size_t>(patterns), "pattern", "patterns"))
                         .arg(model.pantographModels.size())
                         .arg(model.train.pantographs.empty()
                                  ? tr("none")
                                  : tr("%1 at %2 km/h")
                                        .arg(counted(model.train.pantographs.size(), "pantograph", "pantographs"),
                                             num(kmPerHourFromMetresPerSecond(model.train.speed), 1))));
    return html;
}

// The elasticity and its uniformity per span of the analysis section (e in mm/N).
QString uniformityTable(const JobResult& result, int& tables) {
    if (!result.uniformity || result.uniformity->assessedSpans == 0) {
        return QString();
    }
    const post::ElasticityUniformity& u = *result.uniformity;
    QString html = report::tableCaption(tables, tr("Static elasticity of the contact wires per span of the analysis section"));
    html += tableStart() + row({tr("Span"), tr("Wire"), tr("From [m]"), tr("To [m]"), tr("e max [mm/N]"),
                                tr("e min [mm/N]"), tr("Uniformity u"), tr("e max / e min")}, true);
    for (const post::SpanUniformity& span : u.spans) {
        if (!span.inAnalysis || !std::isfinite(span.u)) {
            continue; // a span held all along has no elasticity to judge
        }
        html += row({QString::number(span.span), qs(span.wire), num(span.from, 1), num(span.to, 1),
                     num(1000.0 * span.eMax, 3), num(1000.0 * span.eMin, 3), num(span.u, 3),
                     std::isfinite(span.ratio) ? num(span.ratio, 2) : QStringLiteral("–")});
    }
    html += QStringLiteral("</table>");
    html += QStringLiteral("<p>%1</p>")
                .arg(tr("Uniformity u = (e max − e min) / (e max + e min), the ratio commonly used to compare "
                        "line designs: mean %1, largest %2 over the %3 spans of the analysis section.")
                         .arg(num(u.meanU, 3), num(u.worstU, 3))
                         .arg(u.assessedSpans));
    return html;
}

QString staticSummary(const JobResult& result, int& tables) {
    const StaticResult& s = result.statics;
    double lo = std::numeric_limits<double>::max(), hi = -lo, fLo = lo, fHi = -lo;
    for (const MeshDropper& dropper : result.mesh.droppers) {
        if (dropper.element < 0 || dropper.element >= static_cast<int>(result.mesh.elements.size())) {
            continue;
        }
        const double length = result.mesh.elements[dropper.element].restLength;
        lo = std::min(lo, length);
        hi = std::max(hi, length);
        if (dropper.element < static_cast<int>(s.elementForce.size())) {
            fLo = std::min(fLo, s.elementForce[dropper.element]);
            fHi = std::max(fHi, s.elementForce[dropper.element]);
        }
    }
    QString html = QStringLiteral("<h2>%1</h2>").arg(tr("Static analysis"));
    html += report::tableCaption(tables, tr("Static equilibrium and form-finding"));
    html += tableStart();
    html += row({tr("Converged"), s.converged ? tr("yes") : tr("no: %1").arg(qs(s.message))});
    html += row({tr("Iterations (form-finding iterations)"),
                 QStringLiteral("%1 (%2)").arg(s.iterations).arg(s.formIterations)});
    html += row({tr("Residual force"), tr("%1 N").arg(s.residual, 0, 'g', 3)});
    html += row({tr("Largest contact-wire height error at the droppers"), tr("%1 mm").arg(num(1000.0 * s.maxHeightError, 3))});
    if (lo <= hi) {
        html += row({tr("Dropper unstretched lengths"), tr("%1 … %2 m").arg(num(lo, 3), num(hi, 3))});
        html += row({tr("Dropper forces"), tr("%1 … %2 N").arg(num(fLo, 1), num(fHi, 1))});
    }
    html += row({tr("Slack droppers"), QString::number(s.slackDroppers)});
    html += row({tr("Wall time"), tr("%1 s").arg(num(s.wallSeconds, 2))});
    html += QStringLiteral("</table>");
    if (!s.wires.empty()) {
        html += report::tableCaption(tables, tr("Wire tensions in the static state"));
        html += tableStart() + row({tr("Wire"), tr("Design [N]"), tr("Horizontal [N]"), tr("Smallest segment force [N]"),
                                    tr("Largest segment force [N]")}, true);
        for (const WireTensionSummary& w : s.wires) {
            html += row({qs(w.wire), num(w.designTension, 0), num(w.horizontalTension, 0), num(w.minForce, 0),
                         num(w.maxForce, 0)});
        }
        html += QStringLiteral("</table>");
    }
    html += uniformityTable(result, tables);
    return html;
}

QString dynamicSummary(const Model& model, const JobResult& result, int& tables) {
    if (!result.dynamics) {
        return QStringLiteral("<h2>%1</h2><p>%2</p>").arg(tr("Dynamic run"), tr("Not run (static analysis only)."));
    }
    const DynamicResult& d = *result.dynamics;
    QString html = QStringLiteral("<h2>%1</h2>").arg(tr("Dynamic run"));
    html += report::tableCaption(tables, tr("Run summary"));
    html += tableStart();
    html += row({tr("Integrator"), qs(model.dynamics.integrator.name)});
    html += row({tr("Degrees of freedom"), QString::number(d.dofs)});
    html += row({tr("Time step"), tr("%1 s").arg(d.timeStep, 0, 'g', 4)});
    html += row({tr("Steps"), QString::number(d.steps)});
    html += row({tr("Simulated time"), tr("%1 s").arg(num(d.simulated, 3))});
    html += row({tr("Wall time"), tr("%1 s").arg(num(d.wallSeconds, 1))});
    html += row({tr("Changes of dropper state (slack or taut)"), QString::number(d.dropperStateChanges)});
    html += QStringLiteral("</table>");
    if (result.contact && !result.contact->pantographs.empty()) {
        const post::PantographAnalysis& first = result.contact->pantographs.front();
        html += report::tableCaption(tables, tr("Statistics of the contact force in the analysis section %1–%2 m: "
                                                "every filter band, and every span on the first band")
                                                 .arg(num(first.from, 0), num(first.to, 0)));
        // the symbols as in the rest of the report; "Fm + 3σ" and "27.9 ± 0.1" kept on one line
        const QString nb = QStringLiteral("\u00a0");
        html += tableStart() + row({tr("Pantograph"), tr("Band or span"), tr("Fm [N]"), tr("σ [N]"),
                                    tr("Fm + 3σ [N]").replace(QStringLiteral(" + "), nb + QStringLiteral("+") + nb),
                                    tr("Fm − 3σ [N]").replace(QStringLiteral(" − "), nb + QStringLiteral("−") + nb),
                                    tr("Max [N]"), tr("Min [N]"), tr("Samples"), tr("Loss of contact [%]")},
                                   true);
        for (const StatisticsRow& r : statisticsRows(result)) {
            QStringList cells = statisticsCells(r);
            for (QString& cell : cells) {
                cell = cell.toHtmlEscaped().replace(QStringLiteral(" ± "), nb + QStringLiteral("±") + nb);
            }
            // "span 330–385 m" on one line, ranges with a dash as in the rest of the report
            cells[1].replace(QLatin1Char(' '), nb).replace(QRegularExpression(QStringLiteral("(\\d)-(\\d)")),
                                                           QStringLiteral("\\1–\u2060\\2")); // joined: no break after the dash
            html += row(cells);
        }
        html += QStringLiteral("</table><p>%1</p>")
                    .arg(tr("Largest uplift at a contact-wire support in the section: %1 mm.")
                             .arg(num(1000.0 * result.contact->maxUpliftAtSupports, 1)));
    }
    return html;
}

// The run's warnings (run/Warnings.h): what lies outside the model's range of validity.
QString warningsSection(const JobResult& result, int& tables) {
    QString html = QStringLiteral("<h2>%1</h2>").arg(tr("Warnings"));
    if (result.warnings.empty()) {
        return html + QStringLiteral("<p>%1</p>").arg(tr("None: inputs and results are within the range of "
                                                         "validity the program checks."));
    }
    html += report::tableCaption(tables, tr("Warnings of the model and the run"));
    html += tableStart() + row({tr("Field"), tr("Warning")}, true);
    for (const RunWarning& w : result.warnings) {
        html += row({qs(w.key), qs(w.message)});
    }
    return html + QStringLiteral("</table>");
}

// The report's notation in HTML-escaped text of the criteria file: σ, Fm − 3σ, ≤, ≥.
QString notation(QString html) {
    return html.replace(QStringLiteral(" - 3 sigma"), QStringLiteral(" − 3σ"))
        .replace(QStringLiteral("sigma"), QStringLiteral("σ"))
        .replace(QStringLiteral("&lt;="), QStringLiteral("≤"))
        .replace(QStringLiteral("&gt;="), QStringLiteral("≥"));
}

// "<=" as "≤", ">=" as "≥", HTML-escaped.
QString relationText(const std::string& relation) {
    if (relation == "<=") {
        return QStringLiteral("≤");
    }
    if (relation == ">=") {
        return QStringLiteral("≥");
    }
    return qs(relation);
}

// The design verdict in one sentence (page 1 and the section).
QString designVerdict(const post::DesignAssessment& a) {
    const int passed = a.count(post::Verdict::Passed);
    const int failed = a.count(post::Verdict::Failed);
    const int open = a.count(post::Verdict::NotAssessed);
    const int total = static_cast<int>(a.rows.size());
    return failed == 0 && passed > 0
               ? tr("%1 of %2 design criteria met, none failed%3")
                     .arg(passed).arg(total).arg(open > 0 ? tr(", %1 not assessed").arg(open) : QString())
               : tr("%1 of %2 design criteria failed (%3 met, %4 not assessed)").arg(failed).arg(total).arg(passed).arg(open);
}

// The line against design criteria: one row per criterion and subject, each limit's confidence
// and source beside its result.
QString designHtml(const post::DesignAssessment& a, int& tables) {
    QString html = QStringLiteral("<h2>%1</h2>").arg(tr("Design criteria"));
    html += QStringLiteral("<p>%1</p>")
                .arg(tr("%1, supply %2, %3 km/h: %4. Limits of confidence L (one secondary source) or U (not "
                        "found in a source) still need checking against the standard.")
                         .arg(qs(a.criteriaName), qs(a.supply), num(a.speedKmh, 1), designVerdict(a)));
    html += report::tableCaption(tables, tr("Design criteria"));
    html += tableStart() + row({tr("Criterion"), tr("Subject"), tr("Value"), tr("Limit"), tr("Result"),
                                tr("Confidence"), tr("Source")}, true);
    for (const post::CriterionResult& r : a.rows) {
        // uplifts and their allowance in mm, as everywhere else in the report
        const bool metres = r.unit == "m";
        const double scale = metres ? 1000.0 : 1.0;
        const QString unit = metres ? QStringLiteral("mm") : qs(r.unit);
        const int decimals = r.unit == "%" ? 3 : 1;
        const QString value = std::isfinite(r.value) ? QStringLiteral("%1 %2").arg(num(scale * r.value, decimals), unit)
                                                     : QStringLiteral("–");
        const QString limit = std::isfinite(r.limit)
                                  ? QStringLiteral("%1 %2 %3").arg(relationText(r.relation),
                                                                   num(scale * r.limit, decimals), unit)
                                  : QStringLiteral("–");
        const QString verdict = r.verdict == post::Verdict::NotAssessed
                                    ? tr("not assessed: %1").arg(qs(r.reason))
                                    : QString::fromUtf8(post::verdictName(r.verdict).data());
        html += row({notation(qs(r.label)), qs(r.subject), value, limit, notation(verdict), qs(r.confidence),
                     qs(r.source)});
    }
    return html + QStringLiteral("</table>");
}

QString descriptionHtml(const Model& model) {
    QString html = QStringLiteral("<h2>%1</h2>").arg(tr("Description of the model"));
    // white space as in running text: "pre-wrap" would make every space unbreakable
    return html + (model.description.empty() ? QStringLiteral("<p>%1</p>").arg(tr("The model has no description."))
                                             : Qt::convertFromPlainText(QString::fromStdString(model.description),
                                                                       Qt::WhiteSpaceNormal));
}

// Page 1 (the title, the summary with the verdict), the description, the model, the results, the
// assessment, the warnings, then the figures (their slots replaced by the figures when painted).
QString reportHtml(const Model& model, const JobResult& result, const ReportOptions& options,
                   const std::vector<report::Figure>& figures, bool withSlots) {
    int tables = 0;
    QString html = QStringLiteral(
        "<html><head><style>h1 { font-size: 16pt; margin-bottom: 4px; } "
        "h2 { font-size: 12pt; margin-top: 16px; margin-bottom: 6px; } "
        "h3 { font-size: 9pt; font-weight: normal; margin-top: 10px; margin-bottom: 3px; } "
        "p { margin-top: 3px; margin-bottom: 5px; }</style></head>"
        "<body style=\"font-family: sans-serif; font-size: 9pt;\">");
    const std::string& title = !model.project.name.empty() ? model.project.name : model.name;
    html += QStringLiteral("<h1>%1</h1>")
                .arg(title.empty() ? tr("Simulation report") : qs(title));
    html += QStringLiteral("<p>%1</p>").arg(tr("Dynamic simulation of the overhead contact line and pantographs. "
                                               "Written %1 by Catenary Studio %2.")
                                                .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                                                     QStringLiteral(CATENARY_VERSION)));
    html += report::titleBlock(model);
    const report::AssessmentOutcome outcome = report::assessForReport(model, result, options);
    std::optional<report::DesignVerdict> design;
    if (options.design) {
        design = report::DesignVerdict{qs(options.design->criteriaName), designVerdict(*options.design),
                                       options.design->count(post::Verdict::Failed) > 0};
    }
    // the model file's name only: its folder is the author's, not the client's
    html += report::summaryHtml(model, result, outcome, QFileInfo(options.modelFile).fileName(), design);
    html += descriptionHtml(model);
    html += modelSummary(model, result, tables);
    html += report::dropperTable(model, tables);
    html += report::supportTable(model, tables);
    html += report::pantographTables(model, tables);
    html += report::trainTable(model, tables);
    html += report::settingsTable(model, tables);
    html += staticSummary(result, tables);
    html += dynamicSummary(model, result, tables);
    if (result.contact && !result.contact->pantographs.empty()) {
        html += report::assessmentHtml(outcome, tables);
    }
    if (options.design) {
        html += designHtml(*options.design, tables);
    }
    html += warningsSection(result, tables);
    if (!figures.empty()) {
        html += QStringLiteral("<h2>%1</h2>").arg(tr("Figures"));
        html += report::figuresHtml(figures, withSlots);
    }
    return html + QStringLiteral("</body></html>");
}

} // namespace

void buildReportDocument(QTextDocument& document, const Model& model, const JobResult& result,
                         const ReportOptions& options) {
    document.setHtml(reportHtml(model, result, options, report::reportFigures(model, result, options), false));
}

bool writeReport(const QString& pdfFile, const Model& model, const JobResult& result, const ReportOptions& options,
                 QString* error) {
    // Rendered in memory and written in one step (util/AtomicFile): a reader never sees half a report.
    QByteArray pdf;
    QBuffer out(&pdf);
    out.open(QIODevice::WriteOnly);
    {
        std::vector<report::Figure> figures = report::reportFigures(model, result, options);
        QTextDocument document;
        document.setDefaultFont(QFont(QStringLiteral("sans-serif"), 9));
        document.setHtml(reportHtml(model, result, options, figures, true));
        QPdfWriter writer(&out);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter); // drawn by the page layout
        writer.setResolution(1200); // text is laid out for this device (ReportLayout): its metrics are the PDF's
        writer.setTitle(QString::fromStdString(model.name));
        writer.setCreator(QStringLiteral("Catenary Studio " CATENARY_VERSION));
        QStringList header;
        for (const std::string& part : {model.project.name, model.project.line, model.name}) {
            if (!part.empty()) {
                header << QString::fromStdString(part);
            }
        }
        if (!model.project.revision.empty()) {
            header << tr("revision %1").arg(QString::fromStdString(model.project.revision));
        }
        report::paintReport(writer, document, figures, header.join(QStringLiteral(" · ")));
    } // the writer finishes the file here
    out.close();
    if (pdf.isEmpty()) {
        if (error) {
            *error = tr("cannot write %1").arg(pdfFile);
        }
        return false;
    }
    try {
        writeFileAtomically(QFile::encodeName(pdfFile).toStdString(), std::string_view(pdf.constData(), pdf.size()));
    } catch (const std::exception& e) {
        if (error) {
            *error = QString::fromUtf8(e.what());
        }
        return false;
    }
    return true;
}

bool canRender3D() {
    const QString platform = QGuiApplication::platformName();
    return !platform.isEmpty() && platform != QLatin1String("offscreen") && platform != QLatin1String("minimal");
}

QImage render3DPicture(const Model& model, std::shared_ptr<const JobResult> result, const QSize& size) {
    if (!canRender3D()) {
        return QImage();
    }
    LineView3D view;
    view.resize(size);
    const UpliftFrame peak = result ? maxUpliftFrame(*result) : UpliftFrame{};
    view.setScene(model, std::move(result));
    view.setFrame(peak.frame);
    view.setAttribute(Qt::WA_DontShowOnScreen, false);
    view.show();
    QEventLoop loop;
    QTimer::singleShot(400, &loop, &QEventLoop::quit);
    loop.exec();
    QImage image = view.renderImage();
    view.hide();
    return image;
}

} // namespace catenary::ui
