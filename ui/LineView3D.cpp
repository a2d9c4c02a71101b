#include "LineView3D.h"

#include "fem/Mesh.h"
#include "run/Job.h"

#include <QMouseEvent>
#include <QOpenGLFramebufferObject>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkGlyph3D.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace catenary::ui {

struct LineView3D::Impl {
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkGenericRenderWindowInteractor> interactor;
    vtkNew<vtkInteractorStyleTrackballCamera> style;

    vtkNew<vtkPoints> points;
    vtkNew<vtkFloatArray> uz;
    vtkNew<vtkPolyData> wires;
    vtkNew<vtkPolyData> droppers;
    vtkNew<vtkPolyData> supportPoints;
    vtkNew<vtkPoints> supportCoords;
    vtkNew<vtkPolyDataMapper> wireMapper;
    vtkNew<vtkPolyDataMapper> dropperMapper;
    vtkNew<vtkPolyDataMapper> supportMapper;
    vtkNew<vtkActor> wireActor;
    vtkNew<vtkActor> dropperActor;
    vtkNew<vtkActor> supportActor;
    vtkNew<vtkCubeSource> cube;
    vtkNew<vtkGlyph3D> glyphs;
    vtkNew<vtkLookupTable> lut;
    vtkNew<vtkScalarBarActor> scalarBar;
    std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> labels;
    // pantographs: a strip (glyph) at the head and a frame line down to the roof
    vtkNew<vtkPoints> headCoords;
    vtkNew<vtkPolyData> headPoints;
    vtkNew<vtkCubeSource> strip;
    vtkNew<vtkGlyph3D> stripGlyphs;
    vtkNew<vtkPolyDataMapper> stripMapper;
    vtkNew<vtkActor> stripActor;
    vtkNew<vtkPoints> frameCoords;
    vtkNew<vtkPolyData> frames;
    vtkNew<vtkPolyDataMapper> frameMapper;
    vtkNew<vtkActor> frameActor;
    // contact points: a dot at the head centre of every pantograph in contact
    vtkNew<vtkPoints> contactCoords;
    vtkNew<vtkPolyData> contactPoints;
    vtkNew<vtkPolyDataMapper> contactMapper;
    vtkNew<vtkActor> contactActor;
    vtkNew<vtkTextActor> scaleText; // "displacements × N", the axis scales when not 1
    double halfWidth = 0.8;           // m, head half-width of the first pantograph model
    std::vector<double> headX, headZ; // drawn (unscaled) head positions at the current frame
    int leading = -1;                 // pantograph with the largest offset
    bool follow = false;
    double stripScale = 1.0;          // lateral scale the strip length was set with
    double followX = 0.0;             // x the camera was last centred on
    std::vector<Eigen::Vector3d> labelPositions;

    // scene
    std::shared_ptr<const JobResult> result;
    Mesh ownMesh; // design geometry when there is no result
    const Mesh* mesh = nullptr;
    std::vector<Eigen::Vector3d> positions;
    int frame = -1;
    double exaggeration = 1.0;
    bool colour = true;
    double lateralScale = 1.0;  // true proportions by default: only displacements are exaggerated
    double verticalScale = 1.0;
    bool initialized = false;
    bool cameraPending = true;

    Impl() {
        window->SetMultiSamples(0);
        window->AddRenderer(renderer);
        renderer->SetBackground(0.96, 0.97, 0.99);
        renderer->SetBackground2(0.78, 0.84, 0.92);
        renderer->GradientBackgroundOn();
        interactor->SetRenderWindow(window);
        interactor->SetInteractorStyle(style);
        interactor->EnableRenderOff();

        wires->SetPoints(points);
        droppers->SetPoints(points);
        wireMapper->SetInputData(wires);
        dropperMapper->SetInputData(droppers);
        for (vtkPolyDataMapper* mapper : {wireMapper.Get(), dropperMapper.Get()}) {
            mapper->SetLookupTable(lut);
            mapper->SetScalarModeToUsePointData();
            mapper->UseLookupTableScalarRangeOn();
        }
        lut->SetHueRange(0.667, 0.0); // blue (down) to red (up)
        lut->Build();
        wireActor->SetMapper(wireMapper);
        wireActor->GetProperty()->SetLineWidth(2.5f);
        wireActor->GetProperty()->SetColor(0.10, 0.20, 0.45);
        dropperActor->SetMapper(dropperMapper);
        dropperActor->GetProperty()->SetLineWidth(1.2f);
        dropperActor->GetProperty()->SetColor(0.35, 0.35, 0.35);

        supportPoints->SetPoints(supportCoords);
        cube->SetXLength(1.0);
        cube->SetYLength(1.0);
        cube->SetZLength(1.0);
        glyphs->SetSourceConnection(cube->GetOutputPort());
        glyphs->SetInputData(supportPoints);
        glyphs->ScalingOff();
        supportMapper->SetInputConnection(glyphs->GetOutputPort());
        supportMapper->ScalarVisibilityOff();
        supportActor->SetMapper(supportMapper);
        supportActor->GetProperty()->SetColor(0.85, 0.45, 0.10);

        scalarBar->SetLookupTable(lut);
        scalarBar->SetTitle("uz [m]");
        scalarBar->SetNumberOfLabels(5);
        scalarBar->SetMaximumWidthInPixels(70);
        scalarBar->SetMaximumHeightInPixels(260);
        scalarBar->SetPosition(0.9, 0.1);
        scalarBar->UnconstrainedFontSizeOn();
        scalarBar->GetTitleTextProperty()->SetFontSize(14);
        scalarBar->GetLabelTextProperty()->SetFontSize(12);
        scalarBar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
        scalarBar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);

