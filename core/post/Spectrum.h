#pragma once
// Spectra of a uniformly sampled real signal (FFTW): the one-sided amplitude spectrum, to read
// the amplitude of a periodic component (e.g. at the span passing frequency v / L), and the
// Welch power spectral density, to see where the variance of the contact force lies.

#include <cstddef>
#include <vector>

namespace catenary::post {

struct Spectrum {
    std::vector<double> frequency; // Hz, 0 to the Nyquist frequency
    std::vector<double> value;     // amplitude (signal units) or PSD (units^2 / Hz)
};

// One-sided amplitude spectrum of x (sampleRate Hz) after removing its mean, at k fs / n for
// k = 0..n/2. Scaled so that a sine of amplitude A on a frequency bin reads A; with the Hann window
// the scale includes its coherent gain (0.5), so a sine between bins reads at most 1.42 dB low
// instead of 3.9 dB. Throws catenary::Error for fewer than 2 samples or a bad sample rate.
Spectrum amplitudeSpectrum(const std::vector<double>& x, double sampleRate, bool hannWindow = false);

// Welch estimate of the one-sided power spectral density of x (sampleRate Hz) in units^2 / Hz, at
// k fs / segmentLength: the mean is removed, segments of segmentLength samples overlapping by
// the given fraction (0 <= overlap < 1) are Hann windowed and their periodograms averaged. The
// density is normalized so that sum(value) * fs / segmentLength equals the mean windowed power,
// i.e. the variance of a stationary signal. A segment length above the signal length is reduced
// to it. Throws catenary::Error for segmentLength < 2, fewer than 2 samples or a bad overlap.
Spectrum welchPsd(const std::vector<double>& x, double sampleRate, std::size_t segmentLength,
                  double overlap = 0.5);

} // namespace catenary::post
