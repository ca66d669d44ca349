#include "signal/butterworth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gaitlab {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Butterworth, OnePassHasGainOneOverRootTwoAtItsCutoff) {
  const Biquad f = butterworth_lowpass(6.0, 100.0);
  EXPECT_NEAR(gain_at(f, 6.0, 100.0), 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(gain_at(f, 0.0, 100.0), 1.0, 1e-12);
  // Second order: -40 dB per decade well above the cutoff (bilinear
  // warping steepens it further towards Nyquist).
  EXPECT_LT(gain_at(f, 30.0, 100.0), 0.05);
}

TEST(Butterworth, WintersCorrectionPutsTheDoublePassAtTheCutoff) {
  // Forward-backward squares the gain: uncorrected it is 1/2 at the cutoff;
  // with the corrected single-pass cutoff it is 1/sqrt 2 (the lab's choice).
  const double rate = 100, cutoff = 6;
  const Biquad plain = butterworth_lowpass(cutoff, rate);
  EXPECT_NEAR(std::pow(gain_at(plain, cutoff, rate), 2), 0.5, 1e-12);
  const Biquad corrected = butterworth_lowpass(double_pass_cutoff(cutoff, rate), rate);
  EXPECT_NEAR(std::pow(gain_at(corrected, cutoff, rate), 2), 1 / std::sqrt(2.0), 1e-12);
}

TEST(Butterworth, ForwardBackwardHasZeroPhaseAndTheDesignedGain) {
  // A 3 Hz sinusoid at 100 Hz through the 6 Hz zero-lag filter: in the middle
  // (away from end effects) the output is the input times the double-pass
  // gain, with no shift: it fits a*sin + b*cos with b = 0.
  const double rate = 100, f = 3, cutoff = 6;
  std::vector<double> x(1000);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(2 * kPi * f * i / rate);
  const std::vector<double> y = zero_lag_lowpass(x, cutoff, rate);
  double a = 0, b = 0, norm = 0;
  for (std::size_t i = 200; i < 800; ++i) {
    const double s = std::sin(2 * kPi * f * i / rate), c = std::cos(2 * kPi * f * i / rate);
    a += y[i] * s;
    b += y[i] * c;
    norm += s * s;
  }
  const Biquad single = butterworth_lowpass(double_pass_cutoff(cutoff, rate), rate);
  EXPECT_NEAR(a / norm, std::pow(gain_at(single, f, rate), 2), 1e-3);
  EXPECT_NEAR(b / norm, 0.0, 1e-3);
}

TEST(Butterworth, ConstantsAndRampsPassUnchanged) {
  // DC gain 1 and zero phase; the odd-reflection padding continues a ramp
  // through both ends, and each pass starts in its steady state.
  std::vector<double> ramp(50), constant(50, 2.5);
  for (std::size_t i = 0; i < ramp.size(); ++i) ramp[i] = 0.3 + 0.01 * i;
  const std::vector<double> r = zero_lag_lowpass(ramp, 6, 100);
  const std::vector<double> c = zero_lag_lowpass(constant, 6, 100);
  for (std::size_t i = 0; i < ramp.size(); ++i) {
    EXPECT_NEAR(r[i], ramp[i], 1e-12);
    EXPECT_NEAR(c[i], 2.5, 1e-12);
  }
}

TEST(Butterworth, RefusesACutoffAboveNyquist) {
  EXPECT_THROW(butterworth_lowpass(60, 100), std::invalid_argument);
  EXPECT_THROW(butterworth_lowpass(0, 100), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
