#include "io/ModelError.h"
#include "post/Assessment.h"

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

const std::filesystem::path kRanges =
    std::filesystem::path(CATENARY_SOURCE_DIR) / "resources" / "ranges" / "en50318-2002.json";

// A published simulator result for the 2002 model at 250 km/h (Fm 118.2, sigma 27.6, max 193.7,
// min 70.3 N, uplift 52.2 mm); Fm +- 3 sigma = 201.0 and 35.4 N.
AssessedValues published250() {
    return AssessedValues{118.2, 27.6, 118.2 + 3 * 27.6, 118.2 - 3 * 27.6, 193.7, 70.3, 52.2, 0.0};
}

std::string rangesWith(const std::string& quantities) {
    return R"({"name": "test", "signal": "force", "cases": {"250 km/h": {)" + quantities + "}}}";
}

// The JSON pointer of the ModelError thrown by parseRanges(json).
std::string errorPath(const std::string& json) {
    try {
        parseRanges(json);
    } catch (const catenary::ModelError& e) {
        return e.path();
    }
    return "<no error>";
}

} // namespace

TEST(PostAssessment, LoadsTheBundledRanges) {
    const RangeSpec spec = loadRanges(kRanges);
    EXPECT_NE(spec.name.find("EN 50318:2002"), std::string::npos);
    ASSERT_EQ(spec.cases.size(), 2u);
    const auto& c250 = spec.cases.at("250 km/h");
    EXPECT_EQ(c250.size(), 8u);
    EXPECT_EQ(c250.at("mean_N"), std::make_pair(110.0, 120.0));
    EXPECT_EQ(c250.at("std_N"), std::make_pair(26.0, 31.0));
    EXPECT_EQ(c250.at("max_uplift_at_supports_mm"), std::make_pair(48.0, 55.0));
    EXPECT_EQ(spec.cases.at("300 km/h").at("stat_min_N"), std::make_pair(-5.0, 20.0));
    EXPECT_EQ(spec.cases.at("300 km/h").at("contact_loss_percent"), std::make_pair(0.0, 0.0));
}

