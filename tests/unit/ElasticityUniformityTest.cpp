// Elasticity uniformity per span (post/ElasticityUniformity) against hand-computed values.
#include "post/ElasticityUniformity.h"

#include "TestModels.h"
#include "fem/Mesh.h"
#include "io/ModelError.h"
#include "statics/StaticSolver.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace catenary;
using namespace catenary::post;

namespace {

// Supports at 0, 10 and 20 m, samples every 2.5 m (m/N):
//   span 1: 0.2 0.4 0.5 0.4 0.2  -> e_max 0.5, e_min 0.2, mean 0.34, u 0.3/0.7, ratio 2.5
//   span 2: 0.2 0.3 0.6 0.3 0.25 -> e_max 0.6, e_min 0.2, mean 0.33, u 0.4/0.8, ratio 3
ElasticityCurve madeUpCurve() {
    ElasticityCurve c;
    c.wire = "CW";
    c.x = {0.0, 2.5, 5.0, 7.5, 10.0, 12.5, 15.0, 17.5, 20.0};
    c.elasticity = {0.2, 0.4, 0.5, 0.4, 0.2, 0.3, 0.6, 0.3, 0.25};
    return c;
}

const std::vector<CurveSupports> kSupports{{"S1", {0.0, 10.0, 20.0}}};

} // namespace

TEST(ElasticityUniformity, PerSpanValuesOfAMadeUpCurve) {
    const ElasticityUniformity u = elasticityUniformity({madeUpCurve()}, kSupports);
    ASSERT_EQ(u.spans.size(), 2u);
    const SpanUniformity& s1 = u.spans[0];
    EXPECT_EQ(s1.section, "S1");
    EXPECT_EQ(s1.wire, "CW");
    EXPECT_EQ(s1.span, 1);
    EXPECT_DOUBLE_EQ(s1.from, 0.0);
    EXPECT_DOUBLE_EQ(s1.to, 10.0);
    EXPECT_EQ(s1.samples, 5);
    EXPECT_DOUBLE_EQ(s1.eMax, 0.5);
    EXPECT_DOUBLE_EQ(s1.eMin, 0.2);
    EXPECT_NEAR(s1.eMean, 0.34, 1e-15);
    EXPECT_NEAR(s1.u, 3.0 / 7.0, 1e-15);
    EXPECT_NEAR(s1.ratio, 2.5, 1e-15);
    const SpanUniformity& s2 = u.spans[1];
    EXPECT_EQ(s2.span, 2);
    EXPECT_EQ(s2.samples, 5); // the support sample at 10 m counts in both spans
    EXPECT_DOUBLE_EQ(s2.eMax, 0.6);
    EXPECT_DOUBLE_EQ(s2.eMin, 0.2);
    EXPECT_NEAR(s2.eMean, 0.33, 1e-15);
    EXPECT_NEAR(s2.u, 0.5, 1e-15);
    EXPECT_NEAR(s2.ratio, 3.0, 1e-15);
    EXPECT_EQ(u.assessedSpans, 2);
    EXPECT_NEAR(u.worstU, 0.5, 1e-15);
    EXPECT_NEAR(u.meanU, 0.5 * (3.0 / 7.0 + 0.5), 1e-15);
    EXPECT_NEAR(u.worstRatio, 3.0, 1e-15);
    EXPECT_NEAR(u.meanRatio, 2.75, 1e-15);
}

// Only the spans whose mid-span lies in the analysis section count in the line's values.
TEST(ElasticityUniformity, LineValuesOverTheAnalysisSection) {
    const ElasticityUniformity u = elasticityUniformity({madeUpCurve()}, kSupports, 12.0, 20.0);
    ASSERT_EQ(u.spans.size(), 2u);
    EXPECT_FALSE(u.spans[0].inAnalysis);
    EXPECT_TRUE(u.spans[1].inAnalysis);
    EXPECT_EQ(u.assessedSpans, 1);
    EXPECT_NEAR(u.worstU, 0.5, 1e-15);
    EXPECT_NEAR(u.meanU, 0.5, 1e-15);
    EXPECT_NEAR(u.meanRatio, 3.0, 1e-15);
}

TEST(ElasticityUniformity, AFixedPointGivesAnInfiniteRatioAndASpanWithoutSamplesIsAnError) {
    ElasticityCurve c = madeUpCurve();
    c.elasticity[0] = 0.0;
    const ElasticityUniformity u = elasticityUniformity({c}, kSupports);
    EXPECT_DOUBLE_EQ(u.spans[0].u, 1.0);
    EXPECT_TRUE(std::isinf(u.spans[0].ratio));
    EXPECT_THROW(elasticityUniformity({c}, {{"S1", {-20.0, -10.0, 0.0, 10.0, 20.0}}}), Error);
    EXPECT_THROW(elasticityUniformity({c, c}, kSupports), Error);
}

