// Static analysis against closed-form cable solutions and form-finding against the design.
#include "TestModels.h"
#include "fem/Mesh.h"
#include "statics/StaticSolver.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace catenary;

namespace {

double midSpanSag(const Mesh& mesh, const StaticResult& r, int wire, double xMid, double zSupport) {
    int seg = 0;
    double w2 = 0.0;
    EXPECT_TRUE(mesh.locate(wire, xMid, seg, w2));
    const auto& w = mesh.wires[static_cast<std::size_t>(wire)];
    const double z1 = r.positions[static_cast<std::size_t>(w.nodes[static_cast<std::size_t>(seg)])].z();
    const double z2 = r.positions[static_cast<std::size_t>(w.nodes[static_cast<std::size_t>(seg) + 1])].z();
    return zSupport - ((1 - w2) * z1 + w2 * z2);
}

} // namespace

// Balance-weight tensioning keeps H = T, so the sag is that of the catenary with horizontal
// tension T: d = (T/w) (cosh(w L / 2T) - 1), close to the parabola w L^2 / (8 T).
TEST(Statics, SingleSpanSagMatchesTheCatenaryWithTheDesignTension) {
    const double L = 50.0, T = 20000.0, m = 1.35, g = 9.81;
    Model model = test::singleWire(L, T, m, 1.5e7, g, 0.25);
    Mesh mesh = buildMesh(model);
    const StaticResult r = solveStatics(model, mesh);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_LT(r.residual, 1e-6);
    EXPECT_NEAR(r.wires[0].horizontalTension, T, 1e-4 * T * 1e-3);
    const double w = m * g;
    const double parabola = w * L * L / (8 * T);
    const double catenaryExact = T / w * (std::cosh(w * L / (2 * T)) - 1.0);
    const double sag = midSpanSag(mesh, r, 0, L / 2, 5.3);
    EXPECT_NEAR(parabola, 0.2069297, 1e-7);
    // The load is lumped at nodes by element length: the nodes lie on the funicular polygon
    // whose vertices are on the parabola; the catenary differs by (wL/T)^2/48 = 2.3e-5.
    EXPECT_NEAR(sag / parabola - 1.0, 0.0, 3e-5);
    EXPECT_NEAR(sag / catenaryExact - 1.0, 0.0, 5e-5);
}

// A wire cut to a fixed length (terminations without balance weights) against the exact elastic
// catenary (Irvine 1981): for level supports with horizontal tension H, unstretched length L0,
// weight per unstretched length w0, total weight W = w0 L0:
//   L = H L0 / EA + (2H / w0) asinh(W / 2H),
//   d = (H / w0) (sqrt(1 + (W / 2H)^2) - 1) + W L0 / (8 EA).
TEST(Statics, FixedLengthSpanMatchesTheExactElasticCatenary) {
    const double L = 60.0, T = 16000.0, m = 1.07, g = 9.81, ea = 1.16e7;
    Model model = test::singleWire(L, T, m, ea, g, 0.1);
    model.sections[0].wires[0].tensioning = Tensioning::Fixed;
    Mesh mesh = buildMesh(model);
    double l0 = 0.0, weight = 0.0;
    for (const MeshElement& e : mesh.elements) {
        l0 += e.restLength;
        weight += e.massPerLength * e.designLength * g;
    }
    const StaticResult r = solveStatics(model, mesh);
    ASSERT_TRUE(r.converged) << r.message;
    const double w0 = weight / l0;
    // Newton on the span equation for H.
    double H = T;
    for (int i = 0; i < 50; ++i) {
        const double a = weight / (2 * H);
        const double f = H * l0 / ea + 2 * H / w0 * std::asinh(a) - L;
        const double df = l0 / ea + 2 / w0 * std::asinh(a) - 2 * H / w0 * a / H / std::sqrt(1 + a * a);
        H -= f / df;
    }
    const double a = weight / (2 * H);
    const double dExact = H / w0 * (std::sqrt(1 + a * a) - 1) + weight * l0 / (8 * ea);
    EXPECT_GT(H, T); // the sag stretches the wire
    EXPECT_NEAR(r.wires[0].horizontalTension / H - 1.0, 0.0, 2e-6);
    EXPECT_NEAR(midSpanSag(mesh, r, 0, L / 2, 5.3) / dExact - 1.0, 0.0, 2e-5);
}

