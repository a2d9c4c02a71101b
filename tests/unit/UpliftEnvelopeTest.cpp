// The uplift envelope of the contact wires (dynamics/UpliftEnvelope): recorded at every time
// step, written as uplift_envelope.csv; the dropper states stored with the frames.
#include "TestModels.h"
#include "run/Job.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace catenary;

namespace {

// Three 50 m spans, a two-mass pantograph at 250 km/h over the middle span, a probe on the
// contact wire at a dropper node (62.5 m), output at every time step.
Model envelopeModel() {
    Model m = test::simpleCatenary(3, 50.0);
    test::addTrain(m, test::twoMassPantograph(), 250.0 / 3.6, 40.0);
    m.dynamics.duration = 0.6;
    m.dynamics.outputRate = 1000.0; // = 1 / time step: the probe samples are step values
    m.dynamics.frameRate = 50.0;
    m.probes.push_back({"cw", "CW", 62.5});
    return m;
}

const JobResult& job() {
    static const JobResult r = runJob(envelopeModel(), true);
    return r;
}

} // namespace

TEST(UpliftEnvelope, CoversEveryContactWireNodeAndIsZeroAtTheFixedEnds) {
    const JobResult& r = job();
    ASSERT_TRUE(r.dynamics);
    ASSERT_EQ(r.dynamics->envelopes.size(), 1U); // the contact wire only
    const WireEnvelope& e = r.dynamics->envelopes[0];
    EXPECT_EQ(e.wire, "CW");
    const int w = r.mesh.findWire("CW");
    ASSERT_EQ(e.x.size(), r.mesh.wires[static_cast<std::size_t>(w)].nodes.size());
    ASSERT_EQ(e.maxUz.size(), e.x.size());
    ASSERT_EQ(e.minUz.size(), e.x.size());
    EXPECT_TRUE(std::is_sorted(e.x.begin(), e.x.end()));
    // the section ends are anchored: no displacement there
    EXPECT_EQ(e.maxUz.front(), 0.0);
    EXPECT_EQ(e.minUz.front(), 0.0);
    EXPECT_EQ(e.maxUz.back(), 0.0);
    EXPECT_EQ(e.minUz.back(), 0.0);
    for (std::size_t i = 0; i < e.x.size(); ++i) {
        EXPECT_GE(e.maxUz[i], 0.0);
        EXPECT_LE(e.minUz[i], 0.0);
    }
    // the pantograph lifts the wire by some millimetres under its path
    EXPECT_GT(*std::max_element(e.maxUz.begin(), e.maxUz.end()), 0.005);
}

TEST(UpliftEnvelope, BoundsEveryFrameAndTheProbeSeries) {
    const JobResult& r = job();
    const DynamicResult& d = *r.dynamics;
    const WireEnvelope& e = d.envelopes[0];
    const MeshWire& wire = r.mesh.wires[static_cast<std::size_t>(r.mesh.findWire("CW"))];
    ASSERT_GT(d.frameTimes.size(), 10U);
    for (std::size_t f = 0; f < d.frameTimes.size(); ++f) {
        for (std::size_t i = 0; i < wire.nodes.size(); ++i) {
            const double uz = d.frameUz[f * static_cast<std::size_t>(d.frameNodes) +
                                        static_cast<std::size_t>(wire.nodes[i])];
            ASSERT_LE(uz, e.maxUz[i] + 1e-6) << "frame " << f << " node " << i; // frames are float
            ASSERT_GE(uz, e.minUz[i] - 1e-6) << "frame " << f << " node " << i;
        }
    }
    // the node of the probe (its static x moves a little from the design 62.5 m)
    std::size_t at = 0;
    for (std::size_t i = 0; i < e.x.size(); ++i) {
        at = std::abs(e.x[i] - 62.5) < std::abs(e.x[at] - 62.5) ? i : at;
    }
    ASSERT_LT(std::abs(e.x[at] - 62.5), 0.01);
    const std::vector<double>& probe = d.probes[0].displacement;
    const double probeMax = *std::max_element(probe.begin(), probe.end());
    const double probeMin = *std::min_element(probe.begin(), probe.end());
    // the probe samples are the step values there: the envelope is their max and min
    EXPECT_NEAR(e.maxUz[at], probeMax, 1e-9);
    EXPECT_NEAR(e.minUz[at], probeMin, 1e-9);
}

TEST(UpliftEnvelope, FramesHoldTheDropperStates) {
    const DynamicResult& d = *job().dynamics;
    const std::size_t droppers = job().mesh.droppers.size();
    ASSERT_EQ(d.frameSlack.size(), d.frameTimes.size() * droppers);
    EXPECT_EQ(std::count(d.frameSlack.begin(), d.frameSlack.begin() + static_cast<std::ptrdiff_t>(droppers), 1), 0)
        << "no dropper is slack in the static state";
    EXPECT_LE(*std::max_element(d.frameSlack.begin(), d.frameSlack.end()), 1);
}

TEST(UpliftEnvelope, IsWrittenAsUpliftEnvelopeCsv) {
    const fs::path dir = fs::temp_directory_path() / "catenary-uplift-envelope-test";
    fs::remove_all(dir);
    writeResults(envelopeModel(), job(), dir);
    EXPECT_TRUE(isResultFile("uplift_envelope.csv"));
    std::ifstream in(dir / "uplift_envelope.csv");
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    EXPECT_EQ(line, "wire,x,max_uz_m,min_uz_m");
    const WireEnvelope& e = job().dynamics->envelopes[0];
    std::size_t rows = 0;
    double largest = 0.0;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::string name, x, hi, lo;
        std::getline(row, name, ',');
        std::getline(row, x, ',');
        std::getline(row, hi, ',');
        std::getline(row, lo, ',');
        EXPECT_EQ(name, "CW");
        largest = std::max(largest, std::stod(hi));
        ++rows;
    }
    EXPECT_EQ(rows, e.x.size());
    EXPECT_DOUBLE_EQ(largest, *std::max_element(e.maxUz.begin(), e.maxUz.end()));
    fs::remove_all(dir);
}
