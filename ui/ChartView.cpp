#include "ChartView.h"

#include "util/AtomicFile.h"
#include "util/Csv.h"

#include <QAreaSeries>
#include <QFile>
#include <QGraphicsLayout>
#include <QGraphicsTextItem>
#include <QLabel>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QMouseEvent>
#include <QPainter>
#include <QScatterSeries>

#include <algorithm>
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
    connect(chart(), &QChart::plotAreaChanged, this, [this] { placeNote(); });
}

void ChartView::clearSeries(const QString& title, const QString& xTitle, const QString& yTitle, bool logY) {
    chart()->removeAllSeries();
    for (QAbstractAxis* axis : chart()->axes()) {
        chart()->removeAxis(axis);
        delete axis;
    }
    m_bands.clear();
    setNote(QString());
    chart()->setTitle(title);
    m_axisX = new QValueAxis;
    m_axisX->setTitleText(xTitle);
    chart()->addAxis(m_axisX, Qt::AlignBottom);
    m_axisY = nullptr;
    m_logAxisY = nullptr;
    if (logY) {
        m_logAxisY = new QLogValueAxis;
        m_logAxisY->setTitleText(yTitle);
        m_logAxisY->setLabelFormat(QStringLiteral("%.0e"));
        m_logAxisY->setMinorTickCount(8);
        chart()->addAxis(m_logAxisY, Qt::AlignLeft);
    } else {
        m_axisY = new QValueAxis;
        m_axisY->setTitleText(yTitle);
        chart()->addAxis(m_axisY, Qt::AlignLeft);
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
    if (m_logAxisY) {
        y0 = std::max(y0, 1e-300);
        y1 = std::max(y1, y0 * 10.0);
        y0 /= 2.0;
        y1 *= 2.0;
    } else {
        const double pad = 0.05 * std::max(y1 - y0, 1e-12 + 1e-6 * std::abs(y1));
        y0 -= pad;
        y1 += pad;
    }
    // bands first, so that the data is drawn over them
    const QList<QAbstractSeries*> dataSeries = chart()->series();
    if (!m_bands.empty()) {
        for (QAbstractSeries* series : dataSeries) {
            chart()->removeSeries(series);
        }
    }
    for (const Band& band : m_bands) {
        auto* upper = new QLineSeries;
        upper->append(band.x0, y1);
        upper->append(band.x1, y1);
        auto* lower = new QLineSeries;
        lower->append(band.x0, y0);
        lower->append(band.x1, y0);
        auto* area = new QAreaSeries(upper, lower);
        area->setName(band.name);
        area->setColor(QColor(255, 210, 90, 55));
        area->setBorderColor(QColor(200, 140, 0, 160));
        attachAxes(area);
        x0 = std::min(x0, band.x0);
        x1 = std::max(x1, band.x1);
    }
    if (!m_bands.empty()) {
        for (QAbstractSeries* series : dataSeries) {
            attachAxes(series);
        }
    }
    m_fullRange = QRectF(QPointF(x0, y0), QPointF(x1, y1));
    resetZoom();
}

int ChartView::seriesCount() const { return static_cast<int>(chart()->series().size()); }

qsizetype ChartView::pointCount() const {
    qsizetype count = 0;
    for (QAbstractSeries* abstract : chart()->series()) {
        if (auto* series = qobject_cast<QXYSeries*>(abstract)) {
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
    m_axisX->setRange(m_fullRange.left(), m_fullRange.right());
    m_axisX->applyNiceNumbers();
    if (m_axisY) {
        m_axisY->setRange(m_fullRange.top(), m_fullRange.bottom());
        m_axisY->applyNiceNumbers();
    } else if (m_logAxisY) {
        m_logAxisY->setRange(m_fullRange.top(), m_fullRange.bottom());
    }
}

QImage ChartView::renderImage(const QSize& size) {
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    // Render the scene at the requested size: resize the chart, render, restore.
    const QRectF oldGeometry = chart()->geometry();
    const QSize oldViewSize = this->size();
    chart()->resize(QSizeF(size));
    if (QGraphicsLayout* layout = chart()->layout()) {
        layout->activate(); // lay out the axes and legend now, not at the next event loop pass
    }
    placeNote();
    scene()->setSceneRect(QRectF(QPointF(0, 0), QSizeF(size)));
    scene()->render(&painter, QRectF(QPointF(0, 0), QSizeF(size)), QRectF(QPointF(0, 0), QSizeF(size)));
    painter.end();
    chart()->resize(oldGeometry.size());
    scene()->setSceneRect(QRectF(QPointF(0, 0), QSizeF(oldViewSize)));
    chart()->setGeometry(oldGeometry);
    return image;
}

bool ChartView::exportPng(const QString& file, const QSize& size) {
    return renderImage(size).save(file, "PNG");
}

bool ChartView::exportCsv(const QString& file) const {
    const QString xTitle = m_axisX ? m_axisX->titleText() : QStringLiteral("x");
    // long format: one row per point, so series of different lengths fit one table
    CsvWriter csv;
    csv.field("series").field(xTitle.toStdString()).field(yAxisTitle().toStdString()).endRow();
    for (QAbstractSeries* abstract : chart()->series()) {
        auto* series = qobject_cast<QXYSeries*>(abstract);
        if (!series) {
            continue; // shaded bands
        }
        const std::string name = series->name().toStdString();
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
