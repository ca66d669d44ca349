#include "optim/speed_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "optim/problem_presets.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

// The default reading over 1.1-1.3 m/s on a coarse grid (N = 40) with 2
// starts per speed: solved alone, 1.2 m/s ends infeasible and 1.1 and 1.3
// converge (deterministic: seeded starts), so the neighbours have work.
std::vector<FirstStepProblem> sweep_problems() {
  std::vector<FirstStepProblem> problems;
  for (double v : {1.1, 1.2, 1.3}) {
    FirstStepDefinition d = problem_preset(kDefaultProblem);
    d.speed = v;
    d.intervals = 40;
    problems.emplace_back(FiveLinkModel(), d);
  }
  return problems;
}

SpeedSweepSettings sweep_settings(unsigned threads, bool neighbours) {
  SpeedSweepSettings s;
  s.starts.starts = 2;
  s.threads = threads;
  s.seed_from_neighbours = neighbours;
  return s;
}

TEST(SpeedSweep, NeighboursNeverMakeASpeedWorseAndReachAFixedPoint) {
  const std::vector<FirstStepProblem> problems = sweep_problems();
  const SpeedSweepResult alone = solve_speed_sweep(problems, sweep_settings(2, false));
  const SpeedSweepResult seeded = solve_speed_sweep(problems, sweep_settings(2, true));
  EXPECT_EQ(alone.neighbour_passes, 0);
  EXPECT_GE(seeded.neighbour_passes, 1);
  int infeasible_alone = 0;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const SolveResult& a = alone.solutions[i].search.best;
    const SolveResult& b = seeded.solutions[i].search.best;
    ASSERT_TRUE(is_feasible(b.status)) << i;
    // The seeded sweep keeps every independent start's run: it can only add.
    if (is_feasible(a.status)) {
      EXPECT_LE(b.cost, a.cost) << i;
    } else {
      ++infeasible_alone;
    }
    // A fixed point: the neighbours' optima, tried once more, improve no
    // speed beyond the 1e-9 relative the sweep treats as re-polishing.
    for (std::size_t j : {i - 1, i + 1}) {
      if (j >= problems.size()) continue;
      const MultiStartResult again =
          solve_multistart(problems[i], {seeded.solutions[j].search.best.x}, SolverOptions{}, 1);
      if (is_feasible(again.best.status)) {
        EXPECT_GE(again.best.cost, b.cost * (1 - 1e-9)) << i << " from " << j;
      }
    }
  }
  EXPECT_GE(infeasible_alone, 1);  // what the neighbours repaired
}

TEST(SpeedSweep, DoesNotDependOnTheThreadCount) {
  const std::vector<FirstStepProblem> problems = sweep_problems();
  const SpeedSweepResult one = solve_speed_sweep(problems, sweep_settings(1, true));
  const SpeedSweepResult two = solve_speed_sweep(problems, sweep_settings(2, true));
  EXPECT_EQ(one.neighbour_passes, two.neighbour_passes);
  for (std::size_t i = 0; i < problems.size(); ++i) {
    EXPECT_EQ(one.solutions[i].search.best.x, two.solutions[i].search.best.x) << i;
  }
}

TEST(SpeedSweep, RefusesSpeedsWithDifferentDecisionVectors) {
  std::vector<FirstStepProblem> problems = sweep_problems();
  problems.emplace_back(FiveLinkModel(), problem_preset("periodic1"));
  EXPECT_NE(test::error_of([&] {
              solve_speed_sweep(problems, sweep_settings(1, true));
            }).find("same decision vector"),
            std::string::npos);
}

}  // namespace
}  // namespace gaitlab
