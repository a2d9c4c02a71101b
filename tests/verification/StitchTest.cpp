// Stitch wires and compound catenaries: the static shape of a stitch wire against the taut
// string under its own weight and its droppers' loads, the horizontal balance at its clamps,
// the softer support it gives (what a stitch wire is for), and the design heights of a compound
// catenary (messenger -> auxiliary messenger -> contact wire).
#include "TestModels.h"
#include "fem/Mesh.h"
#include "fem/MeshSize.h"
#include "io/ModelIO.h"
#include "model/Stitch.h"
#include "statics/StaticSolver.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

using namespace catenary;

namespace {

constexpr double kSpan = 60.0;         // m
constexpr double kStitchLength = 18.0; // m

// Five spans of 60 m, messenger and contact wire at 15 kN, a stitch wire of 18 m at 2.8 kN
// at every intermediate support with droppers 5 m from the support (from the messenger beside
// the section ends), five droppers from the messenger in between (the layout of
// samples/stitched-250.json, shorter).
Model stitchedLine(bool withStitch) {
    Model m = test::simpleCatenary(5, kSpan, 0.0, {});
    SectionSpec& s = m.sections[0];
    s.encumbrance = 1.8;
    s.wires[0].tension = 15000.0;
    s.wires[0].massPerLength = 0.647;
    s.wires[0].axialStiffness = 7.0e6;
    s.wires[1].tension = 15000.0;
    s.wires[1].massPerLength = 1.067;
    s.wires[1].axialStiffness = 1.44e7;
    DropperSpec normal = s.droppers[0];
    normal.clampMassUpper = normal.clampMassLower = 0.0;
    normal.positions = {13.333, 21.667, 30.0, 38.333, 46.667};
    s.droppers.clear();
    if (withStitch) {
        WireSpec sw;
        sw.name = "SW";
        sw.role = WireRole::Stitch;
        sw.tension = 2800.0;
        sw.massPerLength = 0.31;
        sw.axialStiffness = 3.5e6;
        sw.stitchLength = kStitchLength;
        s.wires.push_back(sw);
        DropperSpec onStitch = normal;
        onStitch.upperWire = "SW";
        onStitch.positions = {5.0, 55.0};
        s.droppers.push_back(onStitch);
        // beside the section ends (no stitch wire) the first droppers hang from the messenger
        DropperSpec first = normal, last = normal;
        first.positions = {5.0};
        first.spans = {0};
        last.positions = {55.0};
        last.spans = {4};
        s.droppers.push_back(first);
        s.droppers.push_back(last);
    } else {
        normal.positions.insert(normal.positions.begin(), 5.0);
        normal.positions.push_back(55.0);
    }
    s.droppers.push_back(normal);
    m.discretization.maxElementLength = 0.5;
    return m;
}

struct Solved {
    Model model;
    Mesh mesh;
    StaticResult statics;
};

Solved solve(Model model) {
    Solved s{std::move(model), {}, {}};
    s.mesh = buildMesh(s.model);
    s.statics = solveStatics(s.model, s.mesh);
    return s;
}

// N, horizontal component of the force of element e in the static state.
double horizontalForce(const Solved& s, int e) {
    const MeshElement& el = s.mesh.elements[static_cast<std::size_t>(e)];
    const Eigen::Vector3d d = s.statics.positions[static_cast<std::size_t>(el.node2)] -
                              s.statics.positions[static_cast<std::size_t>(el.node1)];
    return s.statics.elementForce[static_cast<std::size_t>(e)] * std::abs(d.x()) / d.norm();
}

} // namespace

