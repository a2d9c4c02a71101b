#include "io/ModelError.h"
#include "post/Filter.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <vector>

using catenary::post::FilterBand;
using catenary::post::filterZeroPhase;
using catenary::post::magnitudeResponse;

namespace {

constexpr double kPi = std::numbers::pi;
const double kHalfPower = 1.0 / std::sqrt(2.0);

std::vector<double> sine(double f, double fs, std::size_t n, double amplitude = 1.0, double phase = 0.0,
                         double offset = 0.0) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = offset + amplitude * std::sin(2.0 * kPi * f * static_cast<double>(i) / fs + phase);
    }
    return x;
}

// Amplitude and phase of the component at f, fitted over the central half of the signal (an
// integer number of periods), where the filter's edge handling plays no part.
struct Component {
    double amplitude = 0.0;
    double phase = 0.0; // rad, of sin(2 pi f t + phase)
};

Component component(const std::vector<double>& y, double f, double fs) {
    const auto n = y.size();
    const double samplesPerPeriod = fs / f;
    const std::size_t first = n / 4;
    const auto periods = std::floor(0.5 * static_cast<double>(n) / samplesPerPeriod);
    const auto count = static_cast<std::size_t>(std::lround(periods * samplesPerPeriod));
    double s = 0.0, c = 0.0;
    for (std::size_t i = first; i < first + count; ++i) {
        const double arg = 2.0 * kPi * f * static_cast<double>(i) / fs;
        s += y[i] * std::sin(arg);
        c += y[i] * std::cos(arg);
    }
    s *= 2.0 / static_cast<double>(count);
    c *= 2.0 / static_cast<double>(count);
    return {std::hypot(s, c), std::atan2(c, s)};
}

// Gain of the zero-phase filter on a unit sine at f, measured on the filtered output.
double measuredGain(const FilterBand& band, double fs, double f, double seconds = 20.0) {
    const auto n = static_cast<std::size_t>(seconds * fs);
    return component(filterZeroPhase(sine(f, fs, n), fs, band), f, fs).amplitude;
}

double maxAbs(const std::vector<double>& x, std::size_t from, std::size_t to) {
    double m = 0.0;
    for (std::size_t i = from; i < to; ++i) {
        m = std::max(m, std::abs(x[i]));
    }
    return m;
}

} // namespace

TEST(PostFilter, LowPassIsMinus3dBAtTheCutoffOnTheFilteredSine) {
    // 0-20 Hz and 0-5 Hz at the 200 Hz output rate: amplitude ratio 1/sqrt(2) within 1 %.
    EXPECT_NEAR(measuredGain({0.0, 20.0, 4}, 200.0, 20.0), kHalfPower, 0.01 * kHalfPower);
    EXPECT_NEAR(measuredGain({0.0, 5.0, 4}, 200.0, 5.0), kHalfPower, 0.01 * kHalfPower);
    // Odd orders and another sample rate.
    EXPECT_NEAR(measuredGain({0.0, 20.0, 1}, 200.0, 20.0), kHalfPower, 0.01 * kHalfPower);
    EXPECT_NEAR(measuredGain({0.0, 20.0, 3}, 1000.0, 20.0), kHalfPower, 0.01 * kHalfPower);
    // The computed two-pass response agrees to 0.1 %.
    EXPECT_NEAR(magnitudeResponse({0.0, 20.0, 4}, 200.0, 20.0), kHalfPower, 1e-3 * kHalfPower);
    EXPECT_NEAR(magnitudeResponse({0.0, 5.0, 4}, 200.0, 5.0), kHalfPower, 1e-3 * kHalfPower);
}

TEST(PostFilter, BandPassIsMinus3dBAtBothCutoffs) {
    const FilterBand band{5.0, 20.0, 4};
    EXPECT_NEAR(measuredGain(band, 200.0, 5.0), kHalfPower, 0.01 * kHalfPower);
    EXPECT_NEAR(measuredGain(band, 200.0, 20.0), kHalfPower, 0.01 * kHalfPower);
    EXPECT_NEAR(magnitudeResponse(band, 200.0, 5.0), kHalfPower, 1e-3 * kHalfPower);
    EXPECT_NEAR(magnitudeResponse(band, 200.0, 20.0), kHalfPower, 1e-3 * kHalfPower);
    // A narrow band far below the Nyquist frequency (2 kHz sampling) keeps its edges too.
    const FilterBand narrow{0.5, 2.0, 3};
    EXPECT_NEAR(magnitudeResponse(narrow, 2000.0, 0.5), kHalfPower, 0.01 * kHalfPower);
    EXPECT_NEAR(magnitudeResponse(narrow, 2000.0, 2.0), kHalfPower, 0.01 * kHalfPower);
    EXPECT_NEAR(measuredGain({5.0, 20.0, 2}, 1000.0, 5.0), kHalfPower, 0.01 * kHalfPower);
    EXPECT_NEAR(measuredGain({5.0, 20.0, 2}, 1000.0, 20.0), kHalfPower, 0.01 * kHalfPower);
}

