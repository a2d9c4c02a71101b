// Readable names of model keys (study/ParameterLabel): axis titles of the sweep chart and the
// study page instead of JSON pointers.
#include "io/ModelIO.h"
#include "study/ParameterLabel.h"

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

using namespace catenary;
using namespace catenary::study;

TEST(ParameterLabel, UnitsFromTheKeySuffix) {
    EXPECT_EQ(keyUnit("speed_km_h"), "km/h");
    EXPECT_EQ(keyUnit("EA_N"), "N");
    EXPECT_EQ(keyUnit("stiffness_N_per_m"), "N/m");
    EXPECT_EQ(keyUnit("damping_Ns_per_m"), "N s/m");
    EXPECT_EQ(keyUnit("mass_kg_per_m"), "kg/m");
    EXPECT_EQ(keyUnit("mass_kg"), "kg");
    EXPECT_EQ(keyUnit("time_step_s"), "s");
    EXPECT_EQ(keyUnit("output_rate_Hz"), "Hz");
    EXPECT_EQ(keyUnit("viscous_damping_per_s"), "1/s");
    EXPECT_EQ(keyUnit("speed_m_per_s"), "m/s");
    EXPECT_EQ(keyUnit("gravity_m_per_s2"), "m/s²");
    EXPECT_EQ(keyUnit("lift_coefficient_Ns2_per_m2"), "N s²/m²");
    EXPECT_EQ(keyUnit("EI_Nm2"), "N m²");
    EXPECT_EQ(keyUnit("impulse_Ns"), "N s");
    EXPECT_EQ(keyUnit("x_m"), "m");
    EXPECT_EQ(keyUnit("max_uplift_at_supports_mm"), "mm");
    EXPECT_EQ(keyUnit("contact_loss_percent"), "%");
    // no unit: a suffix that is no unit, a key that is only a unit name
    EXPECT_EQ(keyUnit("max_iterations"), "");
    EXPECT_EQ(keyUnit("rho_inf"), "");
    EXPECT_EQ(keyUnit("m"), "");
    EXPECT_EQ(keyUnit("_N"), "");
    EXPECT_EQ(keyWords("time_step_s"), "time step");
    EXPECT_EQ(keyWords("EA_N"), "EA");
    EXPECT_EQ(keyWords("max_iterations"), "max iterations");
}

TEST(ParameterLabel, LabelsOfPointers) {
    EXPECT_EQ(parameterLabel("/train/speed_km_h"), "train speed [km/h]");
    EXPECT_EQ(parameterLabel("/sections/0/droppers/0/EA_N"), "dropper EA [N]");
    EXPECT_EQ(parameterLabel("/sections/1/droppers/12/mass_kg_per_m"), "dropper mass [kg/m]");
    EXPECT_EQ(parameterLabel("/sections/0/wires/1/tension_N"), "wire tension [N]");
    EXPECT_EQ(parameterLabel("/train/pantographs/1/offset_m"), "pantograph offset [m]");
    EXPECT_EQ(parameterLabel("/pantograph_models/0/stages/2/stiffness_N_per_m"), "stage stiffness [N/m]");
    EXPECT_EQ(parameterLabel("/pantograph_models/0/contact_stiffness_N_per_m"),
              "pantograph model contact stiffness [N/m]");
    EXPECT_EQ(parameterLabel("/sections/0/supports/ends/stiffness_N_per_m"), "support ends stiffness [N/m]");
    EXPECT_EQ(parameterLabel("/sections/0/supports/MW/damping_Ns_per_m"), "support MW damping [N s/m]");
    EXPECT_EQ(parameterLabel("/sections/0/supports/intermediate/CW/stiffness_N_per_m"),
              "support intermediate CW stiffness [N/m]");
    EXPECT_EQ(parameterLabel("/sections/0/spans/0/length_m"), "span length [m]");
    EXPECT_EQ(parameterLabel("/sections/0/contact_height_m"), "section contact height [m]");
    EXPECT_EQ(parameterLabel("/pantograph_models/0/lift_table/1/speed_km_h"), "lift table speed [km/h]");
    EXPECT_EQ(parameterLabel("/dynamics/time_step_s"), "dynamics time step [s]");
    EXPECT_EQ(parameterLabel("/dynamics/integrator/rho_inf"), "dynamics integrator rho inf");
    EXPECT_EQ(parameterLabel("/statics/max_iterations"), "statics max iterations");
    EXPECT_EQ(parameterLabel("/analysis/filters/0/high_Hz"), "filter high [Hz]");
    EXPECT_EQ(parameterLabel("/damping/alpha_per_s"), "damping alpha [1/s]");
    EXPECT_EQ(parameterLabel("/loads/0/speed_m_per_s"), "load speed [m/s]");
    EXPECT_EQ(parameterLabel("/gravity_m_per_s2"), "gravity [m/s²]");
    EXPECT_EQ(parameterLabel("/a~1b_m"), "a/b [m]"); // escaped pointer tokens
    // not a pointer (or no key): returned as it is
    EXPECT_EQ(parameterLabel("train/speed_km_h"), "train/speed_km_h");
    EXPECT_EQ(parameterLabel(""), "");
    EXPECT_EQ(parameterLabel("/train/"), "/train/");
    EXPECT_EQ(parameterLabel("/a~2"), "/a~2");
}

TEST(ParameterLabel, NumericKeysOfAModel) {
    const Model model = loadModel(std::filesystem::path(CATENARY_SOURCE_DIR) / "tests" / "sweep" / "tiny-model.json");
    const std::string canonical = serializeModel(model);
    const std::vector<NumericKey> keys = numericKeys(canonical);
    const auto find = [&](const std::string& pointer) {
        return std::find_if(keys.begin(), keys.end(), [&](const NumericKey& k) { return k.pointer == pointer; });
    };
    const auto speed = find("/train/speed_km_h");
    ASSERT_NE(speed, keys.end());
    EXPECT_EQ(speed->label, "train speed [km/h]");
    EXPECT_NEAR(speed->value, model.train.speed * 3.6, 1e-9);
    EXPECT_NE(find("/sections/0/droppers/0/EA_N"), keys.end());
    // every key holds a number the study can set; numbers inside arrays (positions) are left out
    for (const NumericKey& k : keys) {
        EXPECT_TRUE(numberAt(canonical, k.pointer).has_value()) << k.pointer;
        EXPECT_EQ(k.pointer.find("/positions_m/"), std::string::npos) << k.pointer;
        EXPECT_NE(k.label.front(), '/') << k.pointer;
    }
    EXPECT_FALSE(numberAt(canonical, "/train/nothing").has_value());
    EXPECT_FALSE(numberAt(canonical, "/train").has_value()); // an object, not a number
    EXPECT_FALSE(numberAt(canonical, "train").has_value());  // malformed
}
