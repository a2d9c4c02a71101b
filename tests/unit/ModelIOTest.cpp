// Unit tests of the JSON model format (docs/model-format.md): every class of input error with
// its JSON pointer, defaults, integrator shorthands, pantographs, train and analysis, round
// trips, file I/O and the samples.

#include "io/ModelIO.h"

#include "io/ModelError.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

#ifndef CATENARY_SOURCE_DIR
#error "CATENARY_SOURCE_DIR must name the source tree"
#endif

namespace catenary {
namespace {

using Json = nlohmann::ordered_json;

const std::filesystem::path kSourceDir = CATENARY_SOURCE_DIR;

constexpr const char* kMinimal = R"json({
  "format": "catenary-studio-model",
  "version": 1,
  "name": "minimal",
  "sections": [
    {
      "name": "S",
      "spans": [{"length_m": 50}],
      "wires": [{"name": "CW", "role": "contact", "tension_N": 20000, "mass_kg_per_m": 1.35, "EA_N": 1.5e7}]
    }
  ]
})json";

// Section extent [100, 335] m: spans 60, 60, 60, 55 m.
constexpr const char* kCatenary = R"json({
  "format": "catenary-studio-model",
  "version": 1,
  "name": "catenary",
  "sections": [
    {
      "name": "S",
      "start_m": 100,
      "spans": [{"length_m": 60, "count": 3}, {"length_m": 55}],
      "wires": [
        {"name": "MW", "role": "messenger", "tension_N": 16000, "mass_kg_per_m": 1.07, "EA_N": 1.16e7},
        {"name": "CW", "role": "contact", "tension_N": 20000, "mass_kg_per_m": 1.35, "EA_N": 1.5e7,
         "presag_m": 0.05, "stagger_m": [0.3, -0.3]}
      ],
      "droppers": [{"upper_wire": "MW", "lower_wire": "CW", "positions_m": [5, 20, 35, 50], "EA_N": 2e5}],
      "supports": {
        "ends": {"type": "fixed"},
        "intermediate": {"MW": {"type": "spring", "stiffness_N_per_m": 50000}}
      }
    }
  ],
  "loads": [{"type": "moving", "wire": "CW", "force_N": 100, "speed_m_per_s": 70}],
  "probes": [{"name": "p", "wire": "CW", "x_m": 150}],
  "snapshots": {"times_s": [0.5]}
})json";

// kCatenary with two pantograph models, a train of two pantographs and an analysis section.
constexpr const char* kTrainParts = R"json({
  "pantograph_models": [
    {
      "name": "P2",
      "stages": [
        {"mass_kg": 7.2, "stiffness_N_per_m": 4200, "damping_Ns_per_m": 10},
        {"mass_kg": 15, "stiffness_N_per_m": 50, "damping_Ns_per_m": 90, "friction_N": 2,
         "lift_coefficient_Ns2_per_m2": 0.001}
      ],
      "static_force_N": 120,
      "lift_table": [{"speed_km_h": 0, "force_N": 0}, {"speed_km_h": 250, "force_N": 30.5},
                     {"speed_km_h": 320, "force_N": 49}]
    },
    {"name": "unused", "stages": [{"mass_kg": 10, "stiffness_N_per_m": 0}], "static_force_N": 0,
     "contact_stiffness_N_per_m": 80000, "head_half_width_m": 0.6, "friction_smoothing_m_per_s": 0.02}
  ],
  "train": {
    "speed_km_h": 250,
    "pantographs": [{"name": "lead", "model": "P2"}, {"name": "trail", "model": "P2", "offset_m": -100}]
  },
  "analysis": {"from_m": 160, "to_m": 280}
})json";

Json minimal() {
    return Json::parse(kMinimal);
}

Json trainDoc() {
    Json doc = Json::parse(kCatenary);
    const Json parts = Json::parse(kTrainParts);
    for (auto it = parts.begin(); it != parts.end(); ++it) {
        doc[it.key()] = it.value();
    }
    return doc;
}

Json catenaryDoc() {
    return Json::parse(kCatenary);
}

Json with(Json doc, const std::string& pointer, Json value) {
    doc[Json::json_pointer(pointer)] = std::move(value);
    return doc;
}

Json without(Json doc, const std::string& pointer) {
    const Json::json_pointer ptr(pointer);
    Json& parent = doc[ptr.parent_pointer()];
    if (parent.is_array()) {
        parent.erase(std::stoul(ptr.back()));
    } else {
        parent.erase(ptr.back());
    }
    return doc;
}

std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Removes "//" comments (outside strings) up to the end of their line.
std::string withoutLineComments(const std::string& text) {
    std::string out;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            out += c;
            if (c == '\\' && i + 1 < text.size()) {
                out += text[++i];
            } else if (c == '"') {
                inString = false;
            }
        } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
            while (i < text.size() && text[i] != '\n') {
                ++i;
            }
            out += '\n';
        } else {
            inString = (c == '"');
            out += c;
        }
    }
    return out;
}

// The complete example of docs/model-format.md without its "//" comments.
std::string docsExample() {
    const std::string docs = readText(kSourceDir / "docs" / "model-format.md");
    const std::string open = "```jsonc\n";
    const std::size_t begin = docs.find(open);
    if (begin == std::string::npos) {
        return {};
    }
    const std::size_t end = docs.find("```", begin + open.size());
    return withoutLineComments(docs.substr(begin + open.size(), end - begin - open.size()));
}

// Parsing `text` must fail with a ModelError at `path` whose problem contains `fragment`, and
// what() must be "<path>: <problem>".
::testing::AssertionResult failsWith(const std::string& text, const std::string& path,
                                     const std::string& fragment) {
    try {
        parseModel(text);
    } catch (const ModelError& e) {
        if (e.path() != path) {
            return ::testing::AssertionFailure()
                   << "error at '" << e.path() << "', expected '" << path << "': " << e.what();
        }
        if (e.problem().find(fragment) == std::string::npos) {
            return ::testing::AssertionFailure()
                   << "problem '" << e.problem() << "' lacks '" << fragment << "'";
        }
        const std::string what = (path.empty() ? "/" : path) + ": " + e.problem();
        if (what != e.what()) {
            return ::testing::AssertionFailure()
                   << "what() is '" << e.what() << "', expected '" << what << "'";
        }
        return ::testing::AssertionSuccess();
    } catch (const std::exception& e) {
        return ::testing::AssertionFailure() << "other exception: " << e.what();
    }
    return ::testing::AssertionFailure() << "parsed without error";
}

::testing::AssertionResult failsWith(const Json& doc, const std::string& path, const std::string& fragment) {
    return failsWith(doc.dump(), path, fragment);
}

// Exact message of a parse error.
std::string errorOf(const Json& doc) {
    try {
        parseModel(doc.dump());
    } catch (const ModelError& e) {
        return e.what();
    }
    return "no error";
}

::testing::AssertionResult validateFailsWith(const Model& model, const std::string& path,
                                             const std::string& fragment) {
    try {
        validateModel(model);
    } catch (const ModelError& e) {
        if (e.path() != path || e.problem().find(fragment) == std::string::npos) {
            return ::testing::AssertionFailure() << "got " << e.what();
        }
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "no error";
}

void expectSameIntegrator(const IntegratorSpec& a, const IntegratorSpec& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.alphaM, b.alphaM);
    EXPECT_EQ(a.alphaF, b.alphaF);
    EXPECT_EQ(a.beta, b.beta);
    EXPECT_EQ(a.gamma, b.gamma);
    EXPECT_EQ(a.rhoInf, b.rhoInf);
}

void expectSameSupport(const SupportSpec& a, const SupportSpec& b) {
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.stiffness, b.stiffness);
    EXPECT_EQ(a.damping, b.damping);
    EXPECT_EQ(a.mass, b.mass);
    ASSERT_EQ(a.members.size(), b.members.size());
    for (std::size_t i = 0; i < a.members.size(); ++i) {
        EXPECT_EQ(a.members[i].dx, b.members[i].dx);
        EXPECT_EQ(a.members[i].dy, b.members[i].dy);
        EXPECT_EQ(a.members[i].dz, b.members[i].dz);
        EXPECT_EQ(a.members[i].axialStiffness, b.members[i].axialStiffness);
        EXPECT_EQ(a.members[i].massPerLength, b.members[i].massPerLength);
    }
}

// Field-by-field equality of two models (the loads' fields that their type does not use are
// not part of the format and are skipped).
void expectSameModel(const Model& a, const Model& b) {
    EXPECT_EQ(a.version, b.version);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.description, b.description);
    EXPECT_EQ(a.project.name, b.project.name);
    EXPECT_EQ(a.project.line, b.project.line);
    EXPECT_EQ(a.project.revision, b.project.revision);
    EXPECT_EQ(a.project.author, b.project.author);
    EXPECT_EQ(a.project.date, b.project.date);
    EXPECT_EQ(a.gravity, b.gravity);
    ASSERT_EQ(a.geometryDeviations.has_value(), b.geometryDeviations.has_value());
    if (a.geometryDeviations) {
        const GeometryDeviationsSpec& g = *a.geometryDeviations;
        const GeometryDeviationsSpec& h = *b.geometryDeviations;
        EXPECT_EQ(g.seed, h.seed);
        EXPECT_EQ(g.contactHeightSd, h.contactHeightSd);
        EXPECT_EQ(g.distribution, h.distribution);
        EXPECT_EQ(g.dropperLengthSd, h.dropperLengthSd);
        EXPECT_EQ(g.supportHeightSd, h.supportHeightSd);
        ASSERT_EQ(g.contactHeightProfile.size(), h.contactHeightProfile.size());
        for (std::size_t i = 0; i < g.contactHeightProfile.size(); ++i) {
            EXPECT_EQ(g.contactHeightProfile[i].x, h.contactHeightProfile[i].x);
            EXPECT_EQ(g.contactHeightProfile[i].dz, h.contactHeightProfile[i].dz);
        }
    }
    ASSERT_EQ(a.sections.size(), b.sections.size());
    for (std::size_t i = 0; i < a.sections.size(); ++i) {
        const SectionSpec& s = a.sections[i];
        const SectionSpec& t = b.sections[i];
        EXPECT_EQ(s.name, t.name);
        EXPECT_EQ(s.start, t.start);
        EXPECT_EQ(s.spanLengths, t.spanLengths);
        EXPECT_EQ(s.contactHeight, t.contactHeight);
        EXPECT_EQ(s.encumbrance, t.encumbrance);
        ASSERT_EQ(s.wires.size(), t.wires.size());
        for (std::size_t j = 0; j < s.wires.size(); ++j) {
            const WireSpec& w = s.wires[j];
            const WireSpec& v = t.wires[j];
            EXPECT_EQ(w.name, v.name);
            EXPECT_EQ(w.role, v.role);
            EXPECT_EQ(w.tension, v.tension);
            EXPECT_EQ(w.massPerLength, v.massPerLength);
            EXPECT_EQ(w.axialStiffness, v.axialStiffness);
            EXPECT_EQ(w.bendingStiffness, v.bendingStiffness);
            EXPECT_EQ(w.tensioning, v.tensioning);
            EXPECT_EQ(w.heightAtSupports, v.heightAtSupports);
            EXPECT_EQ(w.presag, v.presag);
            EXPECT_EQ(w.stagger, v.stagger);
            EXPECT_EQ(w.supportHeightOffsets, v.supportHeightOffsets);
            EXPECT_EQ(w.viscousDamping, v.viscousDamping);
        }
        ASSERT_EQ(s.droppers.size(), t.droppers.size());
        for (std::size_t k = 0; k < s.droppers.size(); ++k) {
            const DropperSpec& d = s.droppers[k];
            const DropperSpec& e = t.droppers[k];
            EXPECT_EQ(d.upperWire, e.upperWire);
            EXPECT_EQ(d.lowerWire, e.lowerWire);
            EXPECT_EQ(d.positions, e.positions);
            EXPECT_EQ(d.massPerLength, e.massPerLength);
            EXPECT_EQ(d.axialStiffness, e.axialStiffness);
            EXPECT_EQ(d.clampMassUpper, e.clampMassUpper);
            EXPECT_EQ(d.clampMassLower, e.clampMassLower);
            EXPECT_EQ(d.spans, e.spans);
        }
        ASSERT_EQ(s.supports.size(), t.supports.size());
        for (std::size_t k = 0; k < s.supports.size(); ++k) {
            EXPECT_EQ(s.supports[k].wire, t.supports[k].wire);
            expectSameSupport(s.supports[k].support, t.supports[k].support);
        }
        expectSameSupport(s.ends, t.ends);
    }
    ASSERT_EQ(a.loads.size(), b.loads.size());
    for (std::size_t i = 0; i < a.loads.size(); ++i) {
        const LoadSpec& l = a.loads[i];
        const LoadSpec& m = b.loads[i];
        EXPECT_EQ(l.kind, m.kind);
        EXPECT_EQ(l.wire, m.wire);
        EXPECT_EQ(l.x, m.x);
        if (l.kind != LoadKind::Impulse) {
            EXPECT_EQ(l.force, m.force);
        }
        if (l.kind == LoadKind::StaticPoint) {
            EXPECT_EQ(l.lateralForce, m.lateralForce);
        } else {
            EXPECT_EQ(l.time, m.time);
        }
        if (l.kind == LoadKind::Impulse) {
            EXPECT_EQ(l.impulse, m.impulse);
        }
        if (l.kind == LoadKind::Moving) {
            EXPECT_EQ(l.speed, m.speed);
        }
    }
    EXPECT_EQ(a.damping.model, b.damping.model);
    EXPECT_EQ(a.damping.alpha, b.damping.alpha);
    EXPECT_EQ(a.damping.beta, b.damping.beta);
    EXPECT_EQ(a.discretization.maxElementLength, b.discretization.maxElementLength);
    EXPECT_EQ(a.discretization.mass, b.discretization.mass);
    EXPECT_EQ(a.statics.method, b.statics.method);
    EXPECT_EQ(a.statics.relaxation, b.statics.relaxation);
    EXPECT_EQ(a.statics.tolerance, b.statics.tolerance);
    EXPECT_EQ(a.statics.maxIterations, b.statics.maxIterations);
    EXPECT_EQ(a.statics.formFinding, b.statics.formFinding);
    EXPECT_EQ(a.statics.heightTolerance, b.statics.heightTolerance);
    EXPECT_EQ(a.statics.maxFormIterations, b.statics.maxFormIterations);
    EXPECT_EQ(a.dynamics.enabled, b.dynamics.enabled);
    expectSameIntegrator(a.dynamics.integrator, b.dynamics.integrator);
    EXPECT_EQ(a.dynamics.timeStep, b.dynamics.timeStep);
    EXPECT_EQ(a.dynamics.courant, b.dynamics.courant);
    EXPECT_EQ(a.dynamics.duration, b.dynamics.duration);
    EXPECT_EQ(a.dynamics.outputRate, b.dynamics.outputRate);
    EXPECT_EQ(a.dynamics.frameRate, b.dynamics.frameRate);
    EXPECT_EQ(a.dynamics.plane, b.dynamics.plane);
    EXPECT_EQ(a.dynamics.dropperSlack, b.dynamics.dropperSlack);
    EXPECT_EQ(a.dynamics.maxSlackIterations, b.dynamics.maxSlackIterations);
    ASSERT_EQ(a.probes.size(), b.probes.size());
    for (std::size_t i = 0; i < a.probes.size(); ++i) {
        EXPECT_EQ(a.probes[i].name, b.probes[i].name);
        EXPECT_EQ(a.probes[i].wire, b.probes[i].wire);
        EXPECT_EQ(a.probes[i].x, b.probes[i].x);
    }
    EXPECT_EQ(a.snapshots.times, b.snapshots.times);
    EXPECT_EQ(a.snapshots.wires, b.snapshots.wires);
    ASSERT_EQ(a.pantographModels.size(), b.pantographModels.size());
    for (std::size_t i = 0; i < a.pantographModels.size(); ++i) {
        const PantographModel& p = a.pantographModels[i];
        const PantographModel& q = b.pantographModels[i];
        EXPECT_EQ(p.name, q.name);
        ASSERT_EQ(p.stages.size(), q.stages.size());
        for (std::size_t k = 0; k < p.stages.size(); ++k) {
            EXPECT_EQ(p.stages[k].mass, q.stages[k].mass);
            EXPECT_EQ(p.stages[k].stiffness, q.stages[k].stiffness);
            EXPECT_EQ(p.stages[k].damping, q.stages[k].damping);
            EXPECT_EQ(p.stages[k].friction, q.stages[k].friction);
            EXPECT_EQ(p.stages[k].liftCoefficient, q.stages[k].liftCoefficient);
        }
        EXPECT_EQ(p.staticForce, q.staticForce);
        ASSERT_EQ(p.liftTable.size(), q.liftTable.size());
        for (std::size_t k = 0; k < p.liftTable.size(); ++k) {
            EXPECT_EQ(p.liftTable[k].speed, q.liftTable[k].speed);
            EXPECT_EQ(p.liftTable[k].force, q.liftTable[k].force);
        }
        EXPECT_EQ(p.contactStiffness, q.contactStiffness);
        EXPECT_EQ(p.headHalfWidth, q.headHalfWidth);
        EXPECT_EQ(p.frictionSmoothing, q.frictionSmoothing);
    }
    EXPECT_EQ(a.train.speed, b.train.speed);
    EXPECT_EQ(a.train.start, b.train.start);
    ASSERT_EQ(a.train.pantographs.size(), b.train.pantographs.size());
    for (std::size_t i = 0; i < a.train.pantographs.size(); ++i) {
        EXPECT_EQ(a.train.pantographs[i].name, b.train.pantographs[i].name);
        EXPECT_EQ(a.train.pantographs[i].model, b.train.pantographs[i].model);
        EXPECT_EQ(a.train.pantographs[i].offset, b.train.pantographs[i].offset);
    }
    EXPECT_EQ(a.analysis.from, b.analysis.from);
    EXPECT_EQ(a.analysis.to, b.analysis.to);
    EXPECT_EQ(a.analysis.sampleRate, b.analysis.sampleRate);
    EXPECT_EQ(a.analysis.histogramBin, b.analysis.histogramBin);
    ASSERT_EQ(a.analysis.filters.size(), b.analysis.filters.size());
    for (std::size_t i = 0; i < a.analysis.filters.size(); ++i) {
        EXPECT_EQ(a.analysis.filters[i].low, b.analysis.filters[i].low);
        EXPECT_EQ(a.analysis.filters[i].high, b.analysis.filters[i].high);
    }
}

