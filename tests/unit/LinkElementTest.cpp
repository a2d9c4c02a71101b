#include "fem/Assembly.h"

#include <gtest/gtest.h>

using namespace catenary;
using Eigen::Vector3d;

TEST(LinkElement, ForceFollowsHookeAndUnloadsInCompression) {
    const double ea = 2.0e5, l0 = 1.0;
    LinkState s = linkState(Vector3d(0, 0, 0), Vector3d(0, 0, -1.001), l0, ea, true);
    EXPECT_NEAR(s.force, ea * 0.001, 1e-6);
    EXPECT_FALSE(s.slack);
    EXPECT_NEAR(s.direction.z(), -1.0, 1e-15);
    s = linkState(Vector3d(0, 0, 0), Vector3d(0, 0, -0.999), l0, ea, true);
    EXPECT_EQ(s.force, 0.0);
    EXPECT_TRUE(s.slack);
    EXPECT_TRUE(linkTangent(s, l0, ea).isZero());
    // A truss member carries compression.
    s = linkState(Vector3d(0, 0, 0), Vector3d(0.999, 0, 0), l0, ea, false);
    EXPECT_NEAR(s.force, -ea * 0.001, 1e-6);
}

TEST(LinkElement, TangentMatchesFiniteDifferencesOfTheNodalForce) {
    const double ea = 1.5e7, l0 = 0.2499;
    const Vector3d x1(0.1, -0.05, 5.3), x2(0.35, 0.02, 5.28);
    const LinkState s = linkState(x1, x2, l0, ea, true);
    const Eigen::Matrix3d k = linkTangent(s, l0, ea);
    const double h = 1e-7;
    for (int j = 0; j < 3; ++j) {
        Vector3d xp = x2, xm = x2;
        xp[j] += h;
        xm[j] -= h;
        const LinkState sp = linkState(x1, xp, l0, ea, true);
        const LinkState sm = linkState(x1, xm, l0, ea, true);
        const Vector3d dF = (sp.force * sp.direction - sm.force * sm.direction) / (2 * h); // force on node 2 is -N e
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(k(i, j), dF[i], 1e-6 * k.norm()) << i << "," << j;
        }
    }
}

TEST(LinkElement, TangentOfATautStringIsTensionOverLengthTransversely) {
    const double ea = 1.5e7, tension = 20000.0, l = 0.25;
    const double l0 = l * ea / (ea + tension);
    const LinkState s = linkState(Vector3d(0, 0, 0), Vector3d(l, 0, 0), l0, ea, true);
    EXPECT_NEAR(s.force, tension, 1e-6);
    const Eigen::Matrix3d k = linkTangent(s, l0, ea);
    EXPECT_NEAR(k(1, 1), tension / l, 1e-6);
    EXPECT_NEAR(k(2, 2), tension / l, 1e-6);
    EXPECT_NEAR(k(0, 0), ea / l0, 1e-3);
    EXPECT_NEAR(k(0, 2), 0.0, 1e-9);
}
