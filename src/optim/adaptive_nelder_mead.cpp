#include "optim/adaptive_nelder_mead.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace gaitlab {

SimplexResult adaptive_nelder_mead(const std::function<double(std::span<const double>)>& f,
                                   std::span<const double> start, std::span<const double> edges,
                                   const SimplexSettings& settings) {
  const std::size_t n = start.size();
  if (n == 0 || edges.size() != n) {
    throw std::invalid_argument("simplex: the start and its edges must have one size, not 0");
  }
  const double dim = static_cast<double>(n);
  const double expansion = 1 + 2 / dim, contraction = 0.75 - 1 / (2 * dim), shrink = 1 - 1 / dim;

  SimplexResult out;
  const auto value = [&](const std::vector<double>& x) {
    ++out.evaluations;
    const double v = f(x);
    return std::isnan(v) ? HUGE_VAL : v;  // NaN would break the ordering
  };
  std::vector<std::vector<double>> vertex(n + 1, std::vector<double>(start.begin(), start.end()));
  for (std::size_t i = 0; i < n; ++i) vertex[i + 1][i] += edges[i];
  std::vector<double> fv(n + 1);
  for (std::size_t i = 0; i <= n; ++i) fv[i] = value(vertex[i]);

  std::vector<std::size_t> order(n + 1);
  std::vector<double> centroid(n), reflected(n), trial(n), spread(n);
  const auto along = [&](double t, const std::vector<double>& from, std::vector<double>& to) {
    for (std::size_t k = 0; k < n; ++k) to[k] = centroid[k] + t * (from[k] - centroid[k]);
  };
  while (out.evaluations < settings.max_evaluations) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return fv[a] < fv[b]; });
    const std::size_t best = order[0], worst = order[n], second = order[n - 1];
    // The largest |v_k - best_k|, per coordinate first: a maximum does not
    // depend on the order it is taken in (std::max keeps the non-NaN side),
    // and per coordinate the loop vectorizes instead of one long chain.
    std::fill(spread.begin(), spread.end(), 0.0);
    for (const std::vector<double>& v : vertex) {
      for (std::size_t k = 0; k < n; ++k) {
        spread[k] = std::max(spread[k], std::abs(v[k] - vertex[best][k]));
      }
    }
    const double size = *std::max_element(spread.begin(), spread.end());
    if (size < settings.size_tolerance ||
        fv[worst] - fv[best] <= settings.value_tolerance * std::abs(fv[best])) {
      out.converged = true;
      break;
    }
    std::fill(centroid.begin(), centroid.end(), 0.0);
    for (std::size_t i = 0; i <= n; ++i) {
      if (i == worst) continue;
      for (std::size_t k = 0; k < n; ++k) centroid[k] += vertex[i][k] / dim;
    }
    along(-1.0, vertex[worst], reflected);
    const double fr = value(reflected);
    if (fr < fv[best]) {
      along(expansion, reflected, trial);
      const double fe = value(trial);
      vertex[worst] = fe < fr ? trial : reflected;
      fv[worst] = std::min(fe, fr);
    } else if (fr < fv[second]) {
      vertex[worst] = reflected;
      fv[worst] = fr;
    } else {
      // Outside contraction toward the reflected point when it beat the
      // worst, inside contraction toward the worst otherwise.
      const bool outside = fr < fv[worst];
      along(contraction, outside ? reflected : vertex[worst], trial);
      const double fc = value(trial);
      if (fc < (outside ? fr : fv[worst])) {
        vertex[worst] = trial;
        fv[worst] = fc;
      } else {
        for (std::size_t i = 0; i <= n; ++i) {
          if (i == best) continue;
          for (std::size_t k = 0; k < n; ++k) {
            vertex[i][k] = vertex[best][k] + shrink * (vertex[i][k] - vertex[best][k]);
          }
          fv[i] = value(vertex[i]);
        }
      }
    }
  }
  const auto best = static_cast<std::size_t>(std::min_element(fv.begin(), fv.end()) - fv.begin());
  out.x = vertex[best];
  out.value = fv[best];
  return out;
}

}  // namespace gaitlab
