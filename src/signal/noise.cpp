#include "signal/noise.hpp"

#include <cmath>

#include "signal/butterworth.hpp"

namespace gaitlab {

Rng seeded_rng(std::uint64_t seed, std::initializer_list<std::uint64_t> stream) {
  std::vector<std::uint32_t> words{static_cast<std::uint32_t>(seed),
                                   static_cast<std::uint32_t>(seed >> 32)};
  for (std::uint64_t s : stream) {
    words.push_back(static_cast<std::uint32_t>(s));
    words.push_back(static_cast<std::uint32_t>(s >> 32));
  }
  std::seed_seq sequence(words.begin(), words.end());
  return Rng(sequence);
}

std::vector<double> white_noise(Rng& rng, std::size_t n, double sigma) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> v(n);
  for (double& x : v) x = sigma * normal(rng);
  return v;
}

std::vector<double> band_limited_noise(Rng& rng, std::size_t n, double sigma, double cutoff,
                                       double rate) {
  std::vector<double> v = white_noise(rng, n, 1.0);
  v = zero_lag_lowpass(v, cutoff, rate);
  const double scale = sigma / band_limited_rms_gain(cutoff, rate);
  for (double& x : v) x *= scale;
  return v;
}

double band_limited_rms_gain(double cutoff, double rate) {
  // RMS gain of the forward-backward filter for unit white noise: the norm
  // of its impulse response, measured on a long, centred impulse.
  const std::size_t length = 20 * static_cast<std::size_t>(std::ceil(rate / cutoff)) + 1;
  std::vector<double> impulse(length, 0.0);
  impulse[length / 2] = 1.0;
  double energy = 0;
  for (double x : zero_lag_lowpass(impulse, cutoff, rate)) energy += x * x;
  return std::sqrt(energy);
}

}  // namespace gaitlab