TEST(Statics, StaticPointForceOnATautWireGivesFLOver4T) {
    Model model = test::singleWire(50.0, 20000.0, 1.0, 1.5e7, 0.0, 0.25);
    LoadSpec f;
    f.kind = LoadKind::StaticPoint;
    f.wire = "W";
    f.x = 25.0;
    f.force = 10.0;
    model.loads.push_back(f);
    Mesh mesh = buildMesh(model);
    const StaticResult r = solveStatics(model, mesh);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_NEAR(-midSpanSag(mesh, r, 0, 25.0, 5.3), 10.0 * 50.0 / (4 * 20000.0), 1e-6); // 6.25 mm
}

// Form-finding: the computed contact-wire heights are the designed ones at every dropper.
TEST(Statics, FormFindingReachesTheDesignedContactWireHeights) {
    for (double presag : {0.0, 0.055}) {
        Model model = test::simpleCatenary(4, 55.0, presag, {4.5, 10.25, 16.0, 21.75, 27.5, 33.25, 39.0, 44.75, 50.5});
        Mesh mesh = buildMesh(model);
        const StaticResult r = solveStatics(model, mesh);
        ASSERT_TRUE(r.converged) << r.message;
        EXPECT_LT(r.maxHeightError, model.statics.heightTolerance);
        for (const MeshDropper& d : mesh.droppers) {
            const double xi = (d.x - 55.0 * d.span) / 55.0;
            const double design = 5.3 - 4.0 * presag * xi * (1 - xi);
            EXPECT_NEAR(r.positions[static_cast<std::size_t>(d.lowerNode)].z(), design, 1e-5);
            EXPECT_GT(r.elementForce[static_cast<std::size_t>(d.element)], 0.0);
        }
        // Balance weights keep both wires at their design tension.
        EXPECT_NEAR(r.wires[0].horizontalTension, 16000.0, 0.01);
        EXPECT_NEAR(r.wires[1].horizontalTension, 20000.0, 0.01);
        // Vertical balance of the contact wire: dropper pulls plus support reactions carry its
        // weight, the lower clamps and the lower halves of the droppers.
        double up = 0.0, weight = 0.0;
        for (const MeshDropper& d : mesh.droppers) {
            const MeshElement& e = mesh.elements[static_cast<std::size_t>(d.element)];
            const Eigen::Vector3d dir = (r.positions[static_cast<std::size_t>(d.upperNode)] -
                                         r.positions[static_cast<std::size_t>(d.lowerNode)]).normalized();
            up += r.elementForce[static_cast<std::size_t>(d.element)] * dir.z();
            weight += (0.165 + 0.5 * e.massPerLength * e.designLength) * 9.81;
        }
        for (int ei : mesh.wires[1].elements) {
            const MeshElement& e = mesh.elements[static_cast<std::size_t>(ei)];
            weight += e.massPerLength * e.designLength * 9.81;
        }
        for (std::size_t s = 0; s < mesh.supports.size(); ++s) {
            if (mesh.nodes[static_cast<std::size_t>(mesh.supports[s].node)].wire == 1) {
                up += r.reactionZ[s];
            }
        }
        EXPECT_NEAR(up / weight, 1.0, 1e-8);
    }
}

TEST(Statics, FixedPointIterationWithRelaxationReachesTheSameEquilibrium) {
    Model model = test::simpleCatenary(2, 50.0, 0.0);
    Mesh meshNewton = buildMesh(model);
    const StaticResult newton = solveStatics(model, meshNewton);
    model.statics.method = StaticMethod::FixedPoint;
    model.statics.relaxation = 0.7;
    model.statics.maxIterations = 400;
    Mesh meshFixed = buildMesh(model);
    const StaticResult fixed = solveStatics(model, meshFixed);
    ASSERT_TRUE(newton.converged) << newton.message;
    ASSERT_TRUE(fixed.converged) << fixed.message;
    EXPECT_GT(fixed.iterations, newton.iterations);
    for (std::size_t n = 0; n < newton.positions.size(); ++n) {
        EXPECT_LT((newton.positions[n] - fixed.positions[n]).norm(), 1e-6);
    }
}

