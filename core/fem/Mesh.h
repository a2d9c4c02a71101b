#pragma once
// The finite element mesh of a model: nodes on the wires (at supports, droppers and in between,
// no longer than the maximum element length), link elements for wire segments and droppers,
// truss members to fixed anchors, nodal supports. Node indices are numbered along the track
// (by x), so that every element couples nodes close in the numbering and the matrices are banded.

#include "model/Model.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace catenary {

enum class ElementKind { WireSegment, Dropper, TrussMember };

struct MeshNode {
    // m, design position with the contact-wire height deviations (form-finding target)
    Eigen::Vector3d design;
    int wire = -1;              // index into Mesh::wires
    double lumpedMass = 0.0;    // kg, clamps and support masses at this node
};

struct MeshElement {
    ElementKind kind = ElementKind::WireSegment;
    int node1 = -1;
    int node2 = -1;             // -1 for a truss member: the second end is the fixed `anchor`
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero(); // m (truss members)
    double designLength = 0.0;  // m, chord length in the design configuration (mass, weight)
    double restLength = 0.0;    // m, unstretched length l0 (set by the static analysis)
    double axialStiffness = 0.0; // EA, N
    double massPerLength = 0.0; // kg/m
    bool tensionOnly = true;    // links carry no compression; truss members do
    int owner = -1;             // wire index (segments), dropper index, support index (truss)
};

struct MeshWire {
    std::string name;
    int section = -1;
    WireRole role = WireRole::Contact;
    const WireSpec* spec = nullptr;
    std::vector<int> nodes;     // along the wire, increasing x
    std::vector<int> elements;  // segment i joins nodes[i] and nodes[i + 1]
    double xStart = 0.0, xEnd = 0.0; // m
    double heightAtSupports = 0.0;   // m
    // A stitch wire's support (0 = first end of the section), -1 for other wires. Its first and
    // last nodes are the messenger's nodes at the clamps.
    int stitchSupport = -1;
};

struct MeshDropper {
    int element = -1;
    int section = -1;
    int span = -1;             // 0-based within the section
    double x = 0.0;            // m along the track
    int upperNode = -1;
    int lowerNode = -1;
    int lowerWire = -1;
    double designLowerHeight = 0.0; // m, design height of the lower wire here (without deviations)
    double heightDeviation = 0.0;   // m, geometry deviation of the lower wire here (form-finding target)
    double lengthDeviation = 0.0;   // m, cut-length tolerance added to the form-found length
};

// One drawn geometry deviation (model "geometry_deviations", fem/GeometryDeviations.h).
enum class DeviationKind {
    DropperHeight,  // contact-wire height at a dropper: value = dz (m, up positive)
    SupportHeight,  // contact-wire height at a support: value = dz (m)
    DropperLength   // cut length of a dropper: value = dL (m, longer positive)
};

struct MeshDeviation {
    DeviationKind kind = DeviationKind::DropperHeight;
    int wire = -1;     // the contact wire (for a dropper length: the dropper's lower wire)
    int node = -1;     // the contact-wire node at x
    double x = 0.0;    // m along the track
    double value = 0.0; // m
};

struct MeshSupport {
    int node = -1;
    SupportSpec spec;
    int section = -1;
    int index = -1;            // support number within the section (0 = first end)
    bool isEnd = false;
    double x = 0.0;            // m
};

struct Mesh {
    std::vector<MeshNode> nodes;
    std::vector<MeshElement> elements;
    std::vector<MeshWire> wires;
    std::vector<MeshDropper> droppers;
    std::vector<MeshSupport> supports;
    std::vector<std::vector<double>> sectionSupportX; // m, x of every support, per section
    // Drawn deviations in drawing order (empty without "geometry_deviations"); the node design
    // positions of the contact wires already include the height deviations.
    std::vector<MeshDeviation> deviations;

    int findWire(const std::string& name) const; // -1 if none
    // The wire of that name whose extent holds x (a stitch wire has one per stitched support),
    // else the first of that name; -1 if none.
    int findWire(const std::string& name, double x) const;
    // Locates x on a wire: the segment and the weight of its second node (0..1); false if off the wire.
    bool locate(int wire, double x, int& segment, double& weight2) const;
};

// Builds the mesh of a validated model. Throws ModelError if the geometry cannot be meshed.
Mesh buildMesh(const Model& model);

// Design height of a wire at x (supports, pre-sag parabola within each span), without the
// geometry deviations.
double designHeight(const Model& model, const MeshWire& wire, double x);

} // namespace catenary
