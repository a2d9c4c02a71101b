// Design criteria (post/DesignCriteria): the bundled file, limits against hand-computed values,
// verdicts, and the errors of bad criteria files.
#include "post/DesignCriteria.h"

#include "io/ModelError.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>

#ifndef CATENARY_SOURCE_DIR
#error "CATENARY_SOURCE_DIR must name the source tree"
#endif

using namespace catenary::post;

namespace {

const std::filesystem::path kCriteriaFile =
    std::filesystem::path(CATENARY_SOURCE_DIR) / "resources" / "criteria" / "en50367-design.json";

const CriteriaSpec& bundled() {
    static const CriteriaSpec spec = loadCriteria(kCriteriaFile);
    return spec;
}

// One pantograph (Fm 120, sigma 30, Fm - 3 sigma 30 N, no contact loss), S0 = 80 mm, a contact
// wire of 20 kN and 1.35 kg/m (c = 121.72 m/s = 438.2 km/h).
DesignInputs inputs(double speedKmh) {
    DesignInputs in;
    in.speedKmh = speedKmh;
    in.pantographs.push_back({"P1", 120.0, 30.0, 30.0, 0.0});
    in.supportUplift = 0.08;
    in.contactWires.push_back({"CW", 20000.0, 1.35});
    return in;
}

const CriterionResult& rowOf(const DesignAssessment& a, const std::string& criterion) {
    for (const CriterionResult& r : a.rows) {
        if (r.criterion == criterion) {
            return r;
        }
    }
    throw std::runtime_error("no row " + criterion);
}

double upperLimit(const std::string& supply, const std::string& variant, double speedKmh) {
    const DesignAssessment a = assessDesign(bundled(), inputs(speedKmh), {supply, variant, {}, false});
    const CriterionResult& r = rowOf(a, "mean_force_upper");
    EXPECT_NE(r.verdict, Verdict::NotAssessed) << r.reason;
    return r.limit;
}

// The JSON pointer of the ModelError of parseCriteria(text), and its message.
std::pair<std::string, std::string> errorOf(const std::string& text) {
    try {
        parseCriteria(text);
    } catch (const catenary::ModelError& e) {
        return {e.path(), e.what()};
    }
    return {"<no error>", ""};
}

std::string withCriterion(const std::string& criterion) {
    return R"({"name": "test", "criteria": {)" + criterion + "}}";
}

} // namespace

TEST(DesignCriteria, BundledFileHasEveryCriterionWithSourceAndConfidence) {
    const CriteriaSpec& spec = bundled();
    ASSERT_EQ(spec.criteria.size(), kCriteria.size());
    for (const CriterionSpec& c : spec.criteria) {
        for (const auto& [supply, limits] : c.supplies) {
            for (const auto& [variant, branches] : limits.variants) {
                for (const CriterionBranch& b : branches) {
                    if (b.missing.empty()) {
                        EXPECT_FALSE(b.source.empty()) << c.id << " " << supply << " " << variant;
                        EXPECT_FALSE(b.confidence.empty()) << c.id << " " << supply << " " << variant;
                    }
                }
            }
        }
    }
    EXPECT_EQ(variantsOf(spec, "dc-3kv"), (std::vector<std::string>{"ocs", "readme", "two-ranges"}));
    EXPECT_EQ(variantsOf(spec, "dc-1.5kv"), (std::vector<std::string>{"ocs", "readme"}));
}

// AC: 0.00047 v^2 + 90 up to 200 km/h, 0.00097 v^2 + 70 above.
TEST(DesignCriteria, AcUpperLimitOfTheMeanForce) {
    EXPECT_NEAR(upperLimit("ac", "", 160.0), 102.032, 1e-9);
    EXPECT_NEAR(upperLimit("ac", "", 200.0), 108.8, 1e-9);
    EXPECT_NEAR(upperLimit("ac", "", 250.0), 130.625, 1e-9);
    EXPECT_NEAR(upperLimit("ac", "", 320.0), 169.328, 1e-9);
    const DesignAssessment a = assessDesign(bundled(), inputs(250.0), {"ac", "", {}, false});
    EXPECT_EQ(rowOf(a, "mean_force_upper").confidence, "M");
    EXPECT_EQ(rowOf(a, "mean_force_upper").verdict, Verdict::Passed); // 120 <= 130.6
    EXPECT_EQ(
        rowOf(assessDesign(bundled(), inputs(160.0), {"ac", "", {}, false}), "mean_force_upper").verdict,
        Verdict::Failed); // 120 > 102.0
}

