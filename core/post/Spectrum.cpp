#include "post/Spectrum.h"

#include "io/ModelError.h"

#include <cmath>
#include <fftw3.h>
#include <mutex>
#include <numbers>
#include <numeric>
#include <string>

namespace catenary::post {

namespace {

// FFTW's planner is not thread-safe; executing a plan is.
std::mutex& plannerMutex() {
    static std::mutex m;
    return m;
}

// A real-to-complex FFT of fixed length with its own (FFTW-aligned) buffers.
class RealFft {
public:
    explicit RealFft(std::size_t n) : m_n(n) {
        m_in = fftw_alloc_real(n);
        m_out = fftw_alloc_complex(n / 2 + 1);
        if (m_in == nullptr || m_out == nullptr) {
            release();
            throw Error("spectrum: out of memory for an FFT of " + std::to_string(n) + " samples");
        }
        const std::lock_guard lock(plannerMutex());
        // FFTW_ESTIMATE plans without touching the buffers and in negligible time.
        m_plan = fftw_plan_dft_r2c_1d(static_cast<int>(n), m_in, m_out, FFTW_ESTIMATE);
        if (m_plan == nullptr) {
            release();
            throw Error("spectrum: FFTW could not plan an FFT of " + std::to_string(n) + " samples");
        }
    }
    ~RealFft() { release(); }
    RealFft(const RealFft&) = delete;
    RealFft& operator=(const RealFft&) = delete;

    double* input() { return m_in; }
    void execute() { fftw_execute(m_plan); }
    // |X_k|^2 for k = 0..n/2
    double power(std::size_t k) const { return m_out[k][0] * m_out[k][0] + m_out[k][1] * m_out[k][1]; }

private:
    void release() {
        if (m_plan != nullptr) {
            const std::lock_guard lock(plannerMutex());
            fftw_destroy_plan(m_plan);
        }
        fftw_free(m_in);
        fftw_free(m_out);
        m_plan = nullptr;
        m_in = nullptr;
        m_out = nullptr;
    }

    std::size_t m_n;
    double* m_in = nullptr;
    fftw_complex* m_out = nullptr;
    fftw_plan m_plan = nullptr;
};

void checkSignal(const std::vector<double>& x, double sampleRate, const char* what) {
    if (!(sampleRate > 0.0) || !std::isfinite(sampleRate)) {
        throw Error(std::string(what) + ": sample rate must be positive and finite");
    }
    if (x.size() < 2) {
        throw Error(std::string(what) + ": at least 2 samples are needed (got " + std::to_string(x.size()) +
                    ")");
    }
    for (const double v : x) {
        if (!std::isfinite(v)) {
            throw Error(std::string(what) + ": the signal contains a non-finite sample");
        }
    }
}

// Periodic Hann window (the DFT-even form used for spectral analysis).
std::vector<double> hann(std::size_t n) {
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i) {
        w[i] =
            0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n)));
    }
    return w;
}

double mean(const std::vector<double>& x) {
    return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

std::vector<double> frequencies(std::size_t n, double sampleRate) {
    std::vector<double> f(n / 2 + 1);
    for (std::size_t k = 0; k < f.size(); ++k) {
        f[k] = static_cast<double>(k) * sampleRate / static_cast<double>(n);
    }
    return f;
}

} // namespace

Spectrum amplitudeSpectrum(const std::vector<double>& x, double sampleRate, bool hannWindow) {
    checkSignal(x, sampleRate, "amplitude spectrum");
    const std::size_t n = x.size();
    const std::vector<double> w = hannWindow ? hann(n) : std::vector<double>(n, 1.0);
    const double gain = std::accumulate(w.begin(), w.end(), 0.0); // coherent gain times n
    const double m = mean(x);
    RealFft fft(n);
    for (std::size_t i = 0; i < n; ++i) {
        fft.input()[i] = (x[i] - m) * w[i];
    }
    fft.execute();
    Spectrum s;
    s.frequency = frequencies(n, sampleRate);
    s.value.resize(s.frequency.size());
    for (std::size_t k = 0; k < s.value.size(); ++k) {
        // DC and the Nyquist bin have no mirror image in the other half of the spectrum.
        const bool single = k == 0 || 2 * k == n;
        s.value[k] = (single ? 1.0 : 2.0) * std::sqrt(fft.power(k)) / gain;
    }
    return s;
}

Spectrum welchPsd(const std::vector<double>& x, double sampleRate, std::size_t segmentLength,
                  double overlap) {
    checkSignal(x, sampleRate, "Welch PSD");
    if (segmentLength < 2) {
        throw Error("Welch PSD: segment length must be at least 2 samples");
    }
    if (!(overlap >= 0.0) || !(overlap < 1.0)) {
        throw Error("Welch PSD: overlap must be in [0, 1) (got " + std::to_string(overlap) + ")");
    }
    const std::size_t n = x.size();
    const std::size_t len = std::min(segmentLength, n);
    const auto overlapSamples = static_cast<std::size_t>(std::lround(overlap * static_cast<double>(len)));
    const std::size_t step = std::max<std::size_t>(1, len - std::min(overlapSamples, len - 1));

    const std::vector<double> w = hann(len);
    double windowPower = 0.0;
    for (const double v : w) {
        windowPower += v * v;
    }
    const double m = mean(x);
    RealFft fft(len);
    Spectrum s;
    s.frequency = frequencies(len, sampleRate);
    s.value.assign(s.frequency.size(), 0.0);
    std::size_t segments = 0;
    for (std::size_t start = 0; start + len <= n; start += step) {
        for (std::size_t i = 0; i < len; ++i) {
            fft.input()[i] = (x[start + i] - m) * w[i];
        }
        fft.execute();
        for (std::size_t k = 0; k < s.value.size(); ++k) {
            s.value[k] += fft.power(k);
        }
        ++segments;
    }
    // Parseval: sum_k |X_k|^2 over both halves = len sum (x w)^2, so this scale makes the
    // one-sided sum times fs / len the mean of sum (x w)^2 / sum w^2.
    const double scale = 1.0 / (sampleRate * windowPower * static_cast<double>(segments));
    for (std::size_t k = 0; k < s.value.size(); ++k) {
        const bool single = k == 0 || 2 * k == len;
        s.value[k] *= (single ? 1.0 : 2.0) * scale;
    }
    return s;
}

} // namespace catenary::post
