#pragma once
// 3D view of the line: wires as polylines through the static positions, droppers as lines,
// supports as small cubes, span numbers as labels. Plays the dynamic frames with a displacement
// exaggeration (vertical displacements only, drawn that many times whatever the axis scales; the
// heights are drawn 8 times by default, both stated on the picture) and colours by vertical displacement. Runs with a train show the
// pantographs to scale (a collector strip of the model's head width on a frame) at their head
// height, the contact point marked, moving with the frames; the camera can follow the leading
// pantograph (on by default when the run has one). VTK is hidden behind the pimpl: this
// header does not include VTK.

#include "AnimationSource.h"
#include "model/Model.h"

#include <QOpenGLWidget>

#include <memory>

namespace catenary {
struct JobResult;
}

namespace catenary::ui {

class LineView3D : public QOpenGLWidget, public AnimationSource {
    Q_OBJECT
public:
    explicit LineView3D(QWidget* parent = nullptr);
    ~LineView3D() override;

    // VTK renders into this widget: an OpenGL 3.2 core profile with depth and stencil buffers.
    // Call before the QApplication is made (every program that shows or renders the view).
    static void setDefaultSurfaceFormat();

    // Shows `result` (static positions, frames) or, when null, the design geometry of `model`.
    void setScene(const Model& model, std::shared_ptr<const JobResult> result);
    bool hasScene() const;

    int frameCount() const override;
    double frameTime(int frame) const override; // s
    int frame() const;
    void setFrame(int frame);          // -1 = static state
    void setExaggeration(double factor);
    double exaggeration() const;
    void setColourByDisplacement(bool on);
    // Drawing scales of the lateral (y) and vertical (z) axes, to make stagger and sag visible.
    void setAxisScales(double lateral, double vertical);
    // The default view: about 150 m of track (two to three spans) around the leading pantograph
    // (at the train's start in the static state, mid-line without a train), obliquely from the
    // side and above; it follows the pantograph when following is on.
    void resetView();
    void showWholeLine(); // the whole line in the picture, until resetView
    bool showsWholeLine() const;
    // Where the model point (x, y, z) (m, at the current frame's scales) is drawn with the current
    // camera: device pixels from the top left of pixelSize().
    QPointF projectToPixel(double x, double y, double z);
    QSize pixelSize() const;
    // Pantographs of the shown run (none without a contact analysis).
    int pantographCount() const;
    // The drawn head position of pantograph `index` at the current frame (x along the track, z the
    // head height, m, before the axis scales: the static height plus the displacement times the
    // exaggeration over the vertical scale, so that it is drawn exaggeration times); false if none.
    bool pantographHead(int index, double& x, double& z) const;
    // Keeps the leading pantograph (largest offset) in the centre of the picture while playing.
    void setFollowLeadingPantograph(bool on);
    bool followsLeadingPantograph() const;
    // The line at the top right of the picture: the time and the leading pantograph's position
    // and span (FrameCaption) of the shown frame; empty in the static state.
    QString frameCaption() const;
    QImage renderImage(); // the current picture (grabFramebuffer)
    // Frame `frame` drawn off screen at `size` (device pixels) with the current settings and camera;
    // the view keeps showing its own frame. A null image before the view was first shown.
    QImage renderFrame(int frame, const QSize& size) override;

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace catenary::ui
