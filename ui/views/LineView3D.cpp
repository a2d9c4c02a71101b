#include "LineView3DImpl.h"

#include <QMouseEvent>
#include <QOpenGLFramebufferObject>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkCamera.h>
#include <vtkOpenGLState.h>

#include <algorithm>
#include <cmath>

namespace catenary::ui {

void LineView3D::setDefaultSurfaceFormat() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    QSurfaceFormat::setDefaultFormat(format);
}

LineView3D::LineView3D(QWidget* parent) : QOpenGLWidget(parent), m_impl(std::make_unique<Impl>()) {
    setObjectName(QStringLiteral("lineView3D"));
    setMinimumSize(200, 150);
    setFocusPolicy(Qt::StrongFocus);
}

LineView3D::~LineView3D() {
    makeCurrent();
    m_impl->renderer->RemoveAllViewProps();
    m_impl->window->Finalize();
    doneCurrent();
}

void LineView3D::setScene(const Model& model, std::shared_ptr<const JobResult> result) {
    Impl& d = *m_impl;
    d.result = std::move(result);
    d.mesh = nullptr;
    d.positions.clear();
    if (d.result) {
        d.mesh = &d.result->mesh;
        d.positions = d.result->statics.positions;
    } else {
        try {
            d.ownMesh = buildMesh(model);
            d.mesh = &d.ownMesh;
            for (const MeshNode& node : d.ownMesh.nodes) {
                d.positions.push_back(node.design);
            }
        } catch (const std::exception&) {
            d.mesh = nullptr; // an invalid model has no geometry to show
        }
    }
    if (d.mesh && d.positions.size() != d.mesh->nodes.size()) {
        d.positions.clear();
        for (const MeshNode& node : d.mesh->nodes) {
            d.positions.push_back(node.design);
        }
    }
    d.frame = -1;
    d.setupPantographs(model);
    d.buildScene();
    d.cameraPending = true;
    update();
}

int LineView3D::pantographCount() const { return static_cast<int>(m_impl->headX.size()); }

bool LineView3D::pantographHead(int index, double& x, double& z) const {
    if (index < 0 || index >= pantographCount()) {
        return false;
    }
    x = m_impl->headX[static_cast<size_t>(index)];
    z = m_impl->headZ[static_cast<size_t>(index)];
    return true;
}

void LineView3D::setFollowLeadingPantograph(bool on) {
    m_impl->follow = on;
    m_impl->wholeLine = false;
    m_impl->cameraPending = true; // the default view, centred on the pantograph when following
    update();
}

bool LineView3D::followsLeadingPantograph() const { return m_impl->follow; }

bool LineView3D::hasScene() const { return m_impl->mesh != nullptr; }

int LineView3D::frameCount() const {
    return m_impl->hasFrames() ? static_cast<int>(m_impl->result->dynamics->frameTimes.size()) : 0;
}

double LineView3D::frameTime(int frame) const {
    if (frame < 0 || frame >= frameCount()) {
        return 0.0;
    }
    return m_impl->result->dynamics->frameTimes[static_cast<size_t>(frame)];
}

int LineView3D::frame() const { return m_impl->frame; }

void LineView3D::setFrame(int frame) {
    m_impl->frame = std::clamp(frame, -1, frameCount() - 1);
    m_impl->updatePoints();
    update();
}

void LineView3D::setExaggeration(double factor) {
    m_impl->exaggeration = factor;
    m_impl->updatePoints();
    update();
}

double LineView3D::exaggeration() const { return m_impl->exaggeration; }

void LineView3D::setColourByDisplacement(bool on) {
    m_impl->colour = on;
    m_impl->updatePoints();
    update();
}

void LineView3D::setAxisScales(double lateral, double vertical) {
    m_impl->lateralScale = lateral;
    m_impl->verticalScale = vertical;
    m_impl->strip->SetYLength(m_impl->strip->GetYLength() / std::max(1e-9, m_impl->stripScale) * lateral);
    m_impl->stripScale = lateral;
    m_impl->strip->SetZLength(0.1 * vertical);
    if (m_impl->mesh) {
        m_impl->updatePoints();
        m_impl->updateSupportsAndLabels();
    }
    m_impl->cameraPending = true;
    update();
}

void LineView3D::resetView() {
    m_impl->wholeLine = false;
    m_impl->cameraPending = true;
    update();
}

void LineView3D::showWholeLine() {
    m_impl->wholeLine = true;
    m_impl->cameraPending = true;
    update();
}

bool LineView3D::showsWholeLine() const { return m_impl->wholeLine; }

QPointF LineView3D::projectToPixel(double x, double y, double z) {
    Impl& d = *m_impl;
    d.applyPendingCamera();
    const Eigen::Vector3d s = d.scaled(Eigen::Vector3d(x, y, z));
    double p[3] = {s.x(), s.y(), s.z()};
    d.renderer->WorldToDisplay(p[0], p[1], p[2]);
    const int height = d.window->GetSize()[1];
    return QPointF(p[0], height - p[1]);
}

QSize LineView3D::pixelSize() const {
    const int* size = m_impl->window->GetSize();
    return QSize(size[0], size[1]);
}

QImage LineView3D::renderImage() { return grabFramebuffer(); }

QString LineView3D::frameCaption() const {
    return m_impl->captionText->GetVisibility() ? QString::fromUtf8(m_impl->captionText->GetInput()) : QString();
}