// parse -> serialize -> parse gives the same model, and the canonical text is stable.
void expectRoundTrip(const std::string& text) {
    const Model first = parseModel(text);
    const std::string canonical = serializeModel(first);
    const Model second = parseModel(canonical);
    expectSameModel(first, second);
    EXPECT_EQ(serializeModel(second), canonical);
}

// ------------------------------------------------------------------------------------------------
// Valid input and defaults

TEST(ModelIO, MinimalModelTakesAllDefaults) {
    const Model m = parseModel(kMinimal);
    EXPECT_EQ(m.version, 1);
    EXPECT_EQ(m.name, "minimal");
    EXPECT_EQ(m.description, "");
    EXPECT_EQ(m.gravity, 9.81);
    ASSERT_EQ(m.sections.size(), 1u);
    const SectionSpec& s = m.sections[0];
    EXPECT_EQ(s.start, 0.0);
    EXPECT_EQ(s.spanLengths, std::vector<double>{50.0});
    EXPECT_EQ(s.contactHeight, 5.3);
    EXPECT_EQ(s.encumbrance, 1.2);
    EXPECT_TRUE(s.droppers.empty());
    EXPECT_TRUE(s.supports.empty());
    EXPECT_EQ(s.ends.kind, SupportKind::Fixed);
    ASSERT_EQ(s.wires.size(), 1u);
    const WireSpec& w = s.wires[0];
    EXPECT_EQ(w.role, WireRole::Contact);
    EXPECT_EQ(w.tension, 20000.0);
    EXPECT_EQ(w.massPerLength, 1.35);
    EXPECT_EQ(w.axialStiffness, 1.5e7);
    EXPECT_EQ(w.bendingStiffness, 0.0);
    EXPECT_EQ(w.tensioning, Tensioning::Automatic);
    EXPECT_FALSE(w.heightAtSupports.has_value());
    EXPECT_EQ(w.presag, 0.0);
    EXPECT_TRUE(w.stagger.empty());
    EXPECT_TRUE(w.supportHeightOffsets.empty());
    EXPECT_EQ(w.viscousDamping, 0.0);
    EXPECT_TRUE(m.loads.empty());
    EXPECT_EQ(m.damping.model, DampingModel::None);
    EXPECT_EQ(m.discretization.maxElementLength, 0.25);
    EXPECT_EQ(m.discretization.mass, MassMatrix::Consistent);
    EXPECT_EQ(m.statics.method, StaticMethod::Newton);
    EXPECT_EQ(m.statics.relaxation, 1.0);
    EXPECT_EQ(m.statics.tolerance, 1e-6);
    EXPECT_EQ(m.statics.maxIterations, 200);
    EXPECT_TRUE(m.statics.formFinding);
    EXPECT_EQ(m.statics.heightTolerance, 1e-5);
    EXPECT_EQ(m.statics.maxFormIterations, 200);
    EXPECT_TRUE(m.dynamics.enabled);
    expectSameIntegrator(m.dynamics.integrator, *namedIntegrator("generalized-alpha-0.1"));
    EXPECT_FALSE(m.dynamics.timeStep.has_value());
    EXPECT_EQ(m.dynamics.courant, 0.5);
    EXPECT_EQ(m.dynamics.duration, 1.0);
    EXPECT_EQ(m.dynamics.outputRate, 200.0);
    EXPECT_EQ(m.dynamics.frameRate, 50.0);
    EXPECT_EQ(m.dynamics.plane, Plane::Full3D);
    EXPECT_TRUE(m.dynamics.dropperSlack);
    EXPECT_EQ(m.dynamics.maxSlackIterations, 20);
    EXPECT_TRUE(m.probes.empty());
    EXPECT_TRUE(m.snapshots.times.empty());
    EXPECT_TRUE(m.snapshots.wires.empty());
    EXPECT_TRUE(m.pantographModels.empty());
    EXPECT_TRUE(m.train.pantographs.empty()) << "no train";
    EXPECT_EQ(m.train.speed, 0.0);
    EXPECT_EQ(m.train.start, 0.0);
    EXPECT_FALSE(m.analysis.from.has_value());
    EXPECT_FALSE(m.analysis.to.has_value());
    EXPECT_EQ(m.analysis.sampleRate, 200.0);
    EXPECT_EQ(m.analysis.histogramBin, 10.0);
    ASSERT_EQ(m.analysis.filters.size(), 3u);
    const double bands[3][2] = {{0, 20}, {0, 5}, {5, 20}};
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(m.analysis.filters[i].low, bands[i][0]);
        EXPECT_EQ(m.analysis.filters[i].high, bands[i][1]);
    }
}

TEST(ModelIO, EmptyOptionalObjectsTakeDefaults) {
    Json doc = minimal();
    for (const char* key : {"damping", "discretization", "statics", "dynamics", "snapshots"}) {
        doc[key] = Json::object();
    }
    doc["loads"] = Json::array();
    doc["probes"] = Json::array();
    doc["pantograph_models"] = Json::array();
    doc["analysis"] = Json::object();
    const Model m = parseModel(doc.dump());
    EXPECT_EQ(m.analysis.filters.size(), 3u);
    EXPECT_EQ(m.analysis.sampleRate, 200.0);
    EXPECT_EQ(m.damping.model, DampingModel::None);
    EXPECT_EQ(m.dynamics.courant, 0.5);
    EXPECT_EQ(m.dynamics.integrator.name, "generalized-alpha-0.1");
    EXPECT_EQ(m.statics.maxIterations, 200);
}

TEST(ModelIO, NestedDefaults) {
    const Model m = parseModel(kCatenary);
    const SectionSpec& s = m.sections[0];
    EXPECT_EQ(s.spanLengths, (std::vector<double>{60, 60, 60, 55}));
    ASSERT_EQ(s.droppers.size(), 1u);
    const DropperSpec& d = s.droppers[0];
    EXPECT_EQ(d.massPerLength, 0.0);
    EXPECT_EQ(d.clampMassUpper, 0.0);
    EXPECT_EQ(d.clampMassLower, 0.0);
    EXPECT_TRUE(d.spans.empty());
    ASSERT_EQ(s.supports.size(), 1u);
    EXPECT_EQ(s.supports[0].wire, "MW");
    EXPECT_EQ(s.supports[0].support.kind, SupportKind::Spring);
    EXPECT_EQ(s.supports[0].support.stiffness, 50000.0);
    EXPECT_EQ(s.supports[0].support.damping, 0.0);
    EXPECT_EQ(s.supports[0].support.mass, 0.0);
    ASSERT_EQ(m.loads.size(), 1u);
    EXPECT_EQ(m.loads[0].kind, LoadKind::Moving);
    EXPECT_EQ(m.loads[0].x, 100.0) << "a moving load starts at its section's start by default";
    EXPECT_EQ(m.loads[0].time, 0.0);
}

TEST(ModelIO, LoadDefaults) {
    Json doc = catenaryDoc();
    doc["loads"] = Json::parse(R"([
        {"type": "static-point", "wire": "CW", "x_m": 130, "force_N": -20},
        {"type": "released", "wire": "CW", "x_m": 130, "force_N": 20},
        {"type": "impulse", "wire": "MW", "x_m": 140, "impulse_Ns": 3}])");
    const Model m = parseModel(doc.dump());
    ASSERT_EQ(m.loads.size(), 3u);
    EXPECT_EQ(m.loads[0].kind, LoadKind::StaticPoint);
    EXPECT_EQ(m.loads[0].lateralForce, 0.0);
    EXPECT_EQ(m.loads[0].force, -20.0);
    EXPECT_EQ(m.loads[1].kind, LoadKind::Released);
    EXPECT_EQ(m.loads[1].time, 0.0);
    EXPECT_EQ(m.loads[2].kind, LoadKind::Impulse);
    EXPECT_EQ(m.loads[2].impulse, 3.0);
    EXPECT_EQ(m.loads[2].time, 0.0);
}

TEST(ModelIO, SpanGroupsExpandInOrder) {
    const Json doc =
        with(minimal(), "/sections/0/spans",
             Json::parse(R"([{"length_m": 40, "count": 2}, {"length_m": 30}, {"length_m": 40}])"));
    EXPECT_EQ(parseModel(doc.dump()).sections[0].spanLengths, (std::vector<double>{40, 40, 30, 40}));
}

TEST(ModelIO, IntegralFloatsCountAsIntegers) {
    Json doc = with(minimal(), "/version", 1.0);
    doc = with(doc, "/sections/0/spans/0/count", 3.0);
    doc = with(doc, "/statics", Json::parse(R"({"max_iterations": 10.0})"));
    const Model m = parseModel(doc.dump());
    EXPECT_EQ(m.sections[0].spanLengths.size(), 3u);
    EXPECT_EQ(m.statics.maxIterations, 10);
}

TEST(ModelIO, SectionsMayOverlap) {
    Json doc = minimal();
    Json second = doc["sections"][0];
    second["name"] = "T";
    second["start_m"] = 25;
    second["wires"][0]["name"] = "CW2";
    doc["sections"].push_back(second);
    EXPECT_EQ(parseModel(doc.dump()).sections.size(), 2u);
}

TEST(ModelIO, TwinContactWiresMayShareDropperPositions) {
    Json doc = catenaryDoc();
    Json wire = doc["sections"][0]["wires"][1];
    wire["name"] = "CW2";
    doc["sections"][0]["wires"].push_back(wire);
    Json dropper = doc["sections"][0]["droppers"][0];
    dropper["lower_wire"] = "CW2";
    doc["sections"][0]["droppers"].push_back(dropper);
    EXPECT_EQ(parseModel(doc.dump()).sections[0].droppers.size(), 2u);
}

TEST(ModelIO, PatternsOnDifferentSpansMayShareDropperPositions) {
    Json doc = catenaryDoc();
    doc["sections"][0]["droppers"][0]["spans"] = {0, 1};
    Json dropper = doc["sections"][0]["droppers"][0];
    dropper["spans"] = {2, 3};
    doc["sections"][0]["droppers"].push_back(dropper);
    EXPECT_EQ(parseModel(doc.dump()).sections[0].droppers.size(), 2u);
}

TEST(ModelIO, EscapedKeysInPaths) {
    // a wire name with '/' and '~' appears escaped in the JSON pointer (RFC 6901)
    const Json doc =
        with(catenaryDoc(), "/sections/0/supports/intermediate/a~0b~1c", Json::parse(R"({"type": "fixed"})"));
    EXPECT_TRUE(
        failsWith(doc, "/sections/0/supports/intermediate/a~0b~1c", "no wire 'a~b/c' in section 'S'"));
}

// ------------------------------------------------------------------------------------------------
// Integrators

TEST(ModelIO, IntegratorShorthands) {
    const auto integratorOf = [](const Json& value) {
        return parseModel(with(minimal(), "/dynamics/integrator", value).dump()).dynamics.integrator;
    };
    const IntegratorSpec trapezoidal = integratorOf("trapezoidal");
    EXPECT_EQ(trapezoidal.name, "trapezoidal");
    EXPECT_EQ(trapezoidal.beta, 0.25);
    EXPECT_EQ(trapezoidal.gamma, 0.5);
    EXPECT_EQ(trapezoidal.alphaM, 0.0);
    EXPECT_EQ(trapezoidal.alphaF, 0.0);
    EXPECT_FALSE(trapezoidal.rhoInf.has_value());

    const IntegratorSpec dissipative = integratorOf("newmark-0.3025-0.6");
    EXPECT_EQ(dissipative.name, "newmark-0.3025-0.6");
    EXPECT_EQ(dissipative.beta, 0.3025);
    EXPECT_EQ(dissipative.gamma, 0.6);
    EXPECT_EQ(dissipative.alphaM, 0.0);

    const IntegratorSpec alias = integratorOf("newmark-dissipative");
    EXPECT_EQ(alias.name, "newmark-dissipative");
    EXPECT_EQ(alias.beta, 0.3025);
    EXPECT_EQ(alias.gamma, 0.6);

    const IntegratorSpec alpha = integratorOf("generalized-alpha-0.1");
    EXPECT_EQ(alpha.name, "generalized-alpha-0.1");
    ASSERT_TRUE(alpha.rhoInf.has_value());
    EXPECT_EQ(*alpha.rhoInf, 0.1);
    const IntegratorSpec reference = generalizedAlphaIntegrator(0.1);
    EXPECT_EQ(alpha.alphaM, reference.alphaM);
    EXPECT_EQ(alpha.alphaF, reference.alphaF);
    EXPECT_EQ(alpha.beta, reference.beta);
    EXPECT_EQ(alpha.gamma, reference.gamma);
}