// DC 3 kV: [OCS] 0.00097 v^2 + 110, the README's 0.00228 v^2 + 90, or both as two speed ranges.
TEST(DesignCriteria, DcUpperLimitsOfEachVariant) {
    EXPECT_NEAR(upperLimit("dc-3kv", "ocs", 160.0), 134.832, 1e-9);
    EXPECT_NEAR(upperLimit("dc-3kv", "ocs", 250.0), 170.625, 1e-9);
    EXPECT_NEAR(upperLimit("dc-3kv", "readme", 160.0), 148.368, 1e-9);
    EXPECT_NEAR(upperLimit("dc-3kv", "readme", 250.0), 232.5, 1e-9);
    EXPECT_NEAR(upperLimit("dc-3kv", "two-ranges", 160.0), 134.832, 1e-9);
    EXPECT_NEAR(upperLimit("dc-3kv", "two-ranges", 250.0), 232.5, 1e-9);
    // DC 1.5 kV: [OCS] 0.00097 v^2 + 140, the README's 0.00112 v^2 + 140.
    EXPECT_NEAR(upperLimit("dc-1.5kv", "ocs", 160.0), 164.832, 1e-9);
    EXPECT_NEAR(upperLimit("dc-1.5kv", "ocs", 250.0), 200.625, 1e-9);
    EXPECT_NEAR(upperLimit("dc-1.5kv", "readme", 160.0), 168.672, 1e-9);
    EXPECT_NEAR(upperLimit("dc-1.5kv", "readme", 250.0), 210.0, 1e-9);
}

// Without a variant the conflicting limit is not assessed, and says why; the rest is.
TEST(DesignCriteria, ConflictingDcLimitsAreNeverChosenSilently) {
    const DesignAssessment a = assessDesign(bundled(), inputs(160.0), {"dc-3kv", "", {}, false});
    const CriterionResult& upper = rowOf(a, "mean_force_upper");
    EXPECT_EQ(upper.verdict, Verdict::NotAssessed);
    EXPECT_TRUE(std::isnan(upper.limit));
    EXPECT_NE(upper.reason.find("conflicting limits"), std::string::npos) << upper.reason;
    EXPECT_NE(upper.reason.find("ocs, readme or two-ranges"), std::string::npos) << upper.reason;
    EXPECT_EQ(rowOf(a, "mean_force_lower").limit, 90.0);
    EXPECT_EQ(rowOf(a, "mean_force_lower").verdict, Verdict::Passed);
    EXPECT_THROW(assessDesign(bundled(), inputs(160.0), {"dc-3kv", "tsi", {}, false}), catenary::Error);
    EXPECT_THROW(assessDesign(bundled(), inputs(160.0), {"ac", "ocs", {}, false}), catenary::Error);
    EXPECT_THROW(assessDesign(bundled(), inputs(160.0), {"dc-25kv", "", {}, false}), catenary::Error);
}

