#pragma once
// Zero-phase Butterworth filtering of a uniformly sampled signal (contact force, uplift).
// The one-pass Butterworth low-pass is designed with liquid-dsp (a band-pass is derived from it
// by the digital low-pass to band-pass transform), and run forward and then backward in double
// precision (filtfilt), so the result has no phase lag and the magnitude response is the square
// of the one-pass response. The one-pass cut-off is moved so that the two-pass response is
// exactly -3 dB (1/sqrt(2)) at the requested cut-off(s), as EN 50318 evaluations expect.

#include <vector>

namespace catenary::post {

// Pass band of the zero-phase filter, in Hz. low = 0 means a low-pass with cut-off `high`;
// low > 0 a band-pass low..high. `order` is the Butterworth order of the one-pass low-pass
// prototype (a band-pass of order N has 2N poles); the two passes double the roll-off.
struct FilterBand {
    double low = 0.0;   // Hz
    double high = 20.0; // Hz
    int order = 4;
};

// The bands used by the product's contact force evaluation.
inline constexpr FilterBand kBand0To20Hz{0.0, 20.0, 4};
inline constexpr FilterBand kBand0To5Hz{0.0, 5.0, 4};
inline constexpr FilterBand kBand5To20Hz{5.0, 20.0, 4};

// Filters x (sampled at sampleRate Hz) forward and backward. The ends are padded by odd
// reflection over a few time constants of the slowest pole and the filter state starts in the
// steady state of the first padded sample, so that no start-up transient reaches the signal.
// The end samples are the pivots of the reflection, so noise on the first or last sample shows
// in the output for a few time constants (as with any odd-reflection filtfilt): keep the
// analysed section away from the ends. Signals shorter than the padding are padded as far as
// they allow. Throws catenary::Error for an empty signal, a non-positive sample rate,
// order < 1 or > 16, low < 0, low >= high, high >= sampleRate / 2, or a one-pass cut-off below
// 1e-5 of the sample rate (where liquid-dsp's single-precision design is no longer accurate).
std::vector<double> filterZeroPhase(const std::vector<double>& x, double sampleRate, const FilterBand& band);

// Linear magnitude of the two-pass (forward-backward) response at frequency f (Hz, 0..fs/2).
double magnitudeResponse(const FilterBand& band, double sampleRate, double f);

} // namespace catenary::post