TEST(ModelIO, IntegratorObjects) {
    const auto integratorOf = [](const char* value) {
        return parseModel(with(minimal(), "/dynamics/integrator", Json::parse(value)).dump())
            .dynamics.integrator;
    };
    const IntegratorSpec newmark = integratorOf(R"({"scheme": "newmark", "beta": 0.3, "gamma": 0.55})");
    EXPECT_EQ(newmark.beta, 0.3);
    EXPECT_EQ(newmark.gamma, 0.55);
    EXPECT_EQ(newmark.alphaM, 0.0);
    EXPECT_FALSE(newmark.rhoInf.has_value());

    const IntegratorSpec alpha = integratorOf(R"({"scheme": "generalized-alpha", "rho_inf": 0.6})");
    const IntegratorSpec reference = generalizedAlphaIntegrator(0.6);
    EXPECT_EQ(alpha.rhoInf, 0.6);
    EXPECT_EQ(alpha.alphaM, reference.alphaM);
    EXPECT_EQ(alpha.alphaF, reference.alphaF);
    EXPECT_EQ(alpha.gamma, reference.gamma);
}

TEST(ModelIO, IntegratorErrors) {
    const auto doc = [](const Json& value) { return with(minimal(), "/dynamics/integrator", value); };
    EXPECT_TRUE(failsWith(doc("euler"), "/dynamics/integrator", "unknown integrator 'euler'"));
    EXPECT_TRUE(failsWith(doc("euler"), "/dynamics/integrator", "'trapezoidal'"));
    EXPECT_TRUE(failsWith(doc(3), "/dynamics/integrator", "expected an integrator name or an object"));
    EXPECT_TRUE(
        failsWith(doc(Json::parse(R"({"beta": 0.25})")), "/dynamics/integrator", "missing key 'scheme'"));
    EXPECT_TRUE(failsWith(doc(Json::parse(R"({"scheme": "euler"})")), "/dynamics/integrator/scheme",
                          "unknown value 'euler' (expected 'newmark' or 'generalized-alpha')"));
    EXPECT_TRUE(failsWith(doc(Json::parse(R"({"scheme": "newmark", "beta": 0.25})")), "/dynamics/integrator",
                          "missing key 'gamma'"));
    EXPECT_TRUE(failsWith(doc(Json::parse(R"({"scheme": "newmark", "beta": -0.1, "gamma": 0.5})")),
                          "/dynamics/integrator/beta", "must be >= 0 (got -0.1)"));
    EXPECT_TRUE(failsWith(doc(Json::parse(R"({"scheme": "newmark", "beta": 0.25, "gamma": 0.4})")),
                          "/dynamics/integrator/gamma", "must be >= 0.5 (got 0.4)"));
    EXPECT_TRUE(
        failsWith(doc(Json::parse(R"({"scheme": "newmark", "beta": 0.25, "gamma": 0.5, "rho_inf": 1})")),
                  "/dynamics/integrator/rho_inf", "not allowed for integrator scheme 'newmark'"));
    EXPECT_TRUE(failsWith(doc(Json::parse(R"({"scheme": "generalized-alpha", "rho_inf": 1.5})")),
                          "/dynamics/integrator/rho_inf", "must be in [0, 1] (got 1.5)"));
    EXPECT_TRUE(failsWith(doc(Json::parse(R"({"scheme": "generalized-alpha"})")), "/dynamics/integrator",
                          "missing key 'rho_inf'"));
}

// ------------------------------------------------------------------------------------------------
// Frame rate, support height offsets, pantograph models, train and analysis

TEST(ModelIO, ProjectTitleBlockRoundTrips) {
    const Json project = {{"name", "Upgrade A–B"}, {"line", "Line 42, km 10.2–16.8"}, {"revision", "C"},
                          {"author", "J. Smith"}, {"date", "2026-12-16"}};
    const Model m = parseModel(with(minimal(), "/project", project).dump());
    EXPECT_EQ(m.project.name, "Upgrade A–B");
    EXPECT_EQ(m.project.line, "Line 42, km 10.2–16.8");
    EXPECT_EQ(m.project.revision, "C");
    EXPECT_EQ(m.project.author, "J. Smith");
    EXPECT_EQ(m.project.date, "2026-12-16");
    expectRoundTrip(with(minimal(), "/project", project).dump());
    EXPECT_EQ(Json::parse(serializeModel(m))["project"], project);
    // partly given: only the given keys are written; none given: no object
    const Model partial = parseModel(with(minimal(), "/project", Json{{"revision", "A"}}).dump());
    EXPECT_EQ(partial.project.name, "");
    EXPECT_EQ(Json::parse(serializeModel(partial))["project"], (Json{{"revision", "A"}}));
    expectRoundTrip(with(minimal(), "/project", Json{{"revision", "A"}}).dump());
    EXPECT_FALSE(Json::parse(serializeModel(parseModel(kMinimal))).contains("project"));
    EXPECT_TRUE(parseModel(with(minimal(), "/project", Json::object()).dump()).project.empty());
    // errors name the key
    EXPECT_EQ(errorOf(with(minimal(), "/project", Json{{"revison", "A"}})),
              "/project/revison: unknown key (expected name, line, revision, author or date)");
    EXPECT_EQ(errorOf(with(minimal(), "/project", Json{{"revision", 3}})),
              "/project/revision: expected a string (got a number)");
    EXPECT_EQ(errorOf(with(minimal(), "/project", "Upgrade")), "/project: expected an object (got a string)");
}

TEST(ModelIOTrain, FrameRateAndSupportHeightOffsets) {
    Json doc = with(catenaryDoc(), "/dynamics/frame_rate_Hz", 25);
    doc = with(doc, "/sections/0/wires/1/support_height_offsets_m", {0, 0, 0.1, -0.2, 5});
    const Model m = parseModel(doc.dump());
    EXPECT_EQ(m.dynamics.frameRate, 25.0);
    EXPECT_EQ(m.sections[0].wires[1].supportHeightOffsets, (std::vector<double>{0, 0, 0.1, -0.2, 5}));
    EXPECT_TRUE(m.sections[0].wires[0].supportHeightOffsets.empty());
    EXPECT_EQ(parseModel(with(minimal(), "/dynamics/frame_rate_Hz", 0).dump()).dynamics.frameRate, 0.0);
    // fewer entries than supports: the rest are 0
    EXPECT_NO_THROW(
        parseModel(with(catenaryDoc(), "/sections/0/wires/1/support_height_offsets_m", {0.3}).dump()));
}

TEST(ModelIOTrain, ParsesPantographsTrainAndAnalysis) {
    const Model m = parseModel(trainDoc().dump());
    ASSERT_EQ(m.pantographModels.size(), 2u);
    const PantographModel& p = m.pantographModels[0];
    EXPECT_EQ(p.name, "P2");
    ASSERT_EQ(p.stages.size(), 2u);
    EXPECT_EQ(p.stages[0].mass, 7.2);
    EXPECT_EQ(p.stages[0].stiffness, 4200.0);
    EXPECT_EQ(p.stages[0].damping, 10.0);
    EXPECT_EQ(p.stages[0].friction, 0.0);
    EXPECT_EQ(p.stages[0].liftCoefficient, 0.0);
    EXPECT_EQ(p.stages[1].mass, 15.0);
    EXPECT_EQ(p.stages[1].friction, 2.0);
    EXPECT_EQ(p.stages[1].liftCoefficient, 0.001);
    EXPECT_EQ(p.staticForce, 120.0);
    ASSERT_EQ(p.liftTable.size(), 3u);
    EXPECT_EQ(p.liftTable[0].speed, 0.0);
    EXPECT_EQ(p.liftTable[1].speed, 250.0 / 3.6) << "km/h in the file, m/s in memory";
    EXPECT_NEAR(p.liftTable[2].speed, 88.888888888889, 1e-9);
    EXPECT_EQ(p.liftTable[1].force, 30.5);
    EXPECT_EQ(p.contactStiffness, 50000.0);
    EXPECT_EQ(p.headHalfWidth, 0.8);
    EXPECT_EQ(p.frictionSmoothing, 0.01);
    const PantographModel& unused = m.pantographModels[1];
    EXPECT_EQ(unused.stages[0].stiffness, 0.0);
    EXPECT_EQ(unused.staticForce, 0.0);
    EXPECT_TRUE(unused.liftTable.empty());
    EXPECT_EQ(unused.contactStiffness, 80000.0);
    EXPECT_EQ(unused.headHalfWidth, 0.6);
    EXPECT_EQ(unused.frictionSmoothing, 0.02);

    EXPECT_NEAR(m.train.speed, 69.444444444444, 1e-9);
    EXPECT_EQ(m.train.start, 100.0) << "the train starts at the smallest section start by default";
    ASSERT_EQ(m.train.pantographs.size(), 2u);
    EXPECT_EQ(m.train.pantographs[0].name, "lead");
    EXPECT_EQ(m.train.pantographs[0].model, "P2");
    EXPECT_EQ(m.train.pantographs[0].offset, 0.0);
    EXPECT_EQ(m.train.pantographs[1].offset, -100.0);

    EXPECT_EQ(m.analysis.from, 160.0);
    EXPECT_EQ(m.analysis.to, 280.0);
    EXPECT_EQ(m.analysis.sampleRate, 200.0);
    EXPECT_EQ(m.analysis.filters.size(), 3u);
}

TEST(ModelIOTrain, TrainStartDefaultsToTheSmallestSectionStart) {
    Json doc = trainDoc();
    Json second = minimal()["sections"][0];
    second["name"] = "T";
    second["start_m"] = -40;
    second["wires"][0]["name"] = "CW9";
    doc["sections"].push_back(second);
    EXPECT_EQ(parseModel(doc.dump()).train.start, -40.0);
    EXPECT_EQ(parseModel(with(doc, "/train/start_m", 12.5).dump()).train.start, 12.5);
    EXPECT_EQ(parseModel(with(doc, "/train/speed_km_h", 0).dump()).train.speed, 0.0);
}

TEST(ModelIOTrain, ExplicitFiltersReplaceTheDefaults) {
    const Json doc =
        with(trainDoc(), "/analysis", Json::parse(R"({"sample_rate_Hz": 900, "histogram_bin_N": 5,
                              "filters": [{"high_Hz": 400}, {"low_Hz": 2, "high_Hz": 30}]})"));
    const Model m = parseModel(doc.dump());
    EXPECT_FALSE(m.analysis.from.has_value());
    EXPECT_FALSE(m.analysis.to.has_value());
    EXPECT_EQ(m.analysis.sampleRate, 900.0);
    EXPECT_EQ(m.analysis.histogramBin, 5.0);
    ASSERT_EQ(m.analysis.filters.size(), 2u);
    EXPECT_EQ(m.analysis.filters[0].low, 0.0);
    EXPECT_EQ(m.analysis.filters[0].high, 400.0);
    EXPECT_EQ(m.analysis.filters[1].low, 2.0);
    EXPECT_EQ(parseModel(with(doc, "/analysis/filters", Json::array()).dump()).analysis.filters.size(), 0u);
    // one end of the section alone is fine
    EXPECT_EQ(parseModel(with(minimal(), "/analysis/to_m", 30).dump()).analysis.to, 30.0);
}

TEST(ModelIOTrain, UnknownKeysGetAHint) {
    // A missing unit suffix and a typo point to the key meant.
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/speed", 300), "/train/speed", "did you mean 'speed_km_h'?"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/sped_km_h", 300), "/train/sped_km_h", "did you mean 'speed_km_h'?"));
    // Nothing close: the keys allowed there.
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/colour", 1), "/train/colour", "(allowed here: "));
}

TEST(ModelIOTrain, KeysAndTypes) {
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/colour", 1), "/train/colour", "unknown key"));
    EXPECT_TRUE(
        failsWith(with(trainDoc(), "/train/speed_m_per_s", 70), "/train/speed_m_per_s", "unknown key"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/pantographs/0/x_m", 1), "/train/pantographs/0/x_m",
                          "unknown key"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models/0/mass_kg", 1), "/pantograph_models/0/mass_kg",
                          "unknown key"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models/0/stages/1/name", "frame"),
                          "/pantograph_models/0/stages/1/name", "unknown key"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models/0/lift_table/0/speed_m_per_s", 1),
                          "/pantograph_models/0/lift_table/0/speed_m_per_s", "unknown key"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/analysis/window_s", 1), "/analysis/window_s", "unknown key"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/analysis/filters/0/order", 2), "/analysis/filters/0/order",
                          "unknown key"));

    EXPECT_TRUE(
        failsWith(with(trainDoc(), "/train", Json::array()), "/train", "expected an object (got an array)"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/speed_km_h", "250"), "/train/speed_km_h",
                          "expected a number (got a string)"));
    EXPECT_TRUE(
        failsWith(with(trainDoc(), "/train/start_m", nullptr), "/train/start_m", "expected a number"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/pantographs", Json::object()), "/train/pantographs",
                          "expected an array (got an object)"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/pantographs/0/model", 1), "/train/pantographs/0/model",
                          "expected a string (got a number)"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/pantographs/1/offset_m", "-100"),
                          "/train/pantographs/1/offset_m", "expected a number"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models", Json::object()), "/pantograph_models",
                          "expected an array"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models/0/name", false), "/pantograph_models/0/name",
                          "expected a string (got a boolean)"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models/0/stages", Json::object()),
                          "/pantograph_models/0/stages", "expected an array"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models/0/stages/0", 7.2),
                          "/pantograph_models/0/stages/0", "expected an object (got a number)"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models/0/lift_table/1/force_N", "30"),
                          "/pantograph_models/0/lift_table/1/force_N", "expected a number"));
    EXPECT_TRUE(
        failsWith(with(trainDoc(), "/analysis", 1), "/analysis", "expected an object (got a number)"));
    EXPECT_TRUE(
        failsWith(with(trainDoc(), "/analysis/from_m", "240"), "/analysis/from_m", "expected a number"));
    EXPECT_TRUE(
        failsWith(with(trainDoc(), "/analysis/filters", 20), "/analysis/filters", "expected an array"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/dynamics/frame_rate_Hz", true), "/dynamics/frame_rate_Hz",
                          "expected a number (got a boolean)"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/sections/0/wires/1/support_height_offsets_m", 0.3),
                          "/sections/0/wires/1/support_height_offsets_m", "expected an array"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/sections/0/wires/1/support_height_offsets_m", {0, "0.3"}),
                          "/sections/0/wires/1/support_height_offsets_m/1",
                          "expected a number (got a string)"));
}

TEST(ModelIOTrain, MissingKeys) {
    EXPECT_TRUE(failsWith(without(trainDoc(), "/train/speed_km_h"), "/train", "missing key 'speed_km_h'"));
    EXPECT_TRUE(failsWith(without(trainDoc(), "/train/pantographs"), "/train", "missing key 'pantographs'"));
    EXPECT_TRUE(failsWith(without(trainDoc(), "/train/pantographs/0/name"), "/train/pantographs/0",
                          "missing key 'name'"));
    EXPECT_TRUE(failsWith(without(trainDoc(), "/train/pantographs/0/model"), "/train/pantographs/0",
                          "missing key 'model'"));
    for (const char* key : {"name", "stages", "static_force_N"}) {
        EXPECT_TRUE(failsWith(without(trainDoc(), std::string("/pantograph_models/0/") + key),
                              "/pantograph_models/0", std::string("missing key '") + key + "'"));
    }
    for (const char* key : {"mass_kg", "stiffness_N_per_m"}) {
        EXPECT_TRUE(failsWith(without(trainDoc(), std::string("/pantograph_models/0/stages/1/") + key),
                              "/pantograph_models/0/stages/1", std::string("missing key '") + key + "'"));
    }
    for (const char* key : {"speed_km_h", "force_N"}) {
        EXPECT_TRUE(failsWith(without(trainDoc(), std::string("/pantograph_models/0/lift_table/2/") + key),
                              "/pantograph_models/0/lift_table/2", std::string("missing key '") + key + "'"));
    }
    EXPECT_TRUE(failsWith(with(trainDoc(), "/analysis/filters", Json::parse(R"([{"low_Hz": 1}])")),
                          "/analysis/filters/0", "missing key 'high_Hz'"));
}