TEST(DesignCriteria, LowerLimitSpreadStatisticalMinimumAndContactLoss) {
    DesignInputs in = inputs(160.0);
    DesignAssessment a = assessDesign(bundled(), in, {"ac", "", {}, false});
    EXPECT_EQ(rowOf(a, "mean_force_lower").limit, 60.0);
    EXPECT_EQ(rowOf(a, "mean_force_lower").confidence, "U");
    EXPECT_NEAR(rowOf(a, "std_max").limit, 36.0, 1e-12); // 0.3 x 120
    EXPECT_EQ(rowOf(a, "std_max").verdict, Verdict::Passed);
    EXPECT_EQ(rowOf(a, "statistical_minimum").verdict, Verdict::Passed);
    EXPECT_EQ(rowOf(a, "contact_loss").limit, 0.1);
    // above 200 km/h no AC lower limit was found: not assessed
    const CriterionResult lower =
        rowOf(assessDesign(bundled(), inputs(250.0), {"ac", "", {}, false}), "mean_force_lower");
    EXPECT_EQ(lower.verdict, Verdict::NotAssessed);
    EXPECT_NE(lower.reason.find("no lower limit"), std::string::npos) << lower.reason;
    // arcing limits: AC 0.1 % below 250 km/h, 0.2 % from 250; DC 0.2 % above 160
    EXPECT_EQ(rowOf(assessDesign(bundled(), inputs(249.0), {"ac", "", {}, false}), "contact_loss").limit,
              0.1);
    EXPECT_EQ(rowOf(assessDesign(bundled(), inputs(250.0), {"ac", "", {}, false}), "contact_loss").limit,
              0.2);
    EXPECT_EQ(
        rowOf(assessDesign(bundled(), inputs(200.0), {"dc-3kv", "ocs", {}, false}), "contact_loss").limit,
        0.2);
    in.pantographs[0].stdN = 37.0;
    in.pantographs[0].statMinN = 0.0; // Fm - 3 sigma must be above 0
    in.pantographs[0].contactLossPercent = 0.15;
    a = assessDesign(bundled(), in, {"ac", "", {}, false});
    EXPECT_EQ(rowOf(a, "std_max").verdict, Verdict::Failed);
    EXPECT_EQ(rowOf(a, "statistical_minimum").verdict, Verdict::Failed);
    EXPECT_EQ(rowOf(a, "contact_loss").verdict, Verdict::Failed);
    EXPECT_FALSE(a.passed());
}

// Allowance >= 2 S0, or >= 1.5 S0 where the uplift is limited mechanically; S0 = 80 mm.
TEST(DesignCriteria, SteadyArmUpliftSpace) {
    const DesignInputs in = inputs(250.0);
    const CriterionResult none =
        rowOf(assessDesign(bundled(), in, {"ac", "", {}, false}), "steady_arm_uplift");
    EXPECT_EQ(none.verdict, Verdict::NotAssessed);
    EXPECT_EQ(none.reason.rfind("give the steady-arm uplift allowance", 0), 0u) << none.reason;
    const CriterionResult free =
        rowOf(assessDesign(bundled(), in, {"ac", "", 0.15, false}), "steady_arm_uplift");
    EXPECT_NEAR(free.limit, 0.16, 1e-12);
    EXPECT_EQ(free.verdict, Verdict::Failed);
    const CriterionResult limited =
        rowOf(assessDesign(bundled(), in, {"ac", "", 0.15, true}), "steady_arm_uplift");
    EXPECT_NEAR(limited.limit, 0.12, 1e-12);
    EXPECT_EQ(limited.verdict, Verdict::Passed);
}

// 0.7 c = 0.7 x sqrt(20000 / 1.35) m/s = 306.7 km/h.
TEST(DesignCriteria, WaveSpeed) {
    const CriterionResult at250 =
        rowOf(assessDesign(bundled(), inputs(250.0), {"ac", "", {}, false}), "wave_speed");
    EXPECT_NEAR(at250.limit, 0.7 * 3.6 * std::sqrt(20000.0 / 1.35), 1e-9);
    EXPECT_NEAR(at250.limit, 306.73, 0.01);
    EXPECT_EQ(at250.confidence, "H");
    EXPECT_EQ(at250.verdict, Verdict::Passed);
    EXPECT_EQ(rowOf(assessDesign(bundled(), inputs(320.0), {"ac", "", {}, false}), "wave_speed").verdict,
              Verdict::Failed);
}

