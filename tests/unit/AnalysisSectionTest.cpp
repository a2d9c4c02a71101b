#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "post/ContactAnalysis.h"
#include "run/Job.h"

#include <gtest/gtest.h>

#include <string>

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
