#include "io/ModelIO.h"

#include "io/DeviationsFormat.h"
#include "io/InputFile.h"
#include "io/JsonParse.h"
#include "io/ModelFormat.h"
#include "io/ModelError.h"
#include "io/ProjectIO.h"

#include <string>
#include <vector>

namespace catenary {
namespace {

using namespace modelformat;

// ------------------------------------------------------------------------------------------------
// DOM -> Model (structure, types and single-field ranges; cross-field rules in Validator)

WireSpec readWire(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kWireFields, kAllKinds,
                       {"name", "role", "tensioning", "stagger_m", "support_height_offsets_m", "stitch_supports"}));
    WireSpec wire;
    wire.name = r.require("name").string();
    wire.role = r.require("role").choice(kWireRoles);
    readFields(r, wire, kWireFields);
    if (const auto n = r.find("tensioning")) {
        wire.tensioning = n->choice(kTensionings);
    }
    if (const auto n = r.find("stagger_m")) {
        wire.stagger = n->numbers(kStagger);
    }
    if (const auto n = r.find("support_height_offsets_m")) {
        wire.supportHeightOffsets = n->numbers(kSupportHeightOffset);
    }
    if (const auto n = r.find("stitch_supports")) {
        for (const Node& item : n->items()) {
            wire.stitchSupports.push_back(item.integer(kAnyValue));
        }
    }
    return wire;
}

DropperSpec readDropper(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kDropperFields, kAllKinds, {"upper_wire", "lower_wire", "positions_m", "spans"}));
    DropperSpec dropper;
    dropper.upperWire = r.require("upper_wire").string();
    dropper.lowerWire = r.require("lower_wire").string();
    dropper.positions = r.require("positions_m").numbers(kAnyValue);
    readFields(r, dropper, kDropperFields);
    if (const auto n = r.find("spans")) {
        for (const Node& item : n->items()) {
            dropper.spans.push_back(item.integer(kAnyValue));
        }
    }
    return dropper;
}

TrussMember readMember(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kMemberFields, kAllKinds, {"anchor_offset_m"}));
    TrussMember member;
    const Node offset = r.require("anchor_offset_m");
    const std::vector<double> d = offset.numbers(kAnchorOffset);
    if (d.size() != 3) {
        offset.fail("expected 3 numbers [dx, dy, dz] (got " + std::to_string(d.size()) + ")");
    }
    member.dx = d[0];
    member.dy = d[1];
    member.dz = d[2];
    readFields(r, member, kMemberFields);
    return member;
}

SupportSpec readSupport(const Node& node) {
    const ObjectReader r(node);
    SupportSpec support;
    support.kind = r.require("type").choice(kSupportKinds);
    const unsigned kind = bit(support.kind);
    std::vector<std::string_view> allowed = keysOf(kSupportFields, kind, {"type"});
    if (support.kind == SupportKind::Truss) {
        allowed.emplace_back("members");
    }
    r.checkKeys(allowed, keysOf(kSupportFields, kAllKinds, {"type", "members"}),
                "support type " + inQuotes(nameOf(support.kind, kSupportKinds)));
    readFields(r, support, kSupportFields, kind);
    if (support.kind == SupportKind::Truss) {
        for (const Node& item : r.require("members").items()) {
            support.members.push_back(readMember(item));
        }
    }
    return support;
}

void readSupports(const Node& node, SectionSpec& section) {
    const ObjectReader r(node);
    r.checkKeys({"ends", "intermediate"});
    if (const auto n = r.find("ends")) {
        section.ends = readSupport(*n);
    }
    if (const auto n = r.find("intermediate")) {
        for (const auto& [wire, item] : ObjectReader(*n).entries()) {
            section.supports.push_back({wire, readSupport(item)});
        }
    }
}

// An object whose keys are exactly the fields of its table.
template <class S, std::size_t N> S readFieldObject(const Node& node, const Field<S> (&fields)[N]) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(fields, kAllKinds, {}));
    S object;
    readFields(r, object, fields);
    return object;
}