TEST(ModelIOTrain, ValuesOutOfRange) {
    struct Case {
        const char* pointer;
        Json value;
        const char* problem;
    };
    const Case cases[] = {
        {"/dynamics/frame_rate_Hz", -1, "must be in [0, 1000] (got -1)"},
        {"/sections/0/wires/1/support_height_offsets_m/0", 5.5, "must be in [-5, 5] (got 5.5)"},
        {"/sections/0/wires/1/support_height_offsets_m/0", -5.01, "must be in [-5, 5] (got -5.01)"},
        {"/pantograph_models/0/stages/0/mass_kg", 0, "must be in [0.001, 1000] (got 0)"},
        {"/pantograph_models/0/stages/0/stiffness_N_per_m", -1, "must be in [0, 1e+08] (got -1)"},
        {"/pantograph_models/0/stages/0/damping_Ns_per_m", -10, "must be in [0, 1e+06] (got -10)"},
        {"/pantograph_models/0/stages/1/friction_N", -2, "must be in [0, 10000] (got -2)"},
        {"/pantograph_models/0/static_force_N", -120, "must be in [0, 10000] (got -120)"},
        {"/pantograph_models/0/contact_stiffness_N_per_m", 0, "must be in [1, 1e+09] (got 0)"},
        {"/pantograph_models/0/head_half_width_m", -0.8, "must be in [0.001, 5] (got -0.8)"},
        {"/pantograph_models/0/friction_smoothing_m_per_s", 0, "must be in [1e-06, 10] (got 0)"},
        {"/pantograph_models/0/lift_table/0/speed_km_h", -1, "must be in [0, 1000] (got -1)"},
        {"/train/speed_km_h", -250, "must be in [0, 1000] (got -250)"},
        {"/analysis/sample_rate_Hz", 0, "must be in [0.001, 1e+06] (got 0)"},
        {"/analysis/histogram_bin_N", -10, "must be in [0.001, 1e+05] (got -10)"},
        {"/analysis/filters/1/low_Hz", -1, "must be in [0, 1e+05] (got -1)"},
        {"/analysis/filters/1/high_Hz", 0, "must be greater than low_Hz = 0 (got 0)"},
    };
    Json doc = trainDoc();
    doc["sections"][0]["wires"][1]["support_height_offsets_m"] = {0.3};
    doc["analysis"]["filters"] = Json::parse(R"([{"high_Hz": 20}, {"low_Hz": 0, "high_Hz": 5}])");
    for (const Case& c : cases) {
        EXPECT_TRUE(failsWith(with(doc, c.pointer, c.value), c.pointer, c.problem)) << c.pointer;
    }
    // the lift coefficient may be negative (downforce)
    EXPECT_NO_THROW(
        parseModel(with(doc, "/pantograph_models/0/stages/1/lift_coefficient_Ns2_per_m2", -0.01).dump()));
}

TEST(ModelIOTrain, NamesAndReferences) {
    EXPECT_EQ(errorOf(with(trainDoc(), "/train/pantographs/1/model", "DSA")),
              "/train/pantographs/1/model: no pantograph model named 'DSA' (the names are those of "
              "pantograph_models)");
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/pantographs/0/model", "unused2"),
                          "/train/pantographs/0/model", "no pantograph model named 'unused2'"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models", Json::array()), "/train/pantographs/0/model",
                          "no pantograph model named 'P2'"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models/1/name", "P2"), "/pantograph_models/1/name",
                          "duplicate pantograph model name 'P2' (also /pantograph_models/0)"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models/0/name", ""), "/pantograph_models/0/name",
                          "must not be empty"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/pantographs/1/name", "lead"), "/train/pantographs/1/name",
                          "duplicate pantograph name 'lead' (also /train/pantographs/0)"));
    EXPECT_TRUE(failsWith(with(trainDoc(), "/train/pantographs/0/name", ""), "/train/pantographs/0/name",
                          "must not be empty"));
    // pantograph and probe names are separate
    EXPECT_NO_THROW(parseModel(with(trainDoc(), "/train/pantographs/0/name", "p").dump()));
    // models need no train
    EXPECT_NO_THROW(parseModel(without(trainDoc(), "/train").dump()));
}

TEST(ModelIOTrain, EmptyLists) {
    EXPECT_EQ(errorOf(with(trainDoc(), "/train/pantographs", Json::array())),
              "/train/pantographs: needs at least one pantograph");
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models/1/stages", Json::array()),
                          "/pantograph_models/1/stages", "needs at least one stage"));
}

TEST(ModelIOTrain, LiftTableSpeedsIncreaseStrictly) {
    const Json table = Json::parse(R"([{"speed_km_h": 0, "force_N": 0}, {"speed_km_h": 250, "force_N": 30},
        {"speed_km_h": 200, "force_N": 20}])");
    EXPECT_EQ(
        errorOf(with(trainDoc(), "/pantograph_models/0/lift_table", table)),
        "/pantograph_models/0/lift_table/2/speed_km_h: speeds must increase strictly (got 200 km/h after "
        "250 km/h)");
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantograph_models/0/lift_table/1/speed_km_h", 0),
                          "/pantograph_models/0/lift_table/1/speed_km_h", "(got 0 km/h after 0 km/h)"));
    EXPECT_NO_THROW(parseModel(with(trainDoc(), "/pantograph_models/0/lift_table",
                                    Json::parse(R"([{"speed_km_h": 300, "force_N": -5}])"))
                                   .dump()));
}

TEST(ModelIOTrain, AnalysisSectionAndFilters) {
    EXPECT_EQ(errorOf(with(trainDoc(), "/analysis/to_m", 160)),
              "/analysis/to_m: must be greater than from_m = 160 (got 160)");
    EXPECT_TRUE(failsWith(with(trainDoc(), "/analysis/to_m", 100), "/analysis/to_m", "(got 100)"));
    EXPECT_EQ(
        errorOf(with(trainDoc(), "/analysis/filters", Json::parse(R"([{"high_Hz": 120}])"))),
        "/analysis/filters/0/high_Hz: must be below 100 Hz, the Nyquist frequency of sample_rate_Hz = 200 "
        "(got 120)");
    EXPECT_TRUE(failsWith(with(trainDoc(), "/analysis/filters", Json::parse(R"([{"high_Hz": 100}])")),
                          "/analysis/filters/0/high_Hz", "must be below 100 Hz"));
    // the default 0-20 Hz band needs a sample rate above 40 Hz
    EXPECT_TRUE(failsWith(with(trainDoc(), "/analysis/sample_rate_Hz", 40), "/analysis/filters/0/high_Hz",
                          "must be below 20 Hz, the Nyquist frequency of sample_rate_Hz = 40 (got 20)"));
    EXPECT_NO_THROW(parseModel(with(trainDoc(), "/analysis/sample_rate_Hz", 41).dump()));
    EXPECT_TRUE(
        failsWith(with(trainDoc(), "/analysis/filters", Json::parse(R"([{"low_Hz": 5, "high_Hz": 5}])")),
                  "/analysis/filters/0/high_Hz", "must be greater than low_Hz = 5 (got 5)"));
    EXPECT_TRUE(
        failsWith(with(trainDoc(), "/analysis/filters", Json::parse(R"([{"low_Hz": 30, "high_Hz": 20}])")),
                  "/analysis/filters/0/high_Hz", "must be greater than low_Hz = 30 (got 20)"));
}

TEST(ModelIOTrain, SupportHeightOffsetsAtMostOnePerSupport) {
    // 4 spans: 5 supports
    EXPECT_NO_THROW(parseModel(
        with(catenaryDoc(), "/sections/0/wires/1/support_height_offsets_m", {0, 0, 0, 0, 0.4}).dump()));
    EXPECT_EQ(
        errorOf(with(catenaryDoc(), "/sections/0/wires/1/support_height_offsets_m", {0, 0, 0, 0, 0.4, 0})),
        "/sections/0/wires/1/support_height_offsets_m: at most 5 entries, one per support of section 'S' "
        "(got 6)");
}

TEST(ModelIOTrain, TrainNeedsAContactWire) {
    // Every section needs a contact wire, so a model with a train and no contact wire is
    // rejected at its section.
    Json doc = with(trainDoc(), "/sections/0/wires/1/role", "auxiliary");
    EXPECT_TRUE(failsWith(doc, "/sections/0/wires", "needs a contact wire"));
    Model m = parseModel(trainDoc().dump());
    m.sections[0].wires[1].role = WireRole::Auxiliary;
    EXPECT_TRUE(validateFailsWith(m, "/sections/0/wires", "needs a contact wire"));
}

TEST(ModelIOTrain, KilometresPerHourRoundTripExactly) {
    // every speed given in km/h comes back exactly, written as the shortest decimal
    for (int tenths = 0; tenths <= 5000; ++tenths) {
        const double kmh = tenths / 10.0;
        const Model m = parseModel(with(trainDoc(), "/train/speed_km_h", kmh).dump());
        ASSERT_EQ(m.train.speed, kmh / 3.6);
        const Json written = Json::parse(serializeModel(m));
        ASSERT_EQ(written["train"]["speed_km_h"].get<double>(), kmh) << kmh;
        ASSERT_EQ(parseModel(written.dump()).train.speed, m.train.speed) << kmh;
    }
    for (const double kmh :
         {1e-9, 0.1 + 0.2, 123.456789012345, 299.99999999999994, 999.9999999999999, 5e-324}) {
        const Model m = parseModel(with(trainDoc(), "/train/speed_km_h", kmh).dump());
        EXPECT_EQ(parseModel(serializeModel(m)).train.speed, m.train.speed) << kmh;
    }
    // a speed set in memory in m/s comes back to within a rounding error
    Model m = parseModel(trainDoc().dump());
    for (const double speed : {83.3, 69.44, 1.0 / 3.0, 88.88888888888889, 1e-7}) {
        m.train.speed = speed;
        m.pantographModels[0].liftTable[1].speed = speed;
        m.pantographModels[0].liftTable[2].speed = 2 * speed;
        const Model back = parseModel(serializeModel(m));
        EXPECT_NEAR(back.train.speed, speed, 1e-15 * speed) << speed;
        EXPECT_NEAR(back.pantographModels[0].liftTable[2].speed, 2 * speed, 2e-15 * speed) << speed;
    }
}

// ------------------------------------------------------------------------------------------------
// Errors: syntax and document level

TEST(ModelIOErrors, SyntaxErrorNamesThePosition) {
    EXPECT_TRUE(failsWith(std::string("{\"format\": \"catenary-studio-model\",\n  \"version\" 1}"), "",
                          "invalid JSON: parse error at line 2, column"));
    EXPECT_TRUE(failsWith(std::string("{\"format\": "), "", "(byte "));
    EXPECT_TRUE(failsWith(std::string(""), "", "invalid JSON"));
    EXPECT_TRUE(failsWith(std::string(kMinimal) + "x", "", "invalid JSON"));
    EXPECT_TRUE(
        failsWith(std::string("{\"a\": 1e999}"), "/a", "number 1e999 at line 1, column 7 is too large"));
    EXPECT_TRUE(failsWith(std::string("{\"a\": NaN}"), "", "invalid JSON"));
    EXPECT_TRUE(failsWith(std::string("{\"a\": \"\xff\"}"), "", "invalid JSON"));
}

TEST(ModelIOErrors, DuplicateKey) {
    std::string text = kMinimal;
    text.replace(text.find("\"name\": \"S\","), 12, "\"name\": \"S\", \"name\": \"T\",");
    EXPECT_TRUE(failsWith(text, "/sections/0/name", "duplicate key"));
}

TEST(ModelIOErrors, TooDeeplyNested) {
    const std::string deep = std::string(100, '[') + std::string(100, ']');
    try {
        parseModel("{\"description\": " + deep + "}");
        ADD_FAILURE() << "no exception";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.path().rfind("/description/0/0/0/", 0), 0u) << e.path();
        EXPECT_NE(e.problem().find("nested deeper than 64 levels"), std::string::npos) << e.problem();
    }
}

TEST(ModelIOErrors, DocumentMustBeAnObject) {
    EXPECT_TRUE(failsWith(std::string("[]"), "", "expected an object (got an array)"));
    EXPECT_TRUE(failsWith(std::string("42"), "", "expected an object (got a number)"));
}

TEST(ModelIOErrors, FormatAndVersion) {
    EXPECT_TRUE(failsWith(without(minimal(), "/format"), "", "missing key 'format'"));
    EXPECT_TRUE(failsWith(with(minimal(), "/format", "other"), "/format",
                          "unknown format 'other' (expected 'catenary-studio-model')"));
    EXPECT_TRUE(failsWith(without(minimal(), "/version"), "", "missing key 'version'"));
    EXPECT_EQ(errorOf(with(minimal(), "/version", 2)),
              "/version: unsupported format version 2 (this program reads 1)");
    EXPECT_TRUE(
        failsWith(with(minimal(), "/version", "1"), "/version", "expected an integer (got a string)"));
    EXPECT_TRUE(failsWith(with(minimal(), "/version", 1.5), "/version", "expected an integer (got 1.5)"));
    EXPECT_TRUE(failsWith(with(minimal(), "/version", 1e12), "/version", "integer out of range"));
    // the version is checked before the keys: a newer file is named as such
    Json newer = with(minimal(), "/version", 2);
    newer["future_key"] = 1;
    EXPECT_TRUE(failsWith(newer, "/version", "unsupported format version 2"));
}

TEST(ModelIOErrors, Pantographs) {
    EXPECT_EQ(errorOf(with(minimal(), "/pantographs", Json::array())),
              "/pantographs: pantographs belong in train.pantographs (models in pantograph_models)");
    // also when the rest of the pantograph data is right
    EXPECT_TRUE(failsWith(with(trainDoc(), "/pantographs", trainDoc()["train"]["pantographs"]),
                          "/pantographs", "pantographs belong in train.pantographs"));
}

TEST(ModelIOErrors, UnknownKeys) {
    EXPECT_TRUE(failsWith(with(minimal(), "/colour", "red"), "/colour", "unknown key"));
    EXPECT_EQ(errorOf(with(minimal(), "/sections/0/wires/0/colour", "red")),
              "/sections/0/wires/0/colour: unknown key (allowed here: name, role, tensioning, stagger_m, "
              "support_height_offsets_m, stitch_supports, tension_N, mass_kg_per_m, EA_N, EI_Nm2, height_m, "
              "presag_m, viscous_damping_per_s, stitch_length_m)");
    EXPECT_TRUE(failsWith(with(minimal(), "/statics/tolerance", 1), "/statics/tolerance", "unknown key"));
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/spans/0/width_m", 1), "/sections/0/spans/0/width_m",
                          "unknown key"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/EI_Nm2", 1),
                          "/sections/0/droppers/0/EI_Nm2", "unknown key"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/supports/middle", Json::object()),
                          "/sections/0/supports/middle", "unknown key"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/snapshots/every_s", 1), "/snapshots/every_s", "unknown key"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/probes/0/y_m", 1), "/probes/0/y_m", "unknown key"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/loads/0/colour", 1), "/loads/0/colour", "unknown key"));
}

