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
    // one polyline set per wire role (messenger, contact, stitch, auxiliary: the WireRole order)
    static constexpr int kRoles = 4;
    vtkNew<vtkPolyData> wires[kRoles];
    vtkNew<vtkPolyData> droppers;
    vtkNew<vtkPolyData> supportPoints;
    vtkNew<vtkPoints> supportCoords;
    vtkNew<vtkPolyDataMapper> wireMapper[kRoles];
    vtkNew<vtkPolyDataMapper> dropperMapper;
    vtkNew<vtkPolyDataMapper> supportMapper;
    vtkNew<vtkActor> wireActor[kRoles];
    vtkNew<vtkTextActor> legend[kRoles + 1]; // the roles, then the droppers
    bool rolePresent[kRoles] = {};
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
    vtkNew<vtkBillboardTextActor3D> pantographLabel; // names the leading pantograph below its roof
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
    bool cameraMoved = false; // by the mouse since the last fit
    bool wholeLine = false; // the camera frames the whole line instead of the default window
    static constexpr double kWindow = 150.0; // m of track in the default view: two to three spans

    Impl() {
        window->SetMultiSamples(0);
        window->AddRenderer(renderer);
        renderer->SetBackground(0.96, 0.97, 0.99);
        renderer->SetBackground2(0.78, 0.84, 0.92);
        renderer->GradientBackgroundOn();
        interactor->SetRenderWindow(window);
        interactor->SetInteractorStyle(style);
        interactor->EnableRenderOff();

        droppers->SetPoints(points);
        dropperMapper->SetInputData(droppers);
        dropperMapper->ScalarVisibilityOff(); // neutral, also when the wires are coloured by uz
        for (int r = 0; r < kRoles; ++r) {
            wires[r]->SetPoints(points);
            wireMapper[r]->SetInputData(wires[r]);
            wireMapper[r]->SetLookupTable(lut);
            wireMapper[r]->SetScalarModeToUsePointData();
            wireMapper[r]->UseLookupTableScalarRangeOn();
            wireActor[r]->SetMapper(wireMapper[r]);
        }
        lut->SetHueRange(0.667, 0.0); // blue (down) to red (up)
        lut->Build();
        setupWireStyles();
        dropperActor->SetMapper(dropperMapper);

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
        frameActor->GetProperty()->SetLineWidth(4.0f);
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
        pantographLabel->SetInput("pantograph");
        pantographLabel->GetTextProperty()->SetFontSize(15);
        pantographLabel->GetTextProperty()->SetBold(true);
        pantographLabel->GetTextProperty()->SetColor(0.75, 0.08, 0.08);
        pantographLabel->GetTextProperty()->SetJustificationToCentered();
        pantographLabel->SetVisibility(false);
        renderer->AddViewProp(pantographLabel);
        for (int r = 0; r < kRoles; ++r) {
            renderer->AddActor(wireActor[r]);
        }
        for (vtkTextActor* entry : legend) {
            renderer->AddViewProp(entry);
        }
        renderer->AddActor(dropperActor);
        renderer->AddActor(supportActor);
        renderer->AddViewProp(scalarBar);
    }

    // Distinct colours and widths per role (none red: the pantograph's strip is red), a legend
    // in the same colours at the top left.
    void setupWireStyles() {
        static const double colours[kRoles + 1][3] = {
            {0.10, 0.25, 0.70}, {0.05, 0.05, 0.05}, {0.00, 0.60, 0.25}, {0.60, 0.15, 0.75}, {0.50, 0.50, 0.50}};
        static const float widths[kRoles + 1] = {2.5f, 3.0f, 2.0f, 2.0f, 1.5f};
        static const char* names[kRoles + 1] = {"messenger", "contact wire", "stitch wire", "auxiliary messenger",
                                                "droppers"};
        for (int r = 0; r <= kRoles; ++r) {
            vtkProperty* property = r < kRoles ? wireActor[r]->GetProperty() : dropperActor->GetProperty();
            property->SetColor(colours[r][0], colours[r][1], colours[r][2]);
            property->SetLineWidth(widths[r]);
            legend[r]->SetInput((std::string("\u2014 ") + names[r]).c_str());
            legend[r]->GetTextProperty()->SetFontSize(14);
            legend[r]->GetTextProperty()->SetBold(true);
            legend[r]->GetTextProperty()->SetColor(colours[r][0], colours[r][1], colours[r][2]);
        }
    }

    // The legend entries of the roles present (not while the wires show uz), one a line from the top.
    void updateLegend() {
        const bool showColour = showsColour();
        int line = 0;
        const int height = std::max(1, window->GetSize()[1]);
        for (int r = 0; r <= kRoles; ++r) {
            const bool shown = r < kRoles ? rolePresent[r] && !showColour : mesh && !mesh->droppers.empty();
            legend[r]->SetVisibility(shown);
            if (shown) {
                legend[r]->SetDisplayPosition(10, height - 24 - 18 * line++);
            }
        }
    }

    // The displacements are drawn `exaggeration` times on the picture, whatever the heights' scale.
    double displacementFactor() const { return exaggeration / std::max(1e-9, verticalScale); }

    // Colour by uz while a frame is shown (the static state has no displacement).
    bool showsColour() const { return colour && hasFrames() && frame >= 0; }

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
            p.z() += displacementFactor() * u;
            const Eigen::Vector3d s = scaled(p);
            points->SetPoint(static_cast<vtkIdType>(i), s.x(), s.y(), s.z());
            uz->SetValue(static_cast<vtkIdType>(i), static_cast<float>(u));
        }
        points->Modified();
        uz->Modified();
        const bool showColour = showsColour();
        for (vtkPolyDataMapper* mapper : wireMapper) {
            mapper->SetScalarVisibility(showColour);
        }
        scalarBar->SetVisibility(showColour);
        updateLegend();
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
                const double z = frame >= 0 ? zs + displacementFactor() * (h - zs) : zs;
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
                if (static_cast<int>(headX.size()) - 1 == leading) {
                    const Eigen::Vector3d below = scaled(Eigen::Vector3d(x, 0.0, zs - 1.6));
                    pantographLabel->SetPosition(below.x(), below.y(), below.z() - 0.4 * verticalScale);
                }
            }
        }
        pantographLabel->SetVisibility(leading >= 0 && leading < static_cast<int>(headX.size()));
        frames->SetLines(frameCells);
        contactPoints->SetVerts(contactCells);
        contactCoords->Modified();
        contactPoints->Modified();
        headCoords->Modified();
        headPoints->Modified();
        frameCoords->Modified();
        frames->Modified();
        if (follow && !wholeLine && !cameraPending && leading >= 0 && leading < static_cast<int>(headX.size())) {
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
        std::string text;
        if (lateralScale == 1.0 && verticalScale == 1.0) {
            text = "geometry to scale, ";
        } else {
            text = "heights \u00d7 " + formatFactor(verticalScale) + ", ";
            if (lateralScale != 1.0) {
                text += "lateral \u00d7 " + formatFactor(lateralScale) + ", ";
            }
        }
        text += "vertical displacements \u00d7 " + formatFactor(exaggeration);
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
        strip->SetXLength(0.6); // two collector strips 0.3 m apart
        strip->SetYLength(2.0 * halfWidth * lateralScale);
        stripScale = lateralScale;
        strip->SetZLength(0.1 * verticalScale);
    }

    // The drawn static line with the pantographs' roof below and the span numbers above (not the
    // props' bounds: those of the billboard labels change with the camera).
    void lineBounds(double bounds[6]) const {
        double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {1.0, 1.0, 1.0};
        for (size_t i = 0; i < positions.size(); ++i) {
            const Eigen::Vector3d s = scaled(positions[i]);
            for (int k = 0; k < 3; ++k) {
                lo[k] = i == 0 ? s[k] : std::min(lo[k], s[k]);
                hi[k] = i == 0 ? s[k] : std::max(hi[k], s[k]);
            }
        }
        const double margin = verticalScale * (leading >= 0 ? 1.8 : 0.3);
        bounds[0] = lo[0], bounds[1] = hi[0], bounds[2] = lo[1], bounds[3] = hi[1];
        bounds[4] = lo[2] - margin, bounds[5] = hi[2] + verticalScale * 0.8;
    }

    // x the default view is centred on: the leading pantograph at the current frame (at the
    // train's start in the static state), else mid-line.
    double defaultCentreX() const {
        if (leading >= 0 && leading < static_cast<int>(headX.size())) {
            return headX[static_cast<size_t>(leading)];
        }
        if (positions.empty()) {
            return 0.0;
        }
        auto [lo, hi] = std::minmax_element(positions.begin(), positions.end(),
                                            [](const auto& a, const auto& b) { return a.x() < b.x(); });
        return 0.5 * (lo->x() + hi->x());
    }

    // The default view: kWindow metres of track around the centre x, oblique from the side and
    // above; the camera follows the leading pantograph from here.
    void defaultCamera() {
        double bounds[6];
        lineBounds(bounds);
        // the pantograph a third from the left, the wave ahead of it in the picture (the same
        // framing while following); a margin beyond the line's end at the train's start
        const double x = defaultCentreX();
        const bool atPantograph = leading >= 0 && leading < static_cast<int>(headX.size());
        bounds[0] = atPantograph ? x - kWindow / 3.0 : std::max(bounds[0], x - 0.5 * kWindow);
        bounds[1] = atPantograph ? bounds[0] + kWindow : std::min(bounds[1], x + 0.5 * kWindow);
        fitCamera(bounds, 0.5 * (bounds[0] + bounds[1]));
        followX = x;
    }

    // The whole line, as it was the only view before.
    void wholeLineCamera() {
        double bounds[6];
        lineBounds(bounds);
        fitCamera(bounds, 0.5 * (bounds[0] + bounds[1]));
        followX = defaultCentreX();
    }

    void applyPendingCamera() {
        if (cameraPending) {
            if (wholeLine) {
                wholeLineCamera();
            } else {
                defaultCamera();
            }
        }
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
        for (int r = 0; r < kRoles; ++r) {
            wires[r]->SetLines(vtkNew<vtkCellArray>());
            rolePresent[r] = false;
        }
        droppers->SetLines(vtkNew<vtkCellArray>());
        if (!mesh) {
            positions.clear();
            points->SetNumberOfPoints(0);
            supportCoords->Reset();
            return;
        }
        vtkNew<vtkCellArray> wireCells[kRoles];
        for (const MeshWire& wire : mesh->wires) {
            const int r = std::clamp(static_cast<int>(wire.role), 0, kRoles - 1);
            rolePresent[r] = true;
            wireCells[r]->InsertNextCell(static_cast<int>(wire.nodes.size()));
            for (int node : wire.nodes) {
                wireCells[r]->InsertCellPoint(node);
            }
        }
        vtkNew<vtkCellArray> dropperCells;
        for (const MeshDropper& dropper : mesh->droppers) {
            const vtkIdType ids[2] = {dropper.upperNode, dropper.lowerNode};
            dropperCells->InsertNextCell(2, ids);
        }
        for (int r = 0; r < kRoles; ++r) {
            wires[r]->SetLines(wireCells[r]);
            wires[r]->GetPointData()->SetScalars(uz);
            wires[r]->Modified();
        }
        droppers->SetLines(dropperCells);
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
        droppers->Modified();
    }

    // Looks at `bounds` (drawn coordinates) centred on cx, obliquely from the side and above.
    void fitCamera(const double bounds[6], double cx) {
        vtkCamera* camera = renderer->GetActiveCamera();
        const double cy = 0.5 * (bounds[2] + bounds[3]);
        const double cz = 0.5 * (bounds[4] + bounds[5]);
        const double length = std::max(1.0, bounds[1] - bounds[0]);
        camera->SetFocalPoint(cx, cy, cz);
        // oblique view from the side and above, looking along the line at an angle
        camera->SetPosition(cx - 0.25 * length, cy - 0.9 * length, cz + 0.35 * length);
        camera->SetViewUp(0.0, 0.0, 1.0);
        double box[6];
        std::copy(bounds, bounds + 6, box);
        renderer->ResetCamera(box); // fits the bounding sphere: far too small for a long line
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
        cameraMoved = false;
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