// A truss support: one vertical member from an anchor 1.5 m above the wire holds the middle of
// a two-span wire. The member stretches by R l / EA under the reaction R it carries, and the
// wire is continuous over it.
TEST(Statics, TrussSupportHoldsTheWireThroughItsMember) {
    Model model = test::singleWire(50.0, 20000.0, 1.35, 1.5e7, 9.81, 0.25);
    model.sections[0].spanLengths = {50.0, 50.0};
    SupportSpec truss;
    truss.kind = SupportKind::Truss;
    TrussMember member;
    member.dz = 1.5;
    member.axialStiffness = 2.0e6;
    truss.members.push_back(member);
    model.sections[0].supports = {{"W", truss}};
    Mesh mesh = buildMesh(model);
    const StaticResult r = solveStatics(model, mesh);
    ASSERT_TRUE(r.converged) << r.message;
    int memberElement = -1;
    for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
        if (mesh.elements[i].kind == ElementKind::TrussMember) {
            memberElement = static_cast<int>(i);
        }
    }
    ASSERT_GE(memberElement, 0);
    const MeshElement& e = mesh.elements[static_cast<std::size_t>(memberElement)];
    const double force = r.elementForce[static_cast<std::size_t>(memberElement)];
    // By symmetry the member carries the weight of one span (50 m of wire).
    EXPECT_NEAR(force, 1.35 * 9.81 * 50.0, 0.01 * 1.35 * 9.81 * 50.0);
    const double drop = 5.3 - r.positions[static_cast<std::size_t>(e.node1)].z();
    EXPECT_NEAR(drop, force * 1.5 / 2.0e6, 1e-6);
}

// Elasticity of a taut wire: the uplift per unit force at x is x (L - x) / (T L); of a simple
// catenary it is largest at mid-span and smallest at the supports.
TEST(Statics, ElasticityOfATautWireAndOfASimpleCatenary) {
    Model wireModel = test::singleWire(50.0, 20000.0, 1.0, 1.5e7, 0.0, 0.25);
    Mesh wireMesh = buildMesh(wireModel);
    const StaticResult wireStatics = solveStatics(wireModel, wireMesh);
    const auto curves = staticElasticity(wireModel, wireMesh, wireStatics, 1.0);
    ASSERT_EQ(curves.size(), 1u);
    for (std::size_t i = 0; i < curves[0].x.size(); ++i) {
        const double x = curves[0].x[i];
        EXPECT_NEAR(curves[0].elasticity[i], x * (50.0 - x) / (20000.0 * 50.0), 1e-9) << x;
    }
    Model model = test::simpleCatenary(3, 50.0, 0.0);
    Mesh mesh = buildMesh(model);
    const StaticResult statics = solveStatics(model, mesh);
    const auto cat = staticElasticity(model, mesh, statics, 1.0);
    ASSERT_EQ(cat.size(), 1u);
    double atSupport = 0.0, atMid = 0.0;
    for (std::size_t i = 0; i < cat[0].x.size(); ++i) {
        if (std::abs(cat[0].x[i] - 50.0) < 1e-9) {
            atSupport = cat[0].elasticity[i];
        }
        if (std::abs(cat[0].x[i] - 75.0) < 1e-9) {
            atMid = cat[0].elasticity[i];
        }
    }
    EXPECT_GT(atSupport, 0.0);
    EXPECT_GT(atMid, 1.5 * atSupport);
    // Of the order of a simple catenary's 0.3-0.6 mm/N at mid-span.
    EXPECT_GT(atMid, 0.2e-3);
    EXPECT_LT(atMid, 1.0e-3);
}