QImage LineView3D::renderFrame(int frame, const QSize& size) {
    Impl& d = *m_impl;
    if (!d.initialized || !isValid() || size.isEmpty()) {
        return QImage();
    }
    makeCurrent();
    QOpenGLFramebufferObjectFormat format;
    format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
    QOpenGLFramebufferObject target(size, format);
    if (!target.isValid()) {
        doneCurrent();
        return QImage();
    }
    const int shown = d.frame;
    d.window->SetSize(size.width(), size.height());
    d.renderer->ComputeAspect(); // the camera fit below needs the aspect of the export size
    // The default camera fitted again to the export's aspect (the pantograph stays in the frame),
    // at the shown frame, then moved with the pantograph; a camera the user moved is kept.
    vtkNew<vtkCamera> viewCamera;
    viewCamera->DeepCopy(d.renderer->GetActiveCamera());
    const double viewFollowX = d.followX;
    if (!d.cameraMoved) {
        d.cameraPending = true;
    }
    d.applyPendingCamera();
    d.frame = std::clamp(frame, -1, frameCount() - 1);
    d.updatePoints();
    d.updateLegend();
    d.renderer->ResetCameraClippingRange();
    target.bind();
    d.window->GetState()->ResetFramebufferBindings(); // VTK blits into the bound framebuffer
    d.window->SetIsCurrent(true);
    d.window->SetReadyForRendering(true);
    d.window->Render();
    d.window->SetReadyForRendering(false);
    QImage image = target.toImage();
    target.release();
    d.frame = shown;
    d.updatePoints();
    if (!d.cameraMoved) {
        d.renderer->GetActiveCamera()->DeepCopy(viewCamera);
        d.followX = viewFollowX;
    }
    const int ratio = static_cast<int>(std::lround(devicePixelRatioF()));
    d.window->SetSize(width() * ratio, height() * ratio);
    doneCurrent();
    update();
    return image.convertToFormat(QImage::Format_RGB32);
}

void LineView3D::initializeGL() {
    Impl& d = *m_impl;
    d.window->SetOwnContext(false);
    d.window->SetIsCurrent(true);
    d.window->SetFrameBlitModeToBlitToCurrent();
    d.window->OpenGLInitContext();
    d.window->SetMapped(true);
    const int ratio = static_cast<int>(std::lround(devicePixelRatioF()));
    d.window->SetSize(width() * ratio, height() * ratio);
    d.interactor->SetSize(width() * ratio, height() * ratio);
    d.interactor->Initialize();
    d.initialized = true;
}

void LineView3D::resizeGL(int w, int h) {
    const int ratio = static_cast<int>(std::lround(devicePixelRatioF()));
    m_impl->window->SetSize(w * ratio, h * ratio);
    m_impl->interactor->SetSize(w * ratio, h * ratio);
}

void LineView3D::paintGL() {
    Impl& d = *m_impl;
    d.applyPendingCamera();
    d.updateLegend();
    d.renderer->ResetCameraClippingRange();
    d.window->SetIsCurrent(true);
    d.window->SetReadyForRendering(true);
    d.window->Render();
    d.window->SetReadyForRendering(false);
}

namespace {

void setEventInfo(vtkGenericRenderWindowInteractor* interactor, const QWidget* widget, const QPointF& pos,
                  Qt::KeyboardModifiers modifiers) {
    const double ratio = widget->devicePixelRatioF();
    interactor->SetEventInformationFlipY(static_cast<int>(pos.x() * ratio), static_cast<int>(pos.y() * ratio),
                                         (modifiers & Qt::ControlModifier) ? 1 : 0,
                                         (modifiers & Qt::ShiftModifier) ? 1 : 0);
}

} // namespace

void LineView3D::mousePressEvent(QMouseEvent* event) {
    m_impl->cameraMoved = true;
    setEventInfo(m_impl->interactor, this, event->position(), event->modifiers());
    switch (event->button()) {
    case Qt::LeftButton: m_impl->interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent); break;
    case Qt::MiddleButton: m_impl->interactor->InvokeEvent(vtkCommand::MiddleButtonPressEvent); break;
    case Qt::RightButton: m_impl->interactor->InvokeEvent(vtkCommand::RightButtonPressEvent); break;
    default: break;
    }
    update();
}

void LineView3D::mouseReleaseEvent(QMouseEvent* event) {
    setEventInfo(m_impl->interactor, this, event->position(), event->modifiers());
    switch (event->button()) {
    case Qt::LeftButton: m_impl->interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent); break;
    case Qt::MiddleButton: m_impl->interactor->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent); break;
    case Qt::RightButton: m_impl->interactor->InvokeEvent(vtkCommand::RightButtonReleaseEvent); break;
    default: break;
    }
    update();
}

void LineView3D::mouseMoveEvent(QMouseEvent* event) {
    setEventInfo(m_impl->interactor, this, event->position(), event->modifiers());
    m_impl->interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
    update();
}

void LineView3D::wheelEvent(QWheelEvent* event) {
    m_impl->cameraMoved = true;
    setEventInfo(m_impl->interactor, this, event->position(), event->modifiers());
    m_impl->interactor->InvokeEvent(event->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                                : vtkCommand::MouseWheelBackwardEvent);
    update();
}

} // namespace catenary::ui