TEST(PostFilter, PassBandGainIsOne) {
    // Within 0.5 % on the filtered output.
    EXPECT_NEAR(measuredGain({0.0, 20.0, 4}, 200.0, 2.0), 1.0, 0.005);
    EXPECT_NEAR(measuredGain({0.0, 20.0, 4}, 200.0, 10.0), 1.0, 0.005);
    EXPECT_NEAR(measuredGain({0.0, 5.0, 4}, 200.0, 1.0), 1.0, 0.005);
    EXPECT_NEAR(measuredGain({5.0, 20.0, 4}, 200.0, 10.0), 1.0, 0.005);
    EXPECT_NEAR(magnitudeResponse({0.0, 20.0, 4}, 200.0, 0.0), 1.0, 1e-12);
}

TEST(PostFilter, StopBandIsAttenuated) {
    // Two passes of a 4th-order Butterworth: about -48 dB per octave beyond the cut-off
    // (computed: 0.0038 at 40 Hz, 2.9e-5 for 0-5 Hz at 20 Hz, 1e-6 and 4e-5 for 5-20 Hz at 1, 50 Hz).
    EXPECT_LT(measuredGain({0.0, 20.0, 4}, 200.0, 40.0), 0.005);
    EXPECT_LT(measuredGain({0.0, 20.0, 4}, 200.0, 80.0), 1e-4);
    EXPECT_LT(measuredGain({0.0, 5.0, 4}, 200.0, 20.0), 1e-4);
    EXPECT_LT(measuredGain({5.0, 20.0, 4}, 200.0, 1.0), 1e-4);
    EXPECT_LT(measuredGain({5.0, 20.0, 4}, 200.0, 50.0), 1e-4);
    EXPECT_LT(magnitudeResponse({5.0, 20.0, 4}, 200.0, 0.0), 1e-12);
}

TEST(PostFilter, HasZeroPhaseLag) {
    const double fs = 200.0;
    const std::vector<double> x = sine(3.0, fs, 4000, 1.0, 0.7);
    const std::vector<double> y = filterZeroPhase(x, fs, {0.0, 20.0, 4});
    // Phase of the output equals the input's (a one-pass filter would lag by about 0.4 rad here).
    EXPECT_NEAR(component(y, 3.0, fs).phase, 0.7, 1e-3);
    // The cross-correlation of input and output peaks at lag 0.
    int bestLag = 99;
    double best = -1e300;
    for (int lag = -10; lag <= 10; ++lag) {
        double c = 0.0;
        for (std::size_t i = 100; i + 100 < x.size(); ++i) {
            c += x[i] * y[static_cast<std::size_t>(static_cast<long>(i) + lag)];
        }
        if (c > best) {
            best = c;
            bestLag = lag;
        }
    }
    EXPECT_EQ(bestLag, 0);
    // In-band sine through the band-pass: the same phase too.
    const std::vector<double> b = filterZeroPhase(sine(10.0, fs, 4000, 1.0, -1.1), fs, {5.0, 20.0, 4});
    EXPECT_NEAR(component(b, 10.0, fs).phase, -1.1, 1e-3);
}

TEST(PostFilter, LowPass0To20HzOnA200HzSampledForce) {
    // A force sampled at 200 Hz: 120 N mean, a 2 Hz wave of 30 N and 60 Hz noise of 10 N.
    const double fs = 200.0;
    const std::size_t n = 4000;
    std::vector<double> x = sine(2.0, fs, n, 30.0, 0.3, 120.0);
    const std::vector<double> noise = sine(60.0, fs, n, 10.0);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] += noise[i];
    }
    const std::vector<double> y = filterZeroPhase(x, fs, {0.0, 20.0, 4});
    const std::vector<double> clean = sine(2.0, fs, n, 30.0, 0.3, 120.0);
    // Away from the ends (0.25 s) the 60 Hz part is gone to below 0.05 N.
    double maxError = 0.0;
    for (std::size_t i = 50; i + 50 < n; ++i) {
        maxError = std::max(maxError, std::abs(y[i] - clean[i]));
    }
    EXPECT_LT(maxError, 0.05);
    // The end samples are the reflection pivots: there the error is the noise on that sample.
    EXPECT_NEAR(y.front() - clean.front(), noise.front(), 0.05);
    EXPECT_NEAR(y.back() - clean.back(), noise.back(), 0.05);
    EXPECT_LT(component(y, 60.0, fs).amplitude, 0.01);
}

