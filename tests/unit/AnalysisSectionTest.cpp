#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "post/ContactAnalysis.h"
#include "run/Job.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

using catenary::Model;
using catenary::ModelError;

namespace {

Model etalon() { return catenary::loadModel(CATENARY_SOURCE_DIR "/samples/benchmark-ac-55m-320.json"); }

} // namespace

TEST(AnalysisSection, TheBundledEtalonCoversItsSection) {
    EXPECT_NO_THROW(catenary::post::checkAnalysisSection(etalon()));
}

TEST(AnalysisSection, ARunThatNeverReachesTheSectionIsRefusedBeforeItStarts) {
    Model m = etalon();
    m.dynamics.duration = 1.0; // s: the trailing pantograph travels 0..88.9 m, the section is 330..880 m
    try {
        catenary::runJob(m, true);
        FAIL() << "expected a ModelError";
    } catch (const ModelError& e) {
        EXPECT_EQ(e.path(), "/analysis");
        const std::string what = e.what();
        EXPECT_NE(what.find("pantograph 'leading' travels 200..288.889 m"), std::string::npos) << what;
        EXPECT_NE(what.find("330..880 m"), std::string::npos) << what;
    }
}

TEST(AnalysisSection, TwoSamplesInsideAreEnough) {
    Model m = etalon();
    m.train.pantographs.resize(1);
    m.analysis.from = m.train.start;                                     // m, the pantograph's start
    m.analysis.to = m.train.start + m.train.speed / m.analysis.sampleRate; // m, one sample later
    m.dynamics.duration = 1.0;
    EXPECT_NO_THROW(catenary::post::checkAnalysisSection(m));
    m.analysis.from = m.train.start + m.train.speed * m.dynamics.duration; // m, reached at the last sample only
    m.analysis.to = *m.analysis.from + 10.0;
    EXPECT_THROW(catenary::post::checkAnalysisSection(m), ModelError);
}

// Statistics of every filter band over the section: the first is the assessed one; the 0-5 Hz
// band keeps the mean and the 5-20 Hz band none of it; the parts of the variance add up to about
// that of 0-20 Hz (the bands barely overlap, Butterworth edges aside).
TEST(AnalysisSection, StatisticsOfEveryBand) {
    Model m = catenary::loadModel(CATENARY_SOURCE_DIR "/samples/en50318-2002-250.json");
    m.discretization.maxElementLength = 0.5; // m: a coarse mesh is enough for this bookkeeping
    m.dynamics.timeStep = 1e-3;              // s
    const catenary::JobResult r = catenary::runJob(m, true);
    ASSERT_TRUE(r.contact.has_value());
    const catenary::post::PantographAnalysis& p = r.contact->pantographs.front();
    ASSERT_EQ(p.bandStatistics.size(), 3u);
    EXPECT_EQ(p.bandStatistics[0].mean, p.statistics.mean);
    EXPECT_EQ(p.bandStatistics[0].std, p.statistics.std);
    EXPECT_EQ(p.bandStatistics[0].max, p.statistics.max);
    EXPECT_NEAR(p.bandStatistics[1].mean, p.statistics.mean, 0.01 * p.statistics.mean); // 0-5 Hz
    EXPECT_NEAR(p.bandStatistics[2].mean, 0.0, 0.02 * p.statistics.mean);               // 5-20 Hz
    const double low = p.bandStatistics[1].std, high = p.bandStatistics[2].std;
    EXPECT_NEAR(std::sqrt(low * low + high * high), p.statistics.std, 0.1 * p.statistics.std);
    for (const catenary::post::ForceStatistics& s : p.bandStatistics) {
        EXPECT_EQ(s.samples, p.statistics.samples);
        EXPECT_NEAR(s.statMax, s.mean + 3.0 * s.std, 1e-9 * (1.0 + std::abs(s.statMax)));
    }
    // summary.json: pantographs[].bands[] with the filter and the statistics of each band
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("catenary-bands-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    catenary::writeResults(m, r, dir);
    std::ifstream in(dir / "summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    const nlohmann::json& bands = summary["pantographs"][0]["bands"];
    ASSERT_EQ(bands.size(), 3u);
    EXPECT_EQ(bands[2]["filter_Hz"], nlohmann::json::array({5.0, 20.0}));
    EXPECT_EQ(bands[0]["mean_N"].get<double>(), summary["pantographs"][0]["mean_N"].get<double>());
    for (std::size_t b = 0; b < 3; ++b) {
        const catenary::post::ForceStatistics& s = p.bandStatistics[b];
        EXPECT_EQ(bands[b]["std_N"].get<double>(), s.std);
        EXPECT_EQ(bands[b]["stat_max_N"].get<double>(), s.statMax);
        EXPECT_EQ(bands[b]["stat_min_N"].get<double>(), s.statMin);
        EXPECT_EQ(bands[b]["max_N"].get<double>(), s.max);
        EXPECT_EQ(bands[b]["min_N"].get<double>(), s.min);
    }
    std::filesystem::remove_all(dir);
}

// A section the run covers in part: summary.json says over which positions the statistics were
// taken (covered_from_m..covered_to_m), not only the section asked for.
TEST(AnalysisSection, SummaryStatesTheSpanTheStatisticsCover) {
    Model m = catenary::loadModel(CATENARY_SOURCE_DIR "/samples/en50318-2002-250.json");
    m.discretization.maxElementLength = 0.5; // m: a coarse mesh is enough for this bookkeeping
    m.dynamics.timeStep = 1e-3;              // s
    m.dynamics.duration = 3.0;               // s: the pantograph reaches 208.3 m (250 km/h from x = 0)
    m.dynamics.frameRate = 0.0;
    m.analysis.from = 60.0;                  // m
    m.analysis.to = 290.0;                   // m, beyond the run's reach
    const catenary::JobResult r = catenary::runJob(m, true);
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("catenary-covered-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    catenary::writeResults(m, r, dir);
    std::ifstream in(dir / "summary.json");
    const nlohmann::json p = nlohmann::json::parse(in)["pantographs"][0];
    EXPECT_EQ(p["analysis_from_m"].get<double>(), 60.0);
    EXPECT_EQ(p["analysis_to_m"].get<double>(), 290.0);
    const double step = m.train.speed / m.analysis.sampleRate; // m between samples (0.35 m)
    EXPECT_NEAR(p["covered_from_m"].get<double>(), 60.0, step);
    EXPECT_NEAR(p["covered_to_m"].get<double>(), m.train.speed * 3.0, step); // 208.3 m
    std::filesystem::remove_all(dir);
}