TEST(Stitch, MeshHangsOneStitchWireAtEachIntermediateSupportFromTheMessenger) {
    const Model model = stitchedLine(true);
    const Mesh mesh = buildMesh(model);
    const int messenger = mesh.findWire("MW");
    std::vector<const MeshWire*> stitches;
    for (const MeshWire& w : mesh.wires) {
        if (w.role == WireRole::Stitch) {
            stitches.push_back(&w);
        }
    }
    ASSERT_EQ(stitches.size(), 4u); // supports 1 to 4 of 0 to 5
    for (std::size_t k = 0; k < stitches.size(); ++k) {
        const MeshWire& w = *stitches[k];
        EXPECT_EQ(w.stitchSupport, static_cast<int>(k) + 1);
        EXPECT_NEAR(w.xStart, kSpan * static_cast<double>(k + 1) - kStitchLength / 2, 1e-9);
        EXPECT_NEAR(w.xEnd, kSpan * static_cast<double>(k + 1) + kStitchLength / 2, 1e-9);
        // clamped: its end nodes are the messenger's
        EXPECT_EQ(mesh.nodes[static_cast<std::size_t>(w.nodes.front())].wire, messenger);
        EXPECT_EQ(mesh.nodes[static_cast<std::size_t>(w.nodes.back())].wire, messenger);
        // free at the support: no support holds any of its own nodes
        for (const MeshSupport& sp : mesh.supports) {
            EXPECT_NE(mesh.nodes[static_cast<std::size_t>(sp.node)].wire, static_cast<int>(&w - mesh.wires.data()));
        }
    }
    // Droppers on the stitch wire only beside stitched supports: not in front of the section ends.
    int onStitch = 0;
    for (const MeshDropper& d : mesh.droppers) {
        const int upperWire = mesh.nodes[static_cast<std::size_t>(d.upperNode)].wire;
        if (mesh.wires[static_cast<std::size_t>(upperWire)].role == WireRole::Stitch) {
            ++onStitch;
            EXPECT_GT(d.x, 50.0);
            EXPECT_LT(d.x, 250.0);
        }
    }
    EXPECT_EQ(onStitch, 8);
    // The size estimate counts what the mesh holds.
    const MeshSize size = estimateMeshSize(model);
    EXPECT_EQ(size.nodes, static_cast<double>(mesh.nodes.size()));
    EXPECT_EQ(size.droppers, static_cast<double>(mesh.droppers.size()));
    EXPECT_EQ(size.elements, static_cast<double>(mesh.elements.size()));
}

// Hand calculation: a taut string between its clamps A and B with horizontal tension H, its own
// weight w per metre and the droppers' point loads P_j at a_j hangs below the chord AB by
// M(x) / H, M the bending moment of a simply supported beam of span AB under the same loads.
TEST(Stitch, StaticShapeIsTheTautStringUnderItsWeightAndItsDroppersLoads) {
    const Solved s = solve(stitchedLine(true));
    ASSERT_TRUE(s.statics.converged) << s.statics.message;
    const double g = s.model.gravity;
    const double w = 0.31 * g; // N/m
    for (const MeshWire& wire : s.mesh.wires) {
        if (wire.role != WireRole::Stitch) {
            continue;
        }
        const Eigen::Vector3d a = s.statics.positions[static_cast<std::size_t>(wire.nodes.front())];
        const Eigen::Vector3d b = s.statics.positions[static_cast<std::size_t>(wire.nodes.back())];
        const double span = b.x() - a.x();
        double h = 0.0;
        for (int e : wire.elements) {
            h += horizontalForce(s, e) / static_cast<double>(wire.elements.size());
        }
        EXPECT_NEAR(h, 2800.0, 1e-3); // cut to its design tension
        struct Load {
            double x, p;
        };
        std::vector<Load> loads;
        for (const MeshDropper& d : s.mesh.droppers) {
            if (std::find(wire.nodes.begin(), wire.nodes.end(), d.upperNode) != wire.nodes.end()) {
                const MeshElement& el = s.mesh.elements[static_cast<std::size_t>(d.element)];
                const double dropperWeight = 0.5 * el.massPerLength * el.designLength * g;
                loads.push_back({s.statics.positions[static_cast<std::size_t>(d.upperNode)].x(),
                                 s.statics.elementForce[static_cast<std::size_t>(d.element)] + dropperWeight});
            }
        }
        ASSERT_EQ(loads.size(), 2u);
        double maxSag = 0.0;
        for (int node : wire.nodes) {
            const Eigen::Vector3d p = s.statics.positions[static_cast<std::size_t>(node)];
            const double x = p.x() - a.x();
            double moment = 0.5 * w * x * (span - x); // N m
            for (const Load& l : loads) {
                const double al = l.x - a.x();
                moment += l.p * (x <= al ? x * (span - al) : al * (span - x)) / span;
            }
            const double chord = a.z() + (b.z() - a.z()) * x / span;
            EXPECT_NEAR(p.z(), chord - moment / h, 2e-4) << "x = " << p.x();
            maxSag = std::max(maxSag, moment / h);
        }
        EXPECT_GT(maxSag, 0.1); // a real sag, not a straight wire (about 0.14 m)
    }
}

