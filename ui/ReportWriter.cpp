#include "ReportWriter.h"

#include "AssessmentRun.h"
#include "ChartView.h"
#include "LineView3D.h"
#include "ReportPages.h"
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
#include <QScreen>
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

QString modelSummary(const Model& model, const JobResult& result, int& tables) {
    QString html = QStringLiteral("<h2>%1</h2>").arg(tr("Model"));
    html += report::tableCaption(tables, tr("Tension sections"));
    double lineStart = std::numeric_limits<double>::max(), lineEnd = -lineStart;
    int spans = 0;
    html += tableStart() + row({tr("Section"), tr("Start [m]"), tr("Spans"), tr("Span lengths [m]"),
                                tr("Contact height [m]"), tr("Encumbrance [m]")}, true);
    for (const SectionSpec& section : model.sections) {
        double end = section.start;
        QStringList lengths;
        for (double length : section.spanLengths) {
            end += length;
            lengths << QString::number(length, 'g', 6);
        }
        lengths.removeDuplicates();
        spans += static_cast<int>(section.spanLengths.size());
        lineStart = std::min(lineStart, section.start);
        lineEnd = std::max(lineEnd, end);
        html += row({qs(section.name), num(section.start, 1), QString::number(section.spanLengths.size()),
                     lengths.join(QStringLiteral(", ")), num(section.contactHeight, 3), num(section.encumbrance, 3)});
    }
    html += QStringLiteral("</table><p>%1</p>")
                .arg(tr("%1, %2, %3 m of line (x = %4 to %5 m).")
                         .arg(counted(model.sections.size(), "section", "sections"),
                              counted(static_cast<std::size_t>(spans), "span", "spans"), num(lineEnd - lineStart, 1),
                              num(lineStart, 1), num(lineEnd, 1)));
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
    html += row({tr("Dropper slack/taut changes"), QString::number(d.dropperStateChanges)});
    html += QStringLiteral("</table>");
    if (result.contact && !result.contact->pantographs.empty()) {
        const post::PantographAnalysis& first = result.contact->pantographs.front();
        html += report::tableCaption(tables, tr("Statistics of the contact force in the analysis section %1–%2 m: "
                                                "every filter band, and every span on the first band")
                                                 .arg(num(first.from, 0), num(first.to, 0)));
        html += tableStart() + row(statisticsHeader(), true);
        for (const StatisticsRow& r : statisticsRows(result)) {
            QStringList cells = statisticsCells(r);
            for (QString& cell : cells) {
                cell = cell.toHtmlEscaped();
            }
            html += row(cells);
        }
        html += QStringLiteral("</table><p>%1</p>")
                    .arg(tr("Largest uplift at a contact-wire support in the section: %1 mm.")
                             .arg(num(1000.0 * result.contact->maxUpliftAtSupports, 1)));
    }
    return html;
}

