#include "ReportPages.h"

#include "ReportWriter.h"
#include "ResultCharts.h"
#include "run/Job.h"

#include <QAbstractTextDocumentLayout>
#include <QCoreApplication>
#include <QPainter>
#include <QPdfWriter>
#include <QTextDocument>
#include <algorithm>
#include <cmath>
#include <limits>

namespace catenary::ui {

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("ReportWriter", text);
}

constexpr double kMarginMm = 20.0;     // all four sides; the header and footer lie in the margins
constexpr int kChartLayoutWidth = 820; // px at the writer's resolution (the screen's): the chart's fonts
                                       // print at 0.8 of their size on a 170 mm wide figure
constexpr double kChartAspect = 0.5;   // height / width of a chart figure
constexpr int kFiguresPerPage = 2;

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

struct PageGeometry {
    QRectF body;         // device pixels
    double margin = 0.0; // device pixels
    QSizeF page;
};

PageGeometry geometryOf(QPdfWriter& writer) {
    PageGeometry g;
    g.page = QSizeF(writer.width(), writer.height());
    g.margin = kMarginMm / 25.4 * writer.resolution();
    g.body = QRectF(g.margin, g.margin, g.page.width() - 2 * g.margin, g.page.height() - 2 * g.margin);
    return g;
}

class PagePainter {
public:
    PagePainter(QPdfWriter& writer, int pages, QString header)
        : m_writer(writer), m_geometry(geometryOf(writer)), m_pages(pages), m_header(std::move(header)) {
        m_painter.begin(&writer);
    }

    void newPage() {
        if (m_page > 0) {
            m_writer.newPage();
        }
        ++m_page;
        QFont font(QStringLiteral("sans-serif"));
        font.setPointSizeF(7.5);
        m_painter.setFont(font);
        m_painter.setPen(QColor(80, 80, 80));
        const QRectF& b = m_geometry.body;
        const double gap = 0.35 * m_geometry.margin;
        m_painter.drawText(QRectF(b.left(), 0, b.width(), m_geometry.margin - gap),
                           Qt::AlignLeft | Qt::AlignBottom, m_header);
        m_painter.drawLine(QPointF(b.left(), m_geometry.margin - 0.7 * gap),
                           QPointF(b.right(), m_geometry.margin - 0.7 * gap));
        m_painter.drawText(QRectF(b.left(), b.bottom() + gap, b.width(), m_geometry.margin - gap),
                           Qt::AlignRight | Qt::AlignTop, tr("Page %1 of %2").arg(m_page).arg(m_pages));
        m_painter.setPen(Qt::black);
    }

    void drawDocument(QTextDocument& document) {
        const QRectF& b = m_geometry.body;
        const double h = document.pageSize().height();
        for (int p = 0; p < document.pageCount(); ++p) {
            newPage();
            m_painter.save();
            m_painter.translate(b.left(), b.top() - p * h);
            document.drawContents(&m_painter, QRectF(0, p * h, b.width(), h));
            m_painter.restore();
        }
    }

    void drawFigures(std::vector<report::Figure>& figures) {
        const QRectF& b = m_geometry.body;
        const double slot = b.height() / kFiguresPerPage;
        QFont captionFont(QStringLiteral("sans-serif"));
        captionFont.setPointSizeF(9);
        for (std::size_t i = 0; i < figures.size(); ++i) {
            if (i % kFiguresPerPage == 0) {
                newPage();
            }
            report::Figure& figure = figures[i];
            const double top = b.top() + static_cast<double>(i % kFiguresPerPage) * slot;
            QRectF target(b.left(), top, b.width(), b.width() * kChartAspect);
            if (figure.chart) {
                const QSize layout(kChartLayoutWidth, static_cast<int>(kChartLayoutWidth * kChartAspect));
                figure.chart->renderInto(m_painter, target, layout);
            } else if (!figure.image.isNull()) {
                const QSizeF size =
                    QSizeF(figure.image.size()).scaled(b.width(), slot * 0.85, Qt::KeepAspectRatio);
                target =
                    QRectF(b.left() + 0.5 * (b.width() - size.width()), top, size.width(), size.height());
                m_painter.drawImage(target, figure.image);
            }
            m_painter.setFont(captionFont);
            m_painter.drawText(QRectF(b.left(), target.bottom() + 0.01 * b.height(), b.width(), 0.1 * slot),
                               Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
                               tr("Figure %1: %2").arg(i + 1).arg(figure.caption));
        }
    }

    void end() { m_painter.end(); }

private:
    QPdfWriter& m_writer;
    PageGeometry m_geometry;
    QPainter m_painter;
    int m_page = 0;
    int m_pages = 0;
    QString m_header;
};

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
        chart->resize(QSize(kChartLayoutWidth, static_cast<int>(kChartLayoutWidth * kChartAspect)));
        fillChart(chart.get(), which, model, &result);
        if (chart->pointCount() == 0) {
            continue;
        }
        figures.push_back({std::move(chart), QImage(), chartCaption(which, model)});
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
                       .arg(frame.frame + 1)});
    }
    // The elevation view (its picture made by the caller, as for the 3D view) follows the 3D view.
    if (!options.elevation.isNull()) {
        figures.push_back({nullptr, options.elevation, options.elevationCaption});
    }
    return figures;
}

void paintReport(QPdfWriter& writer, QTextDocument& body, std::vector<Figure>& figures, QTextDocument& tail,
                 const QString& header) {
    const PageGeometry geometry = geometryOf(writer);
    for (QTextDocument* document : {&body, &tail}) {
        document->documentLayout()->setPaintDevice(&writer);
        document->setPageSize(geometry.body.size());
    }
    const int figurePages = static_cast<int>((figures.size() + kFiguresPerPage - 1) / kFiguresPerPage);
    const int tailPages = tail.isEmpty() ? 0 : tail.pageCount();
    PagePainter painter(writer, body.pageCount() + figurePages + tailPages, header);
    painter.drawDocument(body);
    painter.drawFigures(figures);
    if (tailPages > 0) {
        painter.drawDocument(tail);
    }
    painter.end();
}

} // namespace report
} // namespace catenary::ui
