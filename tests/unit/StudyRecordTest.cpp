// A study case's record with the line's elasticity uniformity and the design criteria, the shares
// of cases meeting each criterion, the new table columns, and the checks of --resume: a record is
// taken only when its folder's model.json is the case's and its values are well-formed; a new
// study finds the case folders of another (or larger) study in its folder.
#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "post/DesignCriteria.h"
#include "study/CaseRecord.h"
#include "study/DistributionTable.h"
#include "study/Study.h"
#include "study/SweepReport.h"
#include "study/SweepRunner.h"

#include <cmath>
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
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// sigma <= 0.3 Fm and Fm - 3 sigma > 0 N, for every supply.
const char* kCriteria = R"({"name": "test criteria", "criteria": {
    "std_max": {"label": "sigma at most 0.3 Fm", "branches": [{"fraction_of_mean": 0.3, "source": "[X]", "confidence": "H"}]},
    "statistical_minimum": {"label": "Fm - 3 sigma above 0", "branches": [{"value_N": 0, "source": "[X]", "confidence": "H"}]}}})";

PantographRow row(const std::string& name, double mean, double std) {
    return {name, mean, std, mean + 3.0 * std, mean - 3.0 * std, mean + 4.0 * std, mean - 4.0 * std, 0.0};
}

std::string readText(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

void writeText(const fs::path& file, const std::string& text) {
    std::ofstream(file) << text;
}

} // namespace

TEST(StudyRecord, ResultRoundTripKeepsUniformityAndCriteria) {
    CaseResult r;
    r.number = 7;
    r.ok = true;
    r.status = "ok";
    r.wallSeconds = 1.25;
    r.pantographs.push_back(row("leading", 112.5, 24.75));
    r.maxUpliftAtSupports = 0.0421;
    r.uniformity = LineUniformity{0.1875, 1.4615384615384615, 0.0625, 9};
    r.criteria.push_back({"std_max", "leading", "sigma at most 0.3 Fm", post::Verdict::Passed, 24.75, 33.75, "<=", "N",
                          "sigma"});
    r.criteria.push_back({"steady_arm_uplift", "line", "uplift space", post::Verdict::NotAssessed, 42.1, kNaN, ">=",
                          "mm", "S0"});
    const CaseResult back = decodeResult(encodeResult(r));
    EXPECT_EQ(back.number, 7u);
    ASSERT_TRUE(back.uniformity.has_value());
    EXPECT_EQ(back.uniformity->worstU, 0.1875); // exact: the text keeps every digit
    EXPECT_EQ(back.uniformity->worstRatio, 1.4615384615384615);
    EXPECT_EQ(back.uniformity->meanU, 0.0625);
    EXPECT_EQ(back.uniformity->spans, 9);
    ASSERT_EQ(back.criteria.size(), 2u);
    EXPECT_EQ(back.criteria[0].criterion, "std_max");
    EXPECT_EQ(back.criteria[0].verdict, post::Verdict::Passed);
    EXPECT_EQ(back.criteria[0].limit, 33.75);
    EXPECT_EQ(back.criteria[1].verdict, post::Verdict::NotAssessed);
    EXPECT_TRUE(std::isnan(back.criteria[1].limit));
    EXPECT_EQ(back.criteria[1].unit, "mm");
    EXPECT_EQ(back.pantographs[0].statMin, 112.5 - 3.0 * 24.75);

    // A ratio of infinity (some e_min of 0) is written as null and read back as infinity.
    r.uniformity->worstRatio = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(std::isinf(decodeResult(encodeResult(r)).uniformity->worstRatio));
    // No uniformity, no criteria: both stay empty.
    r.uniformity.reset();
    r.criteria.clear();
    const CaseResult bare = decodeResult(encodeResult(r));
    EXPECT_FALSE(bare.uniformity.has_value());
    EXPECT_TRUE(bare.criteria.empty());
}

TEST(StudyRecord, DecodingNamesTheMistypedKey) {
    CaseResult r;
    r.number = 1;
    r.ok = true;
    r.status = "ok";
    r.pantographs.push_back(row("p", 100.0, 20.0));
    nlohmann::json j = nlohmann::json::parse(encodeResult(r));
    j["pantographs"][0]["mean"] = "abc";
    try {
        decodeResult(j.dump());
        FAIL() << "a mean of \"abc\" was read";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("result/pantographs/0/mean: expected a number or null (got string"),
                  std::string::npos) << e.what();
    }
    j["pantographs"][0]["mean"] = 100.0;
    j.erase("wall_s");
    EXPECT_THROW(decodeResult(j.dump()), Error);
}

