// catenary-cli end to end: exit codes, one-line errors, the output contract.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct CliRun {
    int exitCode;
    std::string out; // stdout and stderr
};

CliRun cli(const std::string& args) {
    const std::string cmd = std::string(CATENARY_CLI_PATH) + " " + args + " 2>&1";
    CliRun r{-1, {}};
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (!pipe) {
        return r;
    }
    std::array<char, 4096> buf{};
    std::size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) {
        r.out.append(buf.data(), n);
    }
    const int status = ::pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("catenary-cli-test-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

const std::string kSamples = std::string(CATENARY_SOURCE_DIR) + "/samples/";

} // namespace

TEST(Cli, VersionAndHelp) {
    CliRun v = cli("--version");
    EXPECT_EQ(v.exitCode, 0);
    EXPECT_NE(v.out.find("catenary-cli " CATENARY_VERSION), std::string::npos) << v.out;
    CliRun h = cli("--help");
    EXPECT_EQ(h.exitCode, 0);
    EXPECT_NE(h.out.find("run"), std::string::npos);
    EXPECT_NE(h.out.find("static"), std::string::npos);
    CliRun none = cli("");
    EXPECT_NE(none.exitCode, 0);
}

TEST(Cli, RunWritesTheDocumentedOutputs) {
    const fs::path out = scratch("run");
    CliRun r = cli("run " + kSamples + "model-problem-2.json --out " + out.string() + " --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    for (const char* f : {"summary.json", "probes.csv", "snapshots.csv", "static_nodes.csv", "static_droppers.csv",
                          "static_spans.csv", "static_supports.csv"}) {
        EXPECT_TRUE(fs::exists(out / f)) << f;
    }
    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    for (const char* key : {"dofs", "steps", "time_step_s", "simulated_s", "wall_s"}) {
        EXPECT_TRUE(summary["run"].contains(key)) << key;
    }
    EXPECT_EQ(summary["run"]["steps"], 1000);
    EXPECT_DOUBLE_EQ(summary["run"]["time_step_s"].get<double>(), 0.001);
    EXPECT_TRUE(summary["static"]["converged"].get<bool>());
    const std::string probes = slurp(out / "probes.csv");
    EXPECT_EQ(probes.substr(0, probes.find('\n')), "t,mid,mid.v");
    // 1 s at 1000 Hz: 1001 rows plus the header.
    EXPECT_EQ(std::count(probes.begin(), probes.end(), '\n'), 1002);
    const std::string snaps = slurp(out / "snapshots.csv");
    EXPECT_EQ(snaps.substr(0, snaps.find('\n')), "t,wire,x,uz");
    // Plateau at mid-span at 0.1 s: the last column of the row nearest x = 25 m is about 88 mm.
    EXPECT_NE(snaps.find("0.1,W,25,"), std::string::npos);
    // No temporary files are left behind.
    for (const auto& entry : fs::directory_iterator(out)) {
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
    }
}

TEST(Cli, StaticWritesStaticResultsOnly) {
    const fs::path out = scratch("static");
    CliRun r = cli("static " + kSamples + "simple-catenary.json --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_TRUE(fs::exists(out / "summary.json"));
    EXPECT_TRUE(fs::exists(out / "static_droppers.csv"));
    EXPECT_FALSE(fs::exists(out / "probes.csv"));
    const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
    EXPECT_FALSE(summary.contains("run"));
    EXPECT_EQ(summary["static"]["droppers"]["count"], 28);
    EXPECT_LT(summary["static"]["max_contact_height_error_m"].get<double>(), 1e-5);
}

TEST(Cli, ErrorsExitNonZeroWithOneLineNamingTheProblem) {
    CliRun missing = cli("run /nonexistent/model.json --out /tmp/x");
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_EQ(std::count(missing.out.begin(), missing.out.end(), '\n'), 1) << missing.out;
    EXPECT_NE(missing.out.find("catenary-cli: error:"), std::string::npos);
    EXPECT_NE(missing.out.find("/nonexistent/model.json"), std::string::npos);

    const fs::path dir = scratch("bad");
    std::string text = slurp(kSamples + "model-problem-1.json");
    const std::string from = "\"tension_N\": 20000";
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), "\"tension_N\": -5");
    std::ofstream(dir / "bad.json") << text;
    CliRun bad = cli("run " + (dir / "bad.json").string() + " --out " + (dir / "out").string());
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_EQ(std::count(bad.out.begin(), bad.out.end(), '\n'), 1) << bad.out;
    EXPECT_NE(bad.out.find("/sections/0/wires/0/tension_N"), std::string::npos) << bad.out;
    EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));

    CliRun unknownOption = cli("run " + kSamples + "model-problem-1.json --out /tmp/x --bogus");
    EXPECT_NE(unknownOption.exitCode, 0);
}

