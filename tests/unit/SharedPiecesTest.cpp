// Unit tests of the pieces shared across the core: the JSON reader used by the model, study and
// ranges files, the field-info lookup the editor reads its limits from, the number texts and the
// km/h conversion.

#include "io/FieldInfo.h"
#include "io/JsonNode.h"
#include "io/JsonParse.h"
#include "io/ModelError.h"
#include "post/Assessment.h"
#include "post/AssessmentCase.h"
#include "model/Model.h"
#include "study/Study.h"
#include "util/NumberText.h"
#include "util/Units.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <string>

namespace catenary {
namespace {

// "path: problem" of the ModelError thrown by `read`, or "(no error)".
template <class Read> std::string errorOf(Read read) {
    try {
        read();
    } catch (const ModelError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(JsonNode, TypedAccessNamesTheJsonPointer) {
    const json::Json root = parseStrictJson(R"({"a": {"list": [1, "two", 3]}, "flag": 1})");
    const json::ObjectReader r(json::Node(root, ""));
    const json::ObjectReader a(r.require("a"));
    EXPECT_EQ(errorOf([&] { a.require("list").numbers(json::kAnyValue); }),
              "/a/list/1: expected a number (got a string)");
    EXPECT_EQ(errorOf([&] { r.require("flag").boolean(); }), "/flag: expected true or false (got a number)");
    EXPECT_EQ(errorOf([&] { a.require("size"); }), "/a: missing key 'size'");
    EXPECT_EQ(errorOf([&] { r.require("a").integer(json::kAnyValue); }), "/a: expected an integer (got an object)");
}

TEST(JsonNode, BoundsAndKeyHints) {
    const json::Json root = parseStrictJson(R"({"tension": 0.5, "x/y": 2})");
    const json::ObjectReader r(json::Node(root, ""));
    const json::Bound atLeastOne{1.0, json::kInf, false, false};
    EXPECT_EQ(errorOf([&] { r.require("tension").number(atLeastOne); }), "/tension: must be >= 1 (got 0.5)");
    const json::Bound fraction{0.0, 1.0, true, false};
    EXPECT_EQ(errorOf([&] { r.require("x/y").number(fraction); }), "/x~1y: must be in (0, 1] (got 2)");
    // a missing unit suffix is hinted, an unknown key lists the allowed ones
    EXPECT_EQ(errorOf([&] { r.checkKeys({"tension_N", "x/y"}); }), "/tension: unknown key (did you mean 'tension_N'?)");
    EXPECT_EQ(errorOf([&] { r.checkKeys({"length_m", "count"}); }),
              "/tension: unknown key (allowed here: length_m, count)");
}

TEST(JsonNode, SyntaxErrorsGiveTheLineAndColumn) {
    const std::string text = "{\n  \"a\": 1,\n  \"b\": [2, 1e400]\n}";
    EXPECT_EQ(errorOf([&] { parseStrictJson(text); }),
              "/b/1: number 1e400 at line 3, column 12 is too large for a double (magnitude above 1.8e308)");
    EXPECT_EQ(errorOf([&] { parseStrictJson("{\"a\": 1, \"a\": 2}"); }), "/a: duplicate key");
}

TEST(JsonNode, StudyAndRangesReadThroughTheSharedReader) {
    // the study names the missing key by its own pointer and a typo with a hint
    const std::string head = R"({"format": "catenary-studio-study", "version": 1, "model": "m.json", )";
    EXPECT_EQ(errorOf([&] { study::parseStudy(head + R"("parameters": [{"path": "/a", "range": {"from": 1, "step": 1}}]})", "."); }),
              "/parameters/0/range/to: missing key 'to'");
    EXPECT_EQ(errorOf([&] { study::parseStudy(head + R"("parameters": [{"path": "/a", "valeus": [1]}]})", "."); }),
              "/parameters/0/valeus: unknown key (did you mean 'values'?)");
    EXPECT_EQ(errorOf([&] { post::parseRanges(R"({"name": 5, "cases": {}})"); }), "/name: expected a string (got a number)");
    EXPECT_EQ(errorOf([&] { post::parseRanges(R"({"cases": {"a": {"mean_N": [1, 2]}}, "signl": ""})"); }),
              "/signl: unknown key (did you mean 'signal'?)");
}

TEST(FieldInfo, LimitsAndUnitsComeFromTheFieldTable) {
    const FieldInfo* tension = fieldInfo("/sections/0/wires/1/tension_N");
    ASSERT_NE(tension, nullptr);
    EXPECT_EQ(tension->pattern, "/sections/*/wires/*/tension_N");
    EXPECT_EQ(tension->minimum, 1.0);
    EXPECT_EQ(tension->maximum, 1e6);
    EXPECT_FALSE(tension->minimumOpen);
    EXPECT_EQ(tension->unit, "N");

    const FieldInfo* step = fieldInfo("/dynamics/time_step_s");
    ASSERT_NE(step, nullptr);
    EXPECT_EQ(step->minimum, 0.0);
    EXPECT_TRUE(step->minimumOpen);
    EXPECT_TRUE(std::isinf(step->maximum));
    EXPECT_EQ(step->unit, "s");

    // intermediate supports are keyed by wire name; patterns with '*' are accepted as well
    const FieldInfo* stiffness = fieldInfo("/sections/2/supports/intermediate/MW~1a/stiffness_N_per_m");
    ASSERT_NE(stiffness, nullptr);
    EXPECT_EQ(stiffness->unit, "N/m");
    EXPECT_EQ(fieldInfo("/sections/*/supports/intermediate/*/stiffness_N_per_m"), stiffness);

    const FieldInfo* speed = fieldInfo("/train/speed_km_h");
    ASSERT_NE(speed, nullptr);
    EXPECT_EQ(speed->maximum, 1000.0);
    EXPECT_EQ(speed->unit, "km/h");
    const FieldInfo* iterations = fieldInfo("/statics/max_iterations");
    ASSERT_NE(iterations, nullptr);
    EXPECT_TRUE(iterations->integer);
    EXPECT_EQ(iterations->unit, "");

    EXPECT_EQ(fieldInfo("/sections/0/wires/1/name"), nullptr);       // not a number
    EXPECT_EQ(fieldInfo("/dynamics/enabled"), nullptr);              // a boolean
    EXPECT_EQ(fieldInfo("/sections/0/wires/tension_N"), nullptr);    // one segment short
    EXPECT_EQ(fieldInfo("/sections/0/wires/1/tension_N/0"), nullptr); // one too many
}

TEST(FieldInfo, UnitsFromKeySuffixes) {
    EXPECT_EQ(unitOfKey("gravity_m_per_s2"), "m/s²");
    EXPECT_EQ(unitOfKey("damping_Ns_per_m"), "N s/m");
    EXPECT_EQ(unitOfKey("impulse_Ns"), "N s");
    EXPECT_EQ(unitOfKey("friction_smoothing_m_per_s"), "m/s");
    EXPECT_EQ(unitOfKey("viscous_damping_per_s"), "1/s");
    EXPECT_EQ(unitOfKey("EI_Nm2"), "N m²");
    EXPECT_EQ(unitOfKey("courant"), "");
}

TEST(Units, KmPerHour) {
    EXPECT_DOUBLE_EQ(kmPerHourFromMetresPerSecond(10.0), 36.0);
    EXPECT_DOUBLE_EQ(metresPerSecondFromKmPerHour(36.0), 10.0);
    static_assert(kmPerHourFromMetresPerSecond(1.0) == 3.6);
    const double speed = metresPerSecondFromKmPerHour(250.0);
    EXPECT_NEAR(kmPerHourFromMetresPerSecond(speed), 250.0, 1e-12);
}

TEST(NumberText, ShortestAndFixed) {
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(250.0), "250");
    EXPECT_EQ(formatNumber(1e-6), "1e-06");
    EXPECT_EQ(formatNumber(12.345, 1), "12.3");
    EXPECT_EQ(formatNumber(2.0, 0), "2");
    EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN(), 2), "n/a");
}

TEST(AssessmentCase, ChosenByNameOrTrainSpeed) {
    post::RangeSpec ranges;
    ranges.cases["250 km/h"]["mean_N"] = {110.0, 120.0};
    ranges.cases["300 km/h"]["mean_N"] = {140.0, 150.0};
    Model model;
    model.train.speed = metresPerSecondFromKmPerHour(300.2);
    EXPECT_EQ(post::chooseCase(ranges, model, "").name, "300 km/h");
    EXPECT_EQ(post::chooseCase(ranges, model, "250 km/h").name, "250 km/h");
    const post::CaseChoice unknown = post::chooseCase(ranges, model, "350 km/h");
    EXPECT_TRUE(unknown.unknownCase);
    EXPECT_TRUE(unknown.name.empty());
    model.train.speed = metresPerSecondFromKmPerHour(200.0);
    const post::CaseChoice none = post::chooseCase(ranges, model, "");
    EXPECT_FALSE(none.unknownCase);
    EXPECT_TRUE(none.name.empty());
    EXPECT_NEAR(none.speedKmh, 200.0, 1e-9);

    post::ContactAnalysis contact;
    contact.maxUpliftAtSupports = 0.05;
    contact.pantographs.resize(1);
    contact.pantographs[0].name = "leading";
    contact.pantographs[0].statistics.mean = 115.0;
    const auto values = post::assessedValues(contact);
    ASSERT_EQ(values.size(), 1u);
    EXPECT_EQ(values[0].first, "leading");
    EXPECT_EQ(values[0].second.meanN, 115.0);
    EXPECT_DOUBLE_EQ(values[0].second.maxUpliftAtSupportsMm, 50.0);
}

} // namespace
} // namespace catenary
