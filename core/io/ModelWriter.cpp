#include "io/ModelIO.h"

#include "io/DeviationsFormat.h"
#include "io/ModelFormat.h"
#include "io/ModelError.h"
#include "io/ProjectIO.h"
#include "util/AtomicFile.h"
#include "util/JsonText.h"

#include <algorithm>
#include <string>

namespace catenary {
namespace {

using namespace modelformat;

constexpr std::size_t kLineWidth = 100; // serializer: short scalar containers stay on one line

// ------------------------------------------------------------------------------------------------
// Model -> DOM -> text

template <class E, std::size_t N> Json nameJson(E value, const std::array<Named<E>, N>& names) {
    return std::string(nameOf(value, names));
}

Json writeSupport(const SupportSpec& support) {
    Json j = Json::object();
    j["type"] = nameJson(support.kind, kSupportKinds);
    writeFields(j, support, kSupportFields, bit(support.kind));
    if (support.kind == SupportKind::Truss) {
        Json members = Json::array();
        for (const TrussMember& member : support.members) {
            Json m = Json::object();
            m["anchor_offset_m"] = {member.dx, member.dy, member.dz};
            writeFields(m, member, kMemberFields);
            members.push_back(std::move(m));
        }
        j["members"] = std::move(members);
    }
    return j;
}

Json writeWire(const WireSpec& wire) {
    Json j = Json::object();
    j["name"] = wire.name;
    j["role"] = nameJson(wire.role, kWireRoles);
    writeFields(j, wire, kWireFields);
    j["tensioning"] = nameJson(wire.tensioning, kTensionings);
    j["stagger_m"] = wire.stagger;
    j["support_height_offsets_m"] = wire.supportHeightOffsets;
    if (wire.role == WireRole::Stitch) {
        j["stitch_supports"] = wire.stitchSupports;
    }
    return j;
}

Json writeDropper(const DropperSpec& dropper) {
    Json j = Json::object();
    j["upper_wire"] = dropper.upperWire;
    j["lower_wire"] = dropper.lowerWire;
    j["positions_m"] = dropper.positions;
    writeFields(j, dropper, kDropperFields);
    j["spans"] = dropper.spans;
    return j;
}

Json writeSection(const SectionSpec& section) {
    Json j = Json::object();
    j["name"] = section.name;
    writeFields(j, section, kSectionFields);
    Json spans = Json::array();
    for (const SpanGroup& group : groupSpans(section.spanLengths)) {
        Json g = Json::object();
        writeFields(g, group, kSpanFields);
        spans.push_back(std::move(g));
    }
    j["spans"] = std::move(spans);
    Json wires = Json::array();
    for (const WireSpec& wire : section.wires) {
        wires.push_back(writeWire(wire));
    }
    j["wires"] = std::move(wires);
    Json droppers = Json::array();
    for (const DropperSpec& dropper : section.droppers) {
        droppers.push_back(writeDropper(dropper));
    }
    j["droppers"] = std::move(droppers);
    Json intermediate = Json::object();
    for (const WireSupportSpec& entry : section.supports) {
        intermediate[entry.wire] = writeSupport(entry.support);
    }
    j["supports"] = {{"ends", writeSupport(section.ends)}, {"intermediate", std::move(intermediate)}};
    return j;
}

Json writeLoad(const LoadSpec& load) {
    Json j = Json::object();
    j["type"] = nameJson(load.kind, kLoadKinds);
    j["wire"] = load.wire;
    writeFields(j, load, kLoadFields, bit(load.kind));
    return j;
}

Json writeIntegrator(const IntegratorSpec& integrator) {
    if (const std::optional<IntegratorSpec> named = namedIntegrator(integrator.name)) {
        if (sameParameters(*named, integrator, 0.0)) {
            return integrator.name;
        }
    }
    const Scheme scheme = schemeOf(integrator);
    Json j = Json::object();
    j["scheme"] = nameJson(scheme, kSchemes);
    writeFields(j, paramsOf(integrator), kIntegratorFields, bit(scheme));
    return j;
}

Json writePantographModel(const PantographModel& model) {
    Json j = Json::object();
    j["name"] = model.name;
    Json stages = Json::array();
    for (const PantographStage& stage : model.stages) {
        Json s = Json::object();
        writeFields(s, stage, kStageFields);
        stages.push_back(std::move(s));
    }
    j["stages"] = std::move(stages);
    writeFields(j, model, kPantographModelFields);
    j["static_force_at"] = nameJson(model.staticForceAt, kStaticForceHeights);
    Json table = Json::array();
    for (const LiftTablePoint& point : model.liftTable) {
        Json p = Json::object();
        writeFields(p, paramsOf(point), kLiftPointFields);
        table.push_back(std::move(p));
    }
    j["lift_table"] = std::move(table);
    return j;
}

Json writeTrain(const TrainSpec& train) {
    Json j = Json::object();
    writeFields(j, paramsOf(train), kTrainFields);
    Json pantographs = Json::array();
    for (const PantographSpec& pantograph : train.pantographs) {
        Json p = Json::object();
        p["name"] = pantograph.name;
        p["model"] = pantograph.model;
        writeFields(p, pantograph, kPantographFields);
        pantographs.push_back(std::move(p));
    }
    j["pantographs"] = std::move(pantographs);
    return j;
}

Json writeAnalysis(const AnalysisSpec& analysis) {
    Json j = Json::object();
    writeFields(j, analysis, kAnalysisFields);
    Json filters = Json::array();
    for (const FilterSpec& filter : analysis.filters) {
        Json f = Json::object();
        writeFields(f, filter, kFilterFields);
        filters.push_back(std::move(f));
    }
    j["filters"] = std::move(filters);
    return j;
}

Json writeModel(const Model& model) {
    Json root = Json::object();
    root["format"] = kModelFormatName;
    root["version"] = kModelFormatVersion;
    root["name"] = model.name;
    root["description"] = model.description;
    if (!model.project.empty()) {
        root["project"] = writeProjectInfo(model.project);
    }
    if (!model.dataSources.empty()) {
        root["data_sources"] = writeDataSources(model.dataSources);
    }
    writeFields(root, model, kModelFields);
    Json sections = Json::array();
    for (const SectionSpec& section : model.sections) {
        sections.push_back(writeSection(section));
    }
    root["sections"] = std::move(sections);
    Json loads = Json::array();
    for (const LoadSpec& load : model.loads) {
        loads.push_back(writeLoad(load));
    }
    root["loads"] = std::move(loads);

    Json damping = Json::object();
    damping["model"] = nameJson(model.damping.model, kDampingModels);
    writeFields(damping, model.damping, kDampingFields, bit(model.damping.model));
    root["damping"] = std::move(damping);

    Json discretization = Json::object();
    writeFields(discretization, model.discretization, kDiscretizationFields);
    discretization["mass_matrix"] = nameJson(model.discretization.mass, kMassMatrices);
    root["discretization"] = std::move(discretization);

    Json statics = Json::object();
    statics["method"] = nameJson(model.statics.method, kStaticMethods);
    writeFields(statics, model.statics, kStaticsFields);
    root["statics"] = std::move(statics);

    Json dynamics = Json::object();
    dynamics["enabled"] = model.dynamics.enabled;
    dynamics["integrator"] = writeIntegrator(model.dynamics.integrator);
    writeFields(dynamics, model.dynamics, kDynamicsFields);
    dynamics["plane"] = nameJson(model.dynamics.plane, kPlanes);
    dynamics["formulation"] = nameJson(model.dynamics.formulation, kFormulations);
    root["dynamics"] = std::move(dynamics);

    Json probes = Json::array();
    for (const ProbeSpec& probe : model.probes) {
        Json p = Json::object();
        p["name"] = probe.name;
        p["wire"] = probe.wire;
        writeFields(p, probe, kProbeFields);
        probes.push_back(std::move(p));
    }
    root["probes"] = std::move(probes);
    root["snapshots"] = {{"times_s", model.snapshots.times}, {"wires", model.snapshots.wires}};
    Json pantographModels = Json::array();
    for (const PantographModel& pantographModel : model.pantographModels) {
        pantographModels.push_back(writePantographModel(pantographModel));
    }
    root["pantograph_models"] = std::move(pantographModels);
    if (!model.train.pantographs.empty()) {
        root["train"] = writeTrain(model.train); // no pantographs: no train, no key
    }
    root["analysis"] = writeAnalysis(model.analysis);
    if (model.geometryDeviations) {
        root["geometry_deviations"] = writeGeometryDeviations(*model.geometryDeviations);
    }
    return root;
}

bool hasOnlyScalars(const Json& value) {
    return std::all_of(value.begin(), value.end(), [](const Json& item) { return !item.is_structured(); });
}

// Arrays of scalars, and objects of scalars and such arrays, may be written on one line.
bool isFlat(const Json& value) {
    if (value.is_array()) {
        return hasOnlyScalars(value);
    }
    return std::all_of(value.begin(), value.end(), [](const Json& item) {
        return !item.is_structured() || (item.is_array() && hasOnlyScalars(item));
    });
}

void printInline(std::string& out, const Json& value) {
    if (value.is_object()) {
        out += '{';
        for (auto it = value.begin(); it != value.end(); ++it) {
            out += (it == value.begin()) ? "" : ", ";
            out += Json(it.key()).dump() + ": ";
            printInline(out, it.value());
        }
        out += '}';
    } else if (value.is_array()) {
        out += '[';
        for (std::size_t i = 0; i < value.size(); ++i) {
            out += (i == 0) ? "" : ", ";
            printInline(out, value[i]);
        }
        out += ']';
    } else {
        out += value.dump();
    }
}

// Indented layout with containers of scalars kept on one line when they fit.
void printPretty(std::string& out, const Json& value, std::size_t indent, std::size_t column) {
    if (!value.is_structured() || value.empty()) {
        out += value.dump();
        return;
    }
    if (isFlat(value)) {
        std::string line;
        printInline(line, value);
        if (column + line.size() <= kLineWidth) {
            out += line;
            return;
        }
    }
    const bool isObject = value.is_object();
    const std::string pad(indent + 2, ' ');
    out += isObject ? "{\n" : "[\n";
    std::size_t i = 0;
    for (auto it = value.begin(); it != value.end(); ++it, ++i) {
        out += pad;
        std::size_t itemColumn = pad.size();
        if (isObject) {
            const std::string key = Json(it.key()).dump() + ": ";
            out += key;
            itemColumn += key.size();
        }
        printPretty(out, it.value(), indent + 2, itemColumn);
        out += (i + 1 < value.size()) ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + (isObject ? "}" : "]");
}

} // namespace

std::string serializeModel(const Model& model) {
    validateModel(model); // the text must load again
    return serializeModelUnvalidated(model);
}

std::string serializeModelUnvalidated(const Model& model) {
    const Json root = writeModel(model);
    std::string text;
    try {
        printPretty(text, root, 0, 0);
    } catch (const Json::exception& e) {
        // invalid UTF-8 in a name or the description
        throw ModelError("", "cannot write the model: " + withoutJsonExceptionId(e.what()));
    }
    text += '\n';
    return text;
}

void saveModel(const Model& model, const std::filesystem::path& file) {
    writeFileAtomically(file, serializeModel(model));
}

} // namespace catenary