TEST(StudyCriteria, StudyFileKeyNamesItsProblems) {
    const std::string head = R"({"format": "catenary-studio-study", "version": 1, "model": "tiny-model.json",
        "parameters": [{"path": "/train/speed_km_h", "values": [200]}], "criteria": )";
    const StudySpec spec = parseStudy(
        head + R"({"file": "en50367-design", "supply": "dc-3kv", "variant": "ocs", "uplift_allowance_m": 0.2,
                   "uplift_limited": true}})", kSweepDir);
    ASSERT_TRUE(spec.criteria.has_value());
    EXPECT_EQ(spec.criteria->file, "en50367-design"); // no such file beside the study: a bundled name
    EXPECT_EQ(spec.criteria->choice.supply, "dc-3kv");
    EXPECT_EQ(spec.criteria->choice.variant, "ocs");
    EXPECT_EQ(*spec.criteria->choice.upliftAllowance, 0.2);
    EXPECT_TRUE(spec.criteria->choice.upliftLimited);
    // A file beside the study is resolved against its folder.
    EXPECT_EQ(parseStudy(head + R"("tiny-model.json"})", kSweepDir).criteria->file,
              (kSweepDir / "tiny-model.json").string());
    const auto pathOf = [&](const std::string& criteria) {
        try {
            parseStudy(head + criteria + "}", kSweepDir);
        } catch (const ModelError& e) {
            return e.path();
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(pathOf(R"({"file": "x", "supply": "dc"})"), "/criteria/supply");
    EXPECT_EQ(pathOf(R"({"file": "x", "uplift_allowance_m": -1})"), "/criteria/uplift_allowance_m");
    EXPECT_EQ(pathOf(R"({"supply": "ac"})"), "/criteria/file");
    EXPECT_EQ(pathOf(R"({"file": "x", "speed": 1})"), "/criteria/speed");
    EXPECT_EQ(pathOf("3"), "/criteria");
}

// Three cases by hand: sigma <= 0.3 Fm passes in cases 1 and 3 (20 <= 30, 30 <= 36), fails in
// case 2 (35 > 30); Fm - 3 sigma > 0 passes in 1 and 3 (40, 30), fails in 2 (-5). Case 4 of a
// study of three does not exist; a failed case is not judged.
TEST(StudyCriteria, PassSharesAndColumnsOfAJudgedStudy) {
    PreparedStudy study = prepareStudy(loadStudy(kSweepDir / "tiny-study.json")); // 180, 200, 220 km/h
    setStudyCriteria(study, post::parseCriteria(kCriteria), post::DesignChoice{});
    const std::string p = study.pantographs.front();
    const std::array<std::pair<double, double>, 3> forces = {{{100.0, 20.0}, {100.0, 35.0}, {120.0, 30.0}}};
    std::vector<CaseResult> results;
    for (const StudyCase& c : study.cases) {
        CaseResult r;
        r.number = c.number;
        r.ok = true;
        r.status = "ok";
        r.pantographs.push_back(row(p, forces[c.number - 1].first, forces[c.number - 1].second));
        r.maxUpliftAtSupports = 0.03;
        r.uniformity = LineUniformity{0.1 * static_cast<double>(c.number), 1.5, 0.05, 3};
        judgeCase(study, r);
        results.push_back(r);
    }
    ASSERT_EQ(results[1].criteria.size(), 2u);
    EXPECT_EQ(caseVerdict(results[0]), "met");
    EXPECT_EQ(caseVerdict(results[1]), "failed");
    EXPECT_EQ(results[2].criteria[0].limit, 36.0); // 0.3 x 120 N

    const DistributionTable table = distributionTable(study, results);
    EXPECT_EQ(table.judged, 3u);
    EXPECT_EQ(table.met, 2u);
    ASSERT_EQ(table.criteria.size(), 2u);
    EXPECT_EQ(table.criteria[0].criterion, "std_max");
    EXPECT_EQ(table.criteria[0].passed, 2u);
    EXPECT_EQ(table.criteria[0].failed, 1u);
    EXPECT_EQ(table.criteria[0].notAssessed, 0u);
    EXPECT_EQ(table.criteria[0].limitMin, 30.0);
    EXPECT_EQ(table.criteria[0].limitMax, 36.0);
    EXPECT_EQ(table.criteria[1].passed, 2u);
    const std::string md = distributionMarkdown(table);
    EXPECT_NE(md.find("every assessed criterion met in 2 of 3 cases (66.7 %)"), std::string::npos) << md;
    EXPECT_NE(md.find("| sigma at most 0.3 Fm | " + p + " | sigma <= 30 to 36 N | 2 of 3 cases (66.7 %) | 1 | 0 |"),
              std::string::npos) << md;
    // The uniformity rows: worst u over the cases 0.1, 0.2, 0.3.
    const auto u = std::find_if(table.rows.begin(), table.rows.end(),
                                [](const DistributionRow& r) { return r.quantity == "worst_uniformity_u"; });
    ASSERT_NE(u, table.rows.end());
    EXPECT_NEAR(u->summary.mean, 0.2, 1e-12);
    EXPECT_NEAR(u->summary.max, 0.3, 1e-12);
    EXPECT_NE(md.find("| (line) | Worst elasticity uniformity u of a span | 3 | 0.200 |"), std::string::npos) << md;
    const std::string shares = criteriaCsv(table);
    EXPECT_NE(shares.find("\nstd_max," + p + ",sigma at most 0.3 Fm,sigma,<=,30,36,N,2,1,0,66.66666666666667"),
              std::string::npos) << shares;

    const std::string csv = sweepCsv(study, results);
    EXPECT_NE(csv.find("max_uplift_at_supports_mm,worst_uniformity_u,worst_elasticity_ratio,mean_uniformity_u,"
                       "design_verdict,criterion:std_max:" + p + ",criterion:statistical_minimum:" + p +
                       ",wall_s,status\n"),
              std::string::npos) << csv;
    EXPECT_NE(csv.find(",30,0.2,1.5,0.05,failed,failed,failed,0.000,ok\n"), std::string::npos) << csv;
    EXPECT_NE(csv.find(",30,0.1,1.5,0.05,met,passed,passed,0.000,ok\n"), std::string::npos) << csv;
    const auto json = nlohmann::json::parse(sweepJson(study, results));
    EXPECT_EQ(json["cases"][1]["design_verdict"], "failed");
    EXPECT_EQ(json["cases"][2]["worst_uniformity_u"], 0.30000000000000004); // 0.1 x 3
    EXPECT_EQ(json["criteria"]["name"], "test criteria");

    // A failed case is not judged and not counted.
    results[1].ok = false;
    results[1].pantographs.clear();
    judgeCase(study, results[1]);
    EXPECT_TRUE(results[1].criteria.empty());
    EXPECT_EQ(distributionTable(study, results).judged, 2u);
    // Without criteria the columns are the uniformity's only.
    PreparedStudy plain = prepareStudy(loadStudy(kSweepDir / "tiny-study.json"));
    EXPECT_EQ(sweepCsv(plain, results).find("design_verdict"), std::string::npos);
    EXPECT_TRUE(distributionTable(plain, results).criteriaName.empty());
}

// --resume finding 1 and 2: a record beside a model.json rewritten by another run, and records
// with damaged values, are not taken; each says why.
TEST(StudyResume, RecordIsTakenOnlyForItsOwnModelAndWellFormedValues) {
    const PreparedStudy study = prepareStudy(loadStudy(kSweepDir / "tiny-study.json"));
    const fs::path out = fs::temp_directory_path() / "catenary-record-checks";
    fs::remove_all(out);
    writeStudyMarker(study, out);
    const std::vector<CaseResult> ran = runCases(study, {0}, 1, out);
    ASSERT_TRUE(ran[0].ok) << ran[0].status;
    ASSERT_TRUE(ran[0].uniformity.has_value()); // the tiny line's spans have an elasticity
    const StudyCase& c = study.cases[0];
    RecordCheck check = checkCaseRecord(study, c, out);
    ASSERT_TRUE(check.result.has_value()) << check.reason;
    EXPECT_EQ(check.result->pantographs[0].mean, ran[0].pantographs[0].mean);
    EXPECT_EQ(check.result->uniformity->worstU, ran[0].uniformity->worstU);

    // Another run wrote the folder since: its model.json is case 2's.
    const fs::path model = out / caseFolder(study, 1) / "model.json";
    const std::string original = readText(model);
    writeText(model, serializeModel(study.cases[1].model));
    check = checkCaseRecord(study, c, out);
    EXPECT_FALSE(check.result.has_value());
    EXPECT_NE(check.reason.find("model.json is not the case's model"), std::string::npos) << check.reason;
    writeText(model, original);
    ASSERT_TRUE(checkCaseRecord(study, c, out).result.has_value());

    const fs::path record = out / caseFolder(study, 1) / kCaseRecordName;
    const std::string good = readText(record);
    const auto damaged = [&](const auto& edit) {
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(good);
        edit(j["result"]);
        writeText(record, j.dump(2));
        return checkCaseRecord(study, c, out);
    };
    check = damaged([](auto& r) { r["pantographs"][0]["mean"] = "abc"; });
    EXPECT_FALSE(check.result.has_value());
    EXPECT_NE(check.reason.find("result/pantographs/0/mean"), std::string::npos) << check.reason;
    check = damaged([](auto& r) { r["pantographs"][0]["std"] = -5.0; });
    EXPECT_FALSE(check.result.has_value());
    EXPECT_NE(check.reason.find("sigma -5 N < 0"), std::string::npos) << check.reason;
    check = damaged([](auto& r) { r["pantographs"] = nlohmann::ordered_json::array(); });
    EXPECT_FALSE(check.result.has_value());
    EXPECT_NE(check.reason.find("pantographs (0) are not the model's (1)"), std::string::npos) << check.reason;
    check = damaged([](auto& r) { r["pantographs"][0]["mean"] = 2e307; }); // Fm + 3 sigma no longer follows
    EXPECT_FALSE(check.result.has_value());
    EXPECT_NE(check.reason.find("do not follow"), std::string::npos) << check.reason;
    check = damaged([](auto& r) { r["pantographs"][0]["loss"] = 140.0; });
    EXPECT_NE(check.reason.find("outside 0-100 %"), std::string::npos) << check.reason;
    check = damaged([](auto& r) { r["uniformity"]["worst_u"] = 1.5; });
    EXPECT_NE(check.reason.find("uniformity"), std::string::npos) << check.reason;

    // The resume split names the reason per case to run.
    const ResumeSplit split = splitForResume(study, {0, 1}, out);
    ASSERT_EQ(split.toRun.size(), 2u);
    ASSERT_EQ(split.reasons.size(), 2u);
    EXPECT_NE(split.reasons[0].find("uniformity"), std::string::npos) << split.reasons[0];
    EXPECT_NE(split.reasons[1].find("no result record"), std::string::npos) << split.reasons[1];
    writeText(record, good);
    EXPECT_EQ(splitForResume(study, {0}, out).taken.size(), 1u);
    fs::remove_all(out);
}

// Finding 3: a new study in the folder of an older, larger one finds that study and its case
// folders that it will not rewrite.
TEST(StudyResume, FolderSurveyFindsTheCasesOfAnotherStudy) {
    const PreparedStudy study = prepareStudy(loadStudy(kSweepDir / "tiny-study.json")); // 3 cases
    StudySpec largerSpec = study.spec;
    largerSpec.parameters[0].values.push_back({"240", 240.0});
    largerSpec.parameters[0].values.push_back({"260", 260.0});
    const PreparedStudy larger = prepareStudy(largerSpec); // 5 cases, another study
    const fs::path out = fs::temp_directory_path() / "catenary-folder-survey";
    fs::remove_all(out);
    writeStudyMarker(larger, out);
    for (const char* name : {"case-001", "case-002", "case-003", "case-004", "case-005", "case-0002", "case-notes"}) {
        fs::create_directories(out / name);
    }
    writeText(out / "case-006", "a file, not a case folder");

    FolderSurvey survey = surveyStudyFolder(study, out);
    EXPECT_TRUE(survey.otherStudy);
    EXPECT_NE(survey.described.find("tiny-model.json, mode grid, 5 cases"), std::string::npos) << survey.described;
    ASSERT_EQ(survey.strayCases.size(), 3u);
    EXPECT_EQ(survey.strayCases[0].filename(), "case-0002"); // another width: not a case of this study
    EXPECT_EQ(survey.strayCases[1].filename(), "case-004");
    EXPECT_EQ(survey.strayCases[2].filename(), "case-005");
    removeStrayCases(survey);
    EXPECT_FALSE(fs::exists(out / "case-004"));
    EXPECT_TRUE(fs::exists(out / "case-003"));
    EXPECT_TRUE(fs::exists(out / "case-notes"));
    EXPECT_TRUE(fs::exists(out / "case-006"));

    // The study's own marker: not another study, nothing stray left.
    writeStudyMarker(study, out);
    survey = surveyStudyFolder(study, out);
    EXPECT_FALSE(survey.otherStudy);
    EXPECT_TRUE(survey.strayCases.empty());
    fs::remove_all(out);
}
