#include "ReportPages.h"

#include "ReportLayout.h"
#include "ReportWriter.h"
#include "ResultCharts.h"
#include "run/Job.h"

#include <QAbstractAxis>
#include <QAbstractSeries>
#include <QAreaSeries>
#include <QChart>
#include <QCoreApplication>
#include <QGraphicsLayout>
#include <QGraphicsSimpleTextItem>
#include <QLegend>
#include <QLineSeries>
#include <QValueAxis>
#include <QXYSeries>
#include <algorithm>
#include <cmath>
#include <limits>

namespace catenary::ui {

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("ReportWriter", text);
}

constexpr double kFigureWidthMm = 170.0; // the width of the page's body (A4 less 20 mm margins)
constexpr double kChartAspect = 0.58;    // height / width of a chart figure: two a page with captions

QString num(double value, int decimals) {
    return QString::number(value, 'f', decimals);
}

QString chartCaption(ResultChart which, const Model& model) {
    switch (which) {
    case ResultChart::ProbeDisplacement:
        return tr("Vertical displacement of the probes against time.");
    case ResultChart::ProbeVelocity:
        return tr("Vertical velocity of the probes against time.");
    case ResultChart::WireHeights:
        return tr("Wire heights along the line in the static state.");
    case ResultChart::DropperLengths:
        return tr("Dropper unstretched (cut) lengths l0 along the line.");
    case ResultChart::DropperForces:
        return tr("Dropper forces in the static state.");
    case ResultChart::Elasticity:
        return tr("Elasticity of the contact wires: static uplift per unit upward force along the line.");
    case ResultChart::ContactForce: {
        const QString band = model.analysis.filters.empty() ? tr("unfiltered")
                                                            : tr("filtered %1–%2 Hz")
                                                                  .arg(model.analysis.filters.front().low)
                                                                  .arg(model.analysis.filters.front().high);
        return tr("Contact force, %1, against the pantograph position; the analysis section is shaded, "
                  "supports "
                  "are dashed, droppers ticked at the bottom.")
            .arg(band);
    }
    case ResultChart::ForceHistogram:
        return tr("Histogram of the filtered contact force in the analysis section, with its statistics.");
    case ResultChart::ForceSpectrum:
        return tr(
            "Power spectral density (Welch) of the contact force in the analysis section, with the span- and "
            "dropper-passing frequencies.");
    case ResultChart::SupportUplift:
        return tr("Largest uplift of the contact wire at every support.");
    case ResultChart::Count:
        break;
    }
    return QString();
}

// The chart's fonts, in points, as printed (the chart is laid out at its size on the page); no text
// over the data.
void setReportFonts(ChartView& chart) {
    QFont title(QStringLiteral("sans-serif"));
    title.setPointSizeF(9.5);
    title.setBold(true);
    QFont text(QStringLiteral("sans-serif"));
    text.setPointSizeF(8.5);
    chart.chart()->setMargins(QMargins(2, 2, 2, 2)); // the page has its margins
    chart.chart()->setBackgroundRoundness(0.0);
    chart.chart()->layout()->setContentsMargins(0, 0, 0, 0);
    chart.chart()->legend()->setContentsMargins(0, 0, 0, 0);
    chart.chart()->setTitleFont(title);
    for (QAbstractAxis* axis : chart.chart()->axes()) {
        axis->setLabelsFont(text);
        axis->setTitleFont(text);
    }
    chart.chart()->legend()->setFont(text);
    for (QGraphicsItem* item : chart.chart()->childItems()) {
        if (auto* label = dynamic_cast<QGraphicsSimpleTextItem*>(item)) {
            label->setText(QString()); // the span numbers: in the plot, over the curves of a full page
        }
    }
}

// Legend entries with an explanation in parentheses lose it to the note: a legend as wide as the
// page elides the longest ("v/L = 1.16 Hz (L = 60.0 ..."); the full names are listed instead.
QString shortenLegend(ChartView& chart) {
    QStringList full;
    for (QAbstractSeries* series : chart.chart()->series()) {
        const qsizetype cut = series->name().indexOf(QStringLiteral(" ("));
        if (cut > 0) {
            full << series->name().toHtmlEscaped();
            series->setName(series->name().left(cut));
        }
    }
    return full.isEmpty() ? QString() : tr("Marked: %1.").arg(full.join(QStringLiteral("; ")));
}

// True when two curves would be drawn over one another: the same x, y within a line's width
// (a thousandth of the y axis).
bool sameCurve(const QXYSeries& a, const QXYSeries& b, double yTolerance) {
    if (a.count() < 2 || a.count() != b.count() || a.type() != b.type()) {
        return false;
    }
    const QList<QPointF> p = a.points(), q = b.points();
    for (qsizetype k = 0; k < p.size(); ++k) {
        if (std::abs(p[k].x() - q[k].x()) > 1e-9 * (1.0 + std::abs(p[k].x())) ||
            std::abs(p[k].y() - q[k].y()) > yTolerance) {
            return false;
        }
    }
    return true;
}

