// Refusals before any work (issue 12): step counts, time steps against the duration and the
// sampling rates, physical bounds of the fields, overflowing numbers, input files that are not
// regular files or too large, and the work estimate with its memory limit.
#include "dynamics/TransientSolver.h"
#include "fem/MeshSize.h"
#include "io/InputFile.h"
#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "io/RunBounds.h"
#include "run/Job.h"
#include "run/WorkEstimate.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/stat.h>

using namespace catenary;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

const fs::path kSamples = fs::path(CATENARY_SOURCE_DIR) / "samples";

Json sample(const std::string& name) {
    std::ifstream in(kSamples / name);
    std::stringstream text;
    text << in.rdbuf();
    return Json::parse(text.str());
}

// The ModelError of parsing `json`; fails the test when there is none.
ModelError parseError(const Json& json) {
    try {
        parseModel(json.dump(2));
    } catch (const ModelError& e) {
        return e;
    }
    ADD_FAILURE() << "no ModelError for the model";
    return ModelError("", "none");
}

Json mutated(const std::string& name, const std::function<void(Json&)>& change) {
    Json j = sample(name);
    change(j);
    return j;
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("catenary-reliability-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

} // namespace

// Finding 1: 2 s in steps of 1e-11 s used to overflow the 32-bit step count into one step.
TEST(Reliability, StepCountBeyondTheLimitIsRefusedWithTheCount) {
    const ModelError e =
        parseError(mutated("model-problem-1.json", [](Json& j) { j["dynamics"]["time_step_s"] = 1e-11; }));
    EXPECT_EQ(e.path(), "/dynamics/time_step_s");
    EXPECT_NE(e.problem().find("takes 200000000000 steps, more than the limit of 100000000"),
              std::string::npos)
        << e.what();
    // A step so short that the count is not even finite.
    const ModelError tiny =
        parseError(mutated("model-problem-1.json", [](Json& j) { j["dynamics"]["time_step_s"] = 1e-320; }));
    EXPECT_EQ(tiny.path(), "/dynamics/time_step_s");
    EXPECT_NE(tiny.problem().find("an unbounded number of steps"), std::string::npos) << tiny.what();
}

TEST(Reliability, StepCountsAreCountedInSixtyFourBits) {
    Model m = loadModel(kSamples / "model-problem-1.json");
    m.dynamics.timeStep = 1e-9;
    m.dynamics.duration = 0.05; // 5e7 steps: within the limit, above what 16 bits or floats count exactly
    EXPECT_EQ(dynamicStepCount(m), 50'000'000);
    m.dynamics.duration = 3.0; // 3e9 steps: above 2^31 and the limit
    EXPECT_DOUBLE_EQ(dynamicStepCountReal(m), 3e9);
    EXPECT_THROW(dynamicStepCount(m), ModelError);
}

// Finding 3: a time step longer than the duration, directly or through the Courant number.
TEST(Reliability, TimeStepLongerThanTheDurationIsRefused) {
    const ModelError step = parseError(mutated("model-problem-1.json", [](Json& j) {
        j["dynamics"]["time_step_s"] = 1.0;
        j["dynamics"]["duration_s"] = 0.3;
    }));
    EXPECT_EQ(step.path(), "/dynamics/time_step_s");
    EXPECT_NE(step.problem().find("the time step 1 s is longer than duration_s = 0.3 s"), std::string::npos)
        << step.what();

    const ModelError courant = parseError(mutated("model-problem-1.json", [](Json& j) {
        j["dynamics"].erase("time_step_s");
        j["dynamics"]["courant"] = 1e6;
        j["dynamics"]["duration_s"] = 0.3;
    }));
    EXPECT_EQ(courant.path(), "/dynamics/courant");
    // 1e6 * 0.25 m / sqrt(20000 N / 1 kg/m) = 1767.77 s
    EXPECT_NE(courant.problem().find("gives a time step of 1767.77 s"), std::string::npos) << courant.what();
    EXPECT_NE(courant.problem().find("longer than duration_s = 0.3 s"), std::string::npos) << courant.what();
}

TEST(Reliability, TimeStepLongerThanTheSamplingIntervalsIsRefused) {
    const ModelError output = parseError(mutated("model-problem-1.json", [](Json& j) {
        j["dynamics"]["time_step_s"] = 0.002; // output at 1000 Hz needs at most 1 ms
    }));
    EXPECT_EQ(output.path(), "/dynamics/time_step_s");
    EXPECT_NE(output.problem().find("longer than the output interval 1/output_rate_Hz = 0.001 s"),
              std::string::npos)
        << output.what();

    const ModelError analysis = parseError(mutated("en50318-2002-250.json", [](Json& j) {
        j["dynamics"]["output_rate_Hz"] = 100;
        j["dynamics"]["time_step_s"] = 0.008; // contact force at 200 Hz needs at most 5 ms
    }));
    EXPECT_EQ(analysis.path(), "/dynamics/time_step_s");
    EXPECT_NE(analysis.problem().find("1/sample_rate_Hz = 0.005 s"), std::string::npos) << analysis.what();

    // At the bound the model is valid.
    EXPECT_NO_THROW(parseModel(
        mutated("model-problem-1.json", [](Json& j) { j["dynamics"]["time_step_s"] = 0.001; }).dump()));
}

// The contact analysis ends at duration_s even when the last step ends after it.
TEST(Reliability, ContactAnalysisStopsAtTheDuration) {
    Model m = loadModel(kSamples / "en50318-2002-250.json");
    m.dynamics.duration = 0.2049; // 410 steps of 0.5 ms end at 0.205 s
    m.analysis.from.reset();
    m.analysis.to.reset();
    const JobResult job = runJob(m, true);
    ASSERT_TRUE(job.dynamics && job.contact);
    EXPECT_EQ(job.dynamics->steps, 410);
    EXPECT_DOUBLE_EQ(job.dynamics->simulated, 0.205);
    EXPECT_LE(job.contact->time.back(), 0.2049);
    EXPECT_EQ(job.contact->time.size(), 41u); // 0 .. 0.2 s at 200 Hz, not 0.205 s
}

// Finding 7: values that make no physical sense are refused with the key, not in the solver.
TEST(Reliability, PhysicallyAbsurdValuesAreRefusedByKey) {
    struct Case {
        const char* sample;
        std::function<void(Json&)> change;
        const char* path;
    };
    const std::vector<Case> cases = {
        {"en50318-2002-250.json", [](Json& j) { j["sections"][0]["wires"][0]["tension_N"] = 1e308; },
         "/sections/0/wires/0/tension_N"},
        {"en50318-2002-250.json", [](Json& j) { j["sections"][0]["wires"][1]["tension_N"] = 1e-300; },
         "/sections/0/wires/1/tension_N"},
        {"en50318-2002-250.json", [](Json& j) { j["sections"][0]["wires"][0]["EA_N"] = 1e308; },
         "/sections/0/wires/0/EA_N"},
        {"en50318-2002-250.json", [](Json& j) { j["gravity_m_per_s2"] = 1e308; }, "/gravity_m_per_s2"},
        {"en50318-2002-250.json",
         [](Json& j) { j["sections"][0]["droppers"][0]["clamp_mass_lower_kg"] = 1000; },
         "/sections/0/droppers/0/clamp_mass_lower_kg"},
        {"model-problem-1.json", [](Json& j) { j["loads"][0]["force_N"] = 1e7; }, "/loads/0/force_N"},
        {"en50318-2002-250.json", [](Json& j) { j["train"]["speed_km_h"] = 1e300; }, "/train/speed_km_h"},
        {"en50318-2002-250.json", [](Json& j) { j["pantograph_models"][0]["stages"][0]["mass_kg"] = 1e-320; },
         "/pantograph_models/0/stages/0/mass_kg"},
        {"en50318-2002-250.json", [](Json& j) { j["analysis"]["sample_rate_Hz"] = 3.9e9; },
         "/analysis/sample_rate_Hz"},
        {"en50318-2002-250.json", [](Json& j) { j["dynamics"]["frame_rate_Hz"] = 1e6; },
         "/dynamics/frame_rate_Hz"},
        {"model-problem-1.json", [](Json& j) { j["dynamics"]["output_rate_Hz"] = 1e20; },
         "/dynamics/output_rate_Hz"},
        {"model-problem-1.json", [](Json& j) { j["dynamics"]["duration_s"] = 1e9; }, "/dynamics/duration_s"},
        {"model-problem-1.json",
         [](Json& j) {
             j["discretization"] = {{"max_element_length_m", 1e-6}};
         },
         "/discretization/max_element_length_m"},
    };
    for (const Case& c : cases) {
        const ModelError e = parseError(mutated(c.sample, c.change));
        EXPECT_EQ(e.path(), c.path) << e.what();
        EXPECT_NE(e.problem().find("must be in"), std::string::npos) << e.what();
    }
    // The bound is named: 0.001 m is the shortest element.
    const ModelError h = parseError(mutated("model-problem-1.json", [](Json& j) {
        j["discretization"] = {{"max_element_length_m", 1e-6}};
    }));
    EXPECT_EQ(h.problem(), "must be in [0.001, 1000] (got 1e-06)");
}

// Finding 7: "number overflow parsing '1e309'" without line, column or key.
TEST(Reliability, OverflowingNumberIsNamedByKeyLineAndColumn) {
    const std::string text = "{\n  \"format\": \"catenary-studio-model\",\n  \"version\": 1,\n"
                             "  \"dynamics\": {\"duration_s\": 1, \"time_step_s\": 1e309}\n}\n";
    try {
        parseModel(text);
        FAIL() << "no error";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.path(), "/dynamics/time_step_s");
        EXPECT_EQ(e.problem(),
                  "number 1e309 at line 4, column 48 is too large for a double (magnitude above 1.8e308)");
    }
    try {
        parseModel("{\"a\": \"1e999\", \"list\": [1, -2e400]}");
        FAIL() << "no error";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.path(), "/list/1"); // the string "1e999" is no number
        EXPECT_NE(e.problem().find("number -2e400 at line 1, column 28"), std::string::npos) << e.what();
    }
}

