#pragma once
// The VTK side of LineView3D (private to its .cpp files): the pipeline of the wires, droppers,
// supports, pantographs and texts, the scene state and the camera. LineView3DScene.cpp builds
// and updates the scene, LineView3DCamera.cpp frames it, LineView3D.cpp is the widget.

#include "LineView3D.h"

#include "fem/Mesh.h"
#include "run/Job.h"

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
    vtkNew<vtkTextActor> captionText; // the frame's time and the leading pantograph's place, top right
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

    // The displacements are drawn `exaggeration` times on the picture, whatever the heights' scale.
    double displacementFactor() const { return exaggeration / std::max(1e-9, verticalScale); }

    // Colour by uz while a frame is shown (the static state has no displacement).
    bool showsColour() const { return colour && hasFrames() && frame >= 0; }

    Impl();
    // Distinct colours and widths per role (none red: the pantograph's strip is red), a legend
    // in the same colours at the top left.
    void setupWireStyles();
    // The legend entries of the roles present (not while the wires show uz), one a line from the top.
    void updateLegend();
    Eigen::Vector3d scaled(const Eigen::Vector3d& p) const {
        return {p.x(), p.y() * lateralScale, p.z() * verticalScale};
    }
    bool hasFrames() const {
        return result && result->dynamics && result->dynamics->frameNodes == static_cast<int>(positions.size()) &&
               !result->dynamics->frameTimes.empty();
    }
    void updatePoints();
    // Static height of the (first) contact wire at x; the head height itself when off the wire.
    double staticContactHeight(double x, double fallback) const;
    double currentTime() const;
    void updatePantographs();
    // A pantograph to scale below its strip: head support posts at the strip ends, an upper arm
    // to the knee 0.9 m behind and a lower arm to the base on a roof 1.6 m below the static
    // contact height (z: drawn head height, zs: static contact height, m).
    void addPantographFrame(vtkCellArray* cells, double x, double z, double zs);
    void updateScaleText();
    static std::string formatFactor(double v);
    void setupPantographs(const Model& model);
    // The drawn static line with the pantographs' roof below and the span numbers above (not the
    // props' bounds: those of the billboard labels change with the camera).
    void lineBounds(double bounds[6]) const;
    // x the default view is centred on: the leading pantograph at the current frame (at the
    // train's start in the static state), else mid-line.
    double defaultCentreX() const;
    // The default view: kWindow metres of track around the centre x, oblique from the side and
    // above; the camera follows the leading pantograph from here.
    void defaultCamera();
    // The whole line, as it was the only view before.
    void wholeLineCamera();
    void applyPendingCamera();
    void updateSupportsAndLabels();
    void buildScene();
    // Looks at `bounds` (drawn coordinates) centred on cx, obliquely from the side and above.
    void fitCamera(const double bounds[6], double cx);
};

} // namespace catenary::ui