// Series drawn over one another (two contact wires at the same height, probes moving alike): the
// one below is hidden, so the note says so.
QString coincidentNote(const ChartView& chart) {
    QStringList pairs;
    const QList<QAbstractSeries*> all = chart.chart()->series();
    const auto* y = qobject_cast<const QValueAxis*>(chart.chart()->axes(Qt::Vertical).value(0));
    const double tolerance = y ? 1e-3 * (y->max() - y->min()) : 0.0;
    for (qsizetype i = 0; i < all.size(); ++i) {
        const auto* a = qobject_cast<const QXYSeries*>(all[i]);
        for (qsizetype j = i + 1; a && !a->property("overlay").toBool() && j < all.size(); ++j) {
            const auto* b = qobject_cast<const QXYSeries*>(all[j]);
            if (b && !b->property("overlay").toBool() && sameCurve(*a, *b, tolerance)) {
                pairs << tr("%1 and %2").arg(a->name().toHtmlEscaped(), b->name().toHtmlEscaped());
            }
        }
    }
    return pairs.isEmpty()
               ? QString()
               : tr("Drawn over one another (the same values): %1.").arg(pairs.join(QStringLiteral("; ")));
}

// The fewest decimals that write every multiple of `step` exactly (7.5: one, 0.02: two).
int decimalsFor(double step) {
    for (int decimals = 0; decimals < 4; ++decimals) {
        const double scaled = step * std::pow(10.0, decimals);
        if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) {
            return decimals;
        }
    }
    return 4;
}

// 1, 2 or 5 times a power of ten: at most `most` steps over `span`.
double niceStep(double span, int most) {
    const double raw = span / most;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double m : {1.0, 2.0, 5.0}) {
        if (m * power >= raw) {
            return m * power;
        }
    }
    return 10.0 * power;
}

// The x extent of the data series (not the bands and marks).
std::pair<double, double> dataXRange(const ChartView& chart) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (QAbstractSeries* series : chart.chart()->series()) {
        auto* xy = qobject_cast<QXYSeries*>(series);
        if (auto* area = qobject_cast<QAreaSeries*>(series); area && !area->property("overlay").toBool()) {
            xy = area->upperSeries();
        }
        if (!xy || series->property("overlay").toBool()) {
            continue;
        }
        for (const QPointF& p : xy->points()) {
            lo = std::min(lo, p.x());
            hi = std::max(hi, p.x());
        }
    }
    return {lo, hi};
}

// Axes to the data on paper: an x axis that shows a fifth more than the data is cut to it (with a
// small margin, no point on the frame); tick labels without needless decimals.
void fitAxes(ChartView& chart) {
    auto* x = qobject_cast<QValueAxis*>(chart.chart()->axes(Qt::Horizontal).value(0));
    if (x) {
        const auto [lo, hi] = dataXRange(chart);
        if (lo < hi && x->max() - x->min() > 1.15 * (hi - lo)) {
            const double margin = 0.02 * (hi - lo);
            const double step = niceStep(hi - lo, 6);
            x->setRange(std::max(x->min(), lo - margin), std::min(x->max(), hi + margin));
            x->setTickType(QValueAxis::TicksDynamic);
            x->setTickAnchor(0.0);
            x->setTickInterval(step);
            x->setLabelFormat(QStringLiteral("%.%1f").arg(decimalsFor(step)));
        } else if (x->tickType() == QValueAxis::TicksFixed && x->tickCount() > 1) {
            x->setLabelFormat(
                QStringLiteral("%.%1f").arg(decimalsFor((x->max() - x->min()) / (x->tickCount() - 1))));
        }
    }
    auto* y = qobject_cast<QValueAxis*>(chart.chart()->axes(Qt::Vertical).value(0));
    if (y && y->tickType() == QValueAxis::TicksFixed && y->tickCount() > 1 && y->max() > y->min()) {
        y->setLabelFormat(
            QStringLiteral("%.%1f").arg(decimalsFor((y->max() - y->min()) / (y->tickCount() - 1))));
    }
}

// The contact-force statistics of every pantograph in one line each.
QString statisticsNote(const JobResult& result) {
    QStringList lines;
    for (const post::PantographAnalysis& p : result.contact->pantographs) {
        const post::ForceStatistics& s = p.statistics;
        lines << tr("%1, %2–%3 m: Fm %4 N, σ %5 N, Fm + 3σ %6 N, Fm − 3σ %7 N, max %8 N, min %9 N, "
                    "loss of contact %10 %.")
                     .arg(QString::fromStdString(p.name).toHtmlEscaped(), num(p.from, 0), num(p.to, 0),
                          num(s.mean, 1), num(s.std, 1), num(s.statMax, 1), num(s.statMin, 1), num(s.max, 1),
                          num(s.min, 1))
                     .arg(num(p.contactLossPercent, 2));
    }
    return lines.join(QStringLiteral("<br>"));
}

