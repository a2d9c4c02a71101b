// LineView3D: the VTK scene built from the mesh and updated at every frame (wires per role,
// droppers, supports, span numbers, pantographs, legend and scale text).
#include "LineView3DImpl.h"

#include "FrameCaption.h"

namespace catenary::ui {

LineView3D::Impl::Impl() {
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
    captionText->GetTextProperty()->SetFontSize(16);
    captionText->GetTextProperty()->SetBold(true);
    captionText->GetTextProperty()->SetColor(0.05, 0.05, 0.05);
    captionText->GetTextProperty()->SetJustificationToRight();
    captionText->GetTextProperty()->SetVerticalJustificationToTop();
    captionText->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
    captionText->GetTextProperty()->SetBackgroundOpacity(0.8);
    renderer->AddViewProp(captionText);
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
void LineView3D::Impl::setupWireStyles() {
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
void LineView3D::Impl::updateLegend() {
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
    const int width = window->GetSize()[0];
    captionText->SetDisplayPosition(std::max(10, width - 10), height - 8);
    captionText->GetTextProperty()->SetFontSize(std::clamp(width / 30, 10, 16)); // fits a narrow export
    // the colour bar below the caption line, however short the view
    scalarBar->SetHeight(std::clamp(0.9 - 40.0 / height, 0.2, 0.8));
}

void LineView3D::Impl::updatePoints() {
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
    const QString caption = hasFrames() && frame >= 0 ? catenary::ui::frameCaption(*result, frame) : QString();
    captionText->SetInput(caption.toUtf8().constData());
    captionText->SetVisibility(!caption.isEmpty());
}

// Static height of the (first) contact wire at x; the head height itself when off the wire.
double LineView3D::Impl::staticContactHeight(double x, double fallback) const {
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

double LineView3D::Impl::currentTime() const {
    if (hasFrames() && frame >= 0 && frame < static_cast<int>(result->dynamics->frameTimes.size())) {
        return result->dynamics->frameTimes[static_cast<size_t>(frame)];
    }
    return 0.0;
}

void LineView3D::Impl::updatePantographs() {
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
void LineView3D::Impl::addPantographFrame(vtkCellArray* cells, double x, double z, double zs) {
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

void LineView3D::Impl::updateScaleText() {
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

std::string LineView3D::Impl::formatFactor(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

void LineView3D::Impl::setupPantographs(const Model& model) {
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

void LineView3D::Impl::updateSupportsAndLabels() {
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

void LineView3D::Impl::buildScene() {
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

} // namespace catenary::ui
