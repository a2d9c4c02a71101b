#include "ChartView.h"

#include "ImageFile.h"

#include "util/AtomicFile.h"
#include "util/Csv.h"

#include <QAreaSeries>
#include <QFile>
#include <QGraphicsLayout>
#include <QGraphicsLineItem>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QMouseEvent>
#include <QPainter>
#include <QScatterSeries>

#include <algorithm>
#include <cmath>
#include <limits>

namespace catenary::ui {

ChartView::ChartView(QWidget* parent) : QChartView(new QChart, parent) {
    setRenderHint(QPainter::Antialiasing);
    setRubberBand(QChartView::RectangleRubberBand);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    chart()->legend()->setAlignment(Qt::AlignBottom);
    m_readout = new QLabel(this);
    m_readout->setStyleSheet(QStringLiteral("background: rgba(255,255,255,200); padding: 2px;"));
    m_readout->move(8, 8);
    m_readout->hide();
    m_note = new QGraphicsTextItem(chart());
    m_note->setZValue(20.0);
    m_note->hide();
    connect(chart(), &QChart::plotAreaChanged, this, [this] {
        placeNote();
        placeTopLabels();
        placeCursor();
    });
    m_cursor = new QGraphicsLineItem(chart());
    m_cursor->setPen(QPen(QColor(200, 0, 0), 1.5));
    m_cursor->setZValue(30.0);
    m_cursor->hide();
}

void ChartView::setCursorX(std::optional<double> x) {
    m_cursorX = x;
    placeCursor();
}

void ChartView::placeCursor() {
    if (!m_cursorX || !m_axisX || m_axisX->max() <= m_axisX->min()) {
        m_cursor->hide();
        return;
    }
    const QRectF plot = chart()->plotArea();
    const double share = (*m_cursorX - m_axisX->min()) / (m_axisX->max() - m_axisX->min());
    if (share < 0.0 || share > 1.0) {
        m_cursor->hide();
        return;
    }
    const double px = plot.left() + share * plot.width();
    m_cursor->setLine(px, plot.top(), px, plot.bottom());
    m_cursor->show();
}

void ChartView::clearSeries(const QString& title, const QString& xTitle, const QString& yTitle, bool logY) {
    chart()->removeAllSeries();
    for (QAbstractAxis* axis : chart()->axes()) {
        chart()->removeAxis(axis);
        delete axis;
    }
    m_bands.clear();
    m_yBands.clear();
    m_lines.clear();
    m_overlays.clear();
    for (const TopLabel& label : m_topLabels) {
        delete label.item;
    }
    m_topLabels.clear();
    m_preferredX.reset();
    m_preferredY.reset();
    m_yFromZero = false;
    m_yCounts = false;
    m_xNice = false;
    setNote(QString());
    chart()->setTitle(title);
    m_axisX = new QValueAxis;
    m_axisX->setTitleText(xTitle);
    chart()->addAxis(m_axisX, Qt::AlignBottom);
    connect(m_axisX, &QValueAxis::rangeChanged, this, &ChartView::placeTopLabels);
    connect(m_axisX, &QValueAxis::rangeChanged, this, &ChartView::placeCursor);
    connect(m_axisX, &QValueAxis::rangeChanged, this, &ChartView::xRangeChanged);
    m_axisY = nullptr;
    m_logAxisY = nullptr;
    if (logY) {
        m_logAxisY = new QLogValueAxis;
        m_logAxisY->setTitleText(yTitle);
        m_logAxisY->setLabelFormat(QStringLiteral("%g")); // 0.01, 1, 100, 1e+04: no "1e+02" for 100
        m_logAxisY->setMinorTickCount(8);
        chart()->addAxis(m_logAxisY, Qt::AlignLeft);
    } else {
        m_axisY = new QValueAxis;
        m_axisY->setTitleText(yTitle);
        chart()->addAxis(m_axisY, Qt::AlignLeft);
    }
    if (m_axisY) {
        connect(m_axisY, &QValueAxis::rangeChanged, this, &ChartView::updateOverlays);
    } else {
        connect(m_logAxisY, &QLogValueAxis::rangeChanged, this, &ChartView::updateOverlays);
    }
}

void ChartView::addVerticalLines(const QString& name, const std::vector<double>& xs, const QColor& colour,
                                 Qt::PenStyle style) {
    m_lines.push_back({name, xs, colour, style, false});
}

void ChartView::addBottomTicks(const QString& name, const std::vector<double>& xs, const QColor& colour) {
    m_lines.push_back({name, xs, colour, Qt::SolidLine, true});
}

void ChartView::setTopLabels(const std::vector<double>& bounds, const QStringList& labels) {
    if (bounds.size() < 2) {
        return;
    }
    addVerticalLines(QString(), bounds, QColor(90, 90, 90, 170), Qt::DashLine);
    for (std::size_t i = 1; i < bounds.size() && i - 1 < static_cast<std::size_t>(labels.size()); ++i) {
        auto* item = new QGraphicsSimpleTextItem(labels[static_cast<qsizetype>(i - 1)], chart());
        item->setZValue(15.0);
        item->setBrush(QColor(60, 60, 60));
        m_topLabels.push_back({item, 0.5 * (bounds[i - 1] + bounds[i])});
    }
}

void ChartView::placeTopLabels() {
    const QRectF area = chart()->plotArea();
    for (const TopLabel& label : m_topLabels) {
        const QPointF at = chart()->mapToPosition(QPointF(label.x, 0.0), chart()->series().isEmpty()
                                                                              ? nullptr
                                                                              : chart()->series().back());
        const QRectF box = label.item->boundingRect();
        // inside the plot, just above the bottom ticks: a force chart has no data near its floor
        label.item->setPos(at.x() - 0.5 * box.width(), area.bottom() - 0.05 * area.height() - box.height());
        label.item->setVisible(at.x() >= area.left() && at.x() <= area.right());
    }
}

void ChartView::setPreferredRange(std::optional<std::pair<double, double>> x,
                                  std::optional<std::pair<double, double>> y) {
    m_preferredX = x;
    m_preferredY = y;
}

void ChartView::setShowAll(bool all) {
    m_showAll = all;
    resetZoom();
}

QRectF ChartView::preferredRange() const { return m_preferredRange; }

QAbstractSeries* ChartView::addOverlay(QAbstractSeries* series, bool inLegend) {
    series->setProperty("overlay", true);
    attachAxes(series);
    if (!inLegend) {
        for (QLegendMarker* marker : chart()->legend()->markers(series)) {
            marker->setVisible(false);
        }
    }
    m_overlays.push_back(series);
    return series;
}

void ChartView::updateOverlays() {
    if (m_overlays.empty()) {
        return;
    }
    const double lo = m_axisY ? m_axisY->min() : m_logAxisY->min();
    const double hi = m_axisY ? m_axisY->max() : m_logAxisY->max();
    std::size_t k = m_yBands.size(); // the y bands come first and keep their extent
    for (const Band& band : m_bands) {
        auto* area = qobject_cast<QAreaSeries*>(m_overlays[k++]);
        area->upperSeries()->replace({QPointF(band.x0, hi), QPointF(band.x1, hi)});
        area->lowerSeries()->replace({QPointF(band.x0, lo), QPointF(band.x1, lo)});
    }
    for (const Lines& lines : m_lines) {
        auto* series = qobject_cast<QLineSeries*>(m_overlays[k++]);
        // one polyline for all: up and down at each x, joined along the bottom edge (hidden by the axis)
        const double top = lines.ticks ? (m_logAxisY ? lo * std::pow(hi / lo, 0.04) : lo + 0.04 * (hi - lo)) : hi;
        QList<QPointF> points;
        for (double x : lines.xs) {
            points << QPointF(x, lo) << QPointF(x, top) << QPointF(x, lo);
        }
        series->replace(points);
    }
}

QString ChartView::yAxisTitle() const {
    return m_axisY ? m_axisY->titleText() : m_logAxisY ? m_logAxisY->titleText() : QStringLiteral("y");
}

void ChartView::attachAxes(QAbstractSeries* series) {
    chart()->addSeries(series);
    series->attachAxis(m_axisX);
    if (m_axisY) {
        series->attachAxis(m_axisY);
    } else {
        series->attachAxis(m_logAxisY);
    }
}

QLineSeries* ChartView::addSeries(const QString& name, const QList<QPointF>& points) {
    auto* series = new QLineSeries;
    series->setName(name);
    if (m_logAxisY) {
        QList<QPointF> positive;
        positive.reserve(points.size());
        for (const QPointF& p : points) {
            if (p.y() > 0.0) {
                positive.append(p);
            }
        }
        series->replace(positive);
    } else {
        series->replace(points);
    }
    attachAxes(series);
    return series;
}

void ChartView::addBand(const QString& name, double x0, double x1) { m_bands.push_back({name, x0, x1}); }

void ChartView::addYBand(const QString& name, double y0, double y1, std::optional<std::pair<double, double>> x) {
    m_yBands.push_back({name, std::min(y0, y1), std::max(y0, y1), x});
}

void ChartView::addYBandSeries(double x0, double x1) {
    QStringList named; // one legend entry per name
    for (const YBand& band : m_yBands) {
        const auto [b0, b1] = band.x.value_or(std::pair(x0, x1));
        auto* upper = new QLineSeries;
        upper->replace({QPointF(b0, band.y1), QPointF(b1, band.y1)});
        auto* lower = new QLineSeries;
        lower->replace({QPointF(b0, band.y0), QPointF(b1, band.y0)});
        auto* area = new QAreaSeries(upper, lower);
        area->setName(band.name);
        area->setColor(QColor(60, 170, 90, 50));
        area->setBorderColor(QColor(30, 130, 60, 170));
        addOverlay(area, !named.contains(band.name));
        named << band.name;
    }
}

void ChartView::setNote(const QString& text) {
    m_note->setPlainText(text);
    m_note->setVisible(!text.isEmpty());
    if (!text.isEmpty()) {
        QFont font = m_note->font();
        font.setFamily(QStringLiteral("monospace"));
        font.setStyleHint(QFont::Monospace);
        m_note->setFont(font);
        placeNote();
    }
}

QString ChartView::note() const { return m_note->toPlainText(); }

void ChartView::placeNote() {
    const QRectF area = chart()->plotArea();
    m_note->setPos(area.left() + 6.0, area.top() + 4.0);
}

void ChartView::addArea(const QString& name, const QList<QPointF>& outline) {
    auto* upper = new QLineSeries;
    upper->replace(outline);
    auto* lower = new QLineSeries;
    if (!outline.isEmpty()) {
        lower->replace({QPointF(outline.front().x(), 0.0), QPointF(outline.back().x(), 0.0)});
    }
    auto* area = new QAreaSeries(upper, lower);
    area->setName(name);
    attachAxes(area); // the theme gives the colour
    QColor fill = area->color();
    area->setBorderColor(fill.darker(130));
    fill.setAlpha(120);
    area->setColor(fill);
}

void ChartView::addScatter(const QString& name, const QList<QPointF>& points) {
    auto* series = new QScatterSeries;
    series->setName(name);
    series->setMarkerSize(7.0);
    series->replace(points);
    attachAxes(series);
}

void ChartView::finish() {
    double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
    for (QAbstractSeries* abstract : chart()->series()) {
        auto* series = qobject_cast<QXYSeries*>(abstract);
        if (auto* area = qobject_cast<QAreaSeries*>(abstract)) {
            series = area->upperSeries();
        }
        if (!series) {
            continue;
        }
        for (const QPointF& p : series->points()) {
            x0 = std::min(x0, p.x());
            x1 = std::max(x1, p.x());
            y0 = std::min(y0, p.y());
            y1 = std::max(y1, p.y());
        }
    }
    if (x0 > x1) {
        x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
    }
    if (x1 - x0 <= 0.0) {
        x0 -= 0.5, x1 += 0.5;
    }
    auto padded = [this](double lo, double hi) {
        if (m_logAxisY) {
            lo = std::max(lo, 1e-300);
            hi = std::max(hi, lo * 10.0);
            return std::pair(lo / 2.0, hi * 2.0);
        }
        const double pad = 0.05 * std::max(hi - lo, 1e-12 + 1e-6 * std::abs(hi));
        return std::pair(m_yFromZero && lo >= 0.0 ? 0.0 : lo - pad, hi + pad);
    };
    const double dataX0 = x0, dataX1 = x1;
    for (const YBand& band : m_yBands) {
        y0 = std::min(y0, band.y0);
        y1 = std::max(y1, band.y1);
    }
    std::tie(y0, y1) = padded(y0, y1);
    for (const Band& band : m_bands) {
        x0 = std::min(x0, band.x0);
        x1 = std::max(x1, band.x1);
    }
    m_fullRange = QRectF(QPointF(x0, y0), QPointF(x1, y1));
    const auto [px0, px1] = m_preferredX.value_or(std::pair(x0, x1));
    const auto [py0, py1] = m_preferredY ? padded(m_preferredY->first, m_preferredY->second) : std::pair(y0, y1);
    m_preferredRange = QRectF(QPointF(px0, py0), QPointF(px1, py1));
    // overlays first, so that the data is drawn over them
    const QList<QAbstractSeries*> dataSeries = chart()->series();
    const bool overlays = !m_bands.empty() || !m_lines.empty() || !m_yBands.empty();
    if (overlays) {
        for (QAbstractSeries* series : dataSeries) {
            chart()->removeSeries(series);
        }
    }
    addYBandSeries(dataX0, dataX1);
    for (const Band& band : m_bands) {
        auto* area = new QAreaSeries(new QLineSeries, new QLineSeries);
        area->setName(band.name);
        area->setColor(QColor(255, 210, 90, 55));
        area->setBorderColor(QColor(200, 140, 0, 160));
        addOverlay(area, true);
    }
    for (const Lines& lines : m_lines) {
        auto* series = new QLineSeries;
        series->setName(lines.name);
        series->setPen(QPen(lines.colour, lines.ticks ? 1.5 : 1.2, lines.style));
        addOverlay(series, !lines.name.isEmpty());
    }
    if (overlays) {
        for (QAbstractSeries* series : dataSeries) {
            attachAxes(series);
        }
    }
    resetZoom();
}

int ChartView::seriesCount() const { return static_cast<int>(chart()->series().size()); }

qsizetype ChartView::pointCount() const {
    qsizetype count = 0;
    for (QAbstractSeries* abstract : chart()->series()) {
        if (abstract->property("overlay").toBool()) {
            continue; // marks, not data
        }
        if (auto* area = qobject_cast<QAreaSeries*>(abstract)) {
            count += area->upperSeries()->count();
        } else if (auto* series = qobject_cast<QXYSeries*>(abstract)) {
            count += series->count();
        }
    }
    return count;
}

void ChartView::resetZoom() {
    if (!m_axisX) {
        return;
    }
    chart()->zoomReset();
    applyRange(m_showAll ? m_fullRange : m_preferredRange);
}

bool ChartView::shows(const QRectF& extent) const {
    if (!m_axisX || !m_axisY) {
        return false;
    }
    return m_axisX->min() <= extent.left() && extent.right() <= m_axisX->max() && m_axisY->min() <= extent.top() &&
           extent.bottom() <= m_axisY->max();
}

void ChartView::applyRange(const QRectF& range) {
    m_axisX->setRange(range.left(), range.right());
    if (!m_preferredX || m_showAll || m_xNice) {
        m_axisX->setTickType(QValueAxis::TicksFixed);
        m_axisX->setLabelFormat(QString());
        m_axisX->applyNiceNumbers();
    } else {
        setXTicks();
    }
    if (m_axisY) {
        m_axisY->setRange(range.top(), range.bottom());
        m_axisY->applyNiceNumbers();
        if (m_yCounts) {
            // A whole-number step giving at most about six intervals.
            const double top = std::max(1.0, m_axisY->max());
            double step = 1.0;
            for (const double s : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0}) {
                step = s;
                if (top / s <= 6.0) {
                    break;
                }
            }
            m_axisY->setTickType(QValueAxis::TicksDynamic);
            m_axisY->setTickAnchor(0.0);
            m_axisY->setTickInterval(step);
            m_axisY->setRange(std::min(0.0, m_axisY->min()), std::ceil(top / step) * step);
            m_axisY->setLabelFormat(QStringLiteral("%.0f"));
        } else {
            m_axisY->setTickType(QValueAxis::TicksFixed);
            // as many decimals as the tick step needs: 0, 200, 400 N, not 0.0, 200.0, 400.0
            const double step = (m_axisY->max() - m_axisY->min()) / std::max(1, m_axisY->tickCount() - 1);
            int decimals = 0; // the fewest that write the step exactly (2.5 needs one)
            while (decimals < 6 && step > 0.0 &&
                   std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) >
                       1e-6 * step * std::pow(10.0, decimals)) {
                ++decimals;
            }
            m_axisY->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
        }
    } else if (m_logAxisY) {
        m_logAxisY->setRange(range.top(), range.bottom());
    }
    updateOverlays();
}