// Horizontal balance at a clamp: between the clamps the messenger carries its balance-weight
// tension less the stitch wire's, outside them all of it.
TEST(Stitch, MessengerCarriesItsTensionLessTheStitchTensionBetweenTheClamps) {
    const Solved s = solve(stitchedLine(true));
    ASSERT_TRUE(s.statics.converged) << s.statics.message;
    const MeshWire& mw = s.mesh.wires[static_cast<std::size_t>(s.mesh.findWire("MW"))];
    for (int e : mw.elements) {
        const MeshElement& el = s.mesh.elements[static_cast<std::size_t>(e)];
        const double x = 0.5 * (s.mesh.nodes[static_cast<std::size_t>(el.node1)].design.x() +
                                s.mesh.nodes[static_cast<std::size_t>(el.node2)].design.x());
        const double fromSupport = std::abs(x - kSpan * std::round(x / kSpan));
        const bool inner = x > kSpan / 2 && x < 5 * kSpan - kSpan / 2 && fromSupport < kStitchLength / 2;
        EXPECT_NEAR(horizontalForce(s, e), inner ? 15000.0 - 2800.0 : 15000.0, 2.0) << "x = " << x;
    }
}

// What a stitch wire is for: the contact wire at the support hangs from a soft wire instead of
// next to the messenger's support, so the support is softer and the elasticity along the span
// more even (u = (e_max - e_min) / (e_max + e_min) over the span).
TEST(Stitch, SupportIsSofterAndTheElasticityMoreUniformWithTheStitchWire) {
    double support[2], u[2];
    for (const bool stitched : {false, true}) {
        Solved s = solve(stitchedLine(stitched));
        ASSERT_TRUE(s.statics.converged) << s.statics.message;
        const ElasticityCurve curve = staticElasticity(s.model, s.mesh, s.statics, 1.0, 400)[0];
        double emax = 0.0, emin = 1e9, atSupport = 0.0;
        for (std::size_t k = 0; k < curve.x.size(); ++k) {
            if (curve.x[k] >= 2 * kSpan - 1e-9 && curve.x[k] <= 3 * kSpan + 1e-9) { // the third span
                emax = std::max(emax, curve.elasticity[k]);
                emin = std::min(emin, curve.elasticity[k]);
            }
            if (std::abs(curve.x[k] - 2 * kSpan) < 1e-9) {
                atSupport = curve.elasticity[k];
            }
        }
        support[stitched] = atSupport;
        u[stitched] = (emax - emin) / (emax + emin);
    }
    // Measured: 0.233 -> 0.467 mm/N at the support, u 0.44 -> 0.16.
    EXPECT_GT(support[1], 1.6 * support[0]);
    EXPECT_LT(u[1], 0.5 * u[0]);
    EXPECT_GT(u[1], 0.05);
}