// Finding 5: model files that are not regular files, or too large, are refused before reading.
TEST(Reliability, InputFilesMustBeRegularAndSmall) {
    const auto message = [](const fs::path& file) {
        try {
            loadModel(file);
        } catch (const IoError& e) {
            return std::string(e.what());
        }
        return std::string("no IoError");
    };
    // First the checks that older code fails without hanging: it would read /dev/zero or wait on
    // the FIFO forever.
    const fs::path dir = scratch("files");
    const fs::path big = dir / "big.json";
    std::ofstream(big) << "{}";
    fs::resize_file(big, kMaxInputFileBytes + 1);
    ASSERT_EQ(message(big),
              "cannot read model file '" + big.string() +
                  "': the file has 64.0 MiB, more than the limit of 64.0 MiB for an input file");
    EXPECT_EQ(message("/dev/zero"),
              "cannot read model file '/dev/zero': not a regular file (a device, a FIFO or a socket)");
    EXPECT_EQ(message(dir), "cannot read model file '" + dir.string() + "': is a directory");
    const fs::path fifo = dir / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(message(fifo).find("not a regular file"), std::string::npos);
    EXPECT_NE(message(dir / "missing.json").find("No such file or directory"), std::string::npos);
}

// The mesh is counted without building it: exactly the nodes buildMesh creates.
TEST(Reliability, MeshSizeIsCountedWithoutBuildingTheMesh) {
    for (const char* name : {"simple-catenary.json", "section-overlap.json", "dc-two-contact-wires.json",
                             "en50318-2002-250.json", "model-problem-3.json"}) {
        const Model m = loadModel(kSamples / name);
        const MeshSize size = estimateMeshSize(m);
        const Mesh mesh = buildMesh(m);
        EXPECT_EQ(size.nodes, static_cast<double>(mesh.nodes.size())) << name;
        EXPECT_EQ(size.droppers, static_cast<double>(mesh.droppers.size())) << name;
    }
    Model m = loadModel(kSamples / "en50318-2002-250.json");
    m.discretization.maxElementLength = 1e-5; // 1e8 nodes: refused before anything is allocated
    try {
        buildMesh(m);
        FAIL() << "no error";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.path(), "/discretization/max_element_length_m");
        EXPECT_NE(e.problem().find("more than the limit of 1e+07"), std::string::npos) << e.what();
    }
}

