#include "io/ModelFormat.h"

#include "util/Units.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>

namespace catenary::modelformat {

std::string formatDerived(double value) {
    std::array<char, 32> buffer{};
    const auto result =
        std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::general, 12);
    return std::string(buffer.data(), result.ptr);
}

double metresPerSecond(double kilometresPerHour) {
    return metresPerSecondFromKmPerHour(kilometresPerHour);
}

// The km/h value written for a speed in m/s: the shortest decimal that converts back to exactly
// `speed`, so that a model read from text round-trips (250 km/h stays "250"). Speeds that no
// double in km/h reaches exactly (possible for a model built in memory) get the nearest one.
double kilometresPerHour(double speed) {
    const double guess = kmPerHourFromMetresPerSecond(speed);
    if (!std::isfinite(guess)) {
        return guess;
    }
    std::array<char, 32> buffer{};
    for (int digits = 1; digits <= std::numeric_limits<double>::max_digits10; ++digits) {
        const auto written = std::to_chars(buffer.data(), buffer.data() + buffer.size(), guess,
                                           std::chars_format::general, digits);
        double candidate = 0.0;
        std::from_chars(buffer.data(), written.ptr, candidate);
        if (metresPerSecond(candidate) == speed) {
            return candidate;
        }
    }
    double up = guess;
    double down = guess;
    for (int step = 0; step < 4; ++step) {
        up = std::nextafter(up, kInf);
        if (metresPerSecond(up) == speed) {
            return up;
        }
        down = std::nextafter(down, -kInf);
        if (metresPerSecond(down) == speed) {
            return down;
        }
    }
    return guess;
}

std::vector<SpanGroup> groupSpans(const std::vector<double>& lengths) {
    std::vector<SpanGroup> groups;
    for (const double length : lengths) {
        if (!groups.empty() && groups.back().length == length) {
            ++groups.back().count;
        } else {
            groups.push_back({length, 1});
        }
    }
    return groups;
}

bool sameParameters(const IntegratorSpec& a, const IntegratorSpec& b, double tolerance) {
    const auto near = [tolerance](double x, double y) { return std::abs(x - y) <= tolerance; };
    return near(a.alphaM, b.alphaM) && near(a.alphaF, b.alphaF) && near(a.beta, b.beta) &&
           near(a.gamma, b.gamma) && a.rhoInf.has_value() == b.rhoInf.has_value() &&
           (!a.rhoInf || near(*a.rhoInf, *b.rhoInf));
}

} // namespace catenary::modelformat
