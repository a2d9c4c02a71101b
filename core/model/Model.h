#pragma once
// Plain data describing a catenary line and one analysis case, as read from the JSON model
// format (docs/model-format.md). All quantities SI; the unit of each field is in its comment.
// Coordinates: x along the track (m), y lateral (m, positive to the left in the running
// direction), z vertical (m, up positive, 0 = top of rail).

#include <optional>
#include <string>
#include <vector>

namespace catenary {

enum class WireRole { Messenger, Contact, Stitch, Auxiliary };

// How the ends of a section's wires are held in the static analysis.
enum class Tensioning {
    Automatic, // balance weights: the horizontal tension equals the design tension (default)
    Fixed      // fixed terminations: the wire is cut to the length that gives the design tension
               // in the straight design configuration; the tension then follows from the sag
};

struct WireSpec {
    std::string name;
    WireRole role = WireRole::Contact;
    double tension = 0.0;          // N, design tension
    double massPerLength = 0.0;    // kg/m
    double axialStiffness = 0.0;   // EA, N
    double bendingStiffness = 0.0; // EI, N m^2 (0 = ideally flexible)
    Tensioning tensioning = Tensioning::Automatic;
    // Height of the wire at the supports (m above rail). Unset: contact wires take the
    // section's contact height, messengers contact height + encumbrance, stitch wires
    // messenger height.
    std::optional<double> heightAtSupports;
    double presag = 0.0;           // m, design sag of the wire at mid-span (contact wires)
    // m, added to the height at each support of the section (index = support, 0 = first end);
    // missing entries are 0. Raises the out-of-running wire towards its anchor in an overlap.
    std::vector<double> supportHeightOffsets;
    std::vector<double> stagger;   // m, lateral offset at supports, repeated cyclically; empty = 0
    double viscousDamping = 0.0;   // 2D/m, 1/s: viscous damping rate of the wire (0 = none)
    // Stitch wires only (role Stitch): one short wire around each stitched support, clamped to
    // the section's messenger at stitchLength / 2 on either side and free at the support itself.
    std::optional<double> stitchLength; // m, clamp to clamp
    // Supports carrying a stitch wire (0 = first end of the section); empty = every intermediate
    // support (the section ends are anchors or overlaps, where a line has no stitch wire).
    std::vector<int> stitchSupports;
};

// A dropper pattern: positions measured from the left support of each span.
struct DropperSpec {
    std::string upperWire;          // name of the wire the dropper hangs from
    std::string lowerWire;          // name of the wire it carries
    std::vector<double> positions;  // m from the span's left support, increasing
    double massPerLength = 0.0;     // kg/m
    double axialStiffness = 0.0;    // EA, N (stiffness in tension; none in compression)
    double clampMassUpper = 0.0;    // kg, lumped on the upper wire
    double clampMassLower = 0.0;    // kg, lumped on the lower wire
    // Spans this pattern applies to (0-based indices within the section); empty = all spans.
    std::vector<int> spans;
};

enum class SupportKind {
    Fixed,   // held in all directions
    Spring,  // visco-elastic nodal support: vertical stiffness/damping/mass, fixed laterally
    Truss    // truss members from fixed anchor points (statics); linearized in dynamics
};

struct TrussMember {
    double dx = 0.0, dy = 0.0, dz = 0.0; // m, anchor point relative to the wire's design point
    double axialStiffness = 0.0;         // EA, N
    double massPerLength = 0.0;          // kg/m
};

struct SupportSpec {
    SupportKind kind = SupportKind::Fixed;
    double stiffness = 0.0;  // N/m, vertical (Spring)
    double damping = 0.0;    // N s/m, vertical (Spring)
    double mass = 0.0;       // kg, lumped at the wire point (Spring, Truss)
    std::vector<TrussMember> members; // (Truss)
};

// How one wire is held at the intermediate supports of its section.
struct WireSupportSpec {
    std::string wire;
    SupportSpec support;
};

struct SectionSpec {
    std::string name;
    double start = 0.0;                // m, x of the first support
    std::vector<double> spanLengths;   // m, one per span, in order
    double contactHeight = 5.3;        // m above rail at the supports
    double encumbrance = 1.2;          // m, messenger above contact wire at the supports
    std::vector<WireSpec> wires;
    std::vector<DropperSpec> droppers;
    std::vector<WireSupportSpec> supports; // intermediate supports, per wire; unlisted wires: fixed
    SupportSpec ends;                  // section ends (anchors), all wires
};

enum class LoadKind {
    StaticPoint,   // constant force, part of the static equilibrium
    Released,      // force held (static) and released at `time`: free oscillation
    Impulse,       // impulse applied at `time`
    Moving         // constant force moving at `speed` from `start` at `time`
};

struct LoadSpec {
    LoadKind kind = LoadKind::StaticPoint;
    std::string wire;     // wire the load acts on
    double x = 0.0;       // m, position along the track (StaticPoint, Released, Impulse); start (Moving)
    double force = 0.0;   // N, vertical, up positive (StaticPoint, Released, Moving)
    double lateralForce = 0.0; // N, y direction (StaticPoint)
    double impulse = 0.0; // N s, vertical, up positive (Impulse)
    double speed = 0.0;   // m/s (Moving)
    double time = 0.0;    // s: release time (Released), impulse time (Impulse), start time (Moving)
};

enum class DampingModel { None, Rayleigh, Viscous };

struct DampingSpec {
    DampingModel model = DampingModel::None;
    double alpha = 0.0; // 1/s, Rayleigh mass coefficient
    double beta = 0.0;  // s, Rayleigh stiffness coefficient
    // Viscous: the per-wire rate WireSpec::viscousDamping is used (diagonal damping matrix).
};

// Averaged: half consistent, half lumped. On linear string elements its frequency error is
// fourth order in k h (the consistent and lumped second-order errors cancel; docs/theory.md).
enum class MassMatrix { Consistent, Lumped, Averaged };

struct DiscretizationSpec {
    double maxElementLength = 0.25; // m
    // Relative tolerance: when set, the element length and the time step come from the rule of
    // model/DiscretizationRule.h and max_element_length_m, time_step_s and courant are not used.
    std::optional<double> accuracy;
    MassMatrix mass = MassMatrix::Consistent;
};

enum class StaticMethod { Newton, FixedPoint };

struct StaticsSpec {
    StaticMethod method = StaticMethod::Newton; // Newton: relaxed Newton with line search
    double relaxation = 1.0;       // r in (0, 1], fixed-point relaxation factor
    double tolerance = 1e-6;       // N, residual force norm (max over DOFs)
    int maxIterations = 200;
    bool formFinding = true;       // find dropper lengths that give the design heights
    double heightTolerance = 1e-5; // m, form-finding tolerance on contact-wire heights
    int maxFormIterations = 200;
};

// Integrator: Newmark family (alphaM = alphaF = 0) or generalized-alpha (Chung-Hulbert).
struct IntegratorSpec {
    std::string name = "generalized-alpha"; // as given, for reports
    double alphaM = 0.0;
    double alphaF = 0.0;
    double beta = 0.25;
    double gamma = 0.5;
    std::optional<double> rhoInf; // set when given as generalized-alpha with rho_inf
};

enum class Plane { Full3D, Vertical };

// Full: every node moves in x, y and z. Transverse: no DOFs along the track (the string model
// most codes use): vertical only in the vertical plane, lateral and vertical in 3D.
enum class Formulation { Full, Transverse };

struct DynamicsSpec {
    bool enabled = true;
    IntegratorSpec integrator;
    std::optional<double> timeStep; // s
    std::optional<double> courant;  // time step from c dt / h_min, when timeStep is unset
    double duration = 1.0;          // s
    double outputRate = 200.0;      // Hz, probe sampling rate
    double frameRate = 50.0;        // Hz, animation frames of every node (single precision); 0 = none
    Plane plane = Plane::Full3D;
    Formulation formulation = Formulation::Full;
    bool dropperSlack = true;       // droppers carry no compression
    int maxSlackIterations = 20;    // repeats of one step until dropper states are stable
};

struct ProbeSpec {
    std::string name;
    std::string wire;
    double x = 0.0; // m along the track
};

struct SnapshotSpec {
    std::vector<double> times;      // s
    std::vector<std::string> wires; // empty = all wires
};

// One stage of a lumped-mass pantograph: a mass and the spring, viscous damper and dry-friction
// element that link it to the next stage down (the last stage links to the roof).
struct PantographStage {
    double mass = 0.0;          // kg
    double stiffness = 0.0;     // N/m
    double damping = 0.0;       // N s/m
    double friction = 0.0;      // N, Coulomb friction force magnitude
    double liftCoefficient = 0.0; // N s^2/m^2, aerodynamic lift F = c v^2 on this mass (v in m/s)
};

struct LiftTablePoint {
    double speed = 0.0; // m/s
    double force = 0.0; // N, total aerodynamic lift, applied on the head
};

// Where a pantograph's static force acts (docs/theory.md, "The static force at the working
// height"). Working: F0 is the force the pantograph pushes with at its working height, the mean
// static height of the contact wire under it over the analysis section, so the spring to the
// roof acts on deviations from there. Start: the springs are at rest at the contact wire's
// unloaded height where the run starts, so the roof spring takes k_last x the uplift from F0.
enum class StaticForceHeight { Working, Start };

// A pantograph model: stage 0 is the head (collector strip), the last stage the frame.
struct PantographModel {
    std::string name;
    std::vector<PantographStage> stages;
    double staticForce = 0.0;            // N, static push force F0 on the last stage, upwards
    std::vector<LiftTablePoint> liftTable; // optional; interpolated linearly in speed
    double contactStiffness = 50000.0;   // N/m, penalty stiffness k_c (EN 50318)
    double headHalfWidth = 0.8;          // m, lateral reach of the strip from its centre
    double frictionSmoothing = 0.01;     // m/s, velocity scale of the regularized dry friction
    StaticForceHeight staticForceAt = StaticForceHeight::Working;
};

struct PantographSpec {
    std::string name;
    std::string model;   // name of a PantographModel
    double offset = 0.0; // m, position relative to the train reference (the leading one: 0)
};

// The train: pantographs at fixed offsets moving at constant speed.
struct TrainSpec {
    double speed = 0.0;  // m/s
    double start = 0.0;  // m, x of the train reference (offset 0) at t = 0
    std::vector<PantographSpec> pantographs;
};

struct FilterSpec {
    double low = 0.0;   // Hz (0 = low-pass)
    double high = 20.0; // Hz
};

// Post-processing of the contact force (EN 50318 assessment).
struct AnalysisSpec {
    std::optional<double> from; // m, start of the analysis section (default: whole run)
    std::optional<double> to;   // m
    double sampleRate = 200.0;  // Hz, contact-force sampling, independent of the time step
    std::vector<FilterSpec> filters{{0.0, 20.0}, {0.0, 5.0}, {5.0, 20.0}};
    double histogramBin = 10.0; // N
};

// Deviations of the built line from the design (key "geometry_deviations"): a measured
// contact-wire height profile and random tolerances, drawn reproducibly from `seed`
// (fem/GeometryDeviations.h, docs/model-format.md).
enum class DeviationDistribution { Normal, Uniform };

struct HeightProfilePoint {
    double x = 0.0;  // m along the track
    double dz = 0.0; // m, contact-wire height deviation, up positive
};

struct GeometryDeviationsSpec {
    int seed = 0; // of the random process; the same seed gives the same deviations everywhere
    // Measured survey, linearly interpolated in x, 0 outside [first x, last x]; empty = none.
    // Read from "contact_height_profile" or from the CSV file "contact_height_file".
    std::vector<HeightProfilePoint> contactHeightProfile;
    double contactHeightSd = 0.0; // m, random contact-wire height at droppers and supports
    // Normal: contactHeightSd is the standard deviation; Uniform: the half-width.
    DeviationDistribution distribution = DeviationDistribution::Normal;
    double dropperLengthSd = 0.0; // m, standard deviation of the cut dropper lengths
    double supportHeightSd = 0.0; // m, standard deviation of the contact-wire support heights
};

// Title block of the report and the drawing (key "project"); every field optional, "" = not given.
struct ProjectInfo {
    std::string name;     // project
    std::string line;     // railway line or route
    std::string revision; // drawing / report revision, e.g. "B"
    std::string author;
    std::string date;     // as the user writes it, e.g. "2026-12-16"
    bool empty() const { return name.empty() && line.empty() && revision.empty() && author.empty() && date.empty(); }
};

// Where one value of the model comes from (key "data_sources"): the value's JSON pointer, e.g.
// "/sections/0/wires/1/tension_N", and a note with the source and its confidence.
struct DataSource {
    std::string pointer;
    std::string note;
};

struct Model {
    int version = 1;
    std::string name;
    std::string description;
    ProjectInfo project;
    std::vector<DataSource> dataSources; // in the file's order; kept as given
    double gravity = 9.81; // m/s^2
    std::vector<SectionSpec> sections;
    std::vector<LoadSpec> loads;
    DampingSpec damping;
    DiscretizationSpec discretization;
    StaticsSpec statics;
    DynamicsSpec dynamics;
    std::vector<ProbeSpec> probes;
    SnapshotSpec snapshots;
    std::vector<PantographModel> pantographModels;
    TrainSpec train;
    AnalysisSpec analysis;
    std::optional<GeometryDeviationsSpec> geometryDeviations; // none: the line as designed
};

// Named integrator shorthands of the seed paper and the general families.
IntegratorSpec newmarkIntegrator(double beta, double gamma);
IntegratorSpec generalizedAlphaIntegrator(double rhoInf);
// "trapezoidal", "newmark-0.3025-0.6" ("newmark-dissipative"), "generalized-alpha-0.1";
// returns nullopt for an unknown name.
std::optional<IntegratorSpec> namedIntegrator(const std::string& name);

const char* toString(WireRole role);
const char* toString(SupportKind kind);
const char* toString(LoadKind kind);

} // namespace catenary
