// Parameter studies: the study file, case expansion, pointer application and a threaded run.
#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "study/Study.h"
#include "study/SweepReport.h"
#include "study/SweepRunner.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

using namespace catenary;
using namespace catenary::study;
namespace fs = std::filesystem;

namespace {

const fs::path kSweepDir = fs::path(CATENARY_SOURCE_DIR) / "tests" / "sweep";

std::string studyText(const std::string& parameters, const std::string& extra = "") {
    return R"({"format": "catenary-studio-study", "version": 1, "model": "tiny-model.json", "parameters": )" +
           parameters + extra + "}";
}

// The JSON path of the error parseStudy reports for `text`.
std::string errorPath(const std::string& text) {
    try {
        parseStudy(text, kSweepDir);
    } catch (const ModelError& e) {
        return e.path();
    }
    return "(no error)";
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace

TEST(Sweep, StudyErrorsNameTheJsonPath) {
    EXPECT_EQ(errorPath("[1]"), "");
    EXPECT_EQ(errorPath(R"({"format": "catenary-studio-model", "version": 1})"), "/format");
    EXPECT_EQ(errorPath(R"({"format": "catenary-studio-study", "version": 2})"), "/version");
    EXPECT_EQ(errorPath(R"({"format": "catenary-studio-study", "version": 1, "parameters": []})"), "/model");
    EXPECT_EQ(errorPath(studyText("[]")), "/parameters");
    // A key given twice is an error (the second would silently win), named with its path.
    EXPECT_EQ(errorPath(studyText(R"([{"path": "/a", "values": [1], "values": [2]}])")), "/parameters/0/values");
    EXPECT_EQ(errorPath(studyText(R"([{"path": "train/speed_km_h", "values": [1]}])")), "/parameters/0/path");
    EXPECT_EQ(errorPath(studyText(R"([{"path": "/train/speed_km_h"}])")), "/parameters/0");
    EXPECT_EQ(errorPath(studyText(R"([{"path": "/a", "values": [1]}, {"path": "/b", "values": [1, [2]]}])")),
              "/parameters/1/values/1");
    EXPECT_EQ(errorPath(studyText(R"([{"path": "/a", "range": {"from": 1, "to": 2, "step": 0}}])")),
              "/parameters/0/range/step");
    EXPECT_EQ(errorPath(studyText(R"([{"path": "/a", "range": {"from": 3, "to": 2, "step": 1}}])")),
              "/parameters/0/range/to");
    EXPECT_EQ(errorPath(studyText(R"([{"path": "/a", "range": {"from": 1, "step": 1}}])")),
              "/parameters/0/range/to");
    EXPECT_EQ(errorPath(studyText(R"([{"path": "/a", "values": [1], "step": 1}])")), "/parameters/0/step");
    EXPECT_EQ(errorPath(studyText(R"([{"path": "/a", "values": [1]}])", R"(, "mode": "lottery")")), "/mode");
    EXPECT_EQ(errorPath(studyText(R"([{"path": "/a", "values": [1, 2]}, {"path": "/b", "values": [1]}])",
                                  R"(, "mode": "zip")")),
              "/parameters/1/values");
    try {
        parseStudy(studyText(R"([{"path": "/a", "range": {"from": 1, "to": 2, "step": -1}}])"), kSweepDir);
        FAIL();
    } catch (const ModelError& e) {
        EXPECT_STREQ(e.what(), "/parameters/0/range/step: must be greater than 0 (got -1)");
    }
}

TEST(Sweep, GridAndZipExpansion) {
    const StudySpec grid = parseStudy(
        studyText(R"([{"path": "/a", "range": {"from": 250, "to": 320, "step": 10}}, {"path": "/b", "values": [1, 2, "x"]}])"),
        kSweepDir);
    ASSERT_EQ(grid.parameters[0].values.size(), 8u);
    EXPECT_EQ(grid.parameters[0].values.back().json, "320");
    EXPECT_EQ(grid.parameters[1].values[2].label(), "x");
    EXPECT_EQ(grid.model, kSweepDir / "tiny-model.json");
    const auto cases = expandCases(grid);
    ASSERT_EQ(cases.size(), 24u);
    EXPECT_EQ(cases[1], (std::vector<std::size_t>{0, 1})); // the last parameter varies fastest
    EXPECT_EQ(cases[23], (std::vector<std::size_t>{7, 2}));

    const StudySpec zip = parseStudy(
        studyText(R"([{"path": "/a", "values": [1, 2, 3]}, {"path": "/b", "range": {"from": 0.1, "to": 0.3, "step": 0.1}}])",
                  R"(, "mode": "zip")"),
        kSweepDir);
    const auto zipped = expandCases(zip);
    ASSERT_EQ(zipped.size(), 3u);
    EXPECT_EQ(zipped[2], (std::vector<std::size_t>{2, 2}));
    EXPECT_EQ(zip.parameters[1].values[2].json, "0.3"); // no 0.30000000000000004
}

TEST(Sweep, PointerApplication) {
    const std::string canonical = serializeModel(loadModel(kSweepDir / "tiny-model.json"));
    const std::string text = applyParameters(canonical, {"/train/speed_km_h", "/sections/0/droppers/0/EA_N"},
                                             {"275", "20000"});
    const Model m = parseModel(text);
    EXPECT_DOUBLE_EQ(m.train.speed * 3.6, 275.0);
    EXPECT_DOUBLE_EQ(m.sections[0].droppers[0].axialStiffness, 20000.0);

    const auto pathOf = [&](const std::string& pointer) {
        try {
            applyParameters(canonical, {"/train/speed_km_h", pointer}, {"250", "1"});
        } catch (const ModelError& e) {
            return e.path() + " " + e.problem();
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(pathOf("/train/speed_kmh").rfind("/parameters/1/path \"/train/speed_kmh\" names no field", 0), 0u);
    EXPECT_EQ(pathOf("/sections/7/name").rfind("/parameters/1/path", 0), 0u);
    EXPECT_EQ(pathOf("/sections/x/name").rfind("/parameters/1/path", 0), 0u);
    EXPECT_EQ(pathOf("/train").rfind("/parameters/1/path", 0), 0u); // an object, not a value

    // A value the model rejects fails the preparation, naming the case, before any run.
    StudySpec bad = parseStudy(studyText(R"([{"path": "/train/speed_km_h", "values": [200, -5]}])"), kSweepDir);
    try {
        prepareStudy(bad);
        FAIL();
    } catch (const ModelError& e) {
        EXPECT_EQ(e.path(), "/train/speed_km_h");
        EXPECT_NE(std::string(e.what()).find("case 2 (/train/speed_km_h = -5)"), std::string::npos) << e.what();
    }
}

TEST(Sweep, ThreadedRunWritesRowsAndReportsFailedCases) {
    // Case 2 cannot converge in one static iteration: it fails, case 1 still runs.
    const StudySpec spec = parseStudy(
        studyText(R"([{"path": "/statics/max_iterations", "values": [200, 1]}])"), kSweepDir);
    const PreparedStudy study = prepareStudy(spec);
    ASSERT_EQ(study.cases.size(), 2u);
    const fs::path out = fs::temp_directory_path() / "catenary-sweep-test";
    fs::remove_all(out);
    int reported = 0;
    const std::vector<CaseResult> results =
        runCases(study, {0, 1}, 2, out, [&](const CaseResult&, std::size_t, std::size_t) { ++reported; });
    EXPECT_EQ(reported, 2);
    ASSERT_EQ(results.size(), 2u);
    EXPECT_TRUE(results[0].ok) << results[0].status;
    ASSERT_EQ(results[0].pantographs.size(), 1u);
    EXPECT_GT(results[0].pantographs[0].mean, 50.0);
    EXPECT_FALSE(results[1].ok);
    EXPECT_NE(results[1].status.find("static analysis failed"), std::string::npos) << results[1].status;

    // The results survive the transfer between processes.
    const CaseResult back = decodeResult(encodeResult(results[0]));
    EXPECT_EQ(back.number, 1u);
    EXPECT_DOUBLE_EQ(back.pantographs[0].std, results[0].pantographs[0].std);
    EXPECT_DOUBLE_EQ(*back.maxUpliftAtSupports, *results[0].maxUpliftAtSupports);

    writeSweepOutputs(study, results, out);
    const std::string csv = slurp(out / "sweep.csv");
    std::istringstream lines(csv);
    std::string header, row1, row2, extra;
    std::getline(lines, header);
    std::getline(lines, row1);
    std::getline(lines, row2);
    EXPECT_FALSE(std::getline(lines, extra));
    EXPECT_EQ(header.rfind("case,/statics/max_iterations,pantograph:mean_N,pantograph:std_N,", 0), 0u) << header;
    EXPECT_TRUE(header.ends_with(",max_uplift_at_supports_mm,worst_uniformity_u,worst_elasticity_ratio,"
                                 "mean_uniformity_u,wall_s,status")) << header;
    EXPECT_EQ(row1.rfind("1,200,", 0), 0u) << row1;
    EXPECT_TRUE(row1.ends_with(",ok")) << row1;
    EXPECT_EQ(row2.rfind("2,1,,,,,,,,,", 0), 0u) << row2;
    EXPECT_NE(row2.find("static analysis failed"), std::string::npos) << row2;
    EXPECT_TRUE(fs::exists(out / "case-001" / "summary.json"));
    EXPECT_FALSE(fs::exists(out / "case-002" / "summary.json"));

    const auto json = nlohmann::json::parse(slurp(out / "sweep.json"));
    ASSERT_EQ(json["cases"].size(), 2u);
    EXPECT_EQ(json["cases"][0]["status"], "ok");
    EXPECT_EQ(json["cases"][1]["values"]["/statics/max_iterations"], 1);
    EXPECT_NE(slurp(out / "sweep.md").find("| 1 | 200 |"), std::string::npos);
    const std::string svg = slurp(out / "sweep.svg");
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("<polyline"), std::string::npos);
    EXPECT_TRUE(svg.ends_with("</svg>\n"));
    fs::remove_all(out);
}

TEST(Sweep, SvgNamesTheParameterByItsLabel) {
    const PreparedStudy study = prepareStudy(loadStudy(kSweepDir / "tiny-study.json"));
    std::vector<CaseResult> results;
    for (const StudyCase& c : study.cases) {
        CaseResult r;
        r.number = c.number;
        r.ok = true;
        r.status = "ok";
        r.pantographs.push_back({study.pantographs.front(), 100.0 + static_cast<double>(c.number), 20.0, 160.0, 40.0,
                                 150.0, 50.0, 0.0});
        results.push_back(r);
    }
    const std::string svg = sweepSvg(study, results);
    EXPECT_NE(svg.find(">train speed [km/h]</text>"), std::string::npos) << svg;
    EXPECT_NE(svg.find("against train speed</text>"), std::string::npos);
    EXPECT_EQ(svg.find("/train/speed_km_h"), std::string::npos);
}

TEST(Sweep, ModelInMemoryAndStop) {
    // A study of a model in memory (the unsaved document): spec.model is not read.
    StudySpec spec = loadStudy(kSweepDir / "tiny-study.json");
    Model base = loadModel(spec.model);
    base.name = "changed in memory";
    spec.model = "/nonexistent/unsaved.json";
    const PreparedStudy study = prepareStudy(spec, base);
    ASSERT_EQ(study.cases.size(), 3u);
    EXPECT_EQ(study.base.name, "changed in memory");
    EXPECT_NEAR(study.cases[2].model.train.speed * 3.6, 220.0, 1e-9);

    // A stop requested before the start: no case runs, each reports "cancelled".
    std::stop_source source;
    source.request_stop();
    int reported = 0;
    const std::vector<CaseResult> results = runCases(
        study, {0, 1, 2}, 2, {}, [&](const CaseResult&, std::size_t, std::size_t) { ++reported; }, source.get_token());
    EXPECT_EQ(reported, 0);
    ASSERT_EQ(results.size(), 3u);
    for (std::size_t k = 0; k < results.size(); ++k) {
        EXPECT_EQ(results[k].number, k + 1);
        EXPECT_FALSE(results[k].ok);
        EXPECT_EQ(results[k].status, kCancelledStatus);
    }
}