TEST(DesignCriteria, TablesCarryVerdictConfidenceAndReason) {
    const DesignAssessment a = assessDesign(bundled(), inputs(250.0), {"dc-3kv", "", {}, false});
    const nlohmann::json j = nlohmann::json::parse(toJson(a));
    EXPECT_EQ(j["supply"], "dc-3kv");
    EXPECT_EQ(j["rows"][0]["criterion"], "mean_force_upper");
    EXPECT_EQ(j["rows"][0]["verdict"], "not assessed");
    EXPECT_FALSE(j["rows"][0].contains("limit")); // no null: the block also goes into summary.json
    EXPECT_TRUE(j["rows"][0].contains("value"));
    EXPECT_EQ(j["counts"]["not_assessed"], a.count(Verdict::NotAssessed));
    const std::string md = toMarkdown(a);
    EXPECT_NE(md.find("not assessed: conflicting limits"), std::string::npos) << md;
    EXPECT_NE(toCsv(a).find("criterion,subject,quantity,unit,value,relation,limit,verdict"),
              std::string::npos);
}

TEST(DesignCriteria, BadFilesNameTheKeyAndTheProblem) {
    const std::string branch = R"("source": "[X]", "confidence": "U")";
    auto [path, message] = errorOf(withCriterion(
        R"("std_max": {"label": "s", "branches": [{"fraction_of_mean": 0.3, "source": "[X]"}]})"));
    EXPECT_EQ(path, "/criteria/std_max/branches/0");
    EXPECT_NE(message.find("confidence"), std::string::npos) << message;
    std::tie(path, message) = errorOf(withCriterion(
        R"("std_max": {"label": "s", "branches": [{"fraction_of_mean": 0.3, "source": "[X]", "confidence": "probable"}]})"));
    EXPECT_EQ(path, "/criteria/std_max/branches/0/confidence");
    EXPECT_NE(message.find("H, M, L or U"), std::string::npos) << message;
    std::tie(path, message) = errorOf(withCriterion(R"("sigma_max": {"label": "s", "branches": []})"));
    EXPECT_EQ(path, "/criteria/sigma_max");
    EXPECT_NE(message.find("unknown criterion"), std::string::npos) << message;
    std::tie(path, message) = errorOf(withCriterion(
        R"("std_max": {"label": "s", "branches": [{"fraction_of_mean": -0.3, )" + branch + "}]}"));
    EXPECT_EQ(path, "/criteria/std_max/branches/0/fraction_of_mean");
    std::tie(path, message) =
        errorOf(withCriterion(R"("std_max": {"label": "s", "branches": [{)" + branch + "}]}"));
    EXPECT_EQ(path, "/criteria/std_max/branches/0");
    EXPECT_NE(message.find("fraction_of_mean"), std::string::npos) << message;
    std::tie(path, message) = errorOf(withCriterion(
        R"("mean_force_lower": {"label": "l", "supplies": {"ac": {"branches": [{"up_to_km_h": 200, "value_N": 60, )" +
        branch + R"(}, {"up_to_km_h": 150, "value_N": 60, )" + branch + "}]}}}"));
    EXPECT_EQ(path, "/criteria/mean_force_lower/supplies/ac/branches/1");
    EXPECT_NE(message.find("increase"), std::string::npos) << message;
    std::tie(path, message) = errorOf(withCriterion(
        R"("mean_force_lower": {"label": "l", "supplies": {"dc-3kv": {"variants": {"a": {"branches": [{"value_N": 60, )" +
        branch + R"(}]}, "b": {"branches": [{"value_N": 70, )" + branch + "}]}}}}}"));
    EXPECT_EQ(path, "/criteria/mean_force_lower/supplies/dc-3kv");
    EXPECT_NE(message.find("conflict"), std::string::npos) << message;
    std::tie(path, message) =
        errorOf(withCriterion(R"("std_max": {"label": "s", "supplies": {"dc-25kv": {"branches": []}}})"));
    EXPECT_EQ(path, "/criteria/std_max/supplies/dc-25kv");
    EXPECT_NE(message.find("unknown supply"), std::string::npos) << message;
    std::tie(path, message) = errorOf(R"({"name": "no criteria"})");
    EXPECT_EQ(path, "/criteria");
}
