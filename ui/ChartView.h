#pragma once
// A chart with rubber-band zoom (left drag), pan (right or middle drag, arrow keys), reset
// (double click, Home), a read-out of the value under the cursor, and export of the picture
// (PNG at a chosen size) and of its series (CSV).

#include <QChartView>
#include <QValueAxis>

class QLabel;
class QLineSeries;
class QAbstractSeries;

namespace catenary::ui {

class ChartView : public QChartView {
    Q_OBJECT
public:
    explicit ChartView(QWidget* parent = nullptr);

    // Replaces the content: title and axis titles (with units).
    void clearSeries(const QString& title, const QString& xTitle, const QString& yTitle);
    QLineSeries* addSeries(const QString& name, const QList<QPointF>& points);
    void addScatter(const QString& name, const QList<QPointF>& points);
    void finish(); // fits the axes to the data and remembers that range for reset

    int seriesCount() const;
    qsizetype pointCount() const; // over all series

    void resetZoom();
    QImage renderImage(const QSize& size); // the chart alone, at `size`
    bool exportPng(const QString& file, const QSize& size);
    bool exportCsv(const QString& file) const;
    QString readout() const { return m_readoutText; }

Q_SIGNALS:
    void readoutChanged(const QString& text);

protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    void attachAxes(QAbstractSeries* series);

    QValueAxis* m_axisX = nullptr;
    QValueAxis* m_axisY = nullptr;
    QRectF m_fullRange;
    bool m_panning = false;
    QPointF m_lastPan;
    QLabel* m_readout = nullptr;
    QString m_readoutText;
};

} // namespace catenary::ui
