#pragma once
// The model format's field tables: one entry per scalar key gives its member, its bounds and the
// variants it belongs to, and drives reading, range checking and writing alike. This is the one
// home of every key's bounds; the editor reads them through io/FieldInfo.h. Internal to core/io.

#include "io/JsonNode.h"
#include "model/Model.h"

#include <array>
#include <initializer_list>
#include <optional>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

namespace catenary::modelformat {

using json::alternatives;
using json::Bound;
using json::checkChoice;
using json::checkNumber;
using json::child;
using json::fail;
using json::inQuotes;
using json::Json;
using json::kAnyValue;
using json::kInf;
using json::Named;
using json::nameOf;
using json::Node;
using json::ObjectReader;

constexpr int kMaxSpansPerSection = 10000;  // guards the span expansion against absurd counts

constexpr Bound kPositive{0.0, kInf, true, false};
constexpr Bound kNonNegative{0.0, kInf, false, false};
constexpr Bound kFraction{0.0, 1.0, true, false};      // (0, 1]
constexpr Bound kUnitInterval{0.0, 1.0, false, false}; // [0, 1]
constexpr Bound kAtLeastHalf{0.5, kInf, false, false};
constexpr Bound kAtLeastOne{1.0, kInf, false, false};
constexpr Bound kStagger{-1.0, 1.0, false, false}; // m
constexpr Bound kSpanCount{1.0, double(kMaxSpansPerSection), false, false};
constexpr Bound kSupportHeightOffset{-5.0, 5.0, false, false}; // m

// Physical bounds (docs/model-format.md "Bounds"): wide enough for every real line, narrow
// enough that values like 1e308 or 1e-300 are refused here instead of failing in the solvers.
constexpr Bound kCoordinate{-1e6, 1e6, false, false};       // m, positions along the track
constexpr Bound kGravity{0.0, 100.0, false, false};         // m/s^2
constexpr Bound kHeight{0.1, 30.0, false, false};           // m above rail
constexpr Bound kEncumbrance{0.0, 10.0, false, false};      // m
constexpr Bound kSpanLength{0.1, 1000.0, false, false};     // m
constexpr Bound kTension{1.0, 1e6, false, false};           // N
constexpr Bound kWireMass{1e-3, 100.0, false, false};       // kg/m
constexpr Bound kMassPerLength{0.0, 100.0, false, false};   // kg/m, droppers and truss members
constexpr Bound kWireEA{1e3, 1e10, false, false};           // N
constexpr Bound kLinkEA{1e2, 1e12, false, false};           // N, droppers and truss members
constexpr Bound kBending{0.0, 1e6, false, false};           // N m^2
constexpr Bound kPresag{0.0, 5.0, false, false};            // m
constexpr Bound kStitchLength{0.5, 200.0, false, false};    // m, clamp to clamp
constexpr Bound kDampingRate{0.0, 1e4, false, false};       // 1/s
constexpr Bound kClampMass{0.0, 20.0, false, false};        // kg
constexpr Bound kSupportStiffness{1.0, 1e10, false, false}; // N/m
constexpr Bound kSupportDamping{0.0, 1e8, false, false};    // N s/m
constexpr Bound kSupportMass{0.0, 1000.0, false, false};    // kg
constexpr Bound kLoadForce{-1e4, 1e4, false, false};        // N
constexpr Bound kLoadImpulse{-1e3, 1e3, false, false};      // N s
constexpr Bound kLoadSpeed{1e-3, 300.0, false, false};      // m/s
constexpr Bound kEventTime{0.0, 86400.0, false, false};     // s
constexpr Bound kRayleighBeta{0.0, 1.0, false, false};      // s
constexpr Bound kElementLength{1e-3, 1000.0, false, false}; // m
constexpr Bound kAccuracy{1e-4, 0.5, false, false};        // relative: 0.01 % ... 50 %
constexpr Bound kDuration{1e-6, 86400.0, false, false};     // s
constexpr Bound kSampleRate{1e-3, 1e6, false, false};       // Hz
constexpr Bound kFrameRate{0.0, 1000.0, false, false};      // Hz
constexpr Bound kSlackIterations{1.0, 1000.0, false, false};
constexpr Bound kStageMass{1e-3, 1000.0, false, false};       // kg
constexpr Bound kStageStiffness{0.0, 1e8, false, false};      // N/m
constexpr Bound kStageDamping{0.0, 1e6, false, false};        // N s/m
constexpr Bound kPantographForce{0.0, 1e4, false, false};     // N, friction and static push
constexpr Bound kLiftCoefficient{-10.0, 10.0, false, false};  // N s^2/m^2
constexpr Bound kLiftForce{-1e4, 1e4, false, false};          // N
constexpr Bound kContactStiffness{1.0, 1e9, false, false};    // N/m
constexpr Bound kHeadHalfWidth{1e-3, 5.0, false, false};      // m
constexpr Bound kFrictionSmoothing{1e-6, 10.0, false, false}; // m/s
constexpr Bound kTrainSpeed{0.0, 1000.0, false, false};       // km/h
constexpr Bound kOffset{-1e5, 1e5, false, false};             // m
constexpr Bound kHistogramBin{1e-3, 1e5, false, false};       // N
constexpr Bound kFilterFrequency{0.0, 1e5, false, false};     // Hz
constexpr Bound kAnchorOffset{-1000.0, 1000.0, false, false}; // m, truss anchor from the wire point
constexpr Bound kSeed{0.0, 2147483647.0, false, false};       // any non-negative 32-bit integer
constexpr Bound kDeviationSize{0.0, 0.2, false, false};       // m, height and length tolerances
constexpr Bound kProfileDeviation{-1.0, 1.0, false, false};   // m, surveyed height deviation

// ------------------------------------------------------------------------------------------------
// Enumerations and their names in the format

constexpr std::array<Named<WireRole>, 4> kWireRoles{{{WireRole::Messenger, "messenger"},
                                                     {WireRole::Contact, "contact"},
                                                     {WireRole::Stitch, "stitch"},
                                                     {WireRole::Auxiliary, "auxiliary"}}};
constexpr std::array<Named<Tensioning>, 2> kTensionings{
    {{Tensioning::Automatic, "automatic"}, {Tensioning::Fixed, "fixed"}}};
constexpr std::array<Named<SupportKind>, 3> kSupportKinds{
    {{SupportKind::Fixed, "fixed"}, {SupportKind::Spring, "spring"}, {SupportKind::Truss, "truss"}}};
constexpr std::array<Named<LoadKind>, 4> kLoadKinds{{{LoadKind::StaticPoint, "static-point"},
                                                     {LoadKind::Released, "released"},
                                                     {LoadKind::Impulse, "impulse"},
                                                     {LoadKind::Moving, "moving"}}};
constexpr std::array<Named<DampingModel>, 3> kDampingModels{
    {{DampingModel::None, "none"}, {DampingModel::Rayleigh, "rayleigh"}, {DampingModel::Viscous, "viscous"}}};
constexpr std::array<Named<MassMatrix>, 3> kMassMatrices{
    {{MassMatrix::Consistent, "consistent"}, {MassMatrix::Lumped, "lumped"}, {MassMatrix::Averaged, "averaged"}}};
constexpr std::array<Named<StaticMethod>, 2> kStaticMethods{
    {{StaticMethod::Newton, "newton"}, {StaticMethod::FixedPoint, "fixed-point"}}};
constexpr std::array<Named<Plane>, 2> kPlanes{{{Plane::Full3D, "3d"}, {Plane::Vertical, "vertical"}}};
constexpr std::array<Named<StaticForceHeight>, 2> kStaticForceHeights{
    {{StaticForceHeight::Working, "working_height"}, {StaticForceHeight::Start, "start_height"}}};
constexpr std::array<Named<DeviationDistribution>, 2> kDeviationDistributions{
    {{DeviationDistribution::Normal, "normal"}, {DeviationDistribution::Uniform, "uniform"}}};
constexpr std::array<Named<Formulation>, 2> kFormulations{
    {{Formulation::Full, "full"}, {Formulation::Transverse, "transverse"}}};

// Integrator objects: {"scheme": "newmark", "beta", "gamma"} or {"scheme": "generalized-alpha", "rho_inf"}.
enum class Scheme { Newmark, GeneralizedAlpha };
constexpr std::array<Named<Scheme>, 2> kSchemes{
    {{Scheme::Newmark, "newmark"}, {Scheme::GeneralizedAlpha, "generalized-alpha"}}};
constexpr std::array<std::string_view, 4> kIntegratorNames{"trapezoidal", "newmark-0.3025-0.6",
                                                           "newmark-dissipative", "generalized-alpha-0.1"};

// Bit of a variant kind (support type, load type, ...) in Field::requiredFor / Field::usedBy.
template <class E> constexpr unsigned bit(E kind) {
    return 1u << static_cast<unsigned>(kind);
}

constexpr unsigned kAllKinds = ~0u;

// ------------------------------------------------------------------------------------------------
// Field tables: one entry per scalar key drives reading, range checking and writing alike.

template <class S>
using MemberPtr = std::variant<double S::*, std::optional<double> S::*, int S::*, bool S::*>;

template <class S> struct Field {
    std::string_view key;
    MemberPtr<S> member;
    Bound bound = kAnyValue;
    unsigned requiredFor = 0;    // kinds (bit mask) that must give the key
    unsigned usedBy = kAllKinds; // kinds the key belongs to
};

template <class S, std::size_t N>
std::vector<std::string_view> keysOf(const Field<S> (&fields)[N], unsigned kinds,
                                     std::initializer_list<std::string_view> extra) {
    std::vector<std::string_view> keys(extra);
    for (const Field<S>& field : fields) {
        if ((field.usedBy & kinds) != 0) {
            keys.push_back(field.key);
        }
    }
    return keys;
}

template <class S, std::size_t N>
void readFields(const ObjectReader& reader, S& target, const Field<S> (&fields)[N],
                unsigned kind = kAllKinds) {
    for (const Field<S>& field : fields) {
        if ((field.usedBy & kind) == 0) {
            continue;
        }
        const std::optional<Node> node = reader.find(field.key);
        if (!node) {
            if ((field.requiredFor & kind) != 0) {
                reader.fail("missing key " + inQuotes(field.key));
            }
            continue;
        }
        std::visit(
            [&](auto member) {
                using T = std::remove_cvref_t<decltype(target.*member)>;
                if constexpr (std::is_same_v<T, bool>) {
                    target.*member = node->boolean();
                } else if constexpr (std::is_same_v<T, int>) {
                    target.*member = node->integer(field.bound);
                } else {
                    target.*member = node->number(field.bound);
                }
            },
            field.member);
    }
}

template <class S, std::size_t N>
void checkFields(const S& source, const std::string& path, const Field<S> (&fields)[N],
                 unsigned kind = kAllKinds) {
    for (const Field<S>& field : fields) {
        if ((field.usedBy & kind) == 0) {
            continue;
        }
        std::visit(
            [&](auto member) {
                using T = std::remove_cvref_t<decltype(source.*member)>;
                if constexpr (std::is_same_v<T, std::optional<double>>) {
                    if (source.*member) {
                        checkNumber(child(path, field.key), *(source.*member), field.bound);
                    }
                } else if constexpr (!std::is_same_v<T, bool>) {
                    checkNumber(child(path, field.key), static_cast<double>(source.*member), field.bound);
                }
            },
            field.member);
    }
}

template <class S, std::size_t N>
void writeFields(Json& object, const S& source, const Field<S> (&fields)[N], unsigned kind = kAllKinds) {
    for (const Field<S>& field : fields) {
        if ((field.usedBy & kind) == 0) {
            continue;
        }
        std::visit(
            [&](auto member) {
                using T = std::remove_cvref_t<decltype(source.*member)>;
                if constexpr (std::is_same_v<T, std::optional<double>>) {
                    if (source.*member) {
                        object[std::string(field.key)] = *(source.*member);
                    }
                } else {
                    object[std::string(field.key)] = source.*member;
                }
            },
            field.member);
    }
}

// Span groups of the format ({"length_m", "count"}), expanded into SectionSpec::spanLengths.
struct SpanGroup {
    double length = 0.0; // m
    int count = 1;
};

// Integrator object parameters.
struct IntegratorParams {
    double beta = 0.25;
    double gamma = 0.5;
    double rhoInf = 1.0;
};

// Lift table points and the train as written in the format (speeds in km/h).
struct LiftPointParams {
    double speedKmh = 0.0; // km/h
    double force = 0.0;    // N
};

struct TrainParams {
    double speedKmh = 0.0; // km/h
    double start = 0.0;    // m
};

constexpr unsigned kSpring = bit(SupportKind::Spring);
constexpr unsigned kTruss = bit(SupportKind::Truss);
constexpr unsigned kStatic = bit(LoadKind::StaticPoint);
constexpr unsigned kReleased = bit(LoadKind::Released);
constexpr unsigned kImpulse = bit(LoadKind::Impulse);
constexpr unsigned kMoving = bit(LoadKind::Moving);
constexpr unsigned kRayleigh = bit(DampingModel::Rayleigh);
constexpr unsigned kNewmark = bit(Scheme::Newmark);
constexpr unsigned kGenAlpha = bit(Scheme::GeneralizedAlpha);

// ------------------------------------------------------------------------------------------------
// The tables

inline const Field<Model> kModelFields[] = {
    {"gravity_m_per_s2", &Model::gravity, kGravity},
};

inline const Field<SectionSpec> kSectionFields[] = {
    {"start_m", &SectionSpec::start, kCoordinate},
    {"contact_height_m", &SectionSpec::contactHeight, kHeight},
    {"encumbrance_m", &SectionSpec::encumbrance, kEncumbrance},
};

inline const Field<SpanGroup> kSpanFields[] = {
    {"length_m", &SpanGroup::length, kSpanLength, kAllKinds},
    {"count", &SpanGroup::count, kSpanCount},
};

inline const Field<WireSpec> kWireFields[] = {
    {"tension_N", &WireSpec::tension, kTension, kAllKinds},
    {"mass_kg_per_m", &WireSpec::massPerLength, kWireMass, kAllKinds},
    {"EA_N", &WireSpec::axialStiffness, kWireEA, kAllKinds},
    {"EI_Nm2", &WireSpec::bendingStiffness, kBending},
    {"height_m", &WireSpec::heightAtSupports, kHeight},
    {"presag_m", &WireSpec::presag, kPresag},
    {"viscous_damping_per_s", &WireSpec::viscousDamping, kDampingRate},
    {"stitch_length_m", &WireSpec::stitchLength, kStitchLength},
};

inline const Field<DropperSpec> kDropperFields[] = {
    {"mass_kg_per_m", &DropperSpec::massPerLength, kMassPerLength},
    {"EA_N", &DropperSpec::axialStiffness, kLinkEA, kAllKinds},
    {"clamp_mass_upper_kg", &DropperSpec::clampMassUpper, kClampMass},
    {"clamp_mass_lower_kg", &DropperSpec::clampMassLower, kClampMass},
};

inline const Field<SupportSpec> kSupportFields[] = {
    {"stiffness_N_per_m", &SupportSpec::stiffness, kSupportStiffness, kSpring, kSpring},
    {"damping_Ns_per_m", &SupportSpec::damping, kSupportDamping, 0, kSpring},
    {"mass_kg", &SupportSpec::mass, kSupportMass, 0, kSpring | kTruss},
};

inline const Field<TrussMember> kMemberFields[] = {
    {"EA_N", &TrussMember::axialStiffness, kLinkEA, kAllKinds},
    {"mass_kg_per_m", &TrussMember::massPerLength, kMassPerLength},
};

inline const Field<LoadSpec> kLoadFields[] = {
    {"x_m", &LoadSpec::x, kCoordinate, kStatic | kReleased | kImpulse},
    {"force_N", &LoadSpec::force, kLoadForce, kStatic | kReleased | kMoving, kStatic | kReleased | kMoving},
    {"lateral_force_N", &LoadSpec::lateralForce, kLoadForce, 0, kStatic},
    {"impulse_Ns", &LoadSpec::impulse, kLoadImpulse, kImpulse, kImpulse},
    {"speed_m_per_s", &LoadSpec::speed, kLoadSpeed, kMoving, kMoving},
    {"time_s", &LoadSpec::time, kEventTime, 0, kReleased | kImpulse | kMoving},
};

inline const Field<DampingSpec> kDampingFields[] = {
    {"alpha_per_s", &DampingSpec::alpha, kDampingRate, kRayleigh, kRayleigh},
    {"beta_s", &DampingSpec::beta, kRayleighBeta, kRayleigh, kRayleigh},
};

inline const Field<DiscretizationSpec> kDiscretizationFields[] = {
    {"max_element_length_m", &DiscretizationSpec::maxElementLength, kElementLength},
    {"accuracy", &DiscretizationSpec::accuracy, kAccuracy},
};

inline const Field<StaticsSpec> kStaticsFields[] = {
    {"relaxation", &StaticsSpec::relaxation, kFraction},
    {"tolerance_N", &StaticsSpec::tolerance, kPositive},
    {"max_iterations", &StaticsSpec::maxIterations, kAtLeastOne},
    {"form_finding", &StaticsSpec::formFinding},
    {"height_tolerance_m", &StaticsSpec::heightTolerance, kPositive},
    {"max_form_iterations", &StaticsSpec::maxFormIterations, kAtLeastOne},
};

inline const Field<DynamicsSpec> kDynamicsFields[] = {
    {"enabled", &DynamicsSpec::enabled},
    {"time_step_s", &DynamicsSpec::timeStep, kPositive},
    {"courant", &DynamicsSpec::courant, kPositive},
    {"duration_s", &DynamicsSpec::duration, kDuration},
    {"output_rate_Hz", &DynamicsSpec::outputRate, kSampleRate},
    {"frame_rate_Hz", &DynamicsSpec::frameRate, kFrameRate},
    {"dropper_slack", &DynamicsSpec::dropperSlack},
    {"max_slack_iterations", &DynamicsSpec::maxSlackIterations, kSlackIterations},
};

inline const Field<ProbeSpec> kProbeFields[] = {
    {"x_m", &ProbeSpec::x, kCoordinate, kAllKinds},
};

inline const Field<PantographStage> kStageFields[] = {
    {"mass_kg", &PantographStage::mass, kStageMass, kAllKinds},
    {"stiffness_N_per_m", &PantographStage::stiffness, kStageStiffness, kAllKinds},
    {"damping_Ns_per_m", &PantographStage::damping, kStageDamping},
    {"friction_N", &PantographStage::friction, kPantographForce},
    {"lift_coefficient_Ns2_per_m2", &PantographStage::liftCoefficient, kLiftCoefficient},
};

inline const Field<PantographModel> kPantographModelFields[] = {
    {"static_force_N", &PantographModel::staticForce, kPantographForce, kAllKinds},
    {"contact_stiffness_N_per_m", &PantographModel::contactStiffness, kContactStiffness},
    {"head_half_width_m", &PantographModel::headHalfWidth, kHeadHalfWidth},
    {"friction_smoothing_m_per_s", &PantographModel::frictionSmoothing, kFrictionSmoothing},
};

inline const Field<LiftPointParams> kLiftPointFields[] = {
    {"speed_km_h", &LiftPointParams::speedKmh, kTrainSpeed, kAllKinds},
    {"force_N", &LiftPointParams::force, kLiftForce, kAllKinds},
};

inline const Field<TrainParams> kTrainFields[] = {
    {"speed_km_h", &TrainParams::speedKmh, kTrainSpeed, kAllKinds},
    {"start_m", &TrainParams::start, kCoordinate},
};

inline const Field<PantographSpec> kPantographFields[] = {
    {"offset_m", &PantographSpec::offset, kOffset},
};

inline const Field<AnalysisSpec> kAnalysisFields[] = {
    {"from_m", &AnalysisSpec::from, kCoordinate},
    {"to_m", &AnalysisSpec::to, kCoordinate},
    {"sample_rate_Hz", &AnalysisSpec::sampleRate, kSampleRate},
    {"histogram_bin_N", &AnalysisSpec::histogramBin, kHistogramBin},
};

inline const Field<FilterSpec> kFilterFields[] = {
    {"low_Hz", &FilterSpec::low, kFilterFrequency},
    {"high_Hz", &FilterSpec::high, kFilterFrequency, kAllKinds},
};

// "seed" is required: studies vary it through its JSON pointer /geometry_deviations/seed.
inline const Field<GeometryDeviationsSpec> kGeometryDeviationFields[] = {
    {"seed", &GeometryDeviationsSpec::seed, kSeed, kAllKinds},
    {"contact_height_sd_m", &GeometryDeviationsSpec::contactHeightSd, kDeviationSize},
    {"dropper_length_sd_m", &GeometryDeviationsSpec::dropperLengthSd, kDeviationSize},
    {"support_height_sd_m", &GeometryDeviationsSpec::supportHeightSd, kDeviationSize},
};

inline const Field<IntegratorParams> kIntegratorFields[] = {
    {"beta", &IntegratorParams::beta, kNonNegative, kNewmark, kNewmark},
    {"gamma", &IntegratorParams::gamma, kAtLeastHalf, kNewmark, kNewmark},
    {"rho_inf", &IntegratorParams::rhoInf, kUnitInterval, kGenAlpha, kGenAlpha},
};

} // namespace catenary::modelformat
