#include "post/Statistics.h"

#include "io/ModelError.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace catenary::post {

namespace {

constexpr std::size_t kMaxBins = 10'000'000;

void checkSameSize(const std::vector<double>& values, const std::vector<double>& position, const char* what) {
    if (values.size() != position.size()) {
        throw Error(std::string(what) + ": " + std::to_string(values.size()) + " values but " +
                    std::to_string(position.size()) + " positions");
    }
}

} // namespace

ForceStatistics forceStatistics(const std::vector<double>& force, double lossThreshold) {
    if (force.empty()) {
        throw Error("force statistics: the signal is empty");
    }
    ForceStatistics s;
    s.samples = force.size();
    s.max = -std::numeric_limits<double>::infinity();
    s.min = std::numeric_limits<double>::infinity();
    double sum = 0.0;
    std::size_t lost = 0;
    for (const double f : force) {
        if (!std::isfinite(f)) {
            throw Error("force statistics: the signal contains a non-finite sample");
        }
        sum += f;
        s.max = std::max(s.max, f);
        s.min = std::min(s.min, f);
        if (f <= lossThreshold) {
            ++lost;
        }
    }
    const double n = static_cast<double>(force.size());
    s.mean = sum / n;
    // Two-pass sum of squared deviations: no cancellation for a large mean and a small spread.
    double squares = 0.0;
    for (const double f : force) {
        squares += (f - s.mean) * (f - s.mean);
    }
    s.std = force.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
    s.statMax = s.mean + 3.0 * s.std;
    s.statMin = s.mean - 3.0 * s.std;
    s.contactLossPercent = 100.0 * static_cast<double>(lost) / n;
    return s;
}

Histogram histogram(const std::vector<double>& values, double binWidth) {
    if (!(binWidth > 0.0) || !std::isfinite(binWidth)) {
        throw Error("histogram: bin width must be positive and finite");
    }
    Histogram h;
    h.binWidth = binWidth;
    if (values.empty()) {
        return h;
    }
    for (const double v : values) {
        if (!std::isfinite(v)) {
            throw Error("histogram: the values contain a non-finite sample");
        }
    }
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    h.start = std::floor(*lo / binWidth) * binWidth;
    const double bins = std::floor((*hi - h.start) / binWidth) + 1.0;
    if (bins > static_cast<double>(kMaxBins)) {
        throw Error("histogram: bin width " + std::to_string(binWidth) + " gives more than " +
                    std::to_string(kMaxBins) + " bins");
    }
    h.counts.assign(static_cast<std::size_t>(bins), 0);
    for (const double v : values) {
        // Clamp guards the rounding of (v - start) / binWidth at the outer edges.
        const double k = std::clamp(std::floor((v - h.start) / binWidth), 0.0, bins - 1.0);
        ++h.counts[static_cast<std::size_t>(k)];
    }
    return h;
}

std::vector<double> select(const std::vector<double>& values, const std::vector<double>& position,
                           double from, double to) {
    checkSameSize(values, position, "select");
    if (from > to) {
        throw Error("select: range start " + std::to_string(from) + " m is after its end " +
                    std::to_string(to) + " m");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (position[i] >= from && position[i] <= to) {
            out.push_back(values[i]);
        }
    }
    return out;
}

std::vector<SpanStatistics> spanStatistics(const std::vector<double>& force,
                                           const std::vector<double>& position,
                                           const std::vector<double>& supports, double lossThreshold) {
    checkSameSize(force, position, "span statistics");
    if (supports.size() < 2) {
        throw Error("span statistics: at least two supports are needed");
    }
    for (std::size_t i = 1; i < supports.size(); ++i) {
        if (!(supports[i] > supports[i - 1])) {
            throw Error("span statistics: support positions must be strictly increasing (support " +
                        std::to_string(i) + ")");
        }
    }
    const std::size_t spans = supports.size() - 1;
    std::vector<std::vector<double>> samples(spans);
    for (std::size_t i = 0; i < force.size(); ++i) {
        const double x = position[i];
        if (!(x >= supports.front()) || x > supports.back()) {
            continue;
        }
        // First support beyond x; the span is the one before it (the last span keeps its end).
        const auto it = std::upper_bound(supports.begin(), supports.end(), x);
        const std::size_t k = std::min(static_cast<std::size_t>(it - supports.begin()) - 1, spans - 1);
        samples[k].push_back(force[i]);
    }
    std::vector<SpanStatistics> out(spans);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < spans; ++k) {
        out[k].from = supports[k];
        out[k].to = supports[k + 1];
        if (samples[k].empty()) {
            out[k].statistics = ForceStatistics{nan, nan, nan, nan, nan, nan, nan, 0};
        } else {
            out[k].statistics = forceStatistics(samples[k], lossThreshold);
        }
    }
    return out;
}

} // namespace catenary::post
