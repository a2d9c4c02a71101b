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

// The dispersion of linear elements on a string against its leading terms: (k h)^2 / 24 for the
// consistent (too high) and lumped (too low) mass, (k h)^4 / 480 for their average.
TEST(DiscretizationRule, DispersionOfTheMassMatricesOnAString) {
    const double lambda = 2.0; // m
    for (double h : {0.02, 0.04, 0.08}) {
        const double theta = 2.0 * std::numbers::pi * h / lambda;
        const double second = theta * theta / 24.0, fourth = std::pow(theta, 4) / 480.0;
        EXPECT_NEAR(dispersionError(20000.0, 1.35, 0.0, MassMatrix::Consistent, lambda, h), second, 0.02 * second);
        EXPECT_NEAR(dispersionError(20000.0, 1.35, 0.0, MassMatrix::Lumped, lambda, h), second, 0.02 * second);
        EXPECT_NEAR(dispersionError(20000.0, 1.35, 0.0, MassMatrix::Averaged, lambda, h), fourth, 0.02 * fourth);
    }
    EXPECT_TRUE(std::isinf(dispersionError(20000.0, 1.35, 0.0, MassMatrix::Averaged, lambda, 1.0)));
}

// With the averaged mass the rule takes elements 2-3 times longer for the same accuracy: the
// mesh's half of it, eps / 2 = 0.01, gives (480 eps / 2)^(1/4) against (24 eps / 2)^(1/2) on a
// string, less the contact wire's bending (EI = 195 N m^2 on the 2002 case), whose error the
// averaging does not cancel.
TEST(DiscretizationRule, AveragedMassTakesLongerElements) {
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/en50318-2002-250.json");
    const DiscretizationChoice consistent = chooseDiscretization(m, 0.02);
    m.discretization.mass = MassMatrix::Averaged;
    const DiscretizationChoice averaged = chooseDiscretization(m, 0.02);
    const double ratio = averaged.element_m / consistent.element_m;
    EXPECT_GT(ratio, 2.0);
    EXPECT_LT(ratio, std::pow(480.0 * 0.01, 0.25) / std::sqrt(24.0 * 0.01));
    EXPECT_LE(averaged.combinedError, 0.02 * (1.0 + 1e-9));
}

// Space and time errors compound with their signs: the trapezoidal rule lengthens the period
// and the consistent mass shortens it, so the step may be longer than the rule's own error
// alone would allow (Omega^2 / 12 = 0.02); with the averaged mass both lengthen it.
TEST(DiscretizationRule, MeshAndStepShiftsCompoundWithTheirSigns) {
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/en50318-2002-250.json");
    m.dynamics.integrator = newmarkIntegrator(0.25, 0.5);
    const DiscretizationChoice consistent = chooseDiscretization(m, 0.02);
    EXPECT_NEAR(consistent.meshError, 0.01, 1e-6);
    const double omega = 2.0 * std::numbers::pi * consistent.wireFrequency_Hz; // rad/s
    EXPECT_GT(omega * consistent.timeStep_s, std::sqrt(12.0 * 0.02));
    EXPECT_NEAR(consistent.combinedError, 0.02, 1e-6);
    m.discretization.mass = MassMatrix::Averaged;
    const DiscretizationChoice averaged = chooseDiscretization(m, 0.02);
    EXPECT_LT(omega * averaged.timeStep_s, std::sqrt(12.0 * 0.02));
    EXPECT_NEAR(averaged.combinedError, 0.02, 1e-6);
}

TEST(DiscretizationRule, ChoiceOnThe2002CaseAt250KmPerHour) {
    Model m = loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/en50318-2002-250.json");
    const DiscretizationChoice c = chooseDiscretization(m, 0.02);
    // c = sqrt(20000 / 1.35) = 121.7 m/s (the contact wire), v = 69.44 m/s, f = 20 Hz:
    // wavelength (c - v) / f = 2.614 m, element about 2.614 sqrt(0.24) / (2 pi) = 0.2038 m, where
    // the frequency error of that wave on the mesh is half the accuracy, 1 %.
    EXPECT_NEAR(c.waveSpeed_m_s, std::sqrt(20000.0 / 1.35), 1e-9);
    EXPECT_NEAR(c.wavelength_m, (std::sqrt(20000.0 / 1.35) - 250.0 / 3.6) / 20.0, 1e-9);
    EXPECT_NEAR(c.element_m, c.wavelength_m * std::sqrt(0.24) / (2.0 * std::numbers::pi), 0.03 * 0.2038);
    // The messenger (16 kN, 1.08 kg/m, EI 131.7 N m^2) has the same wave speed; the stiffer
    // contact wire (EI 195 N m^2) decides.
    EXPECT_NEAR(dispersionError(20000.0, 1.35, 195.0, MassMatrix::Consistent, c.wavelength_m, c.element_m), 0.01,
                1e-6);
    // newmark-0.3025-0.6: the mesh's +1 % and the damping term 0.1 omega dt share 2 % at
    // 46.57 Hz on the wire (1.01 x that on the mesh): damping alone would leave 0.01 / (0.1 x 2 pi
    // x 47.0 Hz) = 0.34 ms; the scheme's period elongation offsets part of the mesh's shift
    // (0.375 ms). Without the mesh's share it was 0.68 ms.
    EXPECT_NEAR(c.wireFrequency_Hz, 46.57, 0.01);
    EXPECT_GT(c.timeStep_s, 0.01 / (0.1 * 2.0 * std::numbers::pi * 1.01 * c.wireFrequency_Hz));
    EXPECT_NEAR(c.timeStep_s, 0.375e-3, 0.005e-3);
    EXPECT_NEAR(c.combinedError, 0.02, 1e-6);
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