// The estimate matches the solver's DOFs and bounds its bandwidth.
TEST(Reliability, WorkEstimateMatchesTheSolver) {
    for (const char* name : {"simple-catenary.json", "en50318-2002-250.json", "dc-two-contact-wires.json"}) {
        const Model m = loadModel(kSamples / name);
        const WorkEstimate e = estimateWork(m, true);
        Mesh mesh = buildMesh(m);
        const StaticResult statics = solveStatics(m, mesh);
        const TransientSolver solver(m, mesh, statics);
        EXPECT_NEAR(e.dofs, solver.dofCount(), 0.02 * solver.dofCount()) << name;
        EXPECT_GE(e.bandwidth, solver.bandwidth()) << name;
        EXPECT_LE(e.bandwidth, 3.0 * solver.bandwidth()) << name;
        EXPECT_EQ(e.steps, solver.stepCount()) << name;
        EXPECT_GT(e.bytes, 1e5) << name;
        EXPECT_LT(e.bytes, 5e8) << name;
    }
    const Model m = loadModel(kSamples / "en50318-2002-250.json");
    const WorkEstimate e = estimateWork(m, true);
    EXPECT_EQ(e.steps, 17280);         // 8.64 s / 0.5 ms
    EXPECT_EQ(e.probeSamples, 1729.0); // 8.64 s at 200 Hz, and t = 0
    EXPECT_EQ(e.frames, 217.0);        // at 25 Hz
    EXPECT_EQ(e.analysisSamples, 1729.0);
    EXPECT_NE(describeWork(e).find(" DOFs, 17 280 steps, about "), std::string::npos) << describeWork(e);
    const WorkEstimate statics = estimateWork(m, false);
    EXPECT_EQ(statics.steps, 0);
    EXPECT_LT(statics.bytes, e.bytes);
}

