// Velocities and accelerations from sampled angles, as the inverse-dynamics
// approach must estimate them from measured kinematics: raw central
// differences, a zero-lag Butterworth low-pass then differences,
// Savitzky-Golay polynomial fits, or the field's smoothing spline (quintic by
// default, Woltring's GCVSPL; smoothing_spline.hpp). All for uniformly
// sampled signals.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "model/types.hpp"
#include "signal/smoothing_spline.hpp"

namespace gaitlab {

enum class Differentiation { central, butterworth, savitzky_golay, spline };
Differentiation parse_differentiation(
    const std::string& name);  // central, butterworth, savgol, spline
std::string differentiation_name(Differentiation d);

struct DifferentiationSettings {
  double cutoff = 6.0;     // Hz, Butterworth (Winter's default for gait)
  int savgol_window = 11;  // samples, odd
  int savgol_order = 3;    // polynomial degree
  // Butterworth: samples added at each end by continuing the quadratic
  // through the last end_fit samples (extend_quadratically), and dropped
  // after smoothing. 0 filters the signal as it is. The spline never
  // extends (its natural end conditions are its own; see the .cpp).
  int end_extension = 10;
  int end_fit = 10;
  // Spline: order and criterion (its noise_variance comes with each signal).
  SmoothingSplineSettings spline;
};

// The signal as estimated (smoothed where the method smooths) and its first
// two time derivatives at the same samples.
struct Derivatives {
  std::vector<double> value;
  std::vector<double> rate;
  std::vector<double> acceleration;
};

// Built once for a length n and a spacing h (s), then applied to many
// signals: the Savitzky-Golay filters and the spline's grid work depend on
// the grid only. Throws std::invalid_argument for settings the grid cannot
// support (too few samples, an even window, a cutoff at or above the
// Nyquist frequency).
class Differentiator {
 public:
  Differentiator(int n, double h, Differentiation method, const DifferentiationSettings& settings);
  ~Differentiator();
  Differentiator(Differentiator&&) noexcept;

  // `noise_variance` (signal units^2): the samples' known noise variance,
  // which the spline's known-variance criterion needs (0: noise-free, the
  // fit interpolates); the other methods do not use it.
  Derivatives operator()(std::span<const double> x, double noise_variance = 0) const;

  Differentiation method() const { return method_; }

 private:
  int n_;
  double h_;
  Differentiation method_;
  DifferentiationSettings settings_;
  struct Cache;
  std::unique_ptr<Cache> cache_;
};

// The five angles of a uniformly sampled record differentiated, each joint
// on its own: the estimated angles, rates and accelerations at every
// sample, in q order. The one entry point for measured kinematics
// (`gaitlab inverse`, a study's inverse trials).
struct AngleDerivatives {
  std::vector<Vector5> q, qd, qdd;
};
// threads share the joints (0: every core); the result does not depend on them.
AngleDerivatives differentiate_angles(const Differentiator& differentiator,
                                      std::span<const Vector5> angles, double noise_variance = 0,
                                      unsigned threads = 1);

// Second-order central differences in the interior, second-order one-sided
// differences at the ends (exact for quadratics everywhere).
Derivatives central_differences(std::span<const double> x, double h);

// x extended by `count` samples at each end, continuing a quadratic that
// passes through the end sample and fits the `fit` samples nearest it in
// least squares: continuous in value at the junction, with the data's
// fitted slope and curvature. Smoothing near an end otherwise biases the
// acceleration there towards zero (a natural spline's end condition, a
// reflected filter pad); continuing the trend moves that bias outside the
// data (cf. Vint & Hinrichs 1996 on endpoint error).
std::vector<double> extend_quadratically(std::span<const double> x, int fit, int count);

}  // namespace gaitlab
