// Zero-lag low-pass filtering of sampled kinematics, the biomechanics
// standard (Winter, "Biomechanics and Motor Control of Human Movement"): a
// 2nd-order Butterworth run forward and backward, a 4th-order zero-phase
// filter. No Debian package ships IIR design for C++, so the biquad and the
// forward-backward pass are written out here.
#pragma once

#include <span>
#include <vector>

namespace gaitlab {

// A 2nd-order low-pass section y = (b0 + b1 z^-1 + b2 z^-2)/(1 + a1 z^-1 + a2 z^-2) x.
struct Biquad {
  double b0, b1, b2, a1, a2;
};

// The 2nd-order Butterworth low-pass with -3 dB (gain 1/sqrt 2) at `cutoff`
// Hz for sampling at `rate` Hz, by the bilinear transform with prewarping.
// Throws std::invalid_argument unless 0 < cutoff < rate / 2.
Biquad butterworth_lowpass(double cutoff, double rate);

// The gain |H(e^{i 2 pi f / rate})| of one pass at frequency f (Hz).
double gain_at(const Biquad& filter, double f, double rate);

// Winter's correction: the single-pass cutoff (Hz) that puts the forward-
// backward filter's -3 dB point at `cutoff`. The double pass squares the
// gain, so one pass must have gain 2^(-1/4) there: on the prewarped axis
// tan(pi fc1 / rate) = tan(pi cutoff / rate) / C, C = (2^(1/2) - 1)^(1/4)
// = 0.802 (exact for the bilinear-transformed Butterworth).
double double_pass_cutoff(double cutoff, double rate);

// The forward-backward pass of `filter` over x, zero phase. The ends are
// padded by `pad` samples of odd reflection (as many as x allows), which
// continue a trend through the ends, and each pass starts in the steady state
// of the ramp through its first two samples, so that constants and ramps pass
// through unchanged.
std::vector<double> filtfilt(const Biquad& filter, std::span<const double> x, std::size_t pad);

// The lab's zero-lag 4th-order Butterworth: Winter's corrected cutoff,
// padding of max(9, rate / cutoff) samples. Overall gain 1/sqrt 2 at `cutoff`.
std::vector<double> zero_lag_lowpass(std::span<const double> x, double cutoff, double rate);

}  // namespace gaitlab
