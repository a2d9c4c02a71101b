#pragma once
// Contact force statistics of an EN 50318-style assessment: mean, standard deviation,
// statistical extremes mean +- 3 sigma, actual extremes and the share of contact loss, over the
// whole signal, over a distance range or per span; and histograms.

#include <cstddef>
#include <vector>

namespace catenary::post {

struct ForceStatistics {
    double mean = 0.0;               // N
    double std = 0.0;                // N, sample standard deviation (divisor n - 1; 0 for one sample)
    double statMax = 0.0;            // N, mean + 3 std
    double statMin = 0.0;            // N, mean - 3 std
    double max = 0.0;                // N
    double min = 0.0;                // N
    double contactLossPercent = 0.0; // share of samples with force <= the loss threshold, in %
    std::size_t samples = 0;
};

// Statistics of a force signal (N). The standard deviation is the sample standard deviation
// (divisor n - 1) as EN 50318 uses. A sample counts as contact loss when force <= lossThreshold:
// the raw contact force of the solver is exactly 0 N while contact is lost, so the default
// threshold 0 counts exactly those samples (a filtered force may dip below 0 instead).
// Throws catenary::Error for an empty signal or a non-finite sample.
ForceStatistics forceStatistics(const std::vector<double>& force, double lossThreshold = 0.0);

// counts[i] holds the samples in [start + i binWidth, start + (i + 1) binWidth); start is the
// largest multiple of binWidth not above the minimum, so bins of different signals line up.
struct Histogram {
    double binWidth = 0.0;
    double start = 0.0;
    std::vector<std::size_t> counts;
};

// Empty input gives no bins. Throws catenary::Error for binWidth <= 0, non-finite values or more
// than 10 million bins.
Histogram histogram(const std::vector<double>& values, double binWidth);

// The values whose position (m, one per value) lies in [from, to], both ends included.
// Throws catenary::Error if the sizes differ or from > to.
std::vector<double> select(const std::vector<double>& values, const std::vector<double>& position,
                           double from, double to);

struct SpanStatistics {
    double from = 0.0;          // m, support at the start of the span
    double to = 0.0;            // m, support at its end
    ForceStatistics statistics; // samples = 0 and all values NaN if no sample lies in the span
};

// Statistics per span between consecutive supports (m, strictly increasing, at least two).
// Span i takes the samples with supports[i] <= position < supports[i + 1]; the last span also
// takes position == supports.back(), so each sample counts in one span at most.
std::vector<SpanStatistics> spanStatistics(const std::vector<double>& force,
                                           const std::vector<double>& position,
                                           const std::vector<double>& supports, double lossThreshold = 0.0);

} // namespace catenary::post