// Finding 5: the job is refused before any work, naming the key, the estimate and the limit.
TEST(Reliability, JobBeyondTheMemoryLimitIsRefusedBeforeAnyWork) {
    Model m = loadModel(kSamples / "model-problem-1.json");
    m.dynamics.outputRate = 1e6;
    m.dynamics.timeStep = 1e-6;
    m.dynamics.duration = 50.0; // 5e7 probe samples: about 4.8 GB
    validateModel(m);
    const WorkEstimate e = estimateWork(m, true);
    EXPECT_EQ(e.largestPart().key, "/dynamics/output_rate_Hz");
    EXPECT_GT(e.bytes, memoryLimitBytes(false));
    try {
        runJob(m, true);
        FAIL() << "no error";
    } catch (const ModelError& error) {
        EXPECT_EQ(error.path(), "/dynamics/output_rate_Hz");
        EXPECT_NE(error.problem().find("the job would need about " + formatBytes(e.bytes)), std::string::npos)
            << error.what();
        EXPECT_NE(error.problem().find("for 5e+07 probe samples"), std::string::npos) << error.what();
        EXPECT_NE(error.problem().find("more than the limit of " + formatBytes(memoryLimitBytes(false))),
                  std::string::npos)
            << error.what();
        EXPECT_NE(error.problem().find("--allow-large"), std::string::npos) << error.what();
    }
    // The limit: 2 GiB or half the memory; allowLarge lifts it to 80 % of the memory.
    const double physical = physicalMemoryBytes();
    ASSERT_GT(physical, 0.0);
    EXPECT_DOUBLE_EQ(memoryLimitBytes(false), std::min(2.0 * 1024 * 1024 * 1024, 0.5 * physical));
    EXPECT_DOUBLE_EQ(memoryLimitBytes(true), 0.8 * physical);
    if (e.bytes < memoryLimitBytes(true)) {
        EXPECT_NO_THROW(checkWork(e, true));
    }
    WorkEstimate huge = e; // beyond the machine: refused even with allowLarge
    huge.bytes = physical;
    EXPECT_THROW(checkWork(huge, true), ModelError);
}

TEST(Reliability, FormatsOfTheEstimate) {
    EXPECT_EQ(formatBytes(512.0), "512 B");
    EXPECT_EQ(formatBytes(1.5e9), "1.5 GB");
    EXPECT_EQ(formatBytes(120e6), "120 MB");
    EXPECT_EQ(formatBytes(4.7e12), "4.7 TB");
}

// Finding 7: in-range values that cannot hold a wire above the rail ("stiffness matrix is
// singular" in the statics) are refused with the tension key and the physical cause.
TEST(Reliability, TensionThatCannotHoldTheWireIsRefused) {
    const ModelError contact = parseError(
        mutated("en50318-2002-250.json", [](Json& j) { j["sections"][0]["wires"][1]["tension_N"] = 1; }));
    EXPECT_EQ(contact.path(), "/sections/0/wires/1/tension_N");
    // 1.35 kg/m * 9.81 m/s^2 = 13.24 N/m over the longest gap of 6.5 m between droppers
    EXPECT_EQ(contact.problem(),
              "1 N cannot hold wire 'CW' above the rail: under 13.24 N/m (its weight and the "
              "wires it carries, gravity_m_per_s2 = 9.81) it would sag about 69.9 m over a free "
              "length of 6.5 m, more than its height of 5.3 m (the tension must exceed 13.2 N)");
    // The messenger carries the contact wire over the 60 m span.
    const ModelError heavy =
        parseError(mutated("en50318-2002-250.json", [](Json& j) { j["gravity_m_per_s2"] = 100; }));
    EXPECT_EQ(heavy.path(), "/sections/0/wires/0/tension_N");
    EXPECT_NE(
        heavy.problem().find("sag about 6.81 m over a free length of 60 m, more than its height of 6.5 m"),
        std::string::npos)
        << heavy.what();
    // Without gravity nothing sags.
    EXPECT_NO_THROW(parseModel(mutated("en50318-2002-250.json", [](Json& j) {
                                   j["gravity_m_per_s2"] = 0;
                                   j["sections"][0]["wires"][1]["tension_N"] = 1;
                               }).dump()));
}
