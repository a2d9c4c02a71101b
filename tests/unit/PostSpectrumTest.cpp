#include "io/ModelError.h"
#include "post/Spectrum.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <numeric>
#include <random>
#include <vector>

using namespace catenary::post;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<double> sine(double f, double fs, std::size_t n, double amplitude, double offset = 0.0) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = offset + amplitude * std::sin(2.0 * kPi * f * static_cast<double>(i) / fs + 0.4);
    }
    return x;
}

std::size_t peak(const Spectrum& s) {
    return static_cast<std::size_t>(std::max_element(s.value.begin(), s.value.end()) - s.value.begin());
}

double variance(const std::vector<double>& x) {
    const double m = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
    double v = 0.0;
    for (const double e : x) {
        v += (e - m) * (e - m);
    }
    return v / static_cast<double>(x.size());
}

double integral(const Spectrum& s) {
    const double df = s.frequency[1] - s.frequency[0];
    return std::accumulate(s.value.begin(), s.value.end(), 0.0) * df;
}

} // namespace

TEST(PostSpectrum, AmplitudeSpectrumPeakOnABin) {
    // 3 N at 12.5 Hz on 120 N, 1600 samples at 200 Hz: bins every 0.125 Hz, 12.5 Hz is bin 100.
    const std::vector<double> x = sine(12.5, 200.0, 1600, 3.0, 120.0);
    for (const bool hann : {false, true}) {
        const Spectrum s = amplitudeSpectrum(x, 200.0, hann);
        ASSERT_EQ(s.frequency.size(), 801u);
        EXPECT_DOUBLE_EQ(s.frequency.back(), 100.0);
        const std::size_t k = peak(s);
        EXPECT_EQ(k, 100u);
        EXPECT_DOUBLE_EQ(s.frequency[k], 12.5);
        EXPECT_NEAR(s.value[k], 3.0, 1e-9);
        EXPECT_NEAR(s.value[0], 0.0, 1e-9); // mean removed
    }
    // Without a window the other bins are empty; Hann spreads half the amplitude to each neighbour.
    const Spectrum rect = amplitudeSpectrum(x, 200.0);
    EXPECT_NEAR(rect.value[99], 0.0, 1e-9);
    EXPECT_NEAR(rect.value[101], 0.0, 1e-9);
    const Spectrum hann = amplitudeSpectrum(x, 200.0, true);
    EXPECT_NEAR(hann.value[99], 1.5, 1e-9);
    EXPECT_NEAR(hann.value[101], 1.5, 1e-9);
}

TEST(PostSpectrum, AmplitudeSpectrumBetweenBins) {
    // 2 N at 12.5625 Hz: half-way between bins; the Hann window reads at most 1.42 dB low.
    const std::vector<double> x = sine(12.5625, 200.0, 1600, 2.0);
    const Spectrum s = amplitudeSpectrum(x, 200.0, true);
    const std::size_t k = peak(s);
    EXPECT_NEAR(s.frequency[k], 12.5625, 0.0626);
    EXPECT_GT(s.value[k], 2.0 * std::pow(10.0, -1.43 / 20.0));
    EXPECT_LT(s.value[k], 2.0);
}

TEST(PostSpectrum, WelchPsdIntegralEqualsVariance) {
    // White noise (sigma 2 N) plus a 7 Hz sine of 5 N: variance about 4 + 12.5 N^2.
    const double fs = 200.0;
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 2.0);
    std::vector<double> x = sine(7.0, fs, 20000, 5.0, 110.0);
    for (double& v : x) {
        v += noise(rng);
    }
    const Spectrum s = welchPsd(x, fs, 512);
    ASSERT_EQ(s.value.size(), 257u);
    EXPECT_NEAR(s.frequency[1], fs / 512.0, 1e-12);
    EXPECT_NEAR(integral(s), variance(x), 0.02 * variance(x));
    // The peak lies at the sine's frequency (bin width 0.39 Hz).
    EXPECT_NEAR(s.frequency[peak(s)], 7.0, 0.2);
    // White noise density far from the peak: sigma^2 / (fs / 2) = 0.04 N^2/Hz, within 15 %.
    const auto k60 = static_cast<std::size_t>(60.0 / s.frequency[1]);
    double level = 0.0;
    for (std::size_t k = k60; k < k60 + 40; ++k) {
        level += s.value[k] / 40.0;
    }
    EXPECT_NEAR(level, 0.04, 0.006);
    // Without overlap the integral holds as well.
    EXPECT_NEAR(integral(welchPsd(x, fs, 1024, 0.0)), variance(x), 0.02 * variance(x));
}

TEST(PostSpectrum, WelchPsdOfASine) {
    // A pure sine of amplitude A has variance A^2 / 2 = 4.5.
    const std::vector<double> x = sine(10.0, 200.0, 8000, 3.0);
    const Spectrum s = welchPsd(x, 200.0, 400, 0.5);
    EXPECT_NEAR(integral(s), 4.5, 0.02 * 4.5);
    EXPECT_DOUBLE_EQ(s.frequency[peak(s)], 10.0);
    // A segment longer than the signal uses the whole signal.
    EXPECT_EQ(welchPsd(x, 200.0, 100000).value.size(), 4001u);
}

TEST(PostSpectrum, RejectsBadArguments) {
    const std::vector<double> x(100, 1.0);
    EXPECT_THROW(amplitudeSpectrum({1.0}, 200.0), catenary::Error);
    EXPECT_THROW(amplitudeSpectrum(x, 0.0), catenary::Error);
    EXPECT_THROW(welchPsd(x, 200.0, 1), catenary::Error);
    EXPECT_THROW(welchPsd(x, 200.0, 32, 1.0), catenary::Error);
    EXPECT_THROW(welchPsd(x, 200.0, 32, -0.1), catenary::Error);
    EXPECT_THROW(welchPsd({1.0, std::nan("")}, 200.0, 2), catenary::Error);
}