TEST(PostFilter, Removes200HzFromA2kHzSignal) {
    const double fs = 2000.0;
    const std::size_t n = 20000;
    std::vector<double> x = sine(200.0, fs, n);
    const std::vector<double> keep = sine(5.0, fs, n, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] += keep[i];
    }
    const std::vector<double> y = filterZeroPhase(x, fs, {0.0, 20.0, 4});
    EXPECT_LT(component(y, 200.0, fs).amplitude, 1e-6);
    EXPECT_NEAR(component(y, 5.0, fs).amplitude, 1.0, 0.005);
}

TEST(PostFilter, EdgesHaveNoStartupTransient) {
    // A constant and a ramp pass a zero-phase low-pass unchanged, up to the first and last sample.
    std::vector<double> c(500, 117.0), ramp(500);
    for (std::size_t i = 0; i < ramp.size(); ++i) {
        ramp[i] = 100.0 + 0.25 * static_cast<double>(i);
    }
    const std::vector<double> yc = filterZeroPhase(c, 200.0, {0.0, 20.0, 4});
    const std::vector<double> yr = filterZeroPhase(ramp, 200.0, {0.0, 5.0, 4});
    for (std::size_t i = 0; i < c.size(); ++i) {
        EXPECT_NEAR(yc[i], 117.0, 1e-9);
        EXPECT_NEAR(yr[i], ramp[i], 1e-4);
    }
    // A constant through a band-pass gives zero.
    const std::vector<double> yb = filterZeroPhase(c, 200.0, {5.0, 20.0, 4});
    EXPECT_LT(maxAbs(yb, 0, yb.size()), 1e-6);
}

TEST(PostFilter, ShortSignalsWork) {
    // Shorter than the padding of a few time constants.
    for (const std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{5}, std::size_t{30}}) {
        const std::vector<double> x = sine(3.0, 200.0, n, 10.0, 0.0, 100.0);
        for (const FilterBand& band : {FilterBand{0.0, 20.0, 4}, FilterBand{5.0, 20.0, 4}}) {
            const std::vector<double> y = filterZeroPhase(x, 200.0, band);
            ASSERT_EQ(y.size(), n);
            for (const double v : y) {
                EXPECT_TRUE(std::isfinite(v));
            }
        }
    }
    EXPECT_NEAR(filterZeroPhase({42.0}, 200.0, {0.0, 20.0, 4})[0], 42.0, 1e-9);
}

TEST(PostFilter, RejectsBadArguments) {
    const std::vector<double> x(100, 1.0);
    EXPECT_THROW(filterZeroPhase(x, 200.0, {0.0, 100.0, 4}), catenary::Error); // at Nyquist
    EXPECT_THROW(filterZeroPhase(x, 200.0, {0.0, 150.0, 4}), catenary::Error);
    EXPECT_THROW(filterZeroPhase(x, 200.0, {20.0, 20.0, 4}), catenary::Error); // low >= high
    EXPECT_THROW(filterZeroPhase(x, 200.0, {30.0, 20.0, 4}), catenary::Error);
    EXPECT_THROW(filterZeroPhase(x, 200.0, {-1.0, 20.0, 4}), catenary::Error);
    EXPECT_THROW(filterZeroPhase(x, 200.0, {0.0, 20.0, 0}), catenary::Error); // order < 1
    EXPECT_THROW(filterZeroPhase({}, 200.0, {0.0, 20.0, 4}), catenary::Error);
    EXPECT_THROW(filterZeroPhase(x, 0.0, {0.0, 20.0, 4}), catenary::Error);
    EXPECT_THROW(magnitudeResponse({0.0, 20.0, 4}, 200.0, 150.0), catenary::Error);
    try {
        filterZeroPhase(x, 200.0, {0.0, 120.0, 4});
        FAIL() << "no exception";
    } catch (const catenary::Error& e) {
        EXPECT_NE(std::string(e.what()).find("Nyquist"), std::string::npos) << e.what();
    }
}