void readSpans(const Node& node, std::vector<double>& lengths) {
    for (const Node& item : node.items()) {
        const SpanGroup group = readFieldObject(item, kSpanFields);
        if (lengths.size() + static_cast<std::size_t>(group.count) > kMaxSpansPerSection) {
            item.fail("too many spans in one section (at most " + std::to_string(kMaxSpansPerSection) + ")");
        }
        lengths.insert(lengths.end(), static_cast<std::size_t>(group.count), group.length);
    }
}

SectionSpec readSection(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kSectionFields, kAllKinds, {"name", "spans", "wires", "droppers", "supports"}));
    SectionSpec section;
    section.name = r.require("name").string();
    readFields(r, section, kSectionFields);
    readSpans(r.require("spans"), section.spanLengths);
    for (const Node& item : r.require("wires").items()) {
        section.wires.push_back(readWire(item));
    }
    if (const auto n = r.find("droppers")) {
        for (const Node& item : n->items()) {
            section.droppers.push_back(readDropper(item));
        }
    }
    if (const auto n = r.find("supports")) {
        readSupports(*n, section);
    }
    return section;
}

// The start of the section holding `wire` (moving loads start there by default); 0 if the wire
// does not exist (the validator then reports it).
double sectionStartOf(const std::vector<SectionSpec>& sections, const std::string& wire) {
    for (const SectionSpec& section : sections) {
        for (const WireSpec& w : section.wires) {
            if (w.name == wire) {
                return section.start;
            }
        }
    }
    return 0.0;
}

LoadSpec readLoad(const Node& node, const std::vector<SectionSpec>& sections) {
    const ObjectReader r(node);
    LoadSpec load;
    load.kind = r.require("type").choice(kLoadKinds);
    const unsigned kind = bit(load.kind);
    r.checkKeys(keysOf(kLoadFields, kind, {"type", "wire"}), keysOf(kLoadFields, kAllKinds, {}),
                "load type " + inQuotes(nameOf(load.kind, kLoadKinds)));
    load.wire = r.require("wire").string();
    readFields(r, load, kLoadFields, kind);
    if (load.kind == LoadKind::Moving && !r.find("x_m")) {
        load.x = sectionStartOf(sections, load.wire);
    }
    return load;
}

DampingSpec readDamping(const Node& node) {
    const ObjectReader r(node);
    DampingSpec damping;
    if (const auto n = r.find("model")) {
        damping.model = n->choice(kDampingModels);
    }
    const unsigned kind = bit(damping.model);
    r.checkKeys(keysOf(kDampingFields, kind, {"model"}), keysOf(kDampingFields, kAllKinds, {}),
                "damping model " + inQuotes(nameOf(damping.model, kDampingModels)));
    readFields(r, damping, kDampingFields, kind);
    return damping;
}

DiscretizationSpec readDiscretization(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kDiscretizationFields, kAllKinds, {"mass_matrix"}));
    DiscretizationSpec discretization;
    readFields(r, discretization, kDiscretizationFields);
    if (const auto n = r.find("mass_matrix")) {
        discretization.mass = n->choice(kMassMatrices);
    }
    return discretization;
}

StaticsSpec readStatics(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kStaticsFields, kAllKinds, {"method"}));
    StaticsSpec statics;
    if (const auto n = r.find("method")) {
        statics.method = n->choice(kStaticMethods);
    }
    readFields(r, statics, kStaticsFields);
    return statics;
}

// The format's default integrator (the in-memory default of IntegratorSpec differs).
IntegratorSpec defaultIntegrator() {
    return *namedIntegrator("generalized-alpha-0.1");
}

IntegratorSpec readIntegrator(const Node& node) {
    if (node.json().is_string()) {
        const std::string& name = node.string();
        std::optional<IntegratorSpec> spec = namedIntegrator(name);
        if (!spec) {
            node.fail("unknown integrator " + inQuotes(name) + " (expected " +
                      alternatives(kIntegratorNames, [](std::string_view s) { return s; }) +
                      ", or an object with a 'scheme')");
        }
        return *spec;
    }
    node.expect(node.json().is_object(), "an integrator name or an object");
    const ObjectReader r(node);
    const Scheme scheme = r.require("scheme").choice(kSchemes);
    const unsigned kind = bit(scheme);
    r.checkKeys(keysOf(kIntegratorFields, kind, {"scheme"}), keysOf(kIntegratorFields, kAllKinds, {}),
                "integrator scheme " + inQuotes(nameOf(scheme, kSchemes)));
    IntegratorParams params;
    readFields(r, params, kIntegratorFields, kind);
    return scheme == Scheme::Newmark ? newmarkIntegrator(params.beta, params.gamma)
                                     : generalizedAlphaIntegrator(params.rhoInf);
}

