// Cost of one smoothing-spline fit with its lambda search (goals: 480,000
// quintic samples under 1 s; 117 to 150 quintic samples, GCV or known
// variance, in 13 us or less, as a Monte Carlo trial makes five such fits
// and a study wants 10,000 trials/s on one core).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "signal/noise.hpp"
#include "signal/smoothing_spline.hpp"

namespace gaitlab {
namespace {

// A gait-like angle at 100 Hz: a few harmonics of a 1 Hz stride, plus
// noise of 0.5 % of its range from a seeded generator.
std::vector<double> gait_like_signal(int n) {
  Rng rng = seeded_rng(11, {static_cast<std::uint64_t>(n)});
  const std::vector<double> noise = white_noise(rng, n, 0.005);
  std::vector<double> y(n);
  for (int k = 0; k < n; ++k) {
    const double t = 0.01 * k, w = 2 * std::numbers::pi;
    y[k] = 0.5 * std::sin(w * t) + 0.2 * std::sin(2 * w * t + 1) + 0.05 * std::sin(5 * w * t) +
           noise[k];
  }
  return y;
}

// Arg 0: samples; arg 1: 3 quintic, 2 cubic. The label gives the search's
// criterion evaluations and the factorisations among them.
void fit_spline(benchmark::State& state, SplineCriterion criterion) {
  const int n = static_cast<int>(state.range(0));
  SmoothingSplineSettings settings;
  settings.order = state.range(1) == 3 ? SplineOrder::quintic : SplineOrder::cubic;
  settings.criterion = criterion;
  settings.noise_variance = 0.005 * 0.005;  // the signal's (known variance only)
  const SmoothingSpline spline(n, 0.01, settings);
  const std::vector<double> y = gait_like_signal(n);
  SmoothingSplineFit fit;
  for (auto _ : state) {
    fit = spline(y);
    benchmark::DoNotOptimize(fit.acceleration.data());
  }
  state.SetLabel(spline_order_name(settings.order) + ", " + std::to_string(fit.evaluations) +
                 " criterion evaluations, " + std::to_string(fit.factorizations) +
                 " factorisations");
}

void BM_SmoothingSplineGcv(benchmark::State& state) { fit_spline(state, SplineCriterion::gcv); }
BENCHMARK(BM_SmoothingSplineGcv)
    ->ArgsProduct({{150, 4800, 48000, 480000}, {3}})
    ->Args({117, 3})
    ->Args({150, 2})
    ->Unit(benchmark::kMicrosecond);

void BM_SmoothingSplineKnownVariance(benchmark::State& state) {
  fit_spline(state, SplineCriterion::known_variance);
}
BENCHMARK(BM_SmoothingSplineKnownVariance)
    ->Args({117, 3})
    ->Args({150, 3})
    ->Args({150, 2})
    ->Unit(benchmark::kMicrosecond);

// Building the spline: the search grid's traces and, for short records, its
// factors (once per length and order).
void BM_SmoothingSplineSetup(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(SmoothingSpline(n, 0.01, {}).max_lambda());
}
BENCHMARK(BM_SmoothingSplineSetup)->Arg(150)->Arg(2000)->Arg(480000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace gaitlab