TEST(ModelIOErrors, MissingRequiredKeys) {
    EXPECT_TRUE(failsWith(without(minimal(), "/name"), "", "missing key 'name'"));
    EXPECT_TRUE(failsWith(without(minimal(), "/sections"), "", "missing key 'sections'"));
    EXPECT_TRUE(failsWith(without(minimal(), "/sections/0/name"), "/sections/0", "missing key 'name'"));
    EXPECT_TRUE(failsWith(without(minimal(), "/sections/0/spans"), "/sections/0", "missing key 'spans'"));
    EXPECT_TRUE(failsWith(without(minimal(), "/sections/0/wires"), "/sections/0", "missing key 'wires'"));
    EXPECT_TRUE(failsWith(without(minimal(), "/sections/0/spans/0/length_m"), "/sections/0/spans/0",
                          "missing key 'length_m'"));
    for (const char* key : {"name", "role", "tension_N", "mass_kg_per_m", "EA_N"}) {
        EXPECT_TRUE(failsWith(without(minimal(), std::string("/sections/0/wires/0/") + key),
                              "/sections/0/wires/0", std::string("missing key '") + key + "'"));
    }
    EXPECT_EQ(errorOf(without(catenaryDoc(), "/sections/0/wires/1/mass_kg_per_m")),
              "/sections/0/wires/1: missing key 'mass_kg_per_m'");
    for (const char* key : {"upper_wire", "lower_wire", "positions_m", "EA_N"}) {
        EXPECT_TRUE(failsWith(without(catenaryDoc(), std::string("/sections/0/droppers/0/") + key),
                              "/sections/0/droppers/0", std::string("missing key '") + key + "'"));
    }
    EXPECT_TRUE(failsWith(without(catenaryDoc(), "/sections/0/supports/intermediate/MW/stiffness_N_per_m"),
                          "/sections/0/supports/intermediate/MW", "missing key 'stiffness_N_per_m'"));
    EXPECT_TRUE(failsWith(without(catenaryDoc(), "/sections/0/supports/ends/type"),
                          "/sections/0/supports/ends", "missing key 'type'"));
    EXPECT_TRUE(failsWith(without(catenaryDoc(), "/loads/0/speed_m_per_s"), "/loads/0",
                          "missing key 'speed_m_per_s'"));
    EXPECT_TRUE(failsWith(without(catenaryDoc(), "/loads/0/force_N"), "/loads/0", "missing key 'force_N'"));
    EXPECT_TRUE(failsWith(without(catenaryDoc(), "/loads/0/wire"), "/loads/0", "missing key 'wire'"));
    EXPECT_TRUE(failsWith(without(catenaryDoc(), "/loads/0/type"), "/loads/0", "missing key 'type'"));
    EXPECT_TRUE(failsWith(without(catenaryDoc(), "/probes/0/x_m"), "/probes/0", "missing key 'x_m'"));
    const Json staticLoad = with(catenaryDoc(), "/loads/0", Json::parse(R"({"type": "static-point",
        "wire": "CW", "force_N": 1})"));
    EXPECT_TRUE(failsWith(staticLoad, "/loads/0", "missing key 'x_m'"));
    const Json impulse = with(catenaryDoc(), "/loads/0", Json::parse(R"({"type": "impulse",
        "wire": "CW", "x_m": 150})"));
    EXPECT_TRUE(failsWith(impulse, "/loads/0", "missing key 'impulse_Ns'"));
}

TEST(ModelIOErrors, WrongTypes) {
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/wires/0/tension_N", "20000"),
                          "/sections/0/wires/0/tension_N", "expected a number (got a string)"));
    EXPECT_TRUE(
        failsWith(with(minimal(), "/gravity_m_per_s2", "NaN"), "/gravity_m_per_s2", "expected a number"));
    EXPECT_TRUE(failsWith(with(minimal(), "/gravity_m_per_s2", nullptr), "/gravity_m_per_s2",
                          "expected a number (got null)"));
    EXPECT_TRUE(failsWith(with(minimal(), "/name", 3), "/name", "expected a string (got a number)"));
    EXPECT_TRUE(failsWith(with(minimal(), "/description", false), "/description", "expected a string"));
    EXPECT_TRUE(failsWith(with(minimal(), "/sections", Json::object()), "/sections",
                          "expected an array (got an object)"));
    EXPECT_TRUE(
        failsWith(with(minimal(), "/sections/0", "S"), "/sections/0", "expected an object (got a string)"));
    EXPECT_TRUE(failsWith(with(minimal(), "/statics/form_finding", 1), "/statics/form_finding",
                          "expected true or false (got a number)"));
    EXPECT_TRUE(failsWith(with(minimal(), "/dynamics/enabled", "yes"), "/dynamics/enabled",
                          "expected true or false"));
    EXPECT_TRUE(failsWith(with(minimal(), "/statics/max_iterations", 2.5), "/statics/max_iterations",
                          "expected an integer (got 2.5)"));
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/spans/0/count", "2"), "/sections/0/spans/0/count",
                          "expected an integer"));
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/wires/0/stagger_m", 0.2),
                          "/sections/0/wires/0/stagger_m", "expected an array"));
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/wires/0/stagger_m", {0.2, "x"}),
                          "/sections/0/wires/0/stagger_m/1", "expected a number"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/spans", {0.5}),
                          "/sections/0/droppers/0/spans/0", "expected an integer (got 0.5)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/supports/intermediate", Json::array()),
                          "/sections/0/supports/intermediate", "expected an object"));
    EXPECT_TRUE(
        failsWith(with(catenaryDoc(), "/snapshots/wires", {1}), "/snapshots/wires/0", "expected a string"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/snapshots/times_s", {"0.1"}), "/snapshots/times_s/0",
                          "expected a number"));
}

TEST(ModelIOErrors, ValuesOutOfRange) {
    EXPECT_EQ(errorOf(with(catenaryDoc(), "/sections/0/wires/1/tension_N", -5)),
              "/sections/0/wires/1/tension_N: must be in [1, 1e+06] (got -5)");
    struct Case {
        const char* pointer;
        Json value;
        const char* problem;
    };
    const Case cases[] = {
        {"/gravity_m_per_s2", -9.81, "must be in [0, 100] (got -9.81)"},
        {"/sections/0/wires/0/tension_N", 0, "must be in [1, 1e+06] (got 0)"},
        {"/sections/0/wires/0/mass_kg_per_m", 0, "must be in [0.001, 100] (got 0)"},
        {"/sections/0/wires/0/EA_N", -1e300, "must be in [1000, 1e+10] (got -1e+300)"},
        {"/sections/0/wires/0/EI_Nm2", -1, "must be in [0, 1e+06] (got -1)"},
        {"/sections/0/wires/0/height_m", 0, "must be in [0.1, 30] (got 0)"},
        {"/sections/0/wires/0/presag_m", -0.1, "must be in [0, 5] (got -0.1)"},
        {"/sections/0/wires/0/viscous_damping_per_s", -0.01, "must be in [0, 10000] (got -0.01)"},
        {"/sections/0/contact_height_m", 0, "must be in [0.1, 30] (got 0)"},
        {"/sections/0/encumbrance_m", -1, "must be in [0, 10] (got -1)"},
        {"/sections/0/spans/0/length_m", 0, "must be in [0.1, 1000] (got 0)"},
        {"/sections/0/spans/0/count", 0, "must be in [1, 10000] (got 0)"},
        {"/sections/0/spans/0/count", 20000, "must be in [1, 10000] (got 20000)"},
        {"/discretization/max_element_length_m", 0, "must be in [0.001, 1000] (got 0)"},
        {"/statics/relaxation", 0, "must be in (0, 1] (got 0)"},
        {"/statics/relaxation", 1.5, "must be in (0, 1] (got 1.5)"},
        {"/statics/tolerance_N", 0, "must be > 0"},
        {"/statics/max_iterations", 0, "must be >= 1 (got 0)"},
        {"/statics/height_tolerance_m", -1e-5, "must be > 0"},
        {"/statics/max_form_iterations", -3, "must be >= 1 (got -3)"},
        {"/dynamics/time_step_s", 0, "must be > 0"},
        {"/dynamics/courant", -0.5, "must be > 0"},
        {"/dynamics/duration_s", 0, "must be in [1e-06, 86400] (got 0)"},
        {"/dynamics/output_rate_Hz", 0, "must be in [0.001, 1e+06] (got 0)"},
        {"/dynamics/max_slack_iterations", 0, "must be in [1, 1000] (got 0)"},
        {"/damping", Json::parse(R"({"model": "rayleigh", "alpha_per_s": -1, "beta_s": 0})"),
         "must be in [0, 10000] (got -1)"},
    };
    for (const Case& c : cases) {
        const std::string path = std::string(c.pointer) == "/damping" ? "/damping/alpha_per_s" : c.pointer;
        EXPECT_TRUE(failsWith(with(minimal(), c.pointer, c.value), path, c.problem)) << c.pointer;
    }
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/wires/0/stagger_m", {0.2, -1.5}),
                          "/sections/0/wires/0/stagger_m/1", "must be in [-1, 1] (got -1.5)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/loads/0/speed_m_per_s", 0), "/loads/0/speed_m_per_s",
                          "must be in [0.001, 300] (got 0)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/loads/0/time_s", -1), "/loads/0/time_s",
                          "must be in [0, 86400] (got -1)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/EA_N", 0),
                          "/sections/0/droppers/0/EA_N", "must be in [100, 1e+12] (got 0)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/clamp_mass_lower_kg", -0.1),
                          "/sections/0/droppers/0/clamp_mass_lower_kg", "must be in [0, 20] (got -0.1)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/supports/intermediate/MW/damping_Ns_per_m", -1),
                          "/sections/0/supports/intermediate/MW/damping_Ns_per_m",
                          "must be in [0, 1e+08] (got -1)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/supports/intermediate/MW/stiffness_N_per_m", 0),
                          "/sections/0/supports/intermediate/MW/stiffness_N_per_m",
                          "must be in [1, 1e+10] (got 0)"));
}

TEST(ModelIOErrors, UnknownEnumValues) {
    EXPECT_EQ(errorOf(with(minimal(), "/dynamics/plane", "xy")),
              "/dynamics/plane: unknown value 'xy' (expected '3d' or 'vertical')");
    EXPECT_TRUE(
        failsWith(with(minimal(), "/sections/0/wires/0/role", "feeder"), "/sections/0/wires/0/role",
                  "unknown value 'feeder' (expected 'messenger', 'contact', 'stitch' or 'auxiliary')"));
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/wires/0/tensioning", "weights"),
                          "/sections/0/wires/0/tensioning", "expected 'automatic' or 'fixed'"));
    EXPECT_TRUE(failsWith(with(minimal(), "/damping/model", "coulomb"), "/damping/model",
                          "unknown value 'coulomb' (expected 'none', 'rayleigh' or 'viscous')"));
    EXPECT_TRUE(failsWith(with(minimal(), "/discretization/mass_matrix", "diagonal"),
                          "/discretization/mass_matrix", "expected 'consistent', 'lumped' or 'averaged'"));
    EXPECT_TRUE(failsWith(with(minimal(), "/statics/method", "bfgs"), "/statics/method",
                          "expected 'newton' or 'fixed-point'"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/supports/ends/type", "pinned"),
                          "/sections/0/supports/ends/type", "expected 'fixed', 'spring' or 'truss'"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/loads/0/type", "wind"), "/loads/0/type",
                          "expected 'static-point', 'released', 'impulse' or 'moving'"));
}

TEST(ModelIOErrors, KeysOfAnotherVariant) {
    EXPECT_EQ(errorOf(with(catenaryDoc(), "/sections/0/supports/ends/stiffness_N_per_m", 1e5)),
              "/sections/0/supports/ends/stiffness_N_per_m: not allowed for support type 'fixed'");
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/supports/ends/mass_kg", 1),
                          "/sections/0/supports/ends/mass_kg", "not allowed for support type 'fixed'"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/supports/intermediate/MW/members", Json::array()),
                          "/sections/0/supports/intermediate/MW/members",
                          "not allowed for support type 'spring'"));
    const Json truss = Json::parse(R"({"type": "truss", "damping_Ns_per_m": 1,
        "members": [{"anchor_offset_m": [0, 1, 0], "EA_N": 1e7}]})");
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/supports/ends", truss),
                          "/sections/0/supports/ends/damping_Ns_per_m",
                          "not allowed for support type 'truss'"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/loads/0/impulse_Ns", 1), "/loads/0/impulse_Ns",
                          "not allowed for load type 'moving'"));
    const Json released = Json::parse(R"({"type": "released", "wire": "CW", "x_m": 150, "force_N": 1,
        "speed_m_per_s": 3})");
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/loads/0", released), "/loads/0/speed_m_per_s",
                          "not allowed for load type 'released'"));
    const Json staticLoad = Json::parse(R"({"type": "static-point", "wire": "CW", "x_m": 150, "force_N": 1,
        "time_s": 0})");
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/loads/0", staticLoad), "/loads/0/time_s",
                          "not allowed for load type 'static-point'"));
    EXPECT_EQ(errorOf(with(minimal(), "/damping", Json::parse(R"({"alpha_per_s": 0.1})"))),
              "/damping/alpha_per_s: not allowed for damping model 'none'");
    EXPECT_TRUE(failsWith(with(minimal(), "/damping", Json::parse(R"({"model": "viscous", "beta_s": 0.1})")),
                          "/damping/beta_s", "not allowed for damping model 'viscous'"));
    EXPECT_TRUE(
        failsWith(with(minimal(), "/damping", Json::parse(R"({"model": "rayleigh", "alpha_per_s": 0.1})")),
                  "/damping", "missing key 'beta_s'"));
}

TEST(ModelIOErrors, EmptyArrays) {
    EXPECT_TRUE(
        failsWith(with(minimal(), "/sections", Json::array()), "/sections", "needs at least one section"));
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/spans", Json::array()), "/sections/0/spans",
                          "needs at least one span"));
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/wires", Json::array()), "/sections/0/wires",
                          "needs at least one wire"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/positions_m", Json::array()),
                          "/sections/0/droppers/0/positions_m", "needs at least one position"));
    EXPECT_TRUE(failsWith(
        with(catenaryDoc(), "/sections/0/supports/ends", Json::parse(R"({"type": "truss", "members": []})")),
        "/sections/0/supports/ends/members", "a truss support needs at least one member"));
    EXPECT_TRUE(
        failsWith(with(catenaryDoc(), "/sections/0/supports/ends", Json::parse(R"({"type": "truss"})")),
                  "/sections/0/supports/ends", "missing key 'members'"));
}

TEST(ModelIOErrors, TooManySpans) {
    const Json spans = Json::parse(R"([{"length_m": 50, "count": 6000}, {"length_m": 40, "count": 6000}])");
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/spans", spans), "/sections/0/spans/1",
                          "too many spans in one section (at most 10000)"));
}