std::pair<double, double> ChartView::xRange() const {
    return m_axisX ? std::pair(m_axisX->min(), m_axisX->max()) : std::pair(0.0, 1.0);
}

void ChartView::setXRange(double lo, double hi) {
    if (!m_axisX || hi <= lo || (m_axisX->min() == lo && m_axisX->max() == hi)) {
        return;
    }
    m_axisX->setRange(lo, hi);
}

void ChartView::setXTicks() {
    const double span = m_axisX->max() - m_axisX->min();
    if (!(span > 0.0)) {
        return;
    }
    // the smallest step of 1, 2 or 5 times a power of ten giving at most ten intervals
    const double decade = std::pow(10.0, std::floor(std::log10(span / 10.0)));
    double step = 10.0 * decade;
    for (const double m : {1.0, 2.0, 5.0}) {
        if (span / (m * decade) <= 10.0) {
            step = m * decade;
            break;
        }
    }
    m_axisX->setTickType(QValueAxis::TicksDynamic);
    m_axisX->setTickAnchor(0.0);
    m_axisX->setTickInterval(step);
    const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
    m_axisX->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
}

QImage ChartView::renderImage(const QSize& size) {
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    renderInto(painter, QRectF(QPointF(0, 0), QSizeF(size)), size);
    painter.end();
    return image;
}