        headPoints->SetPoints(headCoords);
        stripGlyphs->SetSourceConnection(strip->GetOutputPort());
        stripGlyphs->SetInputData(headPoints);
        stripGlyphs->ScalingOff();
        stripMapper->SetInputConnection(stripGlyphs->GetOutputPort());
        stripMapper->ScalarVisibilityOff();
        stripActor->SetMapper(stripMapper);
        stripActor->GetProperty()->SetColor(0.75, 0.08, 0.08);
        frames->SetPoints(frameCoords);
        frameMapper->SetInputData(frames);
        frameMapper->ScalarVisibilityOff();
        frameActor->SetMapper(frameMapper);
        frameActor->GetProperty()->SetColor(0.25, 0.25, 0.25);
        frameActor->GetProperty()->SetLineWidth(3.0f);
        contactPoints->SetPoints(contactCoords);
        contactMapper->SetInputData(contactPoints);
        contactMapper->ScalarVisibilityOff();
        contactActor->SetMapper(contactMapper);
        contactActor->GetProperty()->SetColor(1.0, 0.85, 0.0);
        contactActor->GetProperty()->SetPointSize(9.0f);
        contactActor->GetProperty()->SetRenderPointsAsSpheres(true);
        scaleText->GetTextProperty()->SetFontSize(15);
        scaleText->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
        scaleText->SetDisplayPosition(10, 10);
        renderer->AddActor(contactActor);
        renderer->AddViewProp(scaleText);
        renderer->AddActor(stripActor);
        renderer->AddActor(frameActor);
        renderer->AddActor(wireActor);
        renderer->AddActor(dropperActor);
        renderer->AddActor(supportActor);
        renderer->AddViewProp(scalarBar);
    }

    Eigen::Vector3d scaled(const Eigen::Vector3d& p) const {
        return {p.x(), p.y() * lateralScale, p.z() * verticalScale};
    }

    bool hasFrames() const {
        return result && result->dynamics && result->dynamics->frameNodes == static_cast<int>(positions.size()) &&
               !result->dynamics->frameTimes.empty();
    }

    void updatePoints() {
        const float* frameData = nullptr;
        if (hasFrames() && frame >= 0 && frame < static_cast<int>(result->dynamics->frameTimes.size())) {
            frameData = result->dynamics->frameUz.data() + static_cast<size_t>(frame) * positions.size();
        }
        points->SetNumberOfPoints(static_cast<vtkIdType>(positions.size()));
        uz->SetNumberOfValues(static_cast<vtkIdType>(positions.size()));
        for (size_t i = 0; i < positions.size(); ++i) {
            const double u = frameData ? static_cast<double>(frameData[i]) : 0.0;
            Eigen::Vector3d p = positions[i];
            p.z() += exaggeration * u;
            const Eigen::Vector3d s = scaled(p);
            points->SetPoint(static_cast<vtkIdType>(i), s.x(), s.y(), s.z());
            uz->SetValue(static_cast<vtkIdType>(i), static_cast<float>(u));
        }
        points->Modified();
        uz->Modified();
        const bool showColour = colour && hasFrames();
        wireMapper->SetScalarVisibility(showColour);
        dropperMapper->SetScalarVisibility(showColour);
        scalarBar->SetVisibility(showColour);
        updatePantographs();
        updateScaleText();
    }

    // Static height of the (first) contact wire at x; the head height itself when off the wire.
    double staticContactHeight(double x, double fallback) const {
        if (!mesh) {
            return fallback;
        }
        for (int w = 0; w < static_cast<int>(mesh->wires.size()); ++w) {
            if (mesh->wires[w].role != WireRole::Contact) {
                continue;
            }
            int segment = 0;
            double weight = 0.0;
            if (mesh->locate(w, x, segment, weight)) {
                const std::vector<int>& nodes = mesh->wires[w].nodes;
                const int a = nodes[segment], b = nodes[segment + 1];
                if (a >= 0 && b >= 0 && b < static_cast<int>(positions.size())) {
                    return (1.0 - weight) * positions[a].z() + weight * positions[b].z();
                }
            }
        }
        return fallback;
    }

    double currentTime() const {
        if (hasFrames() && frame >= 0 && frame < static_cast<int>(result->dynamics->frameTimes.size())) {
            return result->dynamics->frameTimes[static_cast<size_t>(frame)];
        }
        return 0.0;
    }

    void updatePantographs() {
        headCoords->Reset();
        frameCoords->Reset();
        contactCoords->Reset();
        vtkNew<vtkCellArray> contactCells;
        headX.clear();
        headZ.clear();
        vtkNew<vtkCellArray> frameCells;
        if (result && result->contact && result->contact->sampleRate > 0.0) {
            const post::ContactAnalysis& contact = *result->contact;
            const double t = currentTime();
            for (const post::PantographAnalysis& p : contact.pantographs) {
                const size_t n = std::min(p.position.size(), p.headHeight.size());
                if (n == 0) {
                    continue;
                }
                const double k = std::clamp(t * contact.sampleRate, 0.0, static_cast<double>(n - 1));
                const size_t i0 = static_cast<size_t>(std::floor(k));
                const size_t i1 = std::min(i0 + 1, n - 1);
                const double w = k - static_cast<double>(i0);
                const double x = (1.0 - w) * p.position[i0] + w * p.position[i1];
                const double h = (1.0 - w) * p.headHeight[i0] + w * p.headHeight[i1];
                const double zs = staticContactHeight(x, h);
                const double z = frame >= 0 ? zs + exaggeration * (h - zs) : zs;
                headX.push_back(x);
                headZ.push_back(z);
                const Eigen::Vector3d head = scaled(Eigen::Vector3d(x, 0.0, z));
                // the strip's top at the contact height
                const Eigen::Vector3d stripCentre = scaled(Eigen::Vector3d(x, 0.0, z - 0.05));
                headCoords->InsertNextPoint(stripCentre.x(), stripCentre.y(), stripCentre.z());
                if (frame >= 0 && p.rawForce.size() > i0 && p.rawForce[i0] > 0.0) {
                    const vtkIdType c = contactCoords->InsertNextPoint(head.x(), head.y(), head.z() + 0.02);
                    contactCells->InsertNextCell(1, &c);
                }
                addPantographFrame(frameCells.Get(), x, z, zs);
            }
        }
        frames->SetLines(frameCells);
        contactPoints->SetVerts(contactCells);
        contactCoords->Modified();
        contactPoints->Modified();
        headCoords->Modified();
        headPoints->Modified();
        frameCoords->Modified();
        frames->Modified();
        if (follow && leading >= 0 && leading < static_cast<int>(headX.size())) {
            // move the camera along x with the leading pantograph
            vtkCamera* camera = renderer->GetActiveCamera();
            const double dx = headX[static_cast<size_t>(leading)] - followX;
            double focal[3], position[3];
            camera->GetFocalPoint(focal);
            camera->GetPosition(position);
            camera->SetFocalPoint(focal[0] + dx, focal[1], focal[2]);
            camera->SetPosition(position[0] + dx, position[1], position[2]);
            followX += dx;
        }
    }

    // A pantograph to scale below its strip: head support posts at the strip ends, an upper arm
    // to the knee 0.9 m behind and a lower arm to the base on a roof 1.6 m below the static
    // contact height (z: drawn head height, zs: static contact height, m).
    void addPantographFrame(vtkCellArray* cells, double x, double z, double zs) {
        const double w = 0.6 * halfWidth;
        const Eigen::Vector3d pts[] = {{x, -w, z - 0.1}, {x, w, z - 0.1},      {x, -w, z - 0.35}, {x, w, z - 0.35},
                                       {x, 0.0, z - 0.35}, {x - 0.9, 0.0, 0.5 * (z + zs - 1.6)}, {x, 0.0, zs - 1.6},
                                       {x - 0.5, -w, zs - 1.6}, {x + 0.5, w, zs - 1.6}};
        vtkIdType ids[9];
        for (int k = 0; k < 9; ++k) {
            const Eigen::Vector3d s = scaled(pts[k]);
            ids[k] = frameCoords->InsertNextPoint(s.x(), s.y(), s.z());
        }
        const int segments[][2] = {{0, 2}, {1, 3}, {2, 3}, {4, 5}, {5, 6}, {7, 8}};
        for (const auto& seg : segments) {
            const vtkIdType line[2] = {ids[seg[0]], ids[seg[1]]};
            cells->InsertNextCell(2, line);
        }
    }

    void updateScaleText() {
        std::string text = "displacements x " + formatFactor(exaggeration) + " (vertical only)";
        if (lateralScale != 1.0 || verticalScale != 1.0) {
            text += ", axes: y x " + formatFactor(lateralScale) + ", z x " + formatFactor(verticalScale);
        } else {
            text += ", geometry to scale";
        }
        scaleText->SetInput(text.c_str());
    }

    static std::string formatFactor(double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        return buf;
    }

    void setupPantographs(const Model& model) {
        leading = -1;
        halfWidth = 0.8;
        double best = -1e300;
        for (int i = 0; i < static_cast<int>(model.train.pantographs.size()); ++i) {
            if (model.train.pantographs[i].offset > best) {
                best = model.train.pantographs[i].offset;
                leading = i;
            }
        }
        for (const PantographModel& pm : model.pantographModels) {
            halfWidth = pm.headHalfWidth;
            break;
        }
        if (!result || !result->contact || result->contact->pantographs.empty()) {
            leading = -1;
        }
        // the collector strip to scale: the model's head width, 0.3 m along the track, 0.1 m deep
        strip->SetXLength(0.3);
        strip->SetYLength(2.0 * halfWidth * lateralScale);
        stripScale = lateralScale;
        strip->SetZLength(0.1 * verticalScale);
    }

    // A closer view centred on the leading pantograph.
    void followCamera() {
        if (leading < 0 || leading >= static_cast<int>(headX.size())) {
            return;
        }
        const double x = headX[static_cast<size_t>(leading)];
        const Eigen::Vector3d centre = scaled(Eigen::Vector3d(x, 0.0, headZ[static_cast<size_t>(leading)]));
        const double length = 40.0; // m: a few droppers on each side, the head to scale
        vtkCamera* camera = renderer->GetActiveCamera();
        camera->SetFocalPoint(centre.x(), centre.y(), centre.z());
        camera->SetPosition(centre.x() - 0.35 * length, centre.y() - 0.9 * length, centre.z() + 0.3 * length);
        camera->SetViewUp(0.0, 0.0, 1.0);
        renderer->ResetCameraClippingRange();
        followX = x;
        cameraPending = false;
    }

    void updateSupportsAndLabels() {
        supportCoords->Reset();
        for (const MeshSupport& support : mesh->supports) {
            if (support.node >= 0 && support.node < static_cast<int>(positions.size())) {
                const Eigen::Vector3d s = scaled(positions[support.node]);
                supportCoords->InsertNextPoint(s.x(), s.y(), s.z());
            }
        }
        supportCoords->Modified();
        supportPoints->Modified();
        for (auto& label : labels) {
            renderer->RemoveViewProp(label);
        }
        labels.clear();
        // span numbers above the mid-span of every span
        double top = 0.0;
        for (const Eigen::Vector3d& p : positions) {
            top = std::max(top, p.z());
        }
        int number = 1;
        for (const std::vector<double>& xs : mesh->sectionSupportX) {
            for (size_t i = 0; i + 1 < xs.size(); ++i, ++number) {
                vtkNew<vtkBillboardTextActor3D> label;
                label->SetInput(std::to_string(number).c_str());
                const Eigen::Vector3d s = scaled(Eigen::Vector3d(0.5 * (xs[i] + xs[i + 1]), 0.0, top + 0.6));
                label->SetPosition(s.x(), s.y(), s.z());
                label->GetTextProperty()->SetFontSize(18);
                label->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
                label->GetTextProperty()->SetJustificationToCentered();
                renderer->AddViewProp(label);
                labels.push_back(label);
            }
        }
    }

    void buildScene() {
        wires->SetLines(vtkNew<vtkCellArray>());
        droppers->SetLines(vtkNew<vtkCellArray>());
        if (!mesh) {
            positions.clear();
            points->SetNumberOfPoints(0);
            supportCoords->Reset();
            return;
        }
        vtkNew<vtkCellArray> wireCells;
        for (const MeshWire& wire : mesh->wires) {
            wireCells->InsertNextCell(static_cast<int>(wire.nodes.size()));
            for (int node : wire.nodes) {
                wireCells->InsertCellPoint(node);
            }
        }
        vtkNew<vtkCellArray> dropperCells;
        for (const MeshDropper& dropper : mesh->droppers) {
            const vtkIdType ids[2] = {dropper.upperNode, dropper.lowerNode};
            dropperCells->InsertNextCell(2, ids);
        }
        wires->SetLines(wireCells);
        droppers->SetLines(dropperCells);
        wires->GetPointData()->SetScalars(uz);
        droppers->GetPointData()->SetScalars(uz);
        // colour range: the largest displacement over all frames
        double maxAbs = 1e-6;
        if (hasFrames()) {
            for (float value : result->dynamics->frameUz) {
                maxAbs = std::max(maxAbs, std::abs(static_cast<double>(value)));
            }
        }
        lut->SetTableRange(-maxAbs, maxAbs);
        lut->Build();
        double extent = 1.0;
        if (!positions.empty()) {
            auto [lo, hi] = std::minmax_element(positions.begin(), positions.end(),
                                                [](const auto& a, const auto& b) { return a.x() < b.x(); });
            extent = std::max(1.0, hi->x() - lo->x());
        }
        // at most a metre: near to scale when following the pantograph, still a mark of the whole line
        const double size = std::clamp(extent / 600.0, 0.3, 1.0);
        cube->SetXLength(size);
        cube->SetYLength(size);
        cube->SetZLength(size);
        updatePoints();
        updateSupportsAndLabels();
        wires->Modified();
        droppers->Modified();
    }

    void resetCamera() {
        vtkCamera* camera = renderer->GetActiveCamera();
        double bounds[6] = {0, 1, 0, 1, 0, 1};
        if (!positions.empty()) {
            renderer->ComputeVisiblePropBounds(bounds);
        }
        const double cx = 0.5 * (bounds[0] + bounds[1]);
        const double cy = 0.5 * (bounds[2] + bounds[3]);
        const double cz = 0.5 * (bounds[4] + bounds[5]);
        const double length = std::max(1.0, bounds[1] - bounds[0]);
        camera->SetFocalPoint(cx, cy, cz);
        // oblique view from the side and above, looking along the line at an angle
        camera->SetPosition(cx - 0.25 * length, cy - 0.9 * length, cz + 0.35 * length);
        camera->SetViewUp(0.0, 0.0, 1.0);
        renderer->ResetCamera(bounds); // fits the bounding sphere: far too small for a long line
        // Zoom until the bounding box's corners span 92 % of the view in the tighter direction
        // (two passes: with perspective the first one is approximate).
        for (int pass = 0; pass < 2; ++pass) {
            renderer->ResetCameraClippingRange();
            double extent = 0.0;
            for (int corner = 0; corner < 8; ++corner) {
                double vx = bounds[(corner & 1) ? 1 : 0], vy = bounds[(corner & 2) ? 3 : 2], vz = bounds[(corner & 4) ? 5 : 4];
                renderer->WorldToView(vx, vy, vz);
                extent = std::max({extent, std::abs(vx), std::abs(vy)});
            }
            if (extent > 1e-9) {
                camera->Dolly(0.92 / extent);
            }
        }
        renderer->ResetCameraClippingRange();
        cameraPending = false;
    }
};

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
    if (!on) {
        m_impl->cameraPending = true;
    } else {
        m_impl->updatePantographs();
        m_impl->followCamera();
    }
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
    m_impl->cameraPending = true;
    update();
}


QImage LineView3D::renderImage() { return grabFramebuffer(); }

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
    d.frame = std::clamp(frame, -1, frameCount() - 1);
    d.updatePoints();
    d.window->SetSize(size.width(), size.height());
    d.renderer->ComputeAspect(); // the camera fit below needs the aspect of the export size
    if (d.cameraPending) {
        if (d.follow && d.leading >= 0) {
            d.followCamera();
        } else {
            d.resetCamera();
        }
    }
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
    if (d.cameraPending) {
        if (d.follow && d.leading >= 0) {
            d.followCamera();
        } else {
            d.resetCamera();
        }
    }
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
    setEventInfo(m_impl->interactor, this, event->position(), event->modifiers());
    m_impl->interactor->InvokeEvent(event->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                                : vtkCommand::MouseWheelBackwardEvent);
    update();
}

} // namespace catenary::ui
