// The reference smoothing spline for sampled kinematics (Woltring's GCVSPL
// idea): a natural cubic or quintic smoothing spline on uniformly sampled
// data, its smoothing chosen by generalized cross-validation, by the
// predicted mean squared error for a known noise variance, or fixed; value,
// rate and acceleration at every sample in O(n) time and memory.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace gaitlab {

struct SmoothingSplineSearch;  // the search's grid work, smoothing_spline.cpp

// m: the spline has degree 2m - 1 and the penalty is on the m-th derivative.
enum class SplineOrder { cubic = 2, quintic = 3 };
SplineOrder parse_spline_order(const std::string& name);  // cubic, quintic
std::string spline_order_name(SplineOrder order);

// How lambda is chosen: generalized cross-validation (GCVSPL mode 2), the
// estimated true mean squared error given the noise variance (GCVSPL mode
// 3), or the caller's value.
enum class SplineCriterion { gcv, known_variance, fixed };
SplineCriterion parse_spline_criterion(const std::string& name);  // gcv, variance, fixed
std::string spline_criterion_name(SplineCriterion criterion);

struct SmoothingSplineSettings {
  SplineOrder order = SplineOrder::quintic;
  SplineCriterion criterion = SplineCriterion::gcv;
  double noise_variance = 0;  // signal units^2, known_variance only
  // fixed only, s^(2m-1): the fit minimises
  // sum_k (y_k - f(t_k))^2 + lambda * integral (d^m f / dt^m)^2 dt.
  // Above max_lambda() the fit loses accuracy (about 1e-6 relative at it).
  double lambda = 0;
};

struct SmoothingSplineFit {
  // At the n samples: signal units, per s, per s^2.
  std::vector<double> value, rate, acceleration;
  double lambda = 0;             // s^(2m-1), as used (0: interpolation)
  double effective_dof = 0;      // tr A, A the hat matrix y -> f; m <= tr A <= n
  double residual_variance = 0;  // |y - f|^2 / (n - tr A) (0 if tr A = n), signal units^2
  // The criterion at lambda, signal units^2: GCV n |y - f|^2 / (n - tr A)^2
  // (also for fixed), or the estimated mean squared error for known_variance.
  double criterion = 0;
  int evaluations = 0;     // criterion evaluations the search made (1 for fixed)
  int factorizations = 0;  // of those, the ones that factorised anew (not on the cached grid)
};

// The spline for n samples spaced h apart (s), built once and applied to
// many signals; fitting is const and thread-safe. The search for lambda
// runs over [min_lambda(), max_lambda()]: from near-interpolation to the
// polynomial fit of degree m - 1, or, for long records, to the heaviest
// smoothing the factorisation keeps accurate (a cutoff of 1.6e-4 (cubic) or
// 3.4e-3 (quintic) of the sampling rate; smoothing_spline.cpp). It finds
// the criterion's minimum (a local one, in the basin a coarse grid picks)
// to within its tolerance, 0.02 decade in lambda; a minimum at an end of
// the range returns that end. Building factorises the search's grid once
// and keeps the factors for all but long records: under 1 MB up to a few
// thousand samples (0.55 MB for 150 quintic ones, whose fits then
// factorise once), the coarse grid's alone, up to 8 MB, to about 30,000,
// none beyond. Throws std::invalid_argument for n <= m, h <= 0, or a
// missing or non-finite noise variance or lambda for the criterion that
// needs it.
class SmoothingSpline {
 public:
  SmoothingSpline(int n, double h, const SmoothingSplineSettings& settings);

  // y: the n samples. Throws std::invalid_argument on a wrong size or a
  // non-finite sample.
  SmoothingSplineFit operator()(std::span<const double> y) const;
  // The same with this signal's noise variance (signal units^2) in place of
  // the settings' one, for known_variance (ignored otherwise): 0 means
  // noise-free, and the fit is the interpolating natural spline (lambda =
  // 0). Throws std::invalid_argument for a negative or non-finite variance.
  SmoothingSplineFit fit(std::span<const double> y, double noise_variance) const;

  int size() const { return n_; }
  double spacing() const { return h_; }
  const SmoothingSplineSettings& settings() const { return settings_; }
  // The searched lambda range, s^(2m-1).
  double min_lambda() const;
  double max_lambda() const;

 private:
  int n_;
  double h_;
  SmoothingSplineSettings settings_;
  std::shared_ptr<const SmoothingSplineSearch> search_;  // not for fixed
};

}  // namespace gaitlab