QString assessmentSection(const Model& model, const JobResult& result, const ReportOptions& options, int& tables) {
    if (!result.contact || result.contact->pantographs.empty()) {
        return QString();
    }
    QString html = QStringLiteral("<h2>%1</h2>").arg(tr("Assessment"));
    try {
        const post::RangeSpec ranges = loadRangesFile(options.rangesFile);
        QString why;
        const auto assessment = assessRun(ranges, model, result, options.caseName.toStdString(), &why);
        if (!assessment) {
            return html + QStringLiteral("<p>%1</p>").arg(why.toHtmlEscaped());
        }
        html += QStringLiteral("<p>%1</p>")
                    .arg(tr("Ranges: %1 (%2), case <b>%3</b>. Signal: %4.")
                             .arg(qs(ranges.name),
                                  options.rangesFile.isEmpty() ? tr("bundled") : options.rangesFile.toHtmlEscaped(),
                                  qs(assessment->caseName), qs(ranges.signal)));
        html += report::tableCaption(tables, tr("Assessment of the contact force against the accepted ranges"));
        html += tableStart() + row({tr("Pantograph"), tr("Quantity"), tr("Value"), tr("Accepted range"), tr("Result")}, true);
        for (const post::AssessmentRow& r : assessment->rows) {
            html += QStringLiteral("<tr><td>%1</td><td>%2</td><td align=\"right\">%3</td><td align=\"right\">%4</td>"
                                   "<td align=\"center\" bgcolor=\"%5\"><b>%6</b></td></tr>")
                        .arg(qs(r.pantograph), qs(post::quantityLabel(r.quantity)), formatAssessedValue(r),
                             formatRange(r), r.pass ? QStringLiteral("#c8f0c8") : QStringLiteral("#ffc8c8"),
                             r.pass ? tr("pass") : tr("FAIL"));
        }
        html += QStringLiteral("</table><p><b>%1</b></p>")
                    .arg(assessment->pass() ? tr("Every quantity is within its accepted range.")
                                            : tr("Some quantities are out of their accepted ranges."));
    } catch (const std::exception& e) {
        html += QStringLiteral("<p>%1</p>").arg(tr("Cannot read the ranges: %1").arg(QString::fromUtf8(e.what()).toHtmlEscaped()));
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

// Page 1 to the warnings; the figures follow on their own pages, then the description.
QString bodyHtml(const Model& model, const JobResult& result, const ReportOptions& options,
                 const std::vector<report::Figure>& figures) {
    int tables = 0;
    QString html = QStringLiteral("<html><body style=\"font-family: sans-serif; font-size: 9pt;\">");
    html += QStringLiteral("<h1>%1</h1>").arg(model.project.name.empty() ? tr("Catenary Studio report")
                                                                          : qs(model.project.name));
    const QString written = tr("%1 by Catenary Studio %2")
                                .arg(QDateTime::currentDateTime().toString(Qt::ISODate), QStringLiteral(CATENARY_VERSION));
    html += report::titleBlock(model, options.modelFile, written);
    html += QStringLiteral("<p>%1</p>").arg(tr("The model's description is given in full in the last section."));
    html += modelSummary(model, result, tables);
    html += report::dropperTable(model, tables);
    html += report::supportTable(model, tables);
    html += report::pantographTables(model, tables);
    html += report::trainTable(model, tables);
    html += report::settingsTable(model, tables);
    html += staticSummary(result, tables);
    html += dynamicSummary(model, result, tables);
    html += assessmentSection(model, result, options, tables);
    html += warningsSection(result, tables);
    html += QStringLiteral("<h2>%1</h2><p>%2</p>").arg(tr("Figures"), tr("On the following pages:"));
    for (std::size_t i = 0; i < figures.size(); ++i) {
        html += QStringLiteral("<p>%1</p>").arg(tr("Figure %1: %2").arg(i + 1).arg(figures[i].caption.toHtmlEscaped()));
    }
    if (options.view3D.isNull()) {
        html += QStringLiteral("<p>%1</p>").arg(options.view3DNote.isEmpty() ? tr("No picture of the 3D view is available.")
                                                                             : options.view3DNote.toHtmlEscaped());
    }
    return html + QStringLiteral("</body></html>");
}

QString descriptionHtml(const Model& model) {
    QString html = QStringLiteral("<html><body style=\"font-family: sans-serif; font-size: 9pt;\">");
    html += QStringLiteral("<h2>%1</h2>").arg(tr("Description of the model"));
    html += model.description.empty() ? QStringLiteral("<p>%1</p>").arg(tr("The model has no description."))
                                      : Qt::convertFromPlainText(QString::fromStdString(model.description));
    return html + QStringLiteral("</body></html>");
}

} // namespace

void buildReportDocument(QTextDocument& document, const Model& model, const JobResult& result,
                         const ReportOptions& options) {
    const std::vector<report::Figure> figures = report::reportFigures(model, result, options);
    QString html = bodyHtml(model, result, options, figures);
    html.chop(static_cast<int>(QStringLiteral("</body></html>").size()));
    QString tail = descriptionHtml(model);
    tail.remove(0, tail.indexOf(QStringLiteral("<h2>")));
    document.setHtml(html + tail);
}

bool writeReport(const QString& pdfFile, const Model& model, const JobResult& result, const ReportOptions& options,
                 QString* error) {
    // Rendered in memory and written in one step (util/AtomicFile): a reader never sees half a report.
    QByteArray pdf;
    QBuffer out(&pdf);
    out.open(QIODevice::WriteOnly);
    {
        std::vector<report::Figure> figures = report::reportFigures(model, result, options);
        QTextDocument body;
        QTextDocument tail;
        for (QTextDocument* document : {&body, &tail}) {
            document->setDefaultFont(QFont(QStringLiteral("sans-serif"), 9));
        }
        body.setHtml(bodyHtml(model, result, options, figures));
        tail.setHtml(descriptionHtml(model));
        QPdfWriter writer(&out);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setPageMargins(QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter); // paintReport draws the margins
        // the resolution of the screen the charts are laid out for, so that their fonts keep their
        // size relative to the chart; the PDF is vectors either way
        const QScreen* screen = QGuiApplication::primaryScreen();
        writer.setResolution(screen ? std::max(72, qRound(screen->logicalDotsPerInchY())) : 96);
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
        report::paintReport(writer, body, figures, tail, header.join(QStringLiteral(" · ")));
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