TEST(PostAssessment, PublishedResultPassesAt250) {
    const RangeSpec spec = loadRanges(kRanges);
    const Assessment a = assess(spec, "250 km/h", {{"leading", published250()}});
    ASSERT_EQ(a.rows.size(), 8u);
    EXPECT_TRUE(a.pass());
    EXPECT_EQ(a.rows[0].quantity, "mean_N");
    EXPECT_EQ(a.rows[7].quantity, "contact_loss_percent");
    const std::string md = toMarkdown(a);
    EXPECT_NE(md.find("| Pantograph | Quantity | Value | Accepted range | Result |"), std::string::npos);
    EXPECT_NE(md.find("| leading | Mean contact force Fm (N) | 118.2 | 110 to 120 | pass |"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| leading | Standard deviation sigma (N) | 27.6 | 26 to 31 | pass |"),
              std::string::npos);
    EXPECT_NE(md.find("| leading | Maximum uplift at supports (mm) | 52.2 | 48 to 55 | pass |"),
              std::string::npos);
    EXPECT_NE(md.find("| leading | Loss of contact (%) | 0.0 | 0 to 0 | pass |"), std::string::npos);
    EXPECT_NE(md.find("PASS"), std::string::npos);
}

TEST(PostAssessment, FailsOutsideARange) {
    // sigma 51 N (the 100 kN/m dropper variant at 250 km/h) fails std and the statistical extremes.
    AssessedValues v = published250();
    v.stdN = 51.0;
    v.statMaxN = v.meanN + 3 * v.stdN; // 271.2
    v.statMinN = v.meanN - 3 * v.stdN; // -34.8
    const RangeSpec spec = loadRanges(kRanges);
    const Assessment a = assess(spec, "250 km/h", {{"leading", published250()}, {"trailing", v}});
    ASSERT_EQ(a.rows.size(), 16u);
    EXPECT_FALSE(a.pass());
    int failed = 0;
    for (const AssessmentRow& r : a.rows) {
        if (!r.pass) {
            ++failed;
            EXPECT_EQ(r.pantograph, "trailing");
        }
    }
    EXPECT_EQ(failed, 3);
    const std::string md = toMarkdown(a);
    EXPECT_NE(md.find("| trailing | Standard deviation sigma (N) | 51.0 | 26 to 31 | FAIL |"),
              std::string::npos)
        << md;
    // At 300 km/h the rounded published values (Fm 118.7, sigma 32.8) give Fm - 3 sigma = 20.3 N,
    // just above the range -5..20 N: exactly one row fails.
    const AssessedValues v300{118.7, 32.8, 118.7 + 3 * 32.8, 118.7 - 3 * 32.8, 195.4, 54.7, 59.7, 0.0};
    const Assessment b = assess(spec, "300 km/h", {{"leading", v300}});
    int failed300 = 0;
    for (const AssessmentRow& r : b.rows) {
        failed300 += r.pass ? 0 : 1;
        if (!r.pass) {
            EXPECT_EQ(r.quantity, "stat_min_N");
        }
    }
    EXPECT_EQ(failed300, 1);
    // Contact loss of 0.1 % fails the [0, 0] range.
    v = published250();
    v.contactLossPercent = 0.1;
    EXPECT_FALSE(assess(spec, "250 km/h", {{"p", v}}).pass());
}

TEST(PostAssessment, MissingValueFailsAndJsonHasTheRows) {
    AssessedValues v = published250();
    v.maxUpliftAtSupportsMm = std::nan("");
    const Assessment a = assess(loadRanges(kRanges), "250 km/h", {{"leading", v}});
    EXPECT_FALSE(a.pass());
    EXPECT_NE(toMarkdown(a).find("| n/a | 48 to 55 | FAIL |"), std::string::npos);
    const auto j = nlohmann::json::parse(toJson(a));
    EXPECT_EQ(j.at("case"), "250 km/h");
    EXPECT_EQ(j.at("pass"), false);
    ASSERT_EQ(j.at("rows").size(), 8u);
    EXPECT_EQ(j["rows"][0]["quantity"], "mean_N");
    EXPECT_DOUBLE_EQ(j["rows"][0]["value"].get<double>(), 118.2);
    EXPECT_DOUBLE_EQ(j["rows"][0]["lo"].get<double>(), 110.0);
    EXPECT_EQ(j["rows"][0]["pass"], true);
    EXPECT_TRUE(j["rows"][6]["value"].is_null());
    EXPECT_EQ(j["rows"][6]["pass"], false);
}

TEST(PostAssessment, FromStatisticsAndUnknownCase) {
    ForceStatistics s;
    s.mean = 115.0;
    s.std = 28.0;
    s.statMax = 199.0;
    s.statMin = 31.0;
    s.max = 190.0;
    s.min = 60.0;
    s.contactLossPercent = 0.0;
    const AssessedValues v = assessedValues(s, 50.0);
    EXPECT_DOUBLE_EQ(v.value("stat_max_N"), 199.0);
    EXPECT_DOUBLE_EQ(v.value("max_uplift_at_supports_mm"), 50.0);
    const RangeSpec spec = loadRanges(kRanges);
    EXPECT_TRUE(assess(spec, "250 km/h", {{"p", v}}).pass());
    EXPECT_THROW(assess(spec, "320 km/h", {{"p", v}}), catenary::Error);
    // No pantograph, no rows: not a pass.
    EXPECT_FALSE(assess(spec, "250 km/h", {}).pass());
}

TEST(PostAssessment, PicksTheCaseForASpeed) {
    const RangeSpec spec = loadRanges(kRanges);
    EXPECT_EQ(caseForSpeed(spec, 250.0), "250 km/h");
    EXPECT_EQ(caseForSpeed(spec, 250.4), "250 km/h");
    EXPECT_EQ(caseForSpeed(spec, 299.5), "300 km/h");
    EXPECT_EQ(caseForSpeed(spec, 250.6), std::nullopt);
    EXPECT_EQ(caseForSpeed(spec, 275.0), std::nullopt);
    RangeSpec other;
    other.cases["stitched 320 km/h"];
    other.cases["320km/h"];
    EXPECT_EQ(caseForSpeed(other, 320.0), "320km/h");
}

TEST(PostAssessment, RejectsBadRangesWithTheJsonPath) {
    EXPECT_EQ(errorPath(rangesWith(R"("mean_N": [110, 120])")), "<no error>");
    // '/' in the case name is escaped as "~1" in the JSON pointer.
    EXPECT_EQ(errorPath(rangesWith(R"("mean_kN": [0.11, 0.12])")), "/cases/250 km~1h/mean_kN");
    EXPECT_EQ(errorPath(rangesWith(R"("std_N": [31, 26])")), "/cases/250 km~1h/std_N");
    EXPECT_EQ(errorPath(rangesWith(R"("std_N": [26])")), "/cases/250 km~1h/std_N");
    EXPECT_EQ(errorPath(rangesWith(R"("std_N": ["26", 31])")), "/cases/250 km~1h/std_N");
    EXPECT_EQ(errorPath(rangesWith(R"("std_N": [26, 31], "std_N": [26, 32])")), "/cases/250 km~1h/std_N");
    EXPECT_EQ(errorPath(R"({"name": "x"})"), "/cases");
    EXPECT_EQ(errorPath(R"({"cases": {"250 km/h": [1, 2]}})"), "/cases/250 km~1h");
    EXPECT_EQ(errorPath(R"({"cases": {"a": {"mean_N": [1, 2]}}, "extra": 1})"), "/extra");
    EXPECT_EQ(errorPath(R"({"cases": )"), "");
    try {
        parseRanges(rangesWith(R"("std_N": [31, 26])"));
        FAIL() << "no exception";
    } catch (const catenary::ModelError& e) {
        EXPECT_NE(std::string(e.what()).find("lower limit 31 is above the upper limit 26"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(loadRanges("/nonexistent/ranges.json"), catenary::IoError);
}

TEST(PostAssessment, NamesWithPipesAndLineBreaksKeepTheMarkdownTable) {
    const RangeSpec spec = loadRanges(kRanges);
    const Assessment a = assess(spec, "250 km/h", {{"lead|A\nfront", published250()}});
    const std::string md = toMarkdown(a);
    EXPECT_NE(md.find("| lead\\|A front | Maximum uplift at supports (mm) | 52.2 | 48 to 55 | pass |"),
              std::string::npos)
        << md;
    for (std::size_t start = 0, end = 0; (end = md.find('\n', start)) != std::string::npos; start = end + 1) {
        const std::string line = md.substr(start, end - start);
        if (line.rfind("| lead", 0) == 0) {
            EXPECT_EQ(line.back(), '|') << line; // one row per line
        }
    }
}