void ChartView::renderInto(QPainter& painter, const QRectF& target, const QSize& size) {
    painter.setRenderHint(QPainter::Antialiasing);
    // Render the scene at the requested size: resize the chart, render, restore.
    const QRectF oldGeometry = chart()->geometry();
    const QSize oldViewSize = this->size();
    const bool shadow = chart()->isDropShadowEnabled();
    chart()->setDropShadowEnabled(false); // a shadow is a graphics effect, drawn as a bitmap
    chart()->resize(QSizeF(size));
    if (QGraphicsLayout* layout = chart()->layout()) {
        layout->activate(); // lay out the axes and legend now, not at the next event loop pass
    }
    placeNote();
    placeTopLabels();
    scene()->setSceneRect(QRectF(QPointF(0, 0), QSizeF(size)));
    scene()->render(&painter, target, QRectF(QPointF(0, 0), QSizeF(size)));
    chart()->setDropShadowEnabled(shadow);
    chart()->resize(oldGeometry.size());
    scene()->setSceneRect(QRectF(QPointF(0, 0), QSizeF(oldViewSize)));
    chart()->setGeometry(oldGeometry);
}

bool ChartView::exportPng(const QString& file, const QSize& size) {
    return writePngFile(renderImage(size), file);
}

bool ChartView::exportCsv(const QString& file) const {
    const QString xTitle = m_axisX ? m_axisX->titleText() : QStringLiteral("x");
    // long format: one row per point, so series of different lengths fit one table
    CsvWriter csv;
    csv.field("series").field(xTitle.toStdString()).field(yAxisTitle().toStdString()).endRow();
    for (QAbstractSeries* abstract : chart()->series()) {
        auto* series = qobject_cast<QXYSeries*>(abstract);
        if (auto* area = qobject_cast<QAreaSeries*>(abstract); area && !area->property("overlay").toBool()) {
            series = area->upperSeries(); // histogram bars: their outline
        }
        if (!series || abstract->property("overlay").toBool()) {
            continue; // shaded bands, support lines, ticks
        }
        const std::string name = abstract->name().toStdString();
        for (const QPointF& p : series->points()) {
            csv.field(name).field(p.x()).field(p.y()).endRow();
        }
    }
    try {
        writeFileAtomically(QFile::encodeName(file).toStdString(), csv.text());
    } catch (const std::exception&) {
        return false;
    }
    return true;
}