TEST(ModelIOErrors, TrussMembers) {
    const auto doc = [](const char* member) {
        return with(catenaryDoc(), "/sections/0/supports/ends",
                    Json::parse(std::string(R"({"type": "truss", "members": [)") + member + "]}"));
    };
    EXPECT_TRUE(failsWith(doc(R"({"anchor_offset_m": [0, 1], "EA_N": 1e7})"),
                          "/sections/0/supports/ends/members/0/anchor_offset_m",
                          "expected 3 numbers [dx, dy, dz] (got 2)"));
    EXPECT_TRUE(failsWith(doc(R"({"anchor_offset_m": [0, 0, 0], "EA_N": 1e7})"),
                          "/sections/0/supports/ends/members/0/anchor_offset_m", "must not be [0, 0, 0]"));
    EXPECT_TRUE(failsWith(doc(R"({"anchor_offset_m": [0, 1, 0]})"), "/sections/0/supports/ends/members/0",
                          "missing key 'EA_N'"));
    EXPECT_TRUE(failsWith(doc(R"({"anchor_offset_m": [0, 1, 0], "EA_N": 1e7, "mass_kg_per_m": -1})"),
                          "/sections/0/supports/ends/members/0/mass_kg_per_m",
                          "must be in [0, 100] (got -1)"));
    const Model m = parseModel(doc(R"({"anchor_offset_m": [0.5, -1.1, 0.2], "EA_N": 1e7})").dump());
    ASSERT_EQ(m.sections[0].ends.members.size(), 1u);
    EXPECT_EQ(m.sections[0].ends.members[0].dx, 0.5);
    EXPECT_EQ(m.sections[0].ends.members[0].dy, -1.1);
    EXPECT_EQ(m.sections[0].ends.members[0].dz, 0.2);
    EXPECT_EQ(m.sections[0].ends.members[0].massPerLength, 0.0);
}

// ------------------------------------------------------------------------------------------------
// Errors: cross-field rules

TEST(ModelIOCrossField, NamesMustBeNonEmptyAndUnique) {
    EXPECT_TRUE(failsWith(with(minimal(), "/name", ""), "/name", "must not be empty"));
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/name", ""), "/sections/0/name", "must not be empty"));
    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/wires/0/name", ""), "/sections/0/wires/0/name",
                          "must not be empty"));

    Json twoSections = minimal();
    twoSections["sections"].push_back(twoSections["sections"][0]);
    twoSections["sections"][1]["wires"][0]["name"] = "CW2";
    EXPECT_TRUE(failsWith(twoSections, "/sections/1/name", "duplicate section name 'S' (also /sections/0)"));

    twoSections["sections"][1]["name"] = "T";
    twoSections["sections"][1]["wires"][0]["name"] = "CW";
    EXPECT_TRUE(failsWith(twoSections, "/sections/1/wires/0/name",
                          "duplicate wire name 'CW' (also /sections/0/wires/0"));

    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/wires/1/name", "MW"), "/sections/0/wires/1/name",
                          "duplicate wire name 'MW'"));

    Json probes = catenaryDoc();
    probes["probes"].push_back(probes["probes"][0]);
    EXPECT_TRUE(failsWith(probes, "/probes/1/name", "duplicate probe name 'p' (also /probes/0)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/probes/0/name", ""), "/probes/0/name", "must not be empty"));
}

TEST(ModelIOCrossField, WireRolesPerSection) {
    Json doc = catenaryDoc();
    Json second = doc["sections"][0]["wires"][0];
    second["name"] = "MW2";
    doc["sections"][0]["wires"].push_back(second);
    EXPECT_TRUE(failsWith(doc, "/sections/0/wires/2/role", "a second messenger wire in section 'S'"));

    EXPECT_TRUE(failsWith(with(minimal(), "/sections/0/wires/0/role", "messenger"), "/sections/0/wires",
                          "needs a contact wire"));

    Json contacts = minimal();
    for (const char* name : {"CW2", "CW3"}) {
        Json wire = contacts["sections"][0]["wires"][0];
        wire["name"] = name;
        contacts["sections"][0]["wires"].push_back(wire);
    }
    EXPECT_TRUE(failsWith(contacts, "/sections/0/wires/2/role", "a third contact wire"));

    Json stitches = minimal();
    for (const char* name : {"SW1", "SW2"}) {
        Json wire = stitches["sections"][0]["wires"][0];
        wire["name"] = name;
        wire["role"] = "stitch";
        stitches["sections"][0]["wires"].push_back(wire);
    }
    EXPECT_TRUE(failsWith(stitches, "/sections/0/wires/2/role", "a second stitch wire"));
}

TEST(ModelIOCrossField, DropperWireReferences) {
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/upper_wire", "XW"),
                          "/sections/0/droppers/0/upper_wire", "no wire 'XW' in section 'S'"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/lower_wire", "XW"),
                          "/sections/0/droppers/0/lower_wire", "no wire 'XW' in section 'S'"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/lower_wire", "MW"),
                          "/sections/0/droppers/0/lower_wire", "must differ from upper_wire"));
    // a wire of another section does not count
    Json doc = catenaryDoc();
    Json other = minimal()["sections"][0];
    other["name"] = "T";
    other["wires"][0]["name"] = "CW9";
    doc["sections"].push_back(other);
    doc["sections"][0]["droppers"][0]["lower_wire"] = "CW9";
    EXPECT_TRUE(failsWith(doc, "/sections/0/droppers/0/lower_wire", "no wire 'CW9' in section 'S'"));
}

TEST(ModelIOCrossField, DropperPositions) {
    EXPECT_EQ(errorOf(with(catenaryDoc(), "/sections/0/droppers/0/positions_m", {5, 20, 35, 57})),
              "/sections/0/droppers/0/positions_m/3: dropper at 57 m lies outside span 3 (length 55 m)");
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/positions_m", {0, 20}),
                          "/sections/0/droppers/0/positions_m/0",
                          "dropper at 0 m lies outside span 0 (length 60 m)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/positions_m", {-3, 20}),
                          "/sections/0/droppers/0/positions_m/0", "lies outside span 0"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/positions_m", {5, 60}),
                          "/sections/0/droppers/0/positions_m/1",
                          "dropper at 60 m lies outside span 0 (length 60 m)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/positions_m", {5, 30, 20}),
                          "/sections/0/droppers/0/positions_m/2",
                          "positions must increase strictly (got 20 m after 30 m)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/positions_m", {5, 5}),
                          "/sections/0/droppers/0/positions_m/1", "positions must increase strictly"));
    // 57 m fits when the pattern is limited to the 60 m spans
    Json limited = with(catenaryDoc(), "/sections/0/droppers/0/positions_m", {5, 20, 35, 57});
    limited["sections"][0]["droppers"][0]["spans"] = {0, 1, 2};
    EXPECT_NO_THROW(parseModel(limited.dump()));
}

TEST(ModelIOCrossField, DropperSpanIndices) {
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/spans", {0, 4}),
                          "/sections/0/droppers/0/spans/1",
                          "no span 4 in section 'S' (span indices run from 0 to 3)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/spans", {-1}),
                          "/sections/0/droppers/0/spans/0", "no span -1"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/droppers/0/spans", {1, 2, 1}),
                          "/sections/0/droppers/0/spans/2", "span 1 is listed twice"));
}

TEST(ModelIOCrossField, DuplicateDroppersInOneSpan) {
    Json doc = catenaryDoc();
    doc["sections"][0]["droppers"].push_back(
        Json::parse(R"({"upper_wire": "MW", "lower_wire": "CW", "positions_m": [12, 35], "EA_N": 2e5})"));
    EXPECT_TRUE(failsWith(
        doc, "/sections/0/droppers/1/positions_m/1",
        "duplicate dropper at 35 m in span 0 on wire 'CW' (also /sections/0/droppers/0/positions_m/2)"));
    // the same when only one of the patterns lists the span explicitly
    doc["sections"][0]["droppers"][1]["spans"] = {2};
    EXPECT_TRUE(failsWith(doc, "/sections/0/droppers/1/positions_m/1", "in span 2"));
}

TEST(ModelIOCrossField, DropperGeometry) {
    EXPECT_TRUE(
        failsWith(with(catenaryDoc(), "/sections/0/wires/0/height_m", 5.0), "/sections/0/droppers/0",
                  "upper wire 'MW' (5 m at the supports) must be higher than lower wire 'CW' (5.3 m)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/encumbrance_m", 0), "/sections/0/droppers/0",
                          "must be higher than lower wire 'CW'"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/sections/0/wires/1/presag_m", 1.2), "/sections/0/droppers/0",
                          "presag of lower wire 'CW' (1.2 m) must be less than its distance below 'MW'"));
    // explicit heights replace the role defaults
    Json raised = with(catenaryDoc(), "/sections/0/wires/1/height_m", 5.6);
    raised = with(raised, "/sections/0/wires/1/presag_m", 0.8);
    EXPECT_NO_THROW(parseModel(raised.dump()));
    raised = with(raised, "/sections/0/wires/1/presag_m", 0.95);
    EXPECT_TRUE(failsWith(raised, "/sections/0/droppers/0",
                          "(0.95 m) must be less than its distance below 'MW' at "
                          "the supports (0.9 m)"));
    // a stitch wire sits at the messenger height by default
    Json stitch = catenaryDoc();
    Json sw = stitch["sections"][0]["wires"][0];
    sw["name"] = "SW";
    sw["role"] = "stitch";
    sw["stitch_length_m"] = 55; // every dropper of the pattern lies on the stitch wire of its support
    stitch["sections"][0]["wires"].push_back(sw);
    stitch["sections"][0]["wires"][0]["height_m"] = 6.0;
    stitch["sections"][0]["droppers"][0]["upper_wire"] = "SW";
    stitch["sections"][0]["wires"][1]["presag_m"] = 0.69;
    EXPECT_NO_THROW(parseModel(stitch.dump()));
    stitch["sections"][0]["wires"][1]["presag_m"] = 0.71;
    EXPECT_TRUE(failsWith(stitch, "/sections/0/droppers/0", "below 'SW' at the supports (0.7 m)"));
}

// kCatenary (spans 60, 60, 60, 55 m) with an 18 m stitch wire and droppers on it 4 m from the
// supports; the section ends carry no stitch wire, so the droppers beside them are not hung.
Json stitchedDoc() {
    Json doc = catenaryDoc();
    doc["sections"][0]["wires"].push_back(
        Json::parse(R"({"name": "SW", "role": "stitch", "tension_N": 2800, "mass_kg_per_m": 0.31,
                        "EA_N": 3.5e6, "stitch_length_m": 18})"));
    doc["sections"][0]["droppers"][0]["positions_m"] = {12, 20, 35, 45};
    doc["sections"][0]["droppers"].push_back(
        Json::parse(R"({"upper_wire": "SW", "lower_wire": "CW", "positions_m": [4], "EA_N": 2e5})"));
    doc["sections"][0]["droppers"].push_back(
        Json::parse(R"({"upper_wire": "SW", "lower_wire": "CW", "positions_m": [56], "EA_N": 2e5,
                        "spans": [0, 1, 2]})"));
    return doc;
}

TEST(ModelIOCrossField, StitchWires) {
    const Json doc = stitchedDoc();
    const Model model = parseModel(doc.dump());
    EXPECT_EQ(model.sections[0].wires[2].stitchLength.value_or(0.0), 18.0);
    // written back the same (and read again: the round trip keeps the stitch keys)
    const Model again = parseModel(serializeModel(model));
    EXPECT_EQ(again.sections[0].wires[2].stitchLength.value_or(0.0), 18.0);
    EXPECT_TRUE(failsWith(without(doc, "/sections/0/wires/2/stitch_length_m"), "/sections/0/wires/2",
                          "missing key 'stitch_length_m'"));
    EXPECT_TRUE(failsWith(with(doc, "/sections/0/wires/2/stitch_length_m", 56), "/sections/0/wires/2/stitch_length_m",
                          "is longer than span 3 (55 m) beside support 3"));
    EXPECT_TRUE(failsWith(with(doc, "/sections/0/wires/1/stitch_length_m", 10), "/sections/0/wires/1/stitch_length_m",
                          "only for a wire of role 'stitch'"));
    EXPECT_TRUE(failsWith(with(doc, "/sections/0/wires/2/stitch_supports", {1, 4}), "/sections/0/wires/2/stitch_supports/1",
                          "support 4 is not an intermediate support"));
    EXPECT_TRUE(failsWith(with(doc, "/sections/0/wires/2/stitch_supports", {2, 2}), "/sections/0/wires/2/stitch_supports/1",
                          "listed twice"));
    // a dropper outside the stitch wire of its support
    EXPECT_TRUE(failsWith(with(doc, "/sections/0/droppers/1/positions_m", {9.5}), "/sections/0/droppers/1/positions_m/0",
                          "is 9.5 m from support 1, outside the stitch wire 'SW' (it reaches 9 m"));
    // beside a support without a stitch wire the dropper is not hung, wherever it is, and the
    // messenger may carry one there instead; beside a stitched support that is a duplicate
    EXPECT_NO_THROW(parseModel(with(doc, "/sections/0/wires/2/stitch_supports", {2}).dump()));
    Json endDropper = doc;
    endDropper["sections"][0]["droppers"].push_back(
        Json::parse(R"({"upper_wire": "MW", "lower_wire": "CW", "positions_m": [4], "EA_N": 2e5, "spans": [0]})"));
    EXPECT_NO_THROW(parseModel(endDropper.dump()));
    endDropper["sections"][0]["droppers"][3]["spans"] = {1};
    EXPECT_TRUE(failsWith(endDropper, "/sections/0/droppers/3/positions_m/0", "duplicate dropper at 4 m in span 1"));
    Json carried = doc;
    carried["sections"][0]["droppers"][1]["lower_wire"] = "SW";
    carried["sections"][0]["droppers"][1]["upper_wire"] = "MW";
    EXPECT_TRUE(failsWith(carried, "/sections/0/droppers/1/lower_wire", "no dropper carries it"));
    Json noMessenger = doc;
    noMessenger["sections"][0]["wires"][0]["role"] = "auxiliary";
    noMessenger["sections"][0]["wires"][0]["height_m"] = 6.5;
    EXPECT_TRUE(failsWith(noMessenger, "/sections/0/wires/2/role", "clamped to the messenger"));
}

TEST(ModelIOCrossField, DataSourcesAreKeptAndChecked) {
    Json doc = catenaryDoc();
    doc["data_sources"] = {{"/sections/0/wires/0/tension_N", "16 kN: design value, confidence H"}};
    const Model model = parseModel(doc.dump());
    ASSERT_EQ(model.dataSources.size(), 1u);
    EXPECT_EQ(model.dataSources[0].note, "16 kN: design value, confidence H");
    EXPECT_EQ(parseModel(serializeModel(model)).dataSources[0].pointer, "/sections/0/wires/0/tension_N");
    EXPECT_TRUE(failsWith(with(doc, "/data_sources", {{"tension", "x"}}), "/data_sources/tension", "JSON pointer"));
    EXPECT_TRUE(failsWith(with(doc, "/data_sources", {{"/name", 3}}), "/data_sources/~1name", "expected a string"));
}

TEST(ModelIOCrossField, IntermediateSupportsNameWiresOfTheSection) {
    EXPECT_TRUE(failsWith(
        with(catenaryDoc(), "/sections/0/supports/intermediate/XW", Json::parse(R"({"type": "fixed"})")),
        "/sections/0/supports/intermediate/XW", "no wire 'XW' in section 'S'"));
}

TEST(ModelIOCrossField, References) {
    EXPECT_EQ(errorOf(with(catenaryDoc(), "/loads/0/wire", "XW")), "/loads/0/wire: no wire named 'XW'");
    EXPECT_TRUE(
        failsWith(with(catenaryDoc(), "/probes/0/wire", "XW"), "/probes/0/wire", "no wire named 'XW'"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/snapshots/wires", {"CW", "XW"}), "/snapshots/wires/1",
                          "no wire named 'XW'"));
    EXPECT_NO_THROW(parseModel(with(catenaryDoc(), "/snapshots/wires", {"CW", "MW"}).dump()));
}

