#include "io/ModelError.h"
#include "post/Statistics.h"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

using namespace catenary::post;

TEST(PostStatistics, MatchesHandComputedValues) {
    // Sum 540, mean 90; deviations 10, 30, -10, -90, 20, 40, squares sum 11200;
    // sample variance 11200 / 5 = 2240, std = 47.328638264796929.
    const std::vector<double> f{100.0, 120.0, 80.0, 0.0, 110.0, 130.0};
    const ForceStatistics s = forceStatistics(f);
    EXPECT_EQ(s.samples, 6u);
    EXPECT_DOUBLE_EQ(s.mean, 90.0);
    EXPECT_NEAR(s.std, 47.328638264796929, 1e-12);
    EXPECT_NEAR(s.statMax, 231.98591479439079, 1e-11);
    EXPECT_NEAR(s.statMin, -51.98591479439079, 1e-11);
    EXPECT_DOUBLE_EQ(s.max, 130.0);
    EXPECT_DOUBLE_EQ(s.min, 0.0);
    // One sample of six at exactly 0 N: contact lost.
    EXPECT_NEAR(s.contactLossPercent, 100.0 / 6.0, 1e-12);
    // Threshold 85 N: 80 and 0 count.
    EXPECT_NEAR(forceStatistics(f, 85.0).contactLossPercent, 100.0 / 3.0, 1e-12);
}

TEST(PostStatistics, SingleSampleAndLargeMean) {
    const ForceStatistics one = forceStatistics({120.0});
    EXPECT_DOUBLE_EQ(one.mean, 120.0);
    EXPECT_DOUBLE_EQ(one.std, 0.0);
    EXPECT_DOUBLE_EQ(one.contactLossPercent, 0.0);
    // 1e9 +- 1: sample std of {1e9 - 1, 1e9 + 1} is sqrt(2).
    EXPECT_NEAR(forceStatistics({1e9 - 1.0, 1e9 + 1.0}).std, std::sqrt(2.0), 1e-6);
}

TEST(PostStatistics, RejectsEmptyAndNonFinite) {
    EXPECT_THROW(forceStatistics({}), catenary::Error);
    EXPECT_THROW(forceStatistics({1.0, std::nan("")}), catenary::Error);
}

TEST(PostStatistics, HistogramCounts) {
    // Width 1, start floor(-0.1) = -1: [-1,0): -0.1; [0,1): 0.5; [1,2): 1.0, 1.2; [2,3): 2.9; [3,4): 3.0.
    const Histogram h = histogram({0.5, 1.0, 1.2, 2.9, 3.0, -0.1}, 1.0);
    EXPECT_DOUBLE_EQ(h.binWidth, 1.0);
    EXPECT_DOUBLE_EQ(h.start, -1.0);
    EXPECT_EQ(h.counts, (std::vector<std::size_t>{1, 1, 2, 1, 1}));
    // Forces with 10 N bins: 95 -> [90,100), 100, 105 -> [100,110), 119.9 -> [110,120), 120 -> [120,130).
    const Histogram f = histogram({95.0, 100.0, 105.0, 119.9, 120.0}, 10.0);
    EXPECT_DOUBLE_EQ(f.start, 90.0);
    EXPECT_EQ(f.counts, (std::vector<std::size_t>{1, 2, 1, 1}));
    EXPECT_TRUE(histogram({}, 1.0).counts.empty());
    EXPECT_THROW(histogram({1.0}, 0.0), catenary::Error);
    EXPECT_THROW(histogram({0.0, 1e12}, 1e-6), catenary::Error);
}

TEST(PostStatistics, SelectsADistanceRange) {
    const std::vector<double> v{1, 2, 3, 4, 5};
    const std::vector<double> x{0, 10, 20, 30, 40};
    EXPECT_EQ(select(v, x, 10.0, 30.0), (std::vector<double>{2, 3, 4})); // both ends included
    EXPECT_EQ(select(v, x, 11.0, 12.0), std::vector<double>{});
    EXPECT_THROW(select(v, {0, 10}, 0.0, 10.0), catenary::Error);
    EXPECT_THROW(select(v, x, 30.0, 10.0), catenary::Error);
}

TEST(PostStatistics, PerSpanStatistics) {
    // Supports at 0, 60, 120, 180 m; samples every 20 m up to 120 m with forces 1..7.
    const std::vector<double> x{0, 20, 40, 60, 80, 100, 120};
    const std::vector<double> f{1, 2, 3, 4, 5, 6, 7};
    const auto spans = spanStatistics(f, x, {0.0, 60.0, 120.0, 180.0});
    ASSERT_EQ(spans.size(), 3u);
    // Span 0: 1, 2, 3 (the sample at 60 m starts span 1).
    EXPECT_EQ(spans[0].statistics.samples, 3u);
    EXPECT_DOUBLE_EQ(spans[0].statistics.mean, 2.0);
    EXPECT_DOUBLE_EQ(spans[0].statistics.std, 1.0);
    // Span 1: 4, 5, 6 and the sample at 120 m belongs to span 2.
    EXPECT_EQ(spans[1].statistics.samples, 3u);
    EXPECT_DOUBLE_EQ(spans[1].statistics.mean, 5.0);
    EXPECT_DOUBLE_EQ(spans[1].from, 60.0);
    EXPECT_DOUBLE_EQ(spans[1].to, 120.0);
    EXPECT_EQ(spans[2].statistics.samples, 1u);
    EXPECT_DOUBLE_EQ(spans[2].statistics.max, 7.0);
    // The last span keeps its end support; a span without samples has NaN values.
    const auto two = spanStatistics(f, x, {0.0, 60.0, 120.0});
    EXPECT_EQ(two[1].statistics.samples, 4u);
    EXPECT_DOUBLE_EQ(two[1].statistics.mean, 5.5);
    const auto gap = spanStatistics(f, x, {0.0, 60.0, 120.0, 130.0, 140.0});
    EXPECT_EQ(gap[3].statistics.samples, 0u);
    EXPECT_TRUE(std::isnan(gap[3].statistics.mean));
    EXPECT_THROW(spanStatistics(f, x, {0.0}), catenary::Error);
    EXPECT_THROW(spanStatistics(f, x, {0.0, 60.0, 60.0}), catenary::Error);
}
