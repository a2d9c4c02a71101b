// Warnings about allowed-but-suspect input (run/Warnings), the refusal of a train off the line,
// the stability conditions of the integrator, and where the warnings go: summary.json and the
// command line's stderr.
#include "run/Warnings.h"

#include "TestModels.h"
#include "dynamics/StateCheck.h"
#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "run/Job.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

using namespace catenary;
namespace fs = std::filesystem;

namespace {

Model sample250() {
    return loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/en50318-2002-250.json");
}

std::vector<RunWarning> withKey(const std::vector<RunWarning>& all, const std::string& key) {
    std::vector<RunWarning> out;
    for (const RunWarning& w : all) {
        if (w.key == key) {
            out.push_back(w);
        }
    }
    return out;
}

} // namespace

TEST(Warnings, ReferenceSampleHasNone) {
    EXPECT_TRUE(modelWarnings(sample250()).empty());
}

TEST(Warnings, SpeedAgainstSeventyPercentOfTheContactWireWaveSpeed) {
    // Contact wire 20 kN, 1.35 kg/m: c = 121.7 m/s = 438 km/h; 70 % of it is 307 km/h.
    Model m = sample250();
    m.train.speed = 300.0 / 3.6; // 68 %
    EXPECT_TRUE(withKey(modelWarnings(m), "/train/speed_km_h").empty());
    m.train.speed = 320.0 / 3.6; // 73 %
    const auto at320 = withKey(modelWarnings(m), "/train/speed_km_h");
    ASSERT_EQ(at320.size(), 1u);
    EXPECT_NE(at320[0].message.find("73 % of the wave speed sqrt(T/m) = 438 km/h of wire CW"),
              std::string::npos)
        << at320[0].message;
    m.train.speed = 600.0 / 3.6; // faster than both wires' waves (messenger: 440 km/h)
    const auto at600 = withKey(modelWarnings(m), "/train/speed_km_h");
    ASSERT_EQ(at600.size(), 2u);
    EXPECT_NE(at600[0].message.find("exceeds the wave speed sqrt(T/m) = 440 km/h of wire MW"),
              std::string::npos)
        << at600[0].message;
    EXPECT_NE(at600[1].message.find("exceeds the wave speed sqrt(T/m) = 438 km/h of wire CW"),
              std::string::npos)
        << at600[1].message;
}

TEST(Warnings, ImplausibleInputsNameTheirKey) {
    Model m = sample250();
    m.pantographModels[0].staticForce = 3000.0;
    m.pantographModels[0].contactStiffness = 1e8;
    m.pantographModels[0].stages[0].mass = 0.01;
    m.sections[0].wires[1].massPerLength = 13.5; // a unit slip: 10x
    const auto w = modelWarnings(m);
    EXPECT_EQ(withKey(w, "/pantograph_models/0/static_force_N").size(), 1u);
    EXPECT_EQ(withKey(w, "/pantograph_models/0/contact_stiffness_N_per_m").size(), 1u);
    EXPECT_EQ(withKey(w, "/pantograph_models/0/stages/0/mass_kg").size(), 1u);
    ASSERT_EQ(withKey(w, "/sections/0/wires/1/mass_kg_per_m").size(), 1u);
    EXPECT_NE(
        withKey(w, "/pantograph_models/0/static_force_N")[0].message.find("3000 N is outside the plausible "
                                                                          "range 20-400 N"),
        std::string::npos);
    // The static analysis alone keeps the wire's warnings and drops the pantograph's: the heavy
    // wire's own, and the messenger's sag under it, (1.07 + 13.5) x 9.81 x 60^2 / (8 x 16000) = 4.0 m
    const auto statics = modelWarnings(m, false);
    ASSERT_EQ(statics.size(), 2u);
    EXPECT_EQ(statics[0].key, "/sections/0/spans");
    EXPECT_NE(statics[0].message.find("the messenger would sag 4 m"), std::string::npos) << statics[0].message;
    EXPECT_EQ(statics[1].key, "/sections/0/wires/1/mass_kg_per_m");
}

