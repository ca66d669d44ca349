// Noise for sensitivity studies, always from a generator passed in (seeded
// by the caller from the study's seed, level and trial).
#pragma once

#include <random>
#include <vector>

namespace gaitlab {

using Rng = std::mt19937_64;

// A generator seeded by (seed, stream...) alone: the same arguments give the
// same stream whatever the thread or the order of the calls.
Rng seeded_rng(std::uint64_t seed, std::initializer_list<std::uint64_t> stream);

// n independent N(0, sigma^2) draws.
std::vector<double> white_noise(Rng& rng, std::size_t n, double sigma);

// White noise through the lab's zero-lag 4th-order Butterworth at `cutoff`
// Hz (sampling `rate` Hz), scaled so that its standard deviation is sigma:
// the filter's RMS gain for white noise is computed from its impulse
// response, so every draw has the same expected variance.
std::vector<double> band_limited_noise(Rng& rng, std::size_t n, double sigma, double cutoff,
                                       double rate);
// The filter's RMS gain for unit white noise (band_limited_noise divides by it).
double band_limited_rms_gain(double cutoff, double rate);

}  // namespace gaitlab
