#include "post/Filter.h"

#include "io/ModelError.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <liquid/liquid.h>
#include <numbers>
#include <sstream>
#include <string>

namespace catenary::post {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kMaxOrder = 16;
// Below this one-pass cut-off (cycles per sample) the single-precision coefficients of
// liquid-dsp no longer place the poles accurately enough.
constexpr double kMinNormalizedCutoff = 1e-5;

// One second-order section b(z)/a(z) with a0 = 1, run in direct form II transposed.
struct Section {
    double b0 = 0.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;

    std::complex<double> response(double omega) const {
        const std::complex<double> z1 = std::polar(1.0, -omega);
        const std::complex<double> z2 = z1 * z1;
        return (b0 + b1 * z1 + b2 * z2) / (1.0 + a1 * z1 + a2 * z2);
    }
    double dcGain() const { return (b0 + b1 + b2) / (1.0 + a1 + a2); }
    // Largest pole radius (1 - radius sets the slowest decay).
    double poleRadius() const {
        const double disc = a1 * a1 - 4.0 * a2;
        if (disc < 0.0) {
            return std::sqrt(a2);
        }
        const double s = std::sqrt(disc);
        return std::max(std::abs(-a1 + s), std::abs(-a1 - s)) / 2.0;
    }
};

struct Design {
    std::vector<Section> sections;
    int padding = 0; // samples of odd reflection at each end
};

std::string str(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

void validate(const FilterBand& band, double sampleRate) {
    if (!(sampleRate > 0.0) || !std::isfinite(sampleRate)) {
        throw Error("filter: sample rate must be positive and finite (got " + str(sampleRate) + " Hz)");
    }
    if (band.order < 1 || band.order > kMaxOrder) {
        throw Error("filter: order must be between 1 and " + std::to_string(kMaxOrder) + " (got " +
                    std::to_string(band.order) + ")");
    }
    if (!std::isfinite(band.low) || !std::isfinite(band.high) || band.low < 0.0) {
        throw Error("filter: band limits must be finite and low >= 0 (got " + str(band.low) + " to " +
                    str(band.high) + " Hz)");
    }
    if (band.low >= band.high) {
        throw Error("filter: lower cut-off " + str(band.low) + " Hz must be below the upper cut-off " +
                    str(band.high) + " Hz");
    }
    const double nyquist = 0.5 * sampleRate;
    if (band.high >= nyquist) {
        throw Error("filter: cut-off " + str(band.high) + " Hz must be below the Nyquist frequency " +
                    str(nyquist) + " Hz (sample rate " + str(sampleRate) + " Hz)");
    }
}

double cascadeMagnitude(const std::vector<Section>& sections, double omega) {
    double m = 1.0;
    for (const Section& s : sections) {
        m *= std::abs(s.response(omega));
    }
    return m;
}

// The one-pass low-pass prototype of a band: its cut-off and where the band-pass transform
// puts it.
struct Prototype {
    bool bandPass = false;
    double fc = 0.0;       // one-pass low-pass cut-off, cycles per sample
    double c0 = 1.0;       // band-pass centre: cos(w0) = cos((wh + wl) / 2) / cos((wh - wl) / 2)
    double omegaRef = 0.0; // where the gain is normalized to 1, rad per sample
};

Prototype prototype(const FilterBand& band, double sampleRate) {
    // Two passes square the Butterworth magnitude 1/sqrt(1 + r^(2n)) (r: prewarped frequency over
    // the one-pass cut-off); it is 1/sqrt(2) where r^(2n) = sqrt(2) - 1.
    const double q = std::pow(std::numbers::sqrt2 - 1.0, 1.0 / (2.0 * band.order));
    Prototype p;
    p.bandPass = band.low > 0.0;
    if (!p.bandPass) {
        p.fc = std::atan(std::tan(kPi * band.high / sampleRate) / q) / kPi;
    } else {
        // The transform maps the prototype's prewarped cut-off m = tan(pi fc) to the band edges
        // with m = tan((wh - wl) / 2); widening m by 1/q keeps the centre and meets -3 dB twice.
        const double wl = 2.0 * kPi * band.low / sampleRate;
        const double wh = 2.0 * kPi * band.high / sampleRate;
        p.c0 = std::cos(0.5 * (wh + wl)) / std::cos(0.5 * (wh - wl));
        p.fc = std::atan(std::tan(0.5 * (wh - wl)) / q) / kPi;
        p.omegaRef = std::acos(p.c0);
    }
    if (p.fc < kMinNormalizedCutoff || static_cast<float>(p.fc) >= 0.5f) {
        throw Error("filter: band " + str(band.low) + " to " + str(band.high) + " Hz cannot be designed at " +
                    str(sampleRate) + " Hz sampling (cut-off too close to 0 or to the Nyquist frequency)");
    }
    return p;
}

// liquid-dsp designs the digital Butterworth low-pass (bilinear transform, prewarped cut-off).
std::vector<Section> lowPassSections(int order, double fc) {
    const std::size_t count = static_cast<std::size_t>(order + 1) / 2;
    std::vector<float> b(3 * count), a(3 * count);
    // Ripple and stop-band arguments are unused by a Butterworth design but must be positive.
    const int rc = liquid_iirdes(LIQUID_IIRDES_BUTTER, LIQUID_IIRDES_LOWPASS, LIQUID_IIRDES_SOS,
                                 static_cast<unsigned>(order), static_cast<float>(fc), 0.0f, 1.0f, 60.0f,
                                 b.data(), a.data());
    if (rc != LIQUID_OK) {
        throw Error(std::string("filter: liquid-dsp design failed: ") +
                    liquid_error_info(static_cast<liquid_error_code>(rc)));
    }
    std::vector<Section> sections;
    for (std::size_t i = 0; i < count; ++i) {
        const double a0 = a[3 * i];
        sections.push_back({b[3 * i] / a0, b[3 * i + 1] / a0, b[3 * i + 2] / a0, a[3 * i + 1] / a0, a[3 * i + 2] / a0});
    }
    return sections;
}

// The digital low-pass to band-pass transform, in double precision: liquid's own runs in single
// precision and shifts narrow bands far below the Nyquist frequency by up to a few percent.
// Each prototype pole p becomes the two roots of z^2 - c0 (1 + p) z + p; the zeros at z = -1
// become z = +1 and z = -1.
void appendBandPass(const Section& s, double c0, std::vector<Section>& out) {
    const auto bandPassSection = [](double a1, double a2) { return Section{1.0, 0.0, -1.0, a1, a2}; };
    const double disc = s.a1 * s.a1 - 4.0 * s.a2;
    if (s.a2 == 0.0 || disc >= 0.0) {
        // Real prototype poles (the first-order section of an odd order has a2 = 0).
        const double sq = std::sqrt(std::max(disc, 0.0));
        std::vector<double> poles{-s.a1};
        if (s.a2 != 0.0) {
            poles = {0.5 * (-s.a1 + sq), 0.5 * (-s.a1 - sq)};
        }
        for (const double p : poles) {
            out.push_back(bandPassSection(-c0 * (1.0 + p), p));
        }
        return;
    }
    // A conjugate pair: the images of p and of conj(p) pair up into two real sections.
    const std::complex<double> p(-0.5 * s.a1, 0.5 * std::sqrt(-disc));
    const std::complex<double> t = c0 * (1.0 + p);
    const std::complex<double> root = std::sqrt(t * t - 4.0 * p);
    for (const std::complex<double> z : {0.5 * (t + root), 0.5 * (t - root)}) {
        out.push_back(bandPassSection(-2.0 * z.real(), std::norm(z)));
    }
}

Design design(const FilterBand& band, double sampleRate) {
    validate(band, sampleRate);
    const Prototype proto = prototype(band, sampleRate);
    std::vector<Section> raw;
    for (const Section& s : lowPassSections(band.order, proto.fc)) {
        if (proto.bandPass) {
            appendBandPass(s, proto.c0, raw);
        } else {
            raw.push_back(s);
        }
    }

    Design d;
    double slowest = 0.0;
    for (Section s : raw) {
        // Unit gain per section at DC (low-pass) or the centre (band-pass), in double precision:
        // the single-precision coefficients would leave a small gain error in the pass band.
        const double g = std::abs(s.response(proto.omegaRef));
        if (!(g > 0.0) || !std::isfinite(g)) {
            throw Error("filter: liquid-dsp returned a degenerate section");
        }
        s.b0 /= g;
        s.b1 /= g;
        s.b2 /= g;
        const double r = s.poleRadius();
        if (!(r < 1.0)) {
            throw Error("filter: designed filter is unstable (pole radius " + str(r) + ")");
        }
        slowest = std::max(slowest, r);
        d.sections.push_back(s);
    }

    // Check the design on its actual two-pass response at the requested cut-off(s).
    const double target = 1.0 / std::numbers::sqrt2;
    for (const double f : {band.low, band.high}) {
        if (f <= 0.0) {
            continue;
        }
        const double m = cascadeMagnitude(d.sections, 2.0 * kPi * f / sampleRate);
        if (std::abs(m * m - target) > 2e-3) {
            throw Error("filter: designed response at " + str(f) + " Hz is " + str(m * m) +
                        " instead of 1/sqrt(2)");
        }
    }

    // Odd reflection over ten time constants of the slowest pole: its start-up transient has
    // decayed to e^-10 when the real signal begins.
    const double tau = slowest > 0.0 ? -1.0 / std::log(slowest) : 1.0;
    d.padding = static_cast<int>(std::ceil(10.0 * tau)) + 6 * static_cast<int>(d.sections.size());
    return d;
}

// Runs the cascade over y in place, starting from the steady state for a constant input y[0],
// which removes the step transient a zero initial state would cause.
void runCascade(const std::vector<Section>& sections, std::vector<double>& y) {
    const std::size_t ns = sections.size();
    std::vector<double> z1(ns), z2(ns);
    double level = y.front();
    for (std::size_t k = 0; k < ns; ++k) {
        const Section& s = sections[k];
        const double g = s.dcGain();
        z1[k] = (s.b1 + s.b2 - (s.a1 + s.a2) * g) * level;
        z2[k] = (s.b2 - s.a2 * g) * level;
        level *= g;
    }
    for (double& sample : y) {
        double v = sample;
        for (std::size_t k = 0; k < ns; ++k) {
            const Section& s = sections[k];
            const double out = s.b0 * v + z1[k];
            z1[k] = s.b1 * v - s.a1 * out + z2[k];
            z2[k] = s.b2 * v - s.a2 * out;
            v = out;
        }
        sample = v;
    }
}

} // namespace

std::vector<double> filterZeroPhase(const std::vector<double>& x, double sampleRate, const FilterBand& band) {
    if (x.empty()) {
        throw Error("filter: the signal is empty");
    }
    const Design d = design(band, sampleRate);
    const std::size_t n = x.size();
    const std::size_t pad = std::min<std::size_t>(static_cast<std::size_t>(d.padding), n - 1);

    // Odd reflection about the end samples keeps value and slope continuous at the ends.
    std::vector<double> y;
    y.reserve(n + 2 * pad);
    for (std::size_t k = pad; k >= 1; --k) {
        y.push_back(2.0 * x.front() - x[k]);
    }
    y.insert(y.end(), x.begin(), x.end());
    for (std::size_t k = 1; k <= pad; ++k) {
        y.push_back(2.0 * x.back() - x[n - 1 - k]);
    }

    runCascade(d.sections, y);
    std::reverse(y.begin(), y.end());
    runCascade(d.sections, y);
    std::reverse(y.begin(), y.end());
    const auto first = y.begin() + static_cast<std::ptrdiff_t>(pad);
    return std::vector<double>(first, first + static_cast<std::ptrdiff_t>(n));
}

double magnitudeResponse(const FilterBand& band, double sampleRate, double f) {
    const Design d = design(band, sampleRate);
    if (!(f >= 0.0) || f > 0.5 * sampleRate) {
        throw Error("filter: response frequency " + str(f) + " Hz is outside 0 to " + str(0.5 * sampleRate) +
                    " Hz");
    }
    const double m = cascadeMagnitude(d.sections, 2.0 * kPi * f / sampleRate);
    return m * m;
}

} // namespace catenary::post
