#include "TestModels.h"
#include "fem/Assembly.h"
#include "fem/Mesh.h"

#include <gtest/gtest.h>

using namespace catenary;

TEST(Mesh, PutsNodesAtSupportsAndDroppersWithinTheElementLength) {
    Model m = test::simpleCatenary(2, 50.0);
    m.discretization.maxElementLength = 1.0;
    const Mesh mesh = buildMesh(m);
    ASSERT_EQ(mesh.wires.size(), 2u);
    EXPECT_EQ(mesh.droppers.size(), 14u);
    for (const MeshWire& w : mesh.wires) {
        for (std::size_t i = 1; i < w.nodes.size(); ++i) {
            const double dx = mesh.nodes[static_cast<std::size_t>(w.nodes[i])].design.x() -
                              mesh.nodes[static_cast<std::size_t>(w.nodes[i - 1])].design.x();
            EXPECT_GT(dx, 0.0);
            EXPECT_LE(dx, 1.0 + 1e-9);
        }
        EXPECT_DOUBLE_EQ(mesh.nodes[static_cast<std::size_t>(w.nodes.front())].design.x(), 0.0);
        EXPECT_DOUBLE_EQ(mesh.nodes[static_cast<std::size_t>(w.nodes.back())].design.x(), 100.0);
    }
    for (const MeshDropper& d : mesh.droppers) {
        EXPECT_DOUBLE_EQ(mesh.nodes[static_cast<std::size_t>(d.upperNode)].design.x(), d.x);
        EXPECT_DOUBLE_EQ(mesh.nodes[static_cast<std::size_t>(d.lowerNode)].design.x(), d.x);
        EXPECT_GT(mesh.nodes[static_cast<std::size_t>(d.upperNode)].design.z(),
                  mesh.nodes[static_cast<std::size_t>(d.lowerNode)].design.z());
    }
    // 2 spans: 3 supports per wire.
    EXPECT_EQ(mesh.supports.size(), 6u);
}

TEST(Mesh, NodesAreNumberedAlongTheTrackSoTheBandwidthDoesNotGrowWithLength) {
    int kdShort = 0, kdLong = 0;
    for (int spans : {2, 20}) {
        const Mesh mesh = buildMesh(test::simpleCatenary(spans, 50.0));
        for (std::size_t i = 1; i < mesh.nodes.size(); ++i) {
            EXPECT_LE(mesh.nodes[i - 1].design.x(), mesh.nodes[i].design.x() + 1e-12);
        }
        std::vector<std::array<bool, 3>> fixed(mesh.nodes.size(), {false, false, false});
        const DofMap dofs = numberDofs(mesh, fixed);
        EXPECT_EQ(dofs.count, static_cast<int>(3 * mesh.nodes.size()));
        (spans == 2 ? kdShort : kdLong) = dofs.bandwidth;
    }
    EXPECT_EQ(kdShort, kdLong);
    EXPECT_LE(kdLong, 17); // two wires: at most 3 nodes x 3 DOFs apart, plus bending stencils
}

TEST(Mesh, LocatesPointsOnAWireWithLinearWeights) {
    const Mesh mesh = buildMesh(test::singleWire(50.0));
    int seg = -1;
    double w2 = -1.0;
    ASSERT_TRUE(mesh.locate(0, 25.1, seg, w2));
    EXPECT_EQ(seg, 100);
    EXPECT_NEAR(w2, 0.4, 1e-9);
    EXPECT_FALSE(mesh.locate(0, 50.5, seg, w2));
}

TEST(Mesh, AppliesStaggerAndPresagToTheDesignGeometry) {
    Model m = test::simpleCatenary(2, 50.0, 0.05);
    m.sections[0].wires[1].stagger = {0.2, -0.2};
    const Mesh mesh = buildMesh(m);
    const MeshWire& cw = mesh.wires[1];
    int seg = 0;
    double w2 = 0;
    ASSERT_TRUE(mesh.locate(1, 25.0, seg, w2));
    const auto& mid = mesh.nodes[static_cast<std::size_t>(cw.nodes[static_cast<std::size_t>(seg) + (w2 > 0.5 ? 1 : 0)])].design;
    EXPECT_NEAR(mid.z(), 5.3 - 0.05, 1e-9);
    EXPECT_NEAR(mid.y(), 0.0, 1e-9);
    EXPECT_NEAR(mesh.nodes[static_cast<std::size_t>(cw.nodes.front())].design.y(), 0.2, 1e-12);
    EXPECT_NEAR(designHeight(m, cw, 25.0), 5.25, 1e-12);
}
