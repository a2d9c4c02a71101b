#pragma once
// Elevation (side) view of the line for uplift inspection: messenger, contact wires and droppers
// in their static arrangement (x along the track, z up, the axis in true static heights, m), the
// vertical displacement of the shown frame multiplied by an exaggeration factor (stated, with a
// scale bar in mm of displacement), every contact wire in its own colour and style with a legend
// entry (two wires side by side are drawn apart), supports and span numbers, the pantograph
// heads at their positions, slack droppers of the frame highlighted and the uplift envelope of
// the contact wires (largest and smallest uz over the run). Wheel: zoom along x about the mouse;
// left drag: pan; double click: the whole line; a click without dragging reports the position
// (positionClicked), which the panel turns into the frame where the leading pantograph is there.

#include "AnimationSource.h"

#include "model/Model.h"

#include <QImage>
#include <QPen>
#include <QWidget>

#include <memory>
#include <utility>

namespace catenary {
struct JobResult;
}

namespace catenary::ui {

class ElevationView : public QWidget, public AnimationSource {
    Q_OBJECT
public:
    // One entry of the legend: a wire role or one contact wire, the slack droppers, the envelope.
    struct Key {
        QString name;
        QColor colour;
        Qt::PenStyle style = Qt::SolidLine;
    };

    explicit ElevationView(QWidget* parent = nullptr);

    // Shows `result` (static positions, frames, envelope) or, when null, the design geometry of
    // `model`. Sets the exaggeration to defaultExaggeration(result) and the whole line.
    void setScene(const Model& model, std::shared_ptr<const JobResult> result);
    bool hasScene() const;

    int frameCount() const override;
    double frameTime(int frame) const override; // s
    int frame() const;
    void setFrame(int frame);          // -1 = static state
    void setExaggeration(double factor);
    double exaggeration() const;
    // The largest of 1, 2, 5, 10, 20, 50, 100, 200, 500 at which, in every frame and at every
    // dropper, the exaggerated shortening of the dropper stays below half its static height:
    // the contact wire is then never drawn above its messenger. 1 without frames.
    static double defaultExaggeration(const JobResult& result);

    // The frame of the largest uplift of a contact wire within the model's analysis section (the
    // whole line without one), that uplift in `upliftM` (m); -1 without frames.
    int largestUpliftFrame(double* upliftM = nullptr) const;
    // The legend shown: the roles present, each contact wire by name when there are several.
    std::vector<Key> legendKeys() const;
    // Pen of mesh wire `wire` (index into Mesh::wires): its role's colour; contact wires apart.
    QPen wirePen(int wire) const;
    // The scale bar of the exaggerated displacements on a widget of `size`: its length in mm of
    // displacement (a 1-2-5 value drawn at most a quarter of the plot's height), 0 for none.
    double scaleBarMm(const QSize& size) const;
    // Pixels per mm of displacement as drawn on a widget of `size`.
    double pixelsPerMm(const QSize& size) const;
    static QString heightAxisTitle();

    // Horizontal window (m along the track); follow: a window of `followWidth` m centred on the
    // leading pantograph at every frame.
    void setXRange(double x0, double x1);
    std::pair<double, double> xRange() const;
    void showWholeLine();
    void setFollowPantograph(bool on, double followWidth = 200.0);
    bool followsPantograph() const { return m_follow; }

    // Drawn height of mesh node `node` at `frame` (m): static z + exaggeration * uz.
    double drawnZ(int node, int frame) const;
    // Widget pixel of (x, z) in m for a widget of `size` (z of drawnZ).
    QPointF toPixel(double x, double z, const QSize& size) const;
    double xAtPixel(double px, const QSize& size) const;
    // Droppers slack in `frame` (indices into Mesh::droppers).
    std::vector<int> slackDroppers(int frame) const;
    // Leading pantograph head at `frame`: x (m) and drawn z (m); false without pantographs.
    bool pantographHead(int index, int frame, double& x, double& z) const;
    int pantographCount() const;

    // The view at `frame` rendered off screen into an image of `size` (animation export).
    QImage renderFrame(int frame, const QSize& size) override;

Q_SIGNALS:
    void positionClicked(double x); // m along the track
    void exaggerationChanged(double factor);

protected:
    void paintEvent(QPaintEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;

private:
    struct Scene;
    void fitHeights();
    void followFrame();
    void paint(QPainter& painter, const QSize& size, int frame) const;
    void paintGrid(QPainter& painter, const QSize& size) const;
    void paintWires(QPainter& painter, const QSize& size, int frame) const;
    void paintPantographs(QPainter& painter, const QSize& size, int frame) const;
    void paintLegend(QPainter& painter, const QSize& size, int frame) const;
    void paintScaleBar(QPainter& painter, const QSize& size) const;
    double staticContactHeight(double x, double fallback) const;

    std::shared_ptr<const Scene> m_scene;
    int m_frame = -1;
    double m_exaggeration = 1.0;
    double m_x0 = 0.0, m_x1 = 1.0;     // m, shown along the track
    double m_zLow = 0.0, m_zHigh = 1.0; // m, shown heights
    bool m_follow = false;
    double m_followWidth = 200.0;       // m
    bool m_dragging = false;
    bool m_dragged = false;
    QPointF m_pressPos;
    double m_pressX0 = 0.0, m_pressX1 = 1.0;
};

} // namespace catenary::ui
