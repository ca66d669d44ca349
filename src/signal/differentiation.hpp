// Velocities and accelerations from sampled angles, as the inverse-dynamics
// approach must estimate them from measured kinematics: raw central
// differences, a zero-lag Butterworth low-pass then differences,
// Savitzky-Golay polynomial fits, or a cubic smoothing spline whose
// smoothing is chosen by generalized cross-validation (Woltring's GCVSPL
// idea). All for uniformly sampled signals.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace gaitlab {

enum class Differentiation { central, butterworth, savitzky_golay, spline };
Differentiation parse_differentiation(
    const std::string& name);  // central, butterworth, savgol, spline
std::string differentiation_name(Differentiation d);

struct DifferentiationSettings {
  double cutoff = 6.0;     // Hz, Butterworth (Winter's default for gait)
  int savgol_window = 11;  // samples, odd
  int savgol_order = 3;    // polynomial degree
  // Butterworth and spline: samples added at each end by continuing the
  // quadratic through the last end_fit samples (extend_quadratically), and
  // dropped after smoothing. 0 smooths the signal as it is.
  int end_extension = 10;
  int end_fit = 10;
};

// The signal as estimated (smoothed where the method smooths) and its first
// two time derivatives at the same samples.
struct Derivatives {
  std::vector<double> value;
  std::vector<double> rate;
  std::vector<double> acceleration;
};

// Built once for a length n and a spacing h (s), then applied to many
// signals: the Savitzky-Golay filters and the spline's eigendecomposition
// depend on the grid only. Throws std::invalid_argument for settings the
// grid cannot support (too few samples, an even window, a cutoff at or above
// the Nyquist frequency).
class Differentiator {
 public:
  Differentiator(int n, double h, Differentiation method, const DifferentiationSettings& settings);
  ~Differentiator();
  Differentiator(Differentiator&&) noexcept;

  Derivatives operator()(std::span<const double> x) const;

  // The smoothing parameter GCV chose for the last spline fit (for reports).
  Differentiation method() const { return method_; }

 private:
  int n_;
  double h_;
  Differentiation method_;
  DifferentiationSettings settings_;
  struct Cache;
  std::unique_ptr<Cache> cache_;
};

// Second-order central differences in the interior, second-order one-sided
// differences at the ends (exact for quadratics everywhere).
Derivatives central_differences(std::span<const double> x, double h);

// x extended by `count` samples at each end, continuing the least-squares
// quadratic through its first and last `fit` samples. Smoothing near an end
// otherwise biases the acceleration there towards zero (a natural spline's
// end condition, a reflected filter pad); continuing the trend moves that
// bias outside the data (cf. Vint & Hinrichs 1996 on endpoint error).
std::vector<double> extend_quadratically(std::span<const double> x, int fit, int count);

}  // namespace gaitlab
