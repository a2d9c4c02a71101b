// The accuracy rule (model/DiscretizationRule.h): the integrator error measure against the
// known leading terms, and the element size and time step it gives on the 2002 reference case.
#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "model/DiscretizationRule.h"
#include "run/Warnings.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace catenary;

TEST(DiscretizationRule, TrapezoidalRuleHasOnlyItsPeriodErrorOmegaSquaredOver12) {
    const IntegratorSpec trapezoidal = newmarkIntegrator(0.25, 0.5);
    for (double w : {0.05, 0.1, 0.2}) {
        EXPECT_NEAR(integratorError(trapezoidal, w), w * w / 12.0, 0.02 * w * w / 12.0) << w;
    }
}

TEST(DiscretizationRule, DissipativeNewmarkIsFirstOrderThroughItsDamping) {
    // Algorithmic damping ratio (gamma - 1/2) Omega / 2 for small Omega: twice that is 0.1 Omega.
    const IntegratorSpec newmark = newmarkIntegrator(0.3025, 0.6);
    for (double w : {0.01, 0.05, 0.1}) {
        EXPECT_NEAR(integratorError(newmark, w), 0.1 * w, 0.03 * 0.1 * w) << w;
    }
}

TEST(DiscretizationRule, GeneralizedAlphaIsSecondOrder) {
    const IntegratorSpec ga = generalizedAlphaIntegrator(0.1);
    const double e1 = integratorError(ga, 0.02), e2 = integratorError(ga, 0.01);
    EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.1);
}

TEST(DiscretizationRule, ChoiceOnThe2002CaseAt250KmPerHour) {
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/en50318-2002-250.json");
    const DiscretizationChoice c = chooseDiscretization(m, 0.02);
    // c = sqrt(20000 / 1.35) = 121.7 m/s (the contact wire), v = 69.44 m/s, f = 20 Hz:
    // wavelength (c - v) / f = 2.614 m, element 2.614 sqrt(0.48) / (2 pi) = 0.2883 m.
    EXPECT_NEAR(c.waveSpeed_m_s, std::sqrt(20000.0 / 1.35), 1e-9);
    EXPECT_NEAR(c.wavelength_m, (std::sqrt(20000.0 / 1.35) - 250.0 / 3.6) / 20.0, 1e-9);
    EXPECT_NEAR(c.element_m, c.wavelength_m * std::sqrt(0.48) / (2.0 * std::numbers::pi), 1e-12);
    // newmark-0.3025-0.6: 0.1 omega dt = 0.02 at 46.57 Hz on the wire gives dt of about 0.68 ms.
    EXPECT_NEAR(c.wireFrequency_Hz, 46.57, 0.01);
    EXPECT_NEAR(c.timeStep_s, 0.02 / (0.1 * 2.0 * std::numbers::pi * c.wireFrequency_Hz), 0.03 * 0.000684);
    EXPECT_LE(c.integratorError, 0.02 * (1.0 + 1e-9));
    EXPECT_FALSE(c.timeStepCapped);
    // The model then runs with them.
    m.discretization.accuracy = 0.02;
    EXPECT_DOUBLE_EQ(elementLength(m), c.element_m);
}

TEST(DiscretizationRule, RefusesATrainNearTheWaveSpeed) {
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/en50318-2002-250.json");
    m.train.speed = 120.0; // m/s, 0.986 of the contact wire's wave speed
    EXPECT_THROW(chooseDiscretization(m, 0.02), ModelError);
}

TEST(DiscretizationRule, AccuracyKeyRoundTripsAndIsRefusedWhereTheRuleCannotApply) {
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/en50318-2002-250.json");
    m.discretization.accuracy = 0.02;
    const Model back = parseModel(serializeModel(m));
    ASSERT_TRUE(back.discretization.accuracy.has_value());
    EXPECT_DOUBLE_EQ(*back.discretization.accuracy, 0.02);
    m.train.speed = 430.0 / 3.6; // 98 % of the contact wire's wave speed
    try {
        validateModel(m);
        ADD_FAILURE() << "accepted";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.path(), "/discretization/accuracy");
        EXPECT_NE(std::string(e.what()).find("98 % of the slowest wave speed"), std::string::npos) << e.what();
    }
    m.train.speed = 250.0 / 3.6;
    m.discretization.accuracy = 0.9;
    EXPECT_THROW(validateModel(m), ModelError); // above the bound 0.5
}

TEST(DiscretizationRule, TwoPantographsWithAnAccuracyAreWarnedAbout) {
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/dc-two-contact-wires.json");
    m.discretization.accuracy = 0.02;
    bool warned = false;
    for (const RunWarning& w : modelWarnings(m, true)) {
        warned = warned || (w.key == "/discretization/accuracy" && w.message.find("trailing") != std::string::npos);
    }
    EXPECT_TRUE(warned);
    m.train.pantographs.resize(1);
    for (const RunWarning& w : modelWarnings(m, true)) {
        EXPECT_NE(w.key, "/discretization/accuracy") << w.message;
    }
}
