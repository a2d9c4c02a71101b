#include "model/Model.h"

#include <gtest/gtest.h>

using namespace catenary;

TEST(Integrator, GeneralizedAlphaParametersFollowChungHulbert) {
    const IntegratorSpec s = generalizedAlphaIntegrator(0.1);
    EXPECT_NEAR(s.alphaM, (0.2 - 1.0) / 1.1, 1e-15);
    EXPECT_NEAR(s.alphaF, 0.1 / 1.1, 1e-15);
    EXPECT_NEAR(s.gamma, 0.5 + s.alphaF - s.alphaM, 1e-15);
    EXPECT_NEAR(s.beta, 0.25 * (s.gamma + 0.5) * (s.gamma + 0.5), 1e-15);
    EXPECT_NEAR(s.alphaM, -0.727272727, 1e-9);
    EXPECT_NEAR(s.alphaF, 0.090909091, 1e-9);
    EXPECT_NEAR(s.gamma, 1.318181818, 1e-9);
    EXPECT_NEAR(s.beta, 0.826446281, 1e-9);
}

TEST(Integrator, RhoInfOneIsTheTrapezoidalRule) {
    const IntegratorSpec s = generalizedAlphaIntegrator(1.0);
    EXPECT_NEAR(s.alphaM, 0.5, 1e-15);
    EXPECT_NEAR(s.alphaF, 0.5, 1e-15);
    EXPECT_NEAR(s.gamma, 0.5, 1e-15);
    EXPECT_NEAR(s.beta, 0.25, 1e-15);
}

TEST(Integrator, NamedShorthandsOfTheSeedPaper) {
    const auto trap = namedIntegrator("trapezoidal");
    ASSERT_TRUE(trap);
    EXPECT_EQ(trap->beta, 0.25);
    EXPECT_EQ(trap->gamma, 0.5);
    EXPECT_EQ(trap->alphaM, 0.0);
    const auto diss = namedIntegrator("newmark-0.3025-0.6");
    ASSERT_TRUE(diss);
    EXPECT_EQ(diss->beta, 0.3025);
    EXPECT_EQ(diss->gamma, 0.6);
    const auto ga = namedIntegrator("generalized-alpha-0.1");
    ASSERT_TRUE(ga);
    ASSERT_TRUE(ga->rhoInf);
    EXPECT_EQ(*ga->rhoInf, 0.1);
    EXPECT_FALSE(namedIntegrator("euler"));
}
