#include "optim/starts.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>

namespace gaitlab {

std::vector<std::vector<double>> perturbed_starts(const NlpProblem& problem,
                                                  std::span<const double> first, std::size_t count,
                                                  double spread, std::uint64_t seed) {
  if (first.size() != problem.dimension()) {
    throw std::invalid_argument("start point has the wrong dimension");
  }
  if (!(spread >= 0)) throw std::invalid_argument("start spread must not be negative");
  const std::vector<double>& lo = problem.lower_bounds();
  const std::vector<double>& hi = problem.upper_bounds();
  std::vector<std::vector<double>> starts;
  for (std::size_t i = 0; i < count; ++i) {
    std::vector<double> x(first.begin(), first.end());
    if (i > 0) {
      std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                        static_cast<std::uint32_t>(i)};
      std::mt19937_64 rng(seq);
      std::uniform_real_distribution<double> u(-spread, spread);
      for (std::size_t j = 0; j < x.size(); ++j) x[j] += u(rng) * (hi[j] - lo[j]);
    }
    for (std::size_t j = 0; j < x.size(); ++j) x[j] = std::clamp(x[j], lo[j], hi[j]);
    starts.push_back(std::move(x));
  }
  return starts;
}

}  // namespace gaitlab
