#pragma once
// A chart with rubber-band zoom (left drag), pan (right or middle drag, arrow keys), reset
// (double click, Home), a read-out of the value under the cursor, and export of the picture
// (PNG at a chosen size) and of its series (CSV).

#include <QChartView>
#include <QValueAxis>

#include <vector>

class QGraphicsTextItem;
class QLabel;
class QLogValueAxis;
class QLineSeries;
class QAbstractSeries;

namespace catenary::ui {

class ChartView : public QChartView {
    Q_OBJECT
public:
    explicit ChartView(QWidget* parent = nullptr);

    // Replaces the content: title and axis titles (with units); logY: logarithmic y axis
    // (points with y <= 0 are left out).
    void clearSeries(const QString& title, const QString& xTitle, const QString& yTitle, bool logY = false);
    QLineSeries* addSeries(const QString& name, const QList<QPointF>& points);
    void addScatter(const QString& name, const QList<QPointF>& points);
    // A shaded band from x0 to x1 over the full height (e.g. the analysis section), drawn when
    // the axes are fitted; it does not count in the fitted range.
    void addBand(const QString& name, double x0, double x1);
    // Text written in the upper left corner of the plot area (statistics); empty: none.
    void setNote(const QString& text);
    QString note() const;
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
    void placeNote();
    QString yAxisTitle() const;

    struct Band {
        QString name;
        double x0, x1;
    };

    QValueAxis* m_axisX = nullptr;
    QValueAxis* m_axisY = nullptr;
    QLogValueAxis* m_logAxisY = nullptr;
    std::vector<Band> m_bands;
    QGraphicsTextItem* m_note = nullptr;
    QRectF m_fullRange;
    bool m_panning = false;
    QPointF m_lastPan;
    QLabel* m_readout = nullptr;
    QString m_readoutText;
};

} // namespace catenary::ui