TEST(ModelIOCrossField, PositionsWithinTheSectionExtent) {
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/probes/0/x_m", 400), "/probes/0/x_m",
                          "must lie within [100, 335] m, the extent of section 'S' of wire 'CW' (got 400)"));
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/probes/0/x_m", 99.9), "/probes/0/x_m", "(got 99.9)"));
    EXPECT_NO_THROW(parseModel(with(catenaryDoc(), "/probes/0/x_m", 335).dump()));
    EXPECT_TRUE(
        failsWith(with(catenaryDoc(), "/loads/0/x_m", 0), "/loads/0/x_m", "must lie within [100, 335] m"));
    const Json released = Json::parse(R"({"type": "released", "wire": "MW", "x_m": 50, "force_N": 1})");
    EXPECT_TRUE(
        failsWith(with(catenaryDoc(), "/loads/0", released), "/loads/0/x_m", "of wire 'MW' (got 50)"));
}

TEST(ModelIOCrossField, SnapshotTimesWithinTheDuration) {
    EXPECT_TRUE(failsWith(with(catenaryDoc(), "/snapshots/times_s", {0.5, 1.5}), "/snapshots/times_s/1",
                          "must lie within [0, 1] s, the simulated duration (got 1.5)"));
    EXPECT_TRUE(
        failsWith(with(catenaryDoc(), "/snapshots/times_s", {-0.1}), "/snapshots/times_s/0", "(got -0.1)"));
    Json longer = with(catenaryDoc(), "/snapshots/times_s", {0.5, 1.5});
    longer["dynamics"]["duration_s"] = 2;
    EXPECT_NO_THROW(parseModel(longer.dump()));
}

TEST(ModelIOCrossField, ViscousDampingNeedsAWireRate) {
    const Json doc = with(catenaryDoc(), "/damping", Json::parse(R"({"model": "viscous"})"));
    EXPECT_TRUE(failsWith(doc, "/damping/model",
                          "model 'viscous' needs at least one wire with viscous_damping_per_s > 0"));
    EXPECT_NO_THROW(parseModel(with(doc, "/sections/0/wires/1/viscous_damping_per_s", 0.01).dump()));
}

TEST(ModelIOCrossField, TimeStepOrCourant) {
    const Json both = with(minimal(), "/dynamics", Json::parse(R"({"time_step_s": 0.001, "courant": 0.5})"));
    EXPECT_EQ(errorOf(both), "/dynamics/courant: not allowed together with time_step_s (give one of them)");
    const Model step = parseModel(with(minimal(), "/dynamics/time_step_s", 0.001).dump());
    EXPECT_EQ(step.dynamics.timeStep, 0.001);
    EXPECT_FALSE(step.dynamics.courant.has_value());
    const Model courant = parseModel(with(minimal(), "/dynamics/courant", 0.8).dump());
    EXPECT_EQ(courant.dynamics.courant, 0.8);
    EXPECT_FALSE(courant.dynamics.timeStep.has_value());
}

// ------------------------------------------------------------------------------------------------
// validateModel on models built in memory

TEST(ModelValidate, InMemoryModelsUseCanonicalPaths) {
    const Model base = parseModel(kCatenary);
    Model m = base;
    m.sections[0].wires[0].tension = -1;
    EXPECT_TRUE(validateFailsWith(m, "/sections/0/wires/0/tension_N", "must be in [1, 1e+06] (got -1)"));

    m = base;
    m.sections[0].spanLengths = {50, 50, -3};
    EXPECT_TRUE(validateFailsWith(m, "/sections/0/spans/1/length_m", "must be in [0.1, 1000] (got -3)"));

    m = base;
    m.gravity = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(validateFailsWith(m, "/gravity_m_per_s2", "must be a finite number"));

    m = base;
    m.sections[0].droppers[0].positions[1] = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(
        validateFailsWith(m, "/sections/0/droppers/0/positions_m/1", "must be a finite number (got inf)"));

    m = base;
    m.dynamics.timeStep = 0.001;
    EXPECT_TRUE(validateFailsWith(m, "/dynamics/courant", "not allowed together with time_step_s"));

    m = base;
    m.dynamics.courant.reset();
    EXPECT_TRUE(validateFailsWith(m, "/dynamics", "needs time_step_s or courant"));

    m = base;
    m.dynamics.integrator.alphaF = 0.3;
    m.dynamics.integrator.rhoInf.reset();
    EXPECT_TRUE(validateFailsWith(m, "/dynamics/integrator", "alphaM = alphaF = 0"));

    m = base;
    m.dynamics.integrator.alphaM = 0.3;
    EXPECT_TRUE(validateFailsWith(m, "/dynamics/integrator", "parameters do not match rho_inf"));

    m = base;
    m.dynamics.integrator = newmarkIntegrator(0.25, 0.4);
    EXPECT_TRUE(validateFailsWith(m, "/dynamics/integrator/gamma", "must be >= 0.5"));

    m = base;
    m.sections[0].supports.push_back(m.sections[0].supports[0]);
    EXPECT_TRUE(validateFailsWith(m, "/sections/0/supports/intermediate/MW", "listed twice"));

    m = base;
    m.version = 2;
    EXPECT_TRUE(validateFailsWith(m, "/version", "unsupported format version 2"));

    m = base;
    m.sections[0].wires[1].role = static_cast<WireRole>(17);
    EXPECT_TRUE(validateFailsWith(m, "/sections/0/wires/1/role", "invalid value 17"));

    EXPECT_TRUE(validateFailsWith(Model{}, "/name", "must not be empty"));
    EXPECT_NO_THROW(validateModel(base));
}

TEST(ModelValidate, TrainAndAnalysisInMemory) {
    const Model base = parseModel(trainDoc().dump());
    Model m = base;
    m.train.pantographs.clear();
    EXPECT_TRUE(validateFailsWith(m, "/train/pantographs", "needs at least one pantograph"))
        << "a speed without pantographs would be lost in the file";
    m.train = TrainSpec{};
    EXPECT_NO_THROW(validateModel(m)) << "no train";
    EXPECT_FALSE(Json::parse(serializeModel(m)).contains("train"));

    m = base;
    m.train.speed = -1.0;
    EXPECT_TRUE(validateFailsWith(m, "/train/speed_km_h", "must be in [0, 1000] (got -3.6)"));
    m.train.speed = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(validateFailsWith(m, "/train/speed_km_h", "must be a finite number"));

    m = base;
    m.train.start = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(validateFailsWith(m, "/train/start_m", "must be a finite number (got inf)"));

    m = base;
    m.train.pantographs[1].offset = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(validateFailsWith(m, "/train/pantographs/1/offset_m", "must be a finite number"));

    m = base;
    m.pantographModels[0].liftTable[2].speed = m.pantographModels[0].liftTable[1].speed;
    EXPECT_TRUE(validateFailsWith(m, "/pantograph_models/0/lift_table/2/speed_km_h",
                                  "speeds must increase strictly (got 250 km/h after 250 km/h)"));

    m = base;
    m.pantographModels[0].stages[1].liftCoefficient = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(validateFailsWith(m, "/pantograph_models/0/stages/1/lift_coefficient_Ns2_per_m2",
                                  "must be a finite number"));

    m = base;
    m.pantographModels[1].stages.clear();
    EXPECT_TRUE(validateFailsWith(m, "/pantograph_models/1/stages", "needs at least one stage"));

    m = base;
    m.analysis.from = 300.0;
    EXPECT_TRUE(validateFailsWith(m, "/analysis/to_m", "must be greater than from_m = 300 (got 280)"));

    m = base;
    m.analysis.filters[2].high = 150.0;
    EXPECT_TRUE(validateFailsWith(m, "/analysis/filters/2/high_Hz", "must be below 100 Hz"));

    m = base;
    m.dynamics.frameRate = -25.0;
    EXPECT_TRUE(validateFailsWith(m, "/dynamics/frame_rate_Hz", "must be in [0, 1000] (got -25)"));

    m = base;
    m.sections[0].wires[0].supportHeightOffsets = {0, 0, 0, 0, 0, 0};
    EXPECT_TRUE(validateFailsWith(m, "/sections/0/wires/0/support_height_offsets_m", "at most 5 entries"));
    m.sections[0].wires[0].supportHeightOffsets = {0, 7};
    EXPECT_TRUE(
        validateFailsWith(m, "/sections/0/wires/0/support_height_offsets_m/1", "must be in [-5, 5] (got 7)"));
}

TEST(ModelValidate, SerializeRefusesAnInvalidModel) {
    Model m = parseModel(kCatenary);
    m.probes[0].wire = "nowhere";
    EXPECT_THROW(serializeModel(m), ModelError);
}

// ------------------------------------------------------------------------------------------------
// Serialization and files

TEST(ModelIOWrite, RoundTrips) {
    expectRoundTrip(kMinimal);
    expectRoundTrip(kCatenary);
    expectRoundTrip(docsExample());
    for (const char* integrator :
         {"\"trapezoidal\"", "\"newmark-dissipative\"", R"({"scheme": "newmark", "beta": 0.3, "gamma": 0.6})",
          R"({"scheme": "generalized-alpha", "rho_inf": 0.8})"}) {
        expectRoundTrip(with(minimal(), "/dynamics/integrator", Json::parse(integrator)).dump());
    }
    expectRoundTrip(with(minimal(), "/dynamics/time_step_s", 0.002).dump());
    expectRoundTrip(trainDoc().dump());
    Json train = with(trainDoc(), "/dynamics/frame_rate_Hz", 0);
    train = with(train, "/sections/0/wires/1/support_height_offsets_m", {0.25, 0, -0.1});
    train = with(train, "/analysis", Json::parse(R"({"sample_rate_Hz": 500, "filters": [{"high_Hz": 50}]})"));
    train = with(train, "/train/speed_km_h", 123.4);
    train = with(train, "/train/start_m", -7.5);
    expectRoundTrip(train.dump());
}

TEST(ModelIOWrite, CanonicalTrainAndAnalysis) {
    const Json doc = Json::parse(serializeModel(parseModel(trainDoc().dump())));
    EXPECT_EQ(doc["train"]["speed_km_h"], 250) << "written back in km/h as given";
    EXPECT_EQ(doc["train"]["start_m"], 100);
    EXPECT_EQ(doc["train"]["pantographs"][0],
              Json::parse(R"({"name": "lead", "model": "P2", "offset_m": 0})"));
    EXPECT_EQ(doc["pantograph_models"][0]["lift_table"][2],
              Json::parse(R"({"speed_km_h": 320, "force_N": 49})"));
    EXPECT_EQ(
        doc["pantograph_models"][0]["stages"][0],
        Json::parse(R"({"mass_kg": 7.2, "stiffness_N_per_m": 4200, "damping_Ns_per_m": 10, "friction_N": 0,
                  "lift_coefficient_Ns2_per_m2": 0})"));
    EXPECT_EQ(doc["pantograph_models"][1]["lift_table"], Json::array());
    EXPECT_EQ(doc["analysis"], Json::parse(R"({"from_m": 160, "to_m": 280, "sample_rate_Hz": 200,
        "histogram_bin_N": 10, "filters": [{"low_Hz": 0, "high_Hz": 20}, {"low_Hz": 0, "high_Hz": 5},
        {"low_Hz": 5, "high_Hz": 20}]})"));
    EXPECT_EQ(doc["dynamics"]["frame_rate_Hz"], 50);
    EXPECT_EQ(doc["sections"][0]["wires"][1]["support_height_offsets_m"], Json::array());
    // without a train: no "train" key, the models and the analysis are still written
    const Json none = Json::parse(serializeModel(parseModel(kMinimal)));
    EXPECT_FALSE(none.contains("train"));
    EXPECT_EQ(none["pantograph_models"], Json::array());
    EXPECT_FALSE(none["analysis"].contains("from_m"));
    EXPECT_EQ(none["analysis"]["filters"].size(), 3u);
}

TEST(ModelIOWrite, CanonicalText) {
    const std::string text = serializeModel(parseModel(docsExample()));
    const Json doc = Json::parse(text);
    EXPECT_EQ(doc["format"], "catenary-studio-model");
    EXPECT_EQ(doc["version"], 1);
    EXPECT_EQ(doc.begin().key(), "format");
    EXPECT_EQ(doc["sections"][0]["spans"], Json::parse(R"([{"length_m": 55.0, "count": 3},
        {"length_m": 45.0, "count": 1}])"));
    EXPECT_EQ(doc["statics"]["max_iterations"], 200);
    EXPECT_TRUE(doc["statics"]["max_iterations"].is_number_integer());
    EXPECT_EQ(doc["dynamics"]["integrator"],
              Json::parse(R"({"scheme": "generalized-alpha", "rho_inf": 0.5})"));
    EXPECT_FALSE(doc["dynamics"].contains("courant"));
    EXPECT_EQ(doc["sections"][1]["supports"]["ends"], Json::parse(R"({"type": "fixed"})"));
    // a shorthand stays a shorthand
    const Json shorthand = Json::parse(serializeModel(parseModel(kMinimal)));
    EXPECT_EQ(shorthand["dynamics"]["integrator"], "generalized-alpha-0.1");
    EXPECT_EQ(shorthand["dynamics"]["courant"], 0.5);
    for (std::size_t start = 0, end; start < text.size(); start = end + 1) {
        end = text.find('\n', start);
        EXPECT_LE(end - start, 110u) << text.substr(start, end - start);
    }
}

TEST(ModelIOWrite, SpanGroupsMergeEqualNeighbours) {
    const Json doc =
        with(minimal(), "/sections/0/spans",
             Json::parse(R"([{"length_m": 40, "count": 2}, {"length_m": 40}, {"length_m": 30}])"));
    const Json written = Json::parse(serializeModel(parseModel(doc.dump())));
    EXPECT_EQ(written["sections"][0]["spans"],
              Json::parse(R"([{"length_m": 40.0, "count": 3}, {"length_m": 30.0, "count": 1}])"));
}

class ModelIOFiles : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_dir = std::filesystem::temp_directory_path() /
                (std::string("catenary-modelio-") + info->name() + "-" + std::to_string(::getpid()));
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }

    std::filesystem::path m_dir;
};

TEST_F(ModelIOFiles, SaveAndLoad) {
    const Model model = parseModel(docsExample());
    const std::filesystem::path file = m_dir / "model.json";
    saveModel(model, file);
    expectSameModel(model, loadModel(file));
    // saving again replaces the file
    Model changed = model;
    changed.name = "changed";
    saveModel(changed, file);
    EXPECT_EQ(loadModel(file).name, "changed");
}

