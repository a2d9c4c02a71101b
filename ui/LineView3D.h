#pragma once
// 3D view of the line: wires as polylines through the static positions, droppers as lines,
// supports as small cubes, span numbers as labels. Plays the dynamic frames with a displacement
// exaggeration and colours by vertical displacement. VTK is hidden behind the pimpl: this
// header does not include VTK.

#include "model/Model.h"

#include <QOpenGLWidget>

#include <memory>

namespace catenary {
struct JobResult;
}

namespace catenary::ui {

class LineView3D : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit LineView3D(QWidget* parent = nullptr);
    ~LineView3D() override;

    // Shows `result` (static positions, frames) or, when null, the design geometry of `model`.
    void setScene(const Model& model, std::shared_ptr<const JobResult> result);
    bool hasScene() const;

    int frameCount() const;
    double frameTime(int frame) const; // s
    int frame() const;
    void setFrame(int frame);          // -1 = static state
    void setExaggeration(double factor);
    double exaggeration() const;
    void setColourByDisplacement(bool on);
    // Drawing scales of the lateral (y) and vertical (z) axes, to make stagger and sag visible.
    void setAxisScales(double lateral, double vertical);
    void resetView();
    QImage renderImage(); // the current picture (grabFramebuffer)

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
