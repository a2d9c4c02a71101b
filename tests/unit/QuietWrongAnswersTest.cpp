// Input that runs but answers a question other than the one asked gets a warning naming its key
// (run/Warnings): an analysis section the run covers in part, a survey off the line, pantographs
// at one point, a stage held by no spring, spans too short or too long for the wires; and a
// UTF-8 byte-order mark before a CSV header is accepted.
#include "run/Warnings.h"

#include "io/DeviationsFormat.h"
#include "io/ModelIO.h"
#include "util/CsvReader.h"

#include <gtest/gtest.h>

using namespace catenary;

namespace {

Model sample250() {
    return loadModel(std::string(CATENARY_SOURCE_DIR) + "/samples/en50318-2002-250.json");
}

// The messages of the warnings with `key`.
std::vector<std::string> messages(const Model& m, const std::string& key) {
    std::vector<std::string> out;
    for (const RunWarning& w : modelWarnings(m)) {
        if (w.key == key) {
            out.push_back(w.message);
        }
    }
    return out;
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

} // namespace

TEST(QuietWrongAnswers, AnAnalysisSectionCoveredInPartSaysWhatTheStatisticsSpan) {
    // 250 km/h for 8.64 s from x = 0: the pantograph travels 0..600 m
    Model m = sample250();
    EXPECT_TRUE(messages(m, "/analysis/to_m").empty()); // 240..360 m: inside the path
    m.analysis.to = 700.0;
    const auto to = messages(m, "/analysis/to_m");
    ASSERT_EQ(to.size(), 1u);
    EXPECT_TRUE(contains(to[0], "the analysis section 240..700 m is travelled only over 240..600 m by pantograph "
                                "'pantograph'")) << to[0];
    EXPECT_TRUE(contains(to[0], "dynamics.duration_s = 10.08 s reaches 700 m")) << to[0]; // 700 m / 69.44 m/s
    m.analysis.to = 360.0;
    m.analysis.from = -50.0;
    const auto from = messages(m, "/analysis/from_m");
    ASSERT_EQ(from.size(), 1u);
    EXPECT_TRUE(contains(from[0], "travelled only over 0..360 m")) << from[0];
}

TEST(QuietWrongAnswers, ASurveyOffTheLineIsNamed) {
    Model m = sample250();
    GeometryDeviationsSpec deviations;
    deviations.contactHeightProfile = {{12000.0, 0.01}, {12600.0, -0.02}}; // a chainage in m
    m.geometryDeviations = deviations;
    const auto off = messages(m, "/geometry_deviations");
    ASSERT_EQ(off.size(), 1u);
    EXPECT_TRUE(contains(off[0], "lies at x = 12000..12600 m, entirely off the contact wires at x = 0..600 m"))
        << off[0];
    m.geometryDeviations->contactHeightProfile = {{500.0, 0.01}, {12600.0, -0.02}}; // reaches the line
    EXPECT_TRUE(messages(m, "/geometry_deviations").empty());
}

TEST(QuietWrongAnswers, PantographsAtOnePointAndAStageWithoutSpring) {
    Model m = sample250();
    PantographSpec second = m.train.pantographs.front();
    second.name = "second";
    second.offset = 0.05; // m
    m.train.pantographs.push_back(second);
    const auto same = messages(m, "/train/pantographs/1/offset_m");
    ASSERT_EQ(same.size(), 1u);
    EXPECT_TRUE(contains(same[0], "pantographs 'pantograph' and 'second' are at the same position (offset_m 0 and 0.05)"))
        << same[0];
    m.train.pantographs.back().offset = -8.0;
    EXPECT_TRUE(messages(m, "/train/pantographs/1/offset_m").empty());

    ASSERT_EQ(m.pantographModels.front().stages.size(), 2u);
    m.pantographModels.front().stages[1].stiffness = 0.0;
    const auto loose = messages(m, "/pantograph_models/0/stages/1/stiffness_N_per_m");
    ASSERT_EQ(loose.size(), 1u);
    EXPECT_TRUE(contains(loose[0], "stage 1 of pantograph model EN50318-2002 has no spring (0 N/m) to the roof"))
        << loose[0];
}

TEST(QuietWrongAnswers, SpansTooLongForTheEncumbranceOrImplausiblyShort) {
    Model m = sample250();
    EXPECT_TRUE(messages(m, "/sections/0/spans").empty()); // 60 m: the messenger sags 0.67 m of 1.2 m
    // q = (1.07 + 1.35) kg/m x 9.81 = 23.74 N/m; sag = q L^2 / (8 T) = 23.74 x 500^2 / (8 x 16000) = 46 m
    m.sections[0].spanLengths.assign(10, 500.0);
    const auto longSpans = messages(m, "/sections/0/spans");
    ASSERT_EQ(longSpans.size(), 1u);
    EXPECT_TRUE(contains(longSpans[0], "span 500 m (10 spans of section")) << longSpans[0];
    EXPECT_TRUE(contains(longSpans[0], "the messenger would sag 46 m under the weight of the wires, the encumbrance "
                                       "is 1.2 m")) << longSpans[0];
    // 80 m: 1.19 m of sag, just inside the 1.2 m
    m.sections[0].spanLengths.assign(10, 80.0);
    EXPECT_TRUE(messages(m, "/sections/0/spans").empty());
    m.sections[0].spanLengths.assign(10, 60.0);
    m.sections[0].spanLengths[3] = 0.5;
    const auto shortSpan = messages(m, "/sections/0/spans");
    ASSERT_EQ(shortSpan.size(), 1u);
    EXPECT_TRUE(contains(shortSpan[0], "span 0.5 m (span 4 of section")) << shortSpan[0];
    EXPECT_TRUE(contains(shortSpan[0], "outside the plausible span lengths 10-100 m")) << shortSpan[0];
}

TEST(QuietWrongAnswers, AByteOrderMarkBeforeACsvHeaderIsAccepted) {
    const std::string bom = "\xEF\xBB\xBF";
    const auto points = modelformat::parseSurveyCsv(bom + "x_m,dz_m\r\n0,0.01\r\n50,-0.02\r\n", "survey.csv", "/geometry_deviations");
    ASSERT_EQ(points.size(), 2u);
    EXPECT_DOUBLE_EQ(points[1].x, 50.0);
    EXPECT_DOUBLE_EQ(points[1].dz, -0.02);
    const CsvTable table = parseCsv(bom + "time_s,force_N\n0,120\n", "probes.csv");
    ASSERT_EQ(table.header.size(), 2u);
    EXPECT_EQ(table.header[0], "time_s");
    EXPECT_EQ(table.column("time_s"), 0);
}
