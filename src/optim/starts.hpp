// Starting points for multi-start optimization, reproducible from a seed.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "optim/nlp_problem.hpp"

namespace gaitlab {

// `count` starts: the first is `first` (clipped to the bounds); start i > 0 is
// `first` plus a uniform offset of up to +-spread times each variable's range,
// clipped, drawn from a generator seeded by (seed, i) alone, so each start
// is the same whatever the count or order.
std::vector<std::vector<double>> perturbed_starts(const NlpProblem& problem,
                                                  std::span<const double> first, std::size_t count,
                                                  double spread, std::uint64_t seed);

}  // namespace gaitlab
