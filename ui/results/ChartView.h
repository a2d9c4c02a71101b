#pragma once
// A chart with rubber-band zoom (left drag), pan (right or middle drag, arrow keys), reset
// (double click, Home), a read-out of the value under the cursor, and export of the picture
// (PNG at a chosen size) and of its series (CSV).

#include <QChartView>
#include <QValueAxis>

#include <optional>
#include <utility>
#include <vector>

class QGraphicsLineItem;
class QGraphicsSimpleTextItem;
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
    // A filled area between `outline` and y = 0 (histogram bars); exported as its outline.
    void addArea(const QString& name, const QList<QPointF>& outline);
    // A shaded band from x0 to x1 over the full height (e.g. the analysis section), drawn when
    // the axes are fitted; it does not count in the fitted range.
    void addBand(const QString& name, double x0, double x1);
    // A shaded horizontal band from y0 to y1 (e.g. an accepted range) from x0 to x1, or across
    // the whole x range of the data when x is not given; it counts in the fitted range.
    void addYBand(const QString& name, double y0, double y1, std::optional<std::pair<double, double>> x = {});
    int yBandCount() const { return static_cast<int>(m_yBands.size()); }
    // Vertical lines over the full height at each x (e.g. supports), one legend entry for all.
    void addVerticalLines(const QString& name, const std::vector<double>& xs, const QColor& colour,
                          Qt::PenStyle style = Qt::DotLine);
    // Short ticks up from the bottom edge at each x (e.g. droppers).
    void addBottomTicks(const QString& name, const std::vector<double>& xs, const QColor& colour);
    // Dashed lines at the bounds and labels between them along the bottom of the plot, above the
    // ticks (supports and span numbers).
    void setTopLabels(const std::vector<double>& bounds, const QStringList& labels);
    // The range shown by default and by reset, instead of all the data (e.g. without an end
    // spike); "show all" switches to the whole data range. Unset: all the data.
    void setPreferredRange(std::optional<std::pair<double, double>> x, std::optional<std::pair<double, double>> y);
    void setShowAll(bool all);
    bool showAll() const { return m_showAll; }
    QRectF preferredRange() const; // x: left/right, y: top (low) / bottom (high), as fitted
    // y axis from 0 when no value is negative (shares, counts), without padding below.
    void setYFromZero(bool fromZero) { m_yFromZero = fromZero; }
    // y ticks at whole numbers, labels without decimals (counts); reset by clearSeries.
    void setYCounts(bool counts) { m_yCounts = counts; }
    // The preferred x range widened to round tick values (it is otherwise kept exactly); reset
    // by clearSeries.
    void setXNice(bool nice) { m_xNice = nice; }
    // Text written in the upper left corner of the plot area (statistics); empty: none.
    void setNote(const QString& text);
    QString note() const;
    void finish(); // fits the axes to the data and remembers that range for reset
    // True when the axes already show all of `extent` (x: left..right, y: top..bottom as
    // min..max): a growing chart then needs no finish(), whose every axis change redraws each line.
    bool shows(const QRectF& extent) const;

    int seriesCount() const;       // data and marks
    qsizetype pointCount() const; // of the data series (histogram bars: their outline), without marks

    void resetZoom();
    QImage renderImage(const QSize& size); // the chart alone, at `size`
    // The chart laid out at `layoutSize` and drawn as vectors into `target` of `painter` (a PDF page).
    void renderInto(QPainter& painter, const QRectF& target, const QSize& layoutSize);
    bool exportPng(const QString& file, const QSize& size);
    bool exportCsv(const QString& file) const;
    QString readout() const { return m_readoutText; }
    // A vertical cursor line over the full height at x (data units; e.g. the pantograph at the
    // frame shown by the 3D and elevation views); nullopt: none. Kept by clearSeries.
    void setCursorX(std::optional<double> x);
    std::optional<double> cursorX() const { return m_cursorX; }
    // The x axis shown now (data units); setXRange shows [lo, hi] (panels sharing one x axis).
    std::pair<double, double> xRange() const;
    void setXRange(double lo, double hi);

Q_SIGNALS:
    void readoutChanged(const QString& text);
    void clicked(double x); // left click without dragging inside the plot, x in data units
    void xRangeChanged(double lo, double hi); // by zoom, pan, reset or setXRange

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

    void updateOverlays(); // bands, lines and ticks to the current y range
    void placeTopLabels();
    void placeCursor();
    void applyRange(const QRectF& range);
    void setXTicks(); // round tick values on an x range kept exactly (the line's extent)
    QAbstractSeries* addOverlay(QAbstractSeries* series, bool inLegend);

    struct Band {
        QString name;
        double x0, x1;
    };
    struct Lines {
        QString name;
        std::vector<double> xs;
        QColor colour;
        Qt::PenStyle style;
        bool ticks; // short ticks at the bottom instead of full-height lines
    };

    QValueAxis* m_axisX = nullptr;
    QValueAxis* m_axisY = nullptr;
    QLogValueAxis* m_logAxisY = nullptr;
    std::vector<Band> m_bands;
    struct YBand {
        QString name;
        double y0, y1;
        std::optional<std::pair<double, double>> x;
    };
    std::vector<YBand> m_yBands;
    void addYBandSeries(double x0, double x1);
    std::vector<Lines> m_lines;
    std::vector<QAbstractSeries*> m_overlays; // drawn from the y range: bands, lines, ticks
    struct TopLabel {
        QGraphicsSimpleTextItem* item;
        double x; // centre, in data units
    };
    std::vector<TopLabel> m_topLabels;
    std::optional<std::pair<double, double>> m_preferredX, m_preferredY;
    QRectF m_preferredRange;
    bool m_showAll = false;
    bool m_yFromZero = false;
    bool m_yCounts = false;
    bool m_xNice = false;
    QGraphicsTextItem* m_note = nullptr;
    QRectF m_fullRange;
    bool m_panning = false;
    QPointF m_lastPan;
    QLabel* m_readout = nullptr;
    QString m_readoutText;
    QGraphicsLineItem* m_cursor = nullptr;
    std::optional<double> m_cursorX;
    QPointF m_pressPos;
};

} // namespace catenary::ui