TEST_F(ModelIOFiles, MissingFileIsAnIoErrorNamingTheFile) {
    const std::filesystem::path file = m_dir / "absent.json";
    try {
        loadModel(file);
        ADD_FAILURE() << "no exception";
    } catch (const IoError& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
    EXPECT_THROW(loadModel(m_dir), IoError);
}

TEST_F(ModelIOFiles, BadContentIsAModelError) {
    const std::filesystem::path file = m_dir / "bad.json";
    std::ofstream(file) << "{\"format\": ";
    EXPECT_THROW(loadModel(file), ModelError);
}

TEST_F(ModelIOFiles, SaveToAMissingFolderIsAnIoError) {
    EXPECT_THROW(saveModel(parseModel(kMinimal), m_dir / "no" / "such" / "model.json"), IoError);
}

// ------------------------------------------------------------------------------------------------
// Samples, documentation and schema

TEST(ModelSamples, ModelProblemsLoad) {
    const double durations[] = {2.0, 1.0, 0.37};
    const LoadKind kinds[] = {LoadKind::Released, LoadKind::Impulse, LoadKind::Moving};
    for (int i = 0; i < 3; ++i) {
        const std::string file = "model-problem-" + std::to_string(i + 1) + ".json";
        SCOPED_TRACE(file);
        const Model m = loadModel(kSourceDir / "samples" / file);
        EXPECT_EQ(m.gravity, 0.0);
        ASSERT_EQ(m.sections.size(), 1u);
        const SectionSpec& s = m.sections[0];
        EXPECT_EQ(s.spanLengths, std::vector<double>{50.0});
        EXPECT_EQ(s.ends.kind, SupportKind::Fixed);
        ASSERT_EQ(s.wires.size(), 1u);
        EXPECT_EQ(s.wires[0].name, "W");
        EXPECT_EQ(s.wires[0].tension, 20000.0);
        EXPECT_EQ(s.wires[0].massPerLength, 1.0);
        EXPECT_EQ(s.wires[0].axialStiffness, 1.5e7);
        EXPECT_EQ(s.wires[0].viscousDamping, 0.010185342);
        EXPECT_EQ(m.damping.model, DampingModel::Viscous);
        EXPECT_EQ(m.discretization.maxElementLength, 0.25);
        EXPECT_EQ(m.dynamics.timeStep, 0.001);
        EXPECT_EQ(m.dynamics.integrator.name, "generalized-alpha-0.1");
        EXPECT_EQ(m.dynamics.outputRate, 1000.0);
        EXPECT_EQ(m.dynamics.duration, durations[i]);
        ASSERT_EQ(m.probes.size(), 1u);
        EXPECT_EQ(m.probes[0].name, "mid");
        EXPECT_EQ(m.probes[0].x, 25.0);
        ASSERT_EQ(m.loads.size(), 1u);
        EXPECT_EQ(m.loads[0].kind, kinds[i]);
        // why gravity is 0: in the note on the value's source
        const auto gravity = std::find_if(m.dataSources.begin(), m.dataSources.end(),
                                          [](const DataSource& d) { return d.pointer == "/gravity_m_per_s2"; });
        ASSERT_NE(gravity, m.dataSources.end());
        EXPECT_NE(gravity->note.find("Irvine"), std::string::npos);
        expectRoundTrip(readText(kSourceDir / "samples" / file));
    }
    const Model p1 = loadModel(kSourceDir / "samples" / "model-problem-1.json");
    EXPECT_EQ(p1.loads[0].x, 25.0);
    EXPECT_EQ(p1.loads[0].force, 10.0);
    const Model p2 = loadModel(kSourceDir / "samples" / "model-problem-2.json");
    EXPECT_EQ(p2.loads[0].impulse, 25.0);
    EXPECT_EQ(p2.snapshots.times, std::vector<double>{0.1});
    const Model p3 = loadModel(kSourceDir / "samples" / "model-problem-3.json");
    EXPECT_EQ(p3.loads[0].x, 0.0);
    EXPECT_EQ(p3.loads[0].force, 110.0);
    EXPECT_EQ(p3.loads[0].speed, 135.0);
    EXPECT_EQ(p3.snapshots.times, std::vector<double>{0.185185});
}

TEST(ModelSamples, SimpleCatenaryLoads) {
    const Model m = loadModel(kSourceDir / "samples" / "simple-catenary.json");
    ASSERT_EQ(m.sections.size(), 1u);
    const SectionSpec& s = m.sections[0];
    EXPECT_EQ(s.spanLengths, (std::vector<double>{50, 50, 50, 50}));
    ASSERT_EQ(s.wires.size(), 2u);
    ASSERT_EQ(s.droppers.size(), 1u);
    EXPECT_EQ(s.droppers[0].positions, (std::vector<double>{4, 11, 18, 25, 32, 39, 46}));
    ASSERT_EQ(s.supports.size(), 2u);
    EXPECT_EQ(m.damping.model, DampingModel::Rayleigh);
    EXPECT_EQ(m.dynamics.integrator.name, "newmark-0.3025-0.6");
    ASSERT_EQ(m.probes.size(), 2u);
    EXPECT_EQ(m.probes[0].x, 75.0);
    EXPECT_EQ(m.probes[1].x, 100.0);
    expectRoundTrip(readText(kSourceDir / "samples" / "simple-catenary.json"));
}

TEST(ModelSamples, EverySampleLoadsAndRoundTrips) {
    std::set<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(kSourceDir / "samples")) {
        if (entry.path().extension() != ".json") {
            continue;
        }
        SCOPED_TRACE(entry.path().filename().string());
        names.insert(entry.path().filename().string());
        Model m;
        ASSERT_NO_THROW(m = loadModel(entry.path()));
        EXPECT_FALSE(m.description.empty()) << "a sample says what line it is and what it is for";
        EXPECT_FALSE(m.dataSources.empty()) << "a sample states its sources and assumptions";
        expectRoundTrip(readText(entry.path()));
    }
    for (const char* file :
         {"en50318-2002-250.json", "en50318-2002-300.json", "en50318-2002-250-soft-droppers.json",
          "benchmark-ac-55m-320.json", "dc-two-contact-wires.json", "simple-catenary.json"}) {
        EXPECT_EQ(names.count(file), 1u) << file;
    }
}

TEST(ModelSamples, EN50318Of2002) {
    const Model m250 = loadModel(kSourceDir / "samples" / "en50318-2002-250.json");
    const Model m300 = loadModel(kSourceDir / "samples" / "en50318-2002-300.json");
    const Model soft = loadModel(kSourceDir / "samples" / "en50318-2002-250-soft-droppers.json");
    ASSERT_EQ(m250.sections.size(), 1u);
    const SectionSpec& s = m250.sections[0];
    EXPECT_EQ(s.spanLengths, std::vector<double>(10, 60.0));
    EXPECT_EQ(s.droppers[0].positions,
              (std::vector<double>{5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0}));
    EXPECT_EQ(s.droppers[0].axialStiffness, 1e5);
    EXPECT_EQ(soft.sections[0].droppers[0].axialStiffness, 1e4);
    EXPECT_EQ(m250.dynamics.plane, Plane::Vertical);
    EXPECT_EQ(m250.dynamics.timeStep, 0.0005);
    EXPECT_EQ(m250.dynamics.frameRate, 25.0);
    EXPECT_EQ(m250.discretization.maxElementLength, 0.125);
    EXPECT_NEAR(m250.train.speed, 69.444444444444, 1e-9);
    EXPECT_NEAR(m300.train.speed, 83.333333333333, 1e-9);
    EXPECT_DOUBLE_EQ(m250.dynamics.duration * m250.train.speed, 600.0);
    EXPECT_DOUBLE_EQ(m300.dynamics.duration * m300.train.speed, 600.0);
    ASSERT_EQ(m250.train.pantographs.size(), 1u);
    ASSERT_EQ(m250.pantographModels.size(), 1u);
    const PantographModel& p = m250.pantographModels[0];
    ASSERT_EQ(p.stages.size(), 2u);
    EXPECT_EQ(p.stages[0].mass, 7.2);
    EXPECT_EQ(p.stages[1].stiffness, 50.0);
    EXPECT_EQ(p.staticForce, 115.0);
    EXPECT_EQ(m250.analysis.from, 240.0);
    EXPECT_EQ(m250.analysis.to, 360.0);

    // identical except the speed (and what follows from it), and except the dropper stiffness
    const auto canonicalWithout = [](Model m, bool speed, bool droppers) {
        m.name.clear();
        m.description.clear();
        m.dataSources.clear(); // their notes on the speed and on the dropper EA differ
        if (speed) {
            m.train.speed = 1.0;
            m.dynamics.duration = 1.0;
        }
        if (droppers) {
            m.sections[0].droppers[0].axialStiffness = 1e5; // the stiff droppers of the 250 km/h model
        }
        return serializeModel([&] {
            m.name = "x";
            return m;
        }());
    };
    EXPECT_EQ(canonicalWithout(m250, true, false), canonicalWithout(m300, true, false));
    EXPECT_EQ(canonicalWithout(m250, false, true), canonicalWithout(soft, false, true));
}

TEST(ModelSamples, BenchmarkAndDcLines) {
    const Model ac = loadModel(kSourceDir / "samples" / "benchmark-ac-55m-320.json");
    EXPECT_EQ(ac.sections[0].spanLengths, std::vector<double>(22, 55.0));
    EXPECT_EQ(ac.sections[0].droppers[0].positions.size(), 9u);
    EXPECT_EQ(ac.sections[0].droppers[0].positions[8], 50.5);
    EXPECT_EQ(ac.pantographModels[0].stages.size(), 3u);
    EXPECT_EQ(ac.pantographModels[0].stages[2].stiffness, 160.0);
    ASSERT_EQ(ac.pantographModels[0].liftTable.size(), 3u);
    EXPECT_EQ(ac.pantographModels[0].liftTable[2].speed, 320.0 / 3.6);
    EXPECT_NEAR(ac.pantographModels[0].staticForce + ac.pantographModels[0].liftTable[2].force,
                0.00097 * 320 * 320 + 70, 1e-9);
    EXPECT_NEAR(ac.train.speed, 88.888888888889, 1e-9);
    ASSERT_EQ(ac.train.pantographs.size(), 2u);
    EXPECT_EQ(ac.train.start + ac.train.pantographs[1].offset, 0.0) << "the trailing one starts at x = 0";
    EXPECT_EQ(ac.train.pantographs[0].offset - ac.train.pantographs[1].offset, 200.0);
    EXPECT_NEAR(ac.dynamics.duration * ac.train.speed, 1210.0 - ac.train.start, 1e-9);
    EXPECT_EQ(ac.analysis.from, 330.0);
    EXPECT_EQ(ac.analysis.to, 880.0);

    const Model dc = loadModel(kSourceDir / "samples" / "dc-two-contact-wires.json");
    ASSERT_EQ(dc.sections[0].wires.size(), 3u);
    EXPECT_EQ(dc.sections[0].wires[1].role, WireRole::Contact);
    EXPECT_EQ(dc.sections[0].wires[2].role, WireRole::Contact);
    ASSERT_EQ(dc.sections[0].droppers.size(), 2u);
    EXPECT_EQ(dc.sections[0].droppers[0].positions, dc.sections[0].droppers[1].positions);
    EXPECT_EQ(dc.train.pantographs.size(), 2u);
    EXPECT_NEAR(dc.train.speed, 160.0 / 3.6, 1e-12);
    EXPECT_EQ(dc.pantographModels[0].staticForce, 148.0);
    EXPECT_EQ(dc.analysis.from, 180.0);
    EXPECT_EQ(dc.analysis.to, 420.0);
}

TEST(ModelSamples, DocumentationExampleLoads) {
    const std::string text = docsExample();
    ASSERT_FALSE(text.empty());
    const Model m = parseModel(text);
    ASSERT_EQ(m.sections.size(), 2u);
    EXPECT_EQ(m.sections[0].spanLengths, (std::vector<double>{55, 55, 55, 45}));
    EXPECT_EQ(m.sections[1].start, 165.0);
    EXPECT_EQ(m.loads.size(), 4u);
    EXPECT_EQ(m.dynamics.integrator.rhoInf, 0.5);
    EXPECT_EQ(m.sections[0].supports.size(), 2u);
    EXPECT_EQ(m.sections[0].supports[1].support.kind, SupportKind::Truss);
    EXPECT_EQ(m.sections[0].wires[1].supportHeightOffsets, (std::vector<double>{0, 0, 0, 0, 0.3}));
    EXPECT_EQ(m.pantographModels.size(), 2u);
    EXPECT_EQ(m.train.pantographs.size(), 2u);
    EXPECT_EQ(m.train.start, 20.0);
    EXPECT_EQ(m.analysis.to, 165.0);
    ASSERT_TRUE(m.geometryDeviations);
    EXPECT_EQ(m.geometryDeviations->seed, 7);
    EXPECT_EQ(m.geometryDeviations->contactHeightProfile.size(), 3u);
}

// Collects the property names of every object schema.
void schemaProperties(const Json& node, std::set<std::string>& names, std::vector<std::string>& open,
                      const std::string& path) {
    if (node.is_object()) {
        if (node.contains("properties")) {
            for (auto it = node["properties"].begin(); it != node["properties"].end(); ++it) {
                names.insert(it.key());
            }
            if (!(node.contains("additionalProperties") && node["additionalProperties"] == false)) {
                open.push_back(path);
            }
        }
        for (auto it = node.begin(); it != node.end(); ++it) {
            schemaProperties(it.value(), names, open, path + "/" + it.key());
        }
    } else if (node.is_array()) {
        for (std::size_t i = 0; i < node.size(); ++i) {
            schemaProperties(node[i], names, open, path + "/" + std::to_string(i));
        }
    }
}

// Collects the keys used by a model document (the intermediate support map's keys are wire names,
// the data sources' keys JSON pointers).
void documentKeys(const Json& node, std::set<std::string>& keys, bool isWireMap = false) {
    if (node.is_object()) {
        for (auto it = node.begin(); it != node.end(); ++it) {
            if (!isWireMap) {
                keys.insert(it.key());
            }
            documentKeys(it.value(), keys, it.key() == "intermediate" || it.key() == "data_sources");
        }
    } else if (node.is_array()) {
        for (const Json& item : node) {
            documentKeys(item, keys);
        }
    }
}

TEST(ModelSamples, SchemaMatchesTheFormat) {
    const Json schema = Json::parse(readText(kSourceDir / "resources" / "schema" / "model.schema.json"));
    EXPECT_EQ(schema["$schema"], "https://json-schema.org/draft/2020-12/schema");
    std::set<std::string> properties;
    std::vector<std::string> open;
    schemaProperties(schema, properties, open, "");
    EXPECT_TRUE(open.empty()) << "object schema without additionalProperties: false at " << open.front();

    // The documentation example uses every key except the alternatives it cannot combine.
    std::set<std::string> used;
    documentKeys(Json::parse(docsExample()), used);
    used.insert({"courant", "beta", "gamma", "accuracy"}); // accuracy replaces the explicit element length and step
    used.insert("contact_height_file");                     // the survey as a file instead of inline
    EXPECT_EQ(properties, used);
}

} // namespace
} // namespace catenary

namespace catenary {

// Names are free text (docs/model-format.md): commas, quotes, CR and LF are accepted and survive
// a save and a load.
TEST(ModelIO, NamesWithCommasQuotesAndLineBreaksRoundTrip) {
    const Model m = loadModel(CATENARY_SOURCE_DIR "/tests/csv/odd-names.json");
    EXPECT_EQ(m.sections[0].name, "Sec, \"A\"\nline 2");
    EXPECT_EQ(m.sections[0].wires[2].name, "CW2\nlower");
    EXPECT_EQ(m.train.pantographs[1].name, "trail\r\ning");
    const Model again = parseModel(serializeModel(m));
    EXPECT_EQ(again.name, m.name);
    EXPECT_EQ(again.sections[0].name, m.sections[0].name);
    for (std::size_t i = 0; i < m.sections[0].wires.size(); ++i) {
        EXPECT_EQ(again.sections[0].wires[i].name, m.sections[0].wires[i].name);
    }
    ASSERT_EQ(again.probes.size(), m.probes.size());
    for (std::size_t i = 0; i < m.probes.size(); ++i) {
        EXPECT_EQ(again.probes[i].name, m.probes[i].name);
    }
    for (std::size_t i = 0; i < m.train.pantographs.size(); ++i) {
        EXPECT_EQ(again.train.pantographs[i].name, m.train.pantographs[i].name);
    }
    EXPECT_EQ(serializeModel(again), serializeModel(m));
}

} // namespace catenary
