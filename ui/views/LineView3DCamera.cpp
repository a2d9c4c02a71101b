// LineView3D: the camera, the default view around the leading pantograph and the whole line.
#include "LineView3DImpl.h"

namespace catenary::ui {

// The drawn static line with the pantographs' roof below and the span numbers above (not the
// props' bounds: those of the billboard labels change with the camera).
void LineView3D::Impl::lineBounds(double bounds[6]) const {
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
double LineView3D::Impl::defaultCentreX() const {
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
void LineView3D::Impl::defaultCamera() {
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
void LineView3D::Impl::wholeLineCamera() {
    double bounds[6];
    lineBounds(bounds);
    fitCamera(bounds, 0.5 * (bounds[0] + bounds[1]));
    followX = defaultCentreX();
}

void LineView3D::Impl::applyPendingCamera() {
    if (cameraPending) {
        if (wholeLine) {
            wholeLineCamera();
        } else {
            defaultCamera();
        }
    }
}

// Looks at `bounds` (drawn coordinates) centred on cx, obliquely from the side and above.
void LineView3D::Impl::fitCamera(const double bounds[6], double cx) {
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

} // namespace catenary::ui