TEST(Warnings, TrainEntirelyOffTheLineIsRefused) {
    Model m = sample250(); // line 0..600 m, 8.64 s at 250 km/h: 600 m of path
    m.train.start = -2000.0;
    try {
        checkTrainOnLine(m);
        FAIL() << "no error";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.path(), "/train/start_m");
        EXPECT_NE(e.problem().find("travels -2000..-1400 m"), std::string::npos) << e.problem();
    }
    EXPECT_THROW(runJob(m, true), ModelError);
    EXPECT_NO_THROW(runJob(m, false)); // statics need no train
    // Partly off the line (starts 100 m before it): allowed, with the length off the line.
    m.train.start = -100.0;
    EXPECT_NO_THROW(checkTrainOnLine(m));
    const auto w = withKey(modelWarnings(m), "/train/start_m");
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].message.find("under no contact wire for 100 m"), std::string::npos) << w[0].message;
}

TEST(Warnings, IntegratorStabilityConditions) {
    for (const char* name : {"trapezoidal", "newmark-0.3025-0.6", "generalized-alpha-0.1"}) {
        EXPECT_EQ(conditionalStability(coefficientsOf(*namedIntegrator(name))), "") << name;
    }
    for (double rho : {0.0, 0.3, 0.8, 1.0}) {
        EXPECT_EQ(conditionalStability(coefficientsOf(generalizedAlphaIntegrator(rho))), "") << rho;
    }
    EXPECT_EQ(conditionalStability(coefficientsOf(newmarkIntegrator(0.0, 0.5))), "beta = 0 < gamma/2 = 0.25");
    EXPECT_EQ(conditionalStability(coefficientsOf(newmarkIntegrator(0.3, 0.7))),
              "beta = 0.3 < gamma/2 = 0.35");
    EXPECT_EQ(conditionalStability(coefficientsOf(newmarkIntegrator(0.25, 0.5))), "");
    Model m = sample250();
    m.dynamics.integrator = newmarkIntegrator(0.0, 0.5);
    const auto w = withKey(modelWarnings(m), "/dynamics/integrator/beta");
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].message.find("only conditionally stable (beta = 0 < gamma/2 = 0.25)"), std::string::npos);
}

TEST(Warnings, SummaryAlwaysListsThem) {
    const fs::path dir = fs::temp_directory_path() / "catenary-warnings-summary";
    fs::remove_all(dir);
    Model m = test::simpleCatenary(2);
    JobResult clean = runJob(m, false);
    writeResults(m, clean, dir);
    nlohmann::json s = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
    ASSERT_TRUE(s.contains("warnings"));
    EXPECT_TRUE(s["warnings"].is_array());
    EXPECT_TRUE(s["warnings"].empty());
    m.sections[0].wires[1].massPerLength = 0.01;
    const JobResult suspect = runJob(m, false);
    writeResults(m, suspect, dir);
    s = nlohmann::json::parse(std::ifstream(dir / "summary.json"));
    ASSERT_EQ(s["warnings"].size(), 1u);
    EXPECT_EQ(s["warnings"][0]["key"], "/sections/0/wires/1/mass_kg_per_m");
    EXPECT_NE(s["warnings"][0]["message"].get<std::string>().find("0.01 kg/m"), std::string::npos);
}

TEST(Warnings, CommandLinePrintsOneLinePerWarning) {
    const fs::path dir = fs::temp_directory_path() / "catenary-warnings-cli";
    fs::remove_all(dir);
    fs::create_directories(dir);
    Model m = test::simpleCatenary(2);
    m.name = "light wire";
    m.sections[0].wires[1].massPerLength = 0.01;
    saveModel(m, dir / "model.json");
    const std::string cmd = std::string(CATENARY_CLI_PATH) + " static " + (dir / "model.json").string() +
                            " --out " + (dir / "out").string() + " --quiet 2>&1 >/dev/null";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string err;
    std::array<char, 4096> buf{};
    std::size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) {
        err.append(buf.data(), n);
    }
    const int status = ::pclose(pipe);
    EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0) << err;
    EXPECT_EQ(
        err.rfind("warning: /sections/0/wires/1/mass_kg_per_m: the mass per length of wire CW 0.01 kg/m is "
                  "outside the plausible range",
                  0),
        0u)
        << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}