DynamicsSpec readDynamics(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kDynamicsFields, kAllKinds, {"integrator", "plane", "formulation"}));
    DynamicsSpec dynamics;
    dynamics.integrator = defaultIntegrator();
    readFields(r, dynamics, kDynamicsFields);
    if (const auto n = r.find("integrator")) {
        dynamics.integrator = readIntegrator(*n);
    }
    if (const auto n = r.find("plane")) {
        dynamics.plane = n->choice(kPlanes);
    }
    if (const auto n = r.find("formulation")) {
        dynamics.formulation = n->choice(kFormulations);
    }
    if (!dynamics.timeStep && !dynamics.courant) {
        dynamics.courant = kDefaultCourant;
    }
    return dynamics;
}

ProbeSpec readProbe(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kProbeFields, kAllKinds, {"name", "wire"}));
    ProbeSpec probe;
    probe.name = r.require("name").string();
    probe.wire = r.require("wire").string();
    readFields(r, probe, kProbeFields);
    return probe;
}

SnapshotSpec readSnapshots(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys({"times_s", "wires"});
    SnapshotSpec snapshots;
    if (const auto n = r.find("times_s")) {
        snapshots.times = n->numbers(kAnyValue);
    }
    if (const auto n = r.find("wires")) {
        snapshots.wires = n->strings();
    }
    return snapshots;
}

PantographStage readStage(const Node& node) {
    return readFieldObject(node, kStageFields);
}

LiftTablePoint readLiftPoint(const Node& node) {
    const LiftPointParams params = readFieldObject(node, kLiftPointFields);
    return {metresPerSecond(params.speedKmh), params.force};
}

PantographModel readPantographModel(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kPantographModelFields, kAllKinds, {"name", "stages", "lift_table", "static_force_at"}));
    PantographModel model;
    model.name = r.require("name").string();
    for (const Node& item : r.require("stages").items()) {
        model.stages.push_back(readStage(item));
    }
    readFields(r, model, kPantographModelFields);
    if (const auto n = r.find("static_force_at")) {
        model.staticForceAt = n->choice(kStaticForceHeights);
    }
    if (const auto n = r.find("lift_table")) {
        for (const Node& item : n->items()) {
            model.liftTable.push_back(readLiftPoint(item));
        }
    }
    return model;
}

PantographSpec readPantograph(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kPantographFields, kAllKinds, {"name", "model"}));
    PantographSpec pantograph;
    pantograph.name = r.require("name").string();
    pantograph.model = r.require("model").string();
    readFields(r, pantograph, kPantographFields);
    return pantograph;
}

// The train reference starts at the smallest section start by default.
TrainSpec readTrain(const Node& node, const std::vector<SectionSpec>& sections) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kTrainFields, kAllKinds, {"pantographs"}));
    TrainParams params;
    for (std::size_t i = 0; i < sections.size(); ++i) {
        params.start = (i == 0) ? sections[i].start : std::min(params.start, sections[i].start);
    }
    readFields(r, params, kTrainFields);
    TrainSpec train;
    train.speed = metresPerSecond(params.speedKmh);
    train.start = params.start;
    const Node pantographs = r.require("pantographs");
    for (const Node& item : pantographs.items()) {
        train.pantographs.push_back(readPantograph(item));
    }
    // in memory a train without pantographs is no train: the file must not say otherwise
    if (train.pantographs.empty()) {
        pantographs.fail("needs at least one pantograph");
    }
    return train;
}

FilterSpec readFilter(const Node& node) {
    return readFieldObject(node, kFilterFields);
}