// Compound catenary: droppers messenger -> auxiliary messenger every 10 m, hangers auxiliary ->
// contact wire every 5 m; form-finding puts both lower wires at their design heights.
TEST(Compound, FormFindingReachesTheDesignHeightsOfAuxiliaryAndContactWire) {
    Model m = test::simpleCatenary(3, 50.0, 0.0, {5.0, 15.0, 25.0, 35.0, 45.0});
    SectionSpec& s = m.sections[0];
    s.encumbrance = 1.5;
    WireSpec aux = s.wires[0];
    aux.name = "AUX";
    aux.role = WireRole::Auxiliary;
    aux.tension = 14700.0;
    aux.massPerLength = 1.33;
    aux.heightAtSupports = s.contactHeight + 0.3;
    s.wires.push_back(aux);
    s.droppers[0].lowerWire = "AUX";
    DropperSpec hanger = s.droppers[0];
    hanger.upperWire = "AUX";
    hanger.lowerWire = "CW";
    hanger.positions = {2.5, 7.5, 12.5, 17.5, 22.5, 27.5, 32.5, 37.5, 42.5, 47.5};
    s.droppers.push_back(hanger);
    s.supports.push_back({"AUX", s.supports[0].support});
    Solved solved = solve(std::move(m));
    ASSERT_TRUE(solved.statics.converged) << solved.statics.message;
    EXPECT_LT(solved.statics.maxHeightError, solved.model.statics.heightTolerance);
    for (const MeshDropper& d : solved.mesh.droppers) {
        const double z = solved.statics.positions[static_cast<std::size_t>(d.lowerNode)].z();
        const bool onAux = solved.mesh.wires[static_cast<std::size_t>(d.lowerWire)].name == "AUX";
        EXPECT_NEAR(z, onAux ? 5.6 : 5.3, 1e-5) << "x = " << d.x;
        EXPECT_GT(solved.statics.elementForce[static_cast<std::size_t>(d.element)], 0.0);
    }
    for (const WireTensionSummary& w : solved.statics.wires) {
        EXPECT_NEAR(w.horizontalTension, w.designTension, 1e-7 * w.designTension) << w.wire; // the balance tolerance
    }
}

// The editor's one-click stitch wire: the messenger's droppers on the stitch wire move to it
// (split by span beside the section ends, where no stitch wire hangs), every dropper stays where
// it was, and removing it again gives the unstitched line back.
TEST(Stitch, AddingAndRemovingAStitchWireKeepsEveryDropper) {
    Model plain = stitchedLine(false);
    Model stitched = plain;
    SectionSpec& s = stitched.sections[0];
    StitchDesign design = defaultStitchDesign(s);
    EXPECT_EQ(design.length, 18.0); // spans of 60 m
    EXPECT_EQ(addStitchWire(s, design), "SW");
    EXPECT_THROW(addStitchWire(s, design), std::invalid_argument);
    ASSERT_NO_THROW(validateModel(stitched));
    const Mesh before = buildMesh(plain);
    const Mesh after = buildMesh(stitched);
    ASSERT_EQ(after.droppers.size(), before.droppers.size());
    const auto xs = [](const Mesh& mesh) {
        std::vector<double> x;
        for (const MeshDropper& d : mesh.droppers) {
            x.push_back(d.x);
        }
        std::sort(x.begin(), x.end());
        return x;
    };
    EXPECT_EQ(xs(after), xs(before));
    int onStitch = 0;
    for (std::size_t k = 0; k < after.droppers.size(); ++k) {
        const int upper = after.nodes[static_cast<std::size_t>(after.droppers[k].upperNode)].wire;
        onStitch += after.wires[static_cast<std::size_t>(upper)].role == WireRole::Stitch ? 1 : 0;
    }
    EXPECT_EQ(onStitch, 8); // 5 m either side of supports 1 to 4
    // the same line as written by hand
    const Solved byHand = solve(stitchedLine(true));
    const Solved added = solve(stitched);
    ASSERT_EQ(added.statics.positions.size(), byHand.statics.positions.size());
    for (std::size_t n = 0; n < added.statics.positions.size(); ++n) {
        EXPECT_NEAR(added.statics.positions[n].z(), byHand.statics.positions[n].z(), 1e-9);
    }
    removeStitchWire(s);
    ASSERT_NO_THROW(validateModel(stitched));
    const Mesh back = buildMesh(stitched);
    EXPECT_EQ(xs(back), xs(before));
    EXPECT_EQ(back.nodes.size(), before.nodes.size());
}