void ChartView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
        m_panning = true;
        m_lastPan = event->position();
        event->accept();
        return;
    }
    m_pressPos = event->position();
    QChartView::mousePressEvent(event);
}

void ChartView::mouseMoveEvent(QMouseEvent* event) {
    if (m_panning) {
        const QPointF delta = event->position() - m_lastPan;
        m_lastPan = event->position();
        chart()->scroll(-delta.x(), delta.y());
        event->accept();
        return;
    }
    if (m_axisX && chart()->plotArea().contains(event->position())) {
        const QPointF value = chart()->mapToValue(event->position());
        m_readoutText = QStringLiteral("%1 = %2    %3 = %4")
                            .arg(m_axisX->titleText()).arg(value.x(), 0, 'g', 6)
                            .arg(yAxisTitle()).arg(value.y(), 0, 'g', 6);
        m_readout->setText(m_readoutText);
        m_readout->adjustSize();
        m_readout->show();
        Q_EMIT readoutChanged(m_readoutText);
    } else {
        m_readout->hide();
    }
    QChartView::mouseMoveEvent(event);
}

void ChartView::mouseReleaseEvent(QMouseEvent* event) {
    if (m_panning && (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton)) {
        m_panning = false;
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton && m_axisX && (event->position() - m_pressPos).manhattanLength() < 4.0 &&
        chart()->plotArea().contains(event->position())) {
        const QRectF plot = chart()->plotArea();
        const double x = m_axisX->min() + (event->position().x() - plot.left()) / plot.width() * (m_axisX->max() - m_axisX->min());
        QChartView::mouseReleaseEvent(event);
        Q_EMIT clicked(x);
        return;
    }
    QChartView::mouseReleaseEvent(event);
}

void ChartView::mouseDoubleClickEvent(QMouseEvent* event) {
    resetZoom();
    event->accept();
}

void ChartView::keyPressEvent(QKeyEvent* event) {
    switch (event->key()) {
    case Qt::Key_Left: chart()->scroll(-20, 0); break;
    case Qt::Key_Right: chart()->scroll(20, 0); break;
    case Qt::Key_Up: chart()->scroll(0, 20); break;
    case Qt::Key_Down: chart()->scroll(0, -20); break;
    case Qt::Key_Plus: chart()->zoomIn(); break;
    case Qt::Key_Minus: chart()->zoomOut(); break;
    case Qt::Key_Home: resetZoom(); break;
    default: QChartView::keyPressEvent(event); return;
    }
    event->accept();
}

void ChartView::wheelEvent(QWheelEvent* event) {
    const double factor = event->angleDelta().y() > 0 ? 1.25 : 0.8;
    chart()->zoom(factor);
    event->accept();
}

} // namespace catenary::ui
