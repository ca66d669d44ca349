#include "optim/speed_sweep.hpp"

#include <cmath>
#include <stdexcept>

#include "parallel/parallel_for.hpp"

namespace gaitlab {
namespace {

// An improvement worth another pass: a feasible point where there was none,
// or a feasible cost lower by more than SLSQP's own noise (1e-9 relative);
// re-polishing the same optimum does not count.
bool improves(const SolveResult& candidate, const SolveResult& best) {
  if (!better(candidate, best)) return false;
  if (!is_feasible(best.status) || !is_feasible(candidate.status)) return true;
  return candidate.cost < best.cost - 1e-9 * std::abs(best.cost);
}

}  // namespace

SpeedSweepResult solve_speed_sweep(const std::vector<FirstStepProblem>& problems,
                                   const SpeedSweepSettings& settings) {
  const std::size_t n = problems.size();
  for (std::size_t i = 1; i < n; ++i) {
    if (problems[i].variable_names() != problems[0].variable_names()) {
      throw std::invalid_argument("speed sweep: every speed needs the same decision vector");
    }
  }
  MultiStartSettings starts = settings.starts;
  starts.threads = 1;  // parallel over speeds instead
  SpeedSweepResult result;
  result.solutions.resize(n);
  parallel_for(n, settings.threads, [&](std::size_t i) {
    result.solutions[i] = solve_first_step(problems[i], settings.solver, starts);
  });
  if (!settings.seed_from_neighbours || n < 2) return result;

  // Each pass restarts every speed from its neighbours' current optima
  // (feasible ones only); an improvement can travel one speed per pass, so
  // n passes reach every fixed point.
  const int max_passes = settings.max_passes > 0 ? settings.max_passes : static_cast<int>(n);
  for (int pass = 0; pass < max_passes; ++pass) {
    const std::vector<FirstStepSolution> previous = result.solutions;
    std::vector<char> improved(n, 0);
    parallel_for(n, settings.threads, [&](std::size_t i) {
      std::vector<std::vector<double>> seeds;
      for (std::size_t j : {i - 1, i + 1}) {
        if (j >= n || !is_feasible(previous[j].search.best.status)) continue;
        seeds.push_back(previous[j].search.best.x);
      }
      if (seeds.empty()) return;
      FirstStepSolution& s = result.solutions[i];
      const SolveResult before = s.search.best;
      if (merge_runs(s.search, solve_multistart(problems[i], seeds, settings.solver, 1))) {
        s.report = describe(problems[i], s.search.best.x);
        improved[i] = improves(s.search.best, before);
      }
    });
    bool any = false;
    for (char c : improved) any = any || c;
    if (!any) break;
    ++result.neighbour_passes;
  }
  return result;
}

}  // namespace gaitlab