AnalysisSpec readAnalysis(const Node& node) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kAnalysisFields, kAllKinds, {"filters"}));
    AnalysisSpec analysis;
    readFields(r, analysis, kAnalysisFields);
    if (const auto n = r.find("filters")) {
        analysis.filters.clear();
        for (const Node& item : n->items()) {
            analysis.filters.push_back(readFilter(item));
        }
    }
    return analysis;
}

} // namespace

Model parseModelUnvalidated(const std::string& jsonText, const std::filesystem::path& baseDirectory) {
    const Json root = parseStrictJson(jsonText);
    const ObjectReader r(Node(root, ""));
    Model model;

    // Identify the file before anything else, so a file of another kind or version is named as such.
    const Node format = r.require("format");
    if (format.string() != kModelFormatName) {
        format.fail("unknown format " + inQuotes(format.string()) + " (expected " +
                    inQuotes(kModelFormatName) + ")");
    }
    const Node version = r.require("version");
    model.version = version.integer(kAnyValue);
    if (model.version != kModelFormatVersion) {
        version.fail("unsupported format version " + std::to_string(model.version) + " (this program reads " +
                     std::to_string(kModelFormatVersion) + ")");
    }
    if (const auto n = r.find("pantographs")) {
        n->fail("pantographs belong in train.pantographs (models in pantograph_models)");
    }
    r.checkKeys(
        keysOf(kModelFields, kAllKinds,
               {"format", "version", "name", "description", "project", "data_sources", "sections", "loads", "damping", "discretization",
                "statics", "dynamics", "probes", "snapshots", "pantograph_models", "train", "analysis", "geometry_deviations"}));

    model.name = r.require("name").string();
    if (const auto n = r.find("description")) {
        model.description = n->string();
    }
    if (const auto n = r.find("project")) {
        model.project = readProjectInfo(n->json(), n->path());
    }
    if (const auto n = r.find("data_sources")) {
        model.dataSources = readDataSources(n->json(), n->path());
    }
    readFields(r, model, kModelFields);
    for (const Node& item : r.require("sections").items()) {
        model.sections.push_back(readSection(item));
    }
    if (const auto n = r.find("loads")) {
        for (const Node& item : n->items()) {
            model.loads.push_back(readLoad(item, model.sections));
        }
    }
    if (const auto n = r.find("damping")) {
        model.damping = readDamping(*n);
    }
    if (const auto n = r.find("discretization")) {
        model.discretization = readDiscretization(*n);
    }
    if (const auto n = r.find("statics")) {
        model.statics = readStatics(*n);
    }
    model.dynamics.integrator = defaultIntegrator();
    model.dynamics.courant = kDefaultCourant;
    if (const auto n = r.find("dynamics")) {
        model.dynamics = readDynamics(*n);
    }
    if (const auto n = r.find("probes")) {
        for (const Node& item : n->items()) {
            model.probes.push_back(readProbe(item));
        }
    }
    if (const auto n = r.find("snapshots")) {
        model.snapshots = readSnapshots(*n);
    }
    if (const auto n = r.find("pantograph_models")) {
        for (const Node& item : n->items()) {
            model.pantographModels.push_back(readPantographModel(item));
        }
    }
    if (const auto n = r.find("train")) {
        model.train = readTrain(*n, model.sections);
    }
    if (const auto n = r.find("analysis")) {
        model.analysis = readAnalysis(*n);
    }
    if (const auto n = r.find("geometry_deviations")) {
        model.geometryDeviations = readGeometryDeviations(*n, baseDirectory);
    }
    return model;
}

Model parseModel(const std::string& jsonText, const std::filesystem::path& baseDirectory) {
    Model model = parseModelUnvalidated(jsonText, baseDirectory);
    validateModel(model);
    return model;
}

Model parseModel(const std::string& jsonText) {
    return parseModel(jsonText, std::filesystem::path());
}

Model loadModel(const std::filesystem::path& file) {
    // regular files of at most 64 MiB; a survey file is found next to the model
    return parseModel(readInputFile(file, "model file"), file.parent_path());
}

} // namespace catenary