TEST(Cli, AFolderOfOtherFilesIsRefusedBeforeTheRunAndLeftAlone) {
    const fs::path dir = scratch("not-results");
    std::ofstream(dir / "thesis.tex") << "my thesis\n";
    const CliRun r = cli("run " + kSamples + "simple-catenary.json --out " + dir.string() + " --quiet");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("holds files that are not results"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("thesis.tex"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("static "), std::string::npos) << "refused after the computation: " << r.out;
    EXPECT_EQ(slurp(dir / "thesis.tex"), "my thesis\n");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    for (const auto& entry : fs::directory_iterator(dir.parent_path())) {
        EXPECT_NE(entry.path().filename().string().rfind("." + dir.filename().string() + ".", 0), 0u) << entry.path();
    }
}

TEST(Cli, ValidateThenRunReplacesTheWholeResultFolder) {
    const fs::path dir = scratch("validate-then-static");
    const std::string model = std::string(CATENARY_SOURCE_DIR) + "/tests/csv/odd-names.json";
    const CliRun v = cli("validate " + model + " --ranges en50318-2002 --case '250 km/h' --out " + dir.string() + " --quiet");
    ASSERT_TRUE(v.exitCode == 0 || v.exitCode == 3) << v.out;
    EXPECT_TRUE(fs::exists(dir / "assessment.json"));
    EXPECT_TRUE(fs::exists(dir / "contact.csv"));
    std::ofstream(dir / "notes.txt") << "mine\n";
    const CliRun s = cli("static " + model + " --out " + dir.string() + " --quiet");
    ASSERT_EQ(s.exitCode, 0) << s.out;
    for (const char* name : {"assessment.json", "assessment.md", "contact.csv", "probes.csv"}) {
        EXPECT_FALSE(fs::exists(dir / name)) << name;
    }
    EXPECT_TRUE(fs::exists(dir / "summary.json"));
    EXPECT_EQ(slurp(dir / "notes.txt"), "mine\n");
}

namespace {

// A copy of a sample with one replacement in its text.
fs::path editedSample(const std::string& sample, const std::string& from, const std::string& to,
                      const fs::path& dir) {
    std::string text = slurp(kSamples + sample);
    const std::size_t at = text.find(from);
    if (at != std::string::npos) {
        text.replace(at, from.size(), to);
    }
    const fs::path file = dir / sample;
    std::ofstream(file) << text;
    return file;
}

} // namespace

// Issue 12, finding 1: 2 s in steps of 1e-11 s ran one step and exited 0.
TEST(Cli, StepCountBeyondTheLimitIsRefusedBeforeTheRun) {
    const fs::path dir = scratch("steps");
    const fs::path model =
        editedSample("model-problem-1.json", "\"time_step_s\": 0.001", "\"time_step_s\": 1e-11", dir);
    CliRun r = cli("run " + model.string() + " --out " + (dir / "out").string() + " --quiet");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.out, "catenary-cli: error: /dynamics/time_step_s: duration_s = 2 s in steps of 1e-11 s takes "
                     "200000000000 steps, more than the limit of 100000000 per run\n");
    EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
}

// Finding 5: /dev/zero and folders are refused at once.
TEST(Cli, ModelFilesThatAreNotRegularFilesAreRefused) {
    // First a file above the size limit, which older code read in full (and then /dev/zero forever).
    const fs::path dir = scratch("big");
    std::ofstream(dir / "big.json") << "{}";
    fs::resize_file(dir / "big.json", 64 * 1024 * 1024 + 1);
    CliRun big = cli("run " + (dir / "big.json").string() + " --out " + (dir / "out").string() + " --quiet");
    ASSERT_EQ(big.exitCode, 1);
    ASSERT_NE(big.out.find("more than the limit of 64.0 MiB for an input file"), std::string::npos)
        << big.out;
    CliRun zero = cli("run /dev/zero --out /tmp/catenary-cli-test-zero --quiet");
    EXPECT_EQ(zero.exitCode, 1);
    EXPECT_EQ(zero.out, "catenary-cli: error: cannot read model file '/dev/zero': not a regular file (a device, "
                        "a FIFO or a socket)\n");
    CliRun folder = cli("static " + kSamples + " --out /tmp/catenary-cli-test-zero --quiet");
    EXPECT_EQ(folder.exitCode, 1);
    EXPECT_NE(folder.out.find("is a directory"), std::string::npos) << folder.out;
}

// Finding 5: the estimate is printed before the run; beyond the limit the run is refused, and
// --allow-large is accepted by run, static and validate.
TEST(Cli, PrintsTheWorkEstimateAndRefusesBeyondTheLimit) {
    const fs::path out = scratch("estimate");
    CliRun r = cli("run " + kSamples + "model-problem-2.json --out " + out.string() + " --quiet --allow-large");
    ASSERT_EQ(r.exitCode, 0) << r.out;
    EXPECT_EQ(r.out.rfind("estimate   ", 0), 0u) << r.out; // the first line
    EXPECT_NE(r.out.find(" DOFs, 1 000 steps, about "), std::string::npos) << r.out;
    CliRun s = cli("static " + kSamples + "simple-catenary.json --out " + out.string() + " --allow-large");
    ASSERT_EQ(s.exitCode, 0) << s.out;
    EXPECT_NE(s.out.find("estimate   "), std::string::npos) << s.out;
    EXPECT_EQ(s.out.find(" steps, "), std::string::npos) << s.out; // no dynamics, no steps

    const fs::path dir = scratch("estimate-large");
    std::string text = slurp(kSamples + "model-problem-1.json");
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"\"time_step_s\": 0.001", "\"time_step_s\": 1e-6"},
             {"\"duration_s\": 2.0", "\"duration_s\": 50"},
             {"\"output_rate_Hz\": 1000", "\"output_rate_Hz\": 1e6"}}) {
        ASSERT_NE(text.find(from), std::string::npos) << from;
        text.replace(text.find(from), from.size(), to);
    }
    std::ofstream(dir / "large.json") << text;
    CliRun large = cli("run " + (dir / "large.json").string() + " --out " + (dir / "out").string());
    EXPECT_EQ(large.exitCode, 1);
    EXPECT_EQ(std::count(large.out.begin(), large.out.end(), '\n'), 1) << large.out;
    EXPECT_EQ(large.out.rfind("catenary-cli: error: /dynamics/output_rate_Hz: the job would need about ", 0), 0u)
        << large.out;
    EXPECT_NE(large.out.find("for 5e+07 probe samples), more than the limit of "), std::string::npos) << large.out;
    EXPECT_NE(large.out.find("--allow-large"), std::string::npos) << large.out;
}