// The chart's note (statistics written in the plot, over the data) moved under the caption.
QString chartNote(ResultChart which, const JobResult& result) {
    if (!result.contact) {
        return QString();
    }
    if (which == ResultChart::ForceHistogram) {
        return statisticsNote(result);
    }
    if (which == ResultChart::SupportUplift) {
        return tr("Largest uplift at a support in the analysis section: %1 mm.")
            .arg(num(1000.0 * result.contact->maxUpliftAtSupports, 1));
    }
    return QString();
}

} // namespace

UpliftFrame maxUpliftFrame(const JobResult& result) {
    UpliftFrame best;
    if (!result.dynamics || result.dynamics->frameNodes != static_cast<int>(result.mesh.nodes.size())) {
        return best;
    }
    const DynamicResult& d = *result.dynamics;
    const std::size_t nodes = static_cast<std::size_t>(d.frameNodes);
    // within the analysis section when there is one: not the start transient of a pantograph
    double from = -std::numeric_limits<double>::infinity(), to = -from;
    if (result.contact && !result.contact->pantographs.empty()) {
        from = result.contact->pantographs.front().from;
        to = result.contact->pantographs.front().to;
    }
    for (std::size_t f = 0; f < d.frameTimes.size() && (f + 1) * nodes <= d.frameUz.size(); ++f) {
        for (const MeshWire& wire : result.mesh.wires) {
            if (wire.role != WireRole::Contact) {
                continue;
            }
            for (int node : wire.nodes) {
                const double x = result.mesh.nodes[node].design.x();
                if (x < from || x > to) {
                    continue;
                }
                const double uz = d.frameUz[f * nodes + static_cast<std::size_t>(node)];
                if (best.frame < 0 || uz > best.uplift) {
                    best = {static_cast<int>(f), d.frameTimes[f], uz, x};
                }
            }
        }
    }
    return best;
}

namespace report {

std::vector<Figure> reportFigures(const Model& model, const JobResult& result, const ReportOptions& options) {
    std::vector<Figure> figures;
    for (int i = 0; i < static_cast<int>(ResultChart::Count); ++i) {
        const auto which = static_cast<ResultChart>(i);
        if (!chartHasData(which, result)) {
            continue;
        }
        auto chart = std::make_unique<ChartView>();
        // as wide in the chart's pixels as the figure on paper: its fonts print at their point size
        const int width = qRound(kFigureWidthMm / 25.4 * chart->logicalDpiX());
        const QSize layout(width, qRound(width * kChartAspect));
        chart->resize(layout);
        fillChart(chart.get(), which, model, &result);
        if (chart->pointCount() == 0) {
            continue;
        }
        chart->setNote(QString());
        setReportFonts(*chart);
        fitAxes(*chart);
        QStringList notes{chartNote(which, result), coincidentNote(*chart), shortenLegend(*chart)};
        notes.removeAll(QString());
        figures.push_back({std::move(chart), QImage(), chartCaption(which, model),
                           notes.join(QStringLiteral("<br>")), layout});
    }
    if (!options.view3D.isNull()) {
        const UpliftFrame frame = maxUpliftFrame(result);
        figures.push_back(
            {nullptr, options.view3D,
             frame.frame < 0
                 ? tr("3D view of the line in the static state.")
                 : tr("3D view at the largest uplift of the contact wire in the analysis section: "
                      "%1 mm at x = %2 m, t = %3 s (animation frame %4).")
                       .arg(QString::number(1000.0 * frame.uplift, 'f', 1), QString::number(frame.x, 'f', 1),
                            QString::number(frame.time, 'f', 3))
                       .arg(frame.frame + 1),
             QString(), QSize()});
    }
    // The elevation view (its picture made by the caller, as for the 3D view) follows the 3D view.
    if (!options.elevation.isNull()) {
        figures.push_back({nullptr, options.elevation, options.elevationCaption, QString(), QSize()});
    }
    return figures;
}

QString figuresHtml(const std::vector<Figure>& figures, bool withSlots) {
    QString html;
    for (std::size_t i = 0; i < figures.size(); ++i) {
        if (withSlots) {
            html += QStringLiteral("<p>%1</p>").arg(figureSlot(i));
        }
        html += QStringLiteral("<p style=\"margin-top: 3px; margin-bottom: 14px;\"><b>%1</b> %2%3</p>")
                    .arg(tr("Figure %1:").arg(i + 1), figures[i].caption.toHtmlEscaped(),
                         figures[i].note.isEmpty() ? QString() : QStringLiteral("<br>") + figures[i].note);
    }
    return html;
}

void paintReport(QPdfWriter& writer, QTextDocument& document, std::vector<Figure>& figures,
                 const QString& header) {
    FigureObjects objects(figures);
    paintDocument(writer, document, figures, objects, header);
}

} // namespace report
} // namespace catenary::ui