// A span held all along (every sample 0: one element between fixed supports) has no uniformity:
// no u, no ratio, and it is left out of the line's values.
TEST(ElasticityUniformity, ASpanWithoutElasticityHasNoUniformity) {
    ElasticityCurve c = madeUpCurve();
    for (std::size_t i = 0; i <= 4; ++i) {
        c.elasticity[i] = 0.0; // span 1
    }
    const ElasticityUniformity u = elasticityUniformity({c}, kSupports);
    EXPECT_TRUE(std::isnan(u.spans[0].u));
    EXPECT_TRUE(std::isnan(u.spans[0].ratio));
    EXPECT_EQ(u.assessedSpans, 1); // span 2 only: its first sample is the shared support, now 0
    EXPECT_DOUBLE_EQ(u.meanU, 1.0);
    for (double& e : c.elasticity) {
        e = 0.0;
    }
    EXPECT_EQ(elasticityUniformity({c}, kSupports).assessedSpans, 0);
}

// Supports at 0, 55 and 110 m: supports and mid-spans are 27.5 m apart, so the spacing is
// 27.5 / 28 m and 112 samples land on every one of them.
TEST(ElasticityUniformity, SamplingPlacesASampleOnEverySupportAndMidSpan) {
    Mesh mesh;
    MeshWire w;
    w.name = "CW";
    w.section = 0;
    w.role = WireRole::Contact;
    w.xStart = 0.0;
    w.xEnd = 110.0;
    mesh.wires.push_back(w);
    mesh.sectionSupportX = {{0.0, 55.0, 110.0}};
    const UniformitySampling s = uniformitySampling(mesh);
    EXPECT_TRUE(s.aligned);
    EXPECT_EQ(s.maxPoints, 112);
    EXPECT_NEAR(s.spacing, 27.5 / 28.0, 1e-9);
    EXPECT_EQ(static_cast<int>(std::ceil(110.0 / s.spacing)), 112); // as staticElasticity counts them
    // at most 10 samples: each 27.5 m in two, still on every support and mid-span
    const UniformitySampling few = uniformitySampling(mesh, 1.0, 10);
    EXPECT_TRUE(few.aligned);
    EXPECT_EQ(few.maxPoints, 8);
    EXPECT_NEAR(few.spacing, 13.75, 1e-6);
    EXPECT_FALSE(uniformitySampling(mesh, 1.0, 3).aligned); // fewer than the 4 supports and mid-spans
    // a support off the millimetre grid: the longest wire in maxPoints samples
    mesh.sectionSupportX = {{0.0, 55.0004, 110.0}};
    const UniformitySampling off = uniformitySampling(mesh, 1.0, 5000);
    EXPECT_FALSE(off.aligned);
    EXPECT_EQ(off.maxPoints, 5000);
    EXPECT_NEAR(off.spacing, 110.0 / 5000, 1e-12);
}

// A straight wire on fixed supports at 0, 30 and 50 m: each span is a taut string with
// e(x) = x (L - x) / (T L), e_max = L / (4 T) at mid-span, 0 at the supports; the mean over
// samples 1 m apart is (L - 1) / (6 T).
TEST(ElasticityUniformity, TautStringOnFixedSupports) {
    Model model = test::singleWire();
    model.sections[0].spanLengths = {30.0, 20.0};
    Mesh mesh = buildMesh(model);
    const StaticResult statics = solveStatics(model, mesh);
    ASSERT_TRUE(statics.converged) << statics.message;
    const ElasticityUniformity u = uniformityOfStatics(model, mesh, statics, {});
    EXPECT_TRUE(u.supportsSampled);
    EXPECT_NEAR(u.sampleSpacing, 1.0, 1e-9);
    ASSERT_EQ(u.spans.size(), 2u);
    const double tension = 20000.0;
    for (const auto& [span, length] : {std::pair{0, 30.0}, std::pair{1, 20.0}}) {
        const SpanUniformity& s = u.spans[static_cast<std::size_t>(span)];
        EXPECT_EQ(s.samples, static_cast<int>(length) + 1);
        EXPECT_NEAR(s.eMax, length / (4.0 * tension), 1e-3 * length / (4.0 * tension)) << span;
        EXPECT_NEAR(s.eMin, 0.0, 1e-12) << span;
        EXPECT_NEAR(s.eMean, (length - 1.0) / (6.0 * tension), 1e-3 * (length - 1.0) / (6.0 * tension))
            << span;
        EXPECT_NEAR(s.u, 1.0, 1e-9);
    }
}

// Supports off the millimetre grid: the run's own curves are used, and the summary says how far
// the supports and mid-spans are from their nearest samples.
TEST(ElasticityUniformity, OffGridSupportsKeepTheRunsCurvesAndSayHowFarOff) {
    Model model = test::singleWire();
    model.sections[0].spanLengths = {30.0004, 20.0};
    Mesh mesh = buildMesh(model);
    const StaticResult statics = solveStatics(model, mesh);
    ASSERT_TRUE(statics.converged) << statics.message;
    const std::vector<ElasticityCurve> runCurves = staticElasticity(model, mesh, statics);
    const ElasticityUniformity u = uniformityOfStatics(model, mesh, statics, runCurves);
    EXPECT_FALSE(u.supportsSampled);
    EXPECT_GT(u.maxSampleOffset, 0.0);
    EXPECT_LE(u.maxSampleOffset, 0.5 * u.sampleSpacing + 1e-9);
    EXPECT_NEAR(u.sampleSpacing, 50.0004 / 51, 1e-9); // staticElasticity: ceil(50.0004 / 1 m) steps
    ASSERT_EQ(u.spans.size(), 2u);
    EXPECT_EQ(u.spans[0].samples + u.spans[1].samples, 52); // the 52 samples, none on the middle support
}
