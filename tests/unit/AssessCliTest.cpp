// catenary-cli assess end to end: exit codes, the design assessment files, summary.json blocks,
// the variant of conflicting limits and errors before the run. tests/csv/odd-names.json runs in
// well under a second.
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

nlohmann::json readJson(const fs::path& p) {
    std::ifstream in(p);
    return nlohmann::json::parse(in);
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("catenary-assess-test-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Two pantographs at 160 km/h; both lose contact (0.67 % and 0.22 % of the time).
const std::string kModel = std::string(CATENARY_SOURCE_DIR) + "/tests/csv/odd-names.json";

// The JSON pointer of the first null in `node` (summary.json holds none), empty if none.
std::string firstNull(const nlohmann::json& node, const std::string& path = "") {
    if (node.is_null()) {
        return path.empty() ? "/" : path;
    }
    for (auto it = node.begin(); node.is_structured() && it != node.end(); ++it) {
        const std::string key = node.is_object() ? it.key() : std::to_string(std::distance(node.begin(), it));
        const std::string bad = firstNull(*it, path + "/" + key);
        if (!bad.empty()) {
            return bad;
        }
    }
    return "";
}

const nlohmann::json& rowOf(const nlohmann::json& assessment, const std::string& criterion) {
    for (const nlohmann::json& r : assessment["rows"]) {
        if (r["criterion"] == criterion) {
            return r;
        }
    }
    throw std::runtime_error("no row " + criterion);
}

} // namespace

TEST(AssessCli, HelpListsTheCommand) {
    const CliRun h = cli("--help");
    EXPECT_NE(h.out.find("assess"), std::string::npos) << h.out;
    const CliRun a = cli("assess --help");
    EXPECT_EQ(a.exitCode, 0);
    for (const char* option :
         {"--criteria", "--supply", "--variant", "--uplift-allowance-m", "--uplift-limited"}) {
        EXPECT_NE(a.out.find(option), std::string::npos) << option;
    }
}

// A failed criterion exits 3, as validate does; the files and summary.json hold the same rows.
TEST(AssessCli, FailedCriterionExitsThreeAndWritesTheAssessment) {
    const fs::path dir = scratch("ac");
    const CliRun r = cli("assess " + kModel + " --criteria en50367-design --uplift-allowance-m 0.3 --out " +
                         dir.string() + " --quiet");
    ASSERT_EQ(r.exitCode, 3) << r.out;
    EXPECT_NE(r.out.find("result     FAIL"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir / "design_assessment.csv"));
    const nlohmann::json a = readJson(dir / "design_assessment.json");
    const nlohmann::json summary = readJson(dir / "summary.json");
    EXPECT_EQ(summary["design_criteria"], a);
    EXPECT_EQ(firstNull(summary), ""); // also with a criterion not assessed (no limit, no value)
    EXPECT_EQ(a["supply"], "ac");
    EXPECT_DOUBLE_EQ(a["speed_km_h"].get<double>(), 160.0);
    EXPECT_FALSE(a["passed"].get<bool>());
    EXPECT_NEAR(rowOf(a, "mean_force_upper")["limit"].get<double>(), 102.032, 1e-9);
    EXPECT_EQ(rowOf(a, "contact_loss")["verdict"], "failed");
    EXPECT_EQ(rowOf(a, "steady_arm_uplift")["verdict"], "passed"); // 0.3 m >= 2 S0
    EXPECT_NEAR(rowOf(a, "steady_arm_uplift")["limit"].get<double>(),
                2e-3 * summary["max_uplift_at_supports_mm"].get<double>(), 1e-12);
    EXPECT_EQ(rowOf(a, "wave_speed")["confidence"], "H");
    const nlohmann::json& u = summary["elasticity_uniformity"];
    ASSERT_FALSE(u["spans"].empty());
    EXPECT_EQ(u["spans"][0]["span"], 1);
    EXPECT_TRUE(u["supports_sampled"].get<bool>());
    EXPECT_TRUE(fs::exists(dir / "elasticity_uniformity.csv"));
}

// Conflicting DC limits: not assessed without a variant, the named variant's limit with one.
TEST(AssessCli, DcLimitsNeedAVariant) {
    const fs::path dir = scratch("dc");
    CliRun r = cli("assess " + kModel + " --criteria en50367-design --supply dc-3kv --out " + dir.string() +
                   " --quiet");
    ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 3) << r.out;
    nlohmann::json upper = rowOf(readJson(dir / "design_assessment.json"), "mean_force_upper");
    EXPECT_EQ(upper["verdict"], "not assessed");
    EXPECT_FALSE(upper.contains("limit"));
    EXPECT_EQ(firstNull(readJson(dir / "summary.json")), "");
    EXPECT_NE(upper["reason"].get<std::string>().find("choose a variant"), std::string::npos);
    r = cli("assess " + kModel + " --criteria en50367-design --supply dc-3kv --variant ocs --out " +
            dir.string() + " --quiet");
    ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 3) << r.out;
    upper = rowOf(readJson(dir / "design_assessment.json"), "mean_force_upper");
    EXPECT_NEAR(upper["limit"].get<double>(), 134.832, 1e-9); // 0.00097 x 160^2 + 110
    EXPECT_EQ(upper["variant"], "ocs");
}

// Criteria that the run meets exit 0; a criteria file by its path.
TEST(AssessCli, MetCriteriaExitZero) {
    const fs::path dir = scratch("met");
    std::ofstream(dir / "wave.json")
        << R"({"name": "wave only", "criteria": {"wave_speed": {"label": "wave speed", "branches": [)"
           R"({"fraction_of_wave_speed": 0.7, "source": "EN 50119", "confidence": "H"}]}}})";
    const CliRun r = cli("assess " + kModel + " --criteria " + (dir / "wave.json").string() + " --out " +
                         (dir / "out").string() + " --quiet");
    EXPECT_EQ(r.exitCode, 0) << r.out;
    EXPECT_NE(r.out.find("result     PASS"), std::string::npos) << r.out;
}

// Bad criteria, supply or variant: exit 1 with one line naming the problem, before any run.
TEST(AssessCli, BadInputIsRefusedBeforeTheRun) {
    const fs::path dir = scratch("bad");
    std::ofstream(dir / "bad.json")
        << R"({"criteria": {"std_max": {"label": "s", "branches": [{"fraction_of_mean": 0.3}]}}})";
    CliRun r = cli("assess " + kModel + " --criteria " + (dir / "bad.json").string() + " --out " +
                   (dir / "out").string() + " --quiet");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("/criteria/std_max/branches/0"), std::string::npos) << r.out;
    r = cli("assess " + kModel + " --criteria en50367-design --supply dc-3kv --variant tsi --out " +
            (dir / "out").string() + " --quiet");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("no variant 'tsi'"), std::string::npos) << r.out;
    r = cli("assess " + kModel + " --criteria no-such-criteria --out " + (dir / "out").string() + " --quiet");
    EXPECT_EQ(r.exitCode, 1) << r.out;
    EXPECT_NE(r.out.find("cannot find the criteria file 'no-such-criteria'"), std::string::npos) << r.out;
    r = cli("assess " + kModel + " --criteria en50367-design --supply dc-25kv --out " +
            (dir / "out").string());
    EXPECT_NE(r.exitCode, 0) << r.out;
    EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
}
