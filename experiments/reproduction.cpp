#include "experiments/reproduction.hpp"

#include "integrators/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "optim/problem_presets.hpp"
#include "optim/starts.hpp"
#include "trajectory/quadrature.hpp"
#include "util/named_values.hpp"

namespace gaitlab {
namespace {

constexpr int kFinePoints = 2001;

double squared_integral(const Trajectory& plan, std::initializer_list<Eigen::Index> joints) {
  std::vector<double> f;
  f.reserve(plan.size());
  for (const TrajectorySample& s : plan) {
    double v = 0;
    for (Eigen::Index j : joints) v += s.torque(j) * s.torque(j);
    f.push_back(v);
  }
  return simpson_integral(f, plan.back().t - plan.front().t);
}

// Torque order in T vectors: (T1, T2, T3, T4, T6).
constexpr Eigen::Index kT1 = 0, kT2 = 1, kT3 = 2, kT4 = 3, kT6 = 4;

bool stable(const MultiStartResult& search) {
  const std::size_t half = (search.runs.size() + 1) / 2;
  double best_half = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < half; ++i) {
    if (is_feasible(search.runs[i].status)) best_half = std::min(best_half, search.runs[i].cost);
  }
  return is_feasible(search.best.status) &&
         best_half - search.best.cost <= 1e-6 * std::abs(search.best.cost);
}

ReproductionRow finished(const FiveLinkModel& model, const FirstStepProblem& problem,
                         ReproductionRow row) {
  const std::vector<double>& x = row.solution.search.best.x;
  row.claims = paper_claims(planned_trajectory(problem, x, kFinePoints), row.solution.report);
  const ModelParameters& p = model.parameters();
  double lowest = std::numeric_limits<double>::infinity();
  double shortest = std::numeric_limits<double>::infinity();
  for (const StepReport& s : row.solution.report.steps) {
    lowest = std::min(lowest, s.lowest_hip.minimum);
    shortest = std::min(shortest, s.step_length);
  }
  row.lowest_hip = lowest;
  row.lowest_hip_fraction = lowest / (p.L1 + p.L2);
  row.shortest_step_fraction = shortest / (p.L1 + p.L2);
  row.analysis = analyse_first_step(problem, row.solution);
  if (row.analysis.floquet) row.largest_floquet = row.analysis.floquet->largest_modulus;
  return row;
}

// `x` of `from` as a point of `to`: each variable `to` shares by name takes
// its value from x, the rest (none, or tf when `to` fixes it) the nominal
// start's.
std::vector<double> carried_over(const FirstStepProblem& from, const std::vector<double>& x,
                                 const FirstStepProblem& to) {
  std::vector<double> y = to.nominal_start();
  const std::vector<std::string>& names = from.variable_names();
  const std::vector<std::string>& wanted = to.variable_names();
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    const auto at = std::find(names.begin(), names.end(), wanted[i]);
    if (at != names.end()) y[i] = x[at - names.begin()];
  }
  return y;
}

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

}  // namespace

PaperClaims paper_claims(const Trajectory& plan, const FirstStepReport& r) {
  PaperClaims c;
  c.stance_exceeds_swing =
      squared_integral(plan, {kT1, kT2, kT6}) > squared_integral(plan, {kT3, kT4});
  Eigen::Index largest = 0, smallest = 0;
  for (Eigen::Index j = 1; j < 5; ++j) {
    if (r.peak_torque[j].magnitude > r.peak_torque[largest].magnitude) largest = j;
    if (r.peak_torque[j].magnitude < r.peak_torque[smallest].magnitude) smallest = j;
  }
  c.largest_is_T1_near_touchdown = largest == kT1 && r.peak_torque[kT1].time >= 0.9 * r.duration;
  c.T4_smallest = smallest == kT4;
  c.straight_stance_knee = r.straight_stance_knee_fraction > 0.5;
  return c;
}

SearchBounds widened(const SearchBounds& b, double scale) {
  SearchBounds w = b;
  const auto times = [scale](Range r) { return Range{r.lower * scale, r.upper * scale}; };
  w.fourier = times(b.fourier);
  w.acceleration = times(b.acceleration);
  w.terminal_rate = times(b.terminal_rate);
  const double half = std::min(70.0 * scale, 88.0) * kRadPerDeg;
  w.terminal_angle = {90 * kRadPerDeg - half, 90 * kRadPerDeg + half};
  w.duration.upper = b.duration.upper * scale;
  return w;
}

void validate(const ReproductionSettings& s) {
  require(std::isfinite(s.speed) && s.speed > 0, "speed must be a positive number (m/s)");
  require(!s.variants.empty(), "variants: name at least one problem preset");
  for (const auto* list : {&s.variants, &s.bounds_variants, &s.fixed_tf_variants,
                           &s.hip_bound_variants, &s.paper_era_variants, &s.torque_limit_variants,
                           &s.foot_height_variants, &s.contact_variants}) {
    for (const std::string& v : *list) problem_preset(v);  // throws naming the choices
  }
  require(s.starts >= 2, "starts must be at least 2 (stability compares half of them with all)");
  require(s.max_starts >= s.starts, "max-starts must be at least starts");
  require(s.max_starts <= 10000, "max-starts must be at most 10000");
  for (double scale : s.bounds_scales) {
    require(std::isfinite(scale) && scale >= 1, "bounds-scales must be numbers >= 1");
  }
  for (double tf : s.fixed_tf_values) {
    // A plan's duration lies in 0.001 .. 100 s (io/plan_file.cpp).
    require(std::isfinite(tf) && tf >= 1e-3 && tf <= 100,
            "fixed-tf-values must be in 0.001 .. 100 s");
  }
  for (double h : s.hip_bound_values) {
    require(std::isfinite(h) && h > 0 && h < 1, "hip-bound-values must be in (0, 1)");
  }
  for (double t : s.torque_limit_values) {
    require(std::isfinite(t) && t > 0, "torque-limit-values must be positive (N m/kg)");
  }
  for (double h : s.foot_height_values) {
    require(std::isfinite(h) && h > 0, "foot-height-values must be positive (m)");
  }
  for (double mu : s.friction_values) {
    require(std::isfinite(mu) && mu > 0 && mu <= 10, "friction-values must be in (0, 10]");
  }
  for (double k : s.foot_length_scales) {
    require(std::isfinite(k) && k > 0 && k <= 4, "foot-length-scales must be in (0, 4]");
  }
  for (int e : s.paper_era_evaluations) require(e > 0, "paper-era-evals must be positive");
  for (int r : s.paper_era_restarts) require(r >= 0, "paper-era-restarts must not be negative");
  for (double tf : s.paper_era_start_tf) {
    require(std::isfinite(tf) && tf > 0, "paper-era-start-tf must be positive (s)");
  }
  require(s.physical.min_hip_fraction > 0 && s.physical.min_hip_fraction < 1,
          "min-hip-fraction must be in (0, 1)");
  require(s.physical.min_step_fraction >= 0 && s.physical.min_step_fraction < 2,
          "min-step-fraction must be in [0, 2)");
}

std::string reproduction_group_name(ReproductionGroup g) {
  static constexpr Named<ReproductionGroup> kGroups[] = {
      {ReproductionGroup::variant, "variant"},
      {ReproductionGroup::bounds, "bounds"},
      {ReproductionGroup::fixed_tf, "fixed_tf"},
      {ReproductionGroup::hip_bound, "hip_bound"},
      {ReproductionGroup::paper_era, "paper_era"},
      {ReproductionGroup::torque_limit, "torque_limit"},
      {ReproductionGroup::foot_height, "foot_height"},
      {ReproductionGroup::friction, "friction"},
      {ReproductionGroup::foot_length, "foot_length"}};
  return name_of(kGroups, g);
}

std::string ReproductionRow::label() const {
  char text[128];
  if (group == ReproductionGroup::bounds) {
    std::snprintf(text, sizeof text, "%s, box x%g", variant.c_str(), bounds_scale);
  } else if (group == ReproductionGroup::fixed_tf) {
    std::snprintf(text, sizeof text, "%s, tf = %g s", variant.c_str(), start_tf);
  } else if (group == ReproductionGroup::hip_bound) {
    std::snprintf(text, sizeof text, "%s, hip >= %g leg", variant.c_str(), hip_bound);
  } else if (group == ReproductionGroup::torque_limit) {
    std::snprintf(text, sizeof text, "%s, |T| <= %g N m/kg", variant.c_str(), torque_limit);
  } else if (group == ReproductionGroup::foot_height) {
    std::snprintf(text, sizeof text, "%s, swing foot <= %g m", variant.c_str(), foot_height);
  } else if (group == ReproductionGroup::friction) {
    std::snprintf(text, sizeof text, "%s, contact, mu = %g", variant.c_str(), friction);
  } else if (group == ReproductionGroup::foot_length) {
    std::snprintf(text, sizeof text, "%s, contact, foot x%g", variant.c_str(), foot_scale);
  } else if (group == ReproductionGroup::paper_era) {
    if (restarts > 0) {
      std::snprintf(text, sizeof text, "%s, NM %d evals, %d restarts, from tf %g s",
                    variant.c_str(), max_evaluations, restarts, start_tf);
    } else {
      std::snprintf(text, sizeof text, "%s, NM %d evals from tf %g s", variant.c_str(),
                    max_evaluations, start_tf);
    }
  } else {
    return variant;
  }
  return text;
}

namespace {

// One reproduction study in progress: the rows so far, and the ways a row
// is solved (multi-start until stable, extra starts from other rows'
// optima). One member function per group of runs.
class ReproductionRunner {
 public:
  ReproductionRunner(const FiveLinkModel& model, const ReproductionSettings& s,
                     const std::function<void(const ReproductionRow&)>& progress)
      : model_(model), s_(s), progress_(progress) {
    starts_.starts = s.starts;
    starts_.spread = s.spread;
    starts_.seed = s.seed;
    starts_.threads = s.threads;
  }

  std::vector<ReproductionRow> run() && {
    run_variants();
    run_bounds();
    for (const std::string& v : s_.fixed_tf_variants) run_fixed_tf(v);
    for (const std::string& v : s_.hip_bound_variants) run_hip_bound(v);
    for (const std::string& v : s_.torque_limit_variants) run_torque_limit(v);
    for (const std::string& v : s_.foot_height_variants) run_foot_height(v);
    for (const std::string& v : s_.contact_variants) run_contact(v);
    run_paper_era();
    return std::move(rows_);
  }

 private:
  using Seed = std::pair<std::string, std::vector<double>>;

  static std::vector<double> best_x(const ReproductionRow& r) { return r.solution.search.best.x; }

  void record(ReproductionRow row) {
    rows_.push_back(std::move(row));
    if (progress_) progress_(rows_.back());
  }

  // Appends runs from `extra` starts to a row's search and takes a better
  // best; true when one of them is the new best.
  bool add_starts(const FirstStepProblem& problem, ReproductionRow& row,
                  const std::vector<std::vector<double>>& extra) const {
    if (extra.empty()) return false;
    const bool improved = merge_runs(row.solution.search,
                                     solve_multistart(problem, extra, SolverOptions{}, s_.threads));
    if (improved) row.solution.report = describe(problem, row.solution.search.best.x);
    return improved;
  }

  // Named starts (another run's optimum): added to the row's search, and the
  // row's best_from names the one that gave its best, if any did.
  void add_seeds(const FirstStepProblem& problem, ReproductionRow& row,
                 const std::vector<Seed>& seeds) const {
    std::vector<std::vector<double>> extra;
    for (const Seed& seed : seeds) extra.push_back(seed.second);
    const std::size_t before = row.solution.search.runs.size();
    if (add_starts(problem, row, extra)) {
      row.best_from = seeds[row.solution.search.best_start - before].first;
    }
  }

  // A row of `group` for preset `variant` in the box widened by `scale`;
  // `adjust` sets the row's group-specific field and its definition's
  // change. Enough starts that the best is stable: doubled until it is
  // (each start is seeded by its index, so the first n are the same in 2n).
  ReproductionRow multistart(ReproductionGroup group, const std::string& variant, double scale,
                             const std::function<void(ReproductionRow&)>& adjust) const {
    ReproductionRow row;
    row.group = group;
    row.variant = variant;
    row.bounds_scale = scale;
    row.parameters = model_.parameters();
    row.definition = problem_preset(variant);
    row.definition.speed = s_.speed;
    row.definition.bounds = widened(row.definition.bounds, scale);
    if (adjust) adjust(row);
    const FirstStepProblem problem(FiveLinkModel(row.parameters), row.definition);
    row.solution = solve_first_step(problem, SolverOptions{}, starts_);
    for (std::size_t n = row.solution.search.runs.size();
         !stable(row.solution.search) && n < static_cast<std::size_t>(s_.max_starts);
         n = row.solution.search.runs.size()) {
      const std::vector<std::vector<double>> all =
          perturbed_starts(problem, problem.nominal_start(), 2 * n, s_.spread, s_.seed);
      add_starts(problem, row, std::vector<std::vector<double>>(all.begin() + n, all.end()));
    }
    row.stable = stable(row.solution.search);
    return row;
  }

  // The variants' rows come first, in the settings' order; nullptr when `v`
  // is not among them.
  const ReproductionRow* free_row(const std::string& v) const {
    const auto at = std::find(s_.variants.begin(), s_.variants.end(), v);
    return at == s_.variants.end() ? nullptr : &rows_[at - s_.variants.begin()];
  }

  // The variants, then each re-solved from the others' optima where they
  // share a decision vector: a reading that relaxes another (touchdown-only
  // hip bound against the path bound) must do at least as well, and random
  // starts alone did not always find that basin.
  void run_variants() {
    std::vector<ReproductionRow> variants;
    std::vector<FirstStepProblem> problems;
    for (const std::string& v : s_.variants) {
      variants.push_back(multistart(ReproductionGroup::variant, v, 1.0, {}));
      problems.emplace_back(FiveLinkModel(variants.back().parameters), variants.back().definition);
    }
    for (std::size_t i = 0; i < variants.size(); ++i) {
      std::vector<Seed> seeds;
      for (std::size_t j = 0; j < variants.size(); ++j) {
        if (j == i || problems[j].variable_names() != problems[i].variable_names()) continue;
        if (!is_feasible(variants[j].solution.search.best.status)) continue;
        seeds.emplace_back(variants[j].variant, best_x(variants[j]));
      }
      add_seeds(problems[i], variants[i], seeds);
    }
    for (std::size_t i = 0; i < variants.size(); ++i) {
      record(finished(model_, problems[i], std::move(variants[i])));
    }
  }

  // Wider boxes contain the narrower: each also starts from the previous
  // box's optimum (and the variant's own, for the first box).
  void run_bounds() {
    for (const std::string& v : s_.bounds_variants) {
      std::vector<Seed> previous;
      if (const ReproductionRow* r = free_row(v)) previous.emplace_back(v, best_x(*r));
      for (double scale : s_.bounds_scales) {
        ReproductionRow row = multistart(ReproductionGroup::bounds, v, scale, {});
        const FirstStepProblem problem(FiveLinkModel(row.parameters), row.definition);
        add_seeds(problem, row, previous);
        previous = {{row.label(), best_x(row)}};
        record(finished(model_, problem, std::move(row)));
      }
    }
  }

  // A one-parameter scan of a reading: each value also starts from the
  // free optimum (carried over by variable name) and from the previous
  // value's, since random starts alone found other basins than the free
  // solve did.
  // With `both_ways`, every value also starts from every other value's
  // optimum before the rows are recorded: a scan whose constraint is not
  // active (friction) would otherwise keep a worse basin at one value.
  void scan(ReproductionGroup group, const std::string& v, const std::vector<double>& values,
            const std::function<void(ReproductionRow&, double)>& apply, bool both_ways = false) {
    // Copied out: recording rows below may move the free row.
    std::optional<FirstStepProblem> free_problem;
    std::vector<double> free_x;
    if (const ReproductionRow* free = free_row(v)) {
      free_problem.emplace(FiveLinkModel(free->parameters), free->definition);
      free_x = best_x(*free);
    }
    std::optional<Seed> previous;
    std::vector<ReproductionRow> scanned;
    for (double value : values) {
      ReproductionRow row = multistart(group, v, 1.0, [&](ReproductionRow& r) { apply(r, value); });
      const FirstStepProblem problem(FiveLinkModel(row.parameters), row.definition);
      std::vector<Seed> seeds;
      if (free_problem) seeds.emplace_back(v, carried_over(*free_problem, free_x, problem));
      if (previous) seeds.push_back(*previous);
      add_seeds(problem, row, seeds);
      previous.emplace(row.label(), best_x(row));
      scanned.push_back(std::move(row));
    }
    if (both_ways) {
      std::vector<Seed> optima;
      for (const ReproductionRow& r : scanned) optima.emplace_back(r.label(), best_x(r));
      for (std::size_t i = 0; i < scanned.size(); ++i) {
        std::vector<Seed> others;
        for (std::size_t j = 0; j < scanned.size(); ++j) {
          if (j != i) others.push_back(optima[j]);
        }
        add_seeds(FirstStepProblem(FiveLinkModel(scanned[i].parameters), scanned[i].definition),
                  scanned[i], others);
      }
    }
    for (ReproductionRow& row : scanned) {
      const FirstStepProblem problem(FiveLinkModel(row.parameters), row.definition);
      record(finished(model_, problem, std::move(row)));
    }
  }

  // What the paper's duration costs: the same problem with tf held there.
  void run_fixed_tf(const std::string& v) {
    scan(ReproductionGroup::fixed_tf, v, s_.fixed_tf_values, [](ReproductionRow& r, double tf) {
      r.start_tf = tf;
      r.definition.fixed_duration = tf;
    });
  }

  // How the hip-height bound (a judgement value) sets the step: the path
  // bound at each value.
  void run_hip_bound(const std::string& v) {
    scan(ReproductionGroup::hip_bound, v, s_.hip_bound_values, [](ReproductionRow& r, double h) {
      r.hip_bound = h;
      r.definition.hip_height_bound = HipHeightBound::path;
      r.definition.min_hip_height = h;
    });
  }

  // What the torque a body can give does to the step: one per-kg limit on
  // every joint, generous to tight (the values' order), each solved from the
  // previous limit's optimum too: a homotopy toward the tight end.
  void run_torque_limit(const std::string& v) {
    scan(ReproductionGroup::torque_limit, v, s_.torque_limit_values,
         [](ReproductionRow& r, double limit) {
           r.torque_limit = limit;
           r.definition.torque_limits = TorqueLimits{Vector5::Constant(limit), true};
         });
  }

  // The swing foot's highest point bounded (ankle and toe).
  void run_foot_height(const std::string& v) {
    scan(ReproductionGroup::foot_height, v, s_.foot_height_values,
         [](ReproductionRow& r, double h) {
           r.foot_height = h;
           r.definition.max_foot_height = h;
         });
  }

  // The stance foot on the ground: contact on, mu scanned (the model's
  // foot), then the sole's length scanned (the model's mu); each from every
  // other value's optimum too.
  void run_contact(const std::string& v) {
    scan(
        ReproductionGroup::friction, v, s_.friction_values,
        [](ReproductionRow& r, double mu) {
          r.friction = mu;
          r.parameters.mu = mu;
          r.definition.contact = ContactBounds{};
        },
        true);
    scan(
        ReproductionGroup::foot_length, v, s_.foot_length_scales,
        [](ReproductionRow& r, double k) {
          r.foot_scale = k;
          r.parameters.heel0 *= k;
          r.parameters.L0 *= k;
          r.definition.contact = ContactBounds{};
        },
        true);
  }

  // The paper's solver as it might have been run: one simplex on an exact
  // penalty from a rough start, stopped by an evaluation budget.
  void run_paper_era() {
    for (const std::string& v : s_.paper_era_variants) {
      for (int restarts : s_.paper_era_restarts) {
        for (double tf : s_.paper_era_start_tf) {
          for (int evaluations : s_.paper_era_evaluations) {
            record(paper_era_row(v, restarts, tf, evaluations));
          }
        }
      }
    }
  }

  ReproductionRow paper_era_row(const std::string& v, int restarts, double tf,
                                int evaluations) const {
    ReproductionRow row;
    row.restarts = restarts;
    row.group = ReproductionGroup::paper_era;
    row.variant = v;
    row.max_evaluations = evaluations;
    row.start_tf = tf;
    row.parameters = model_.parameters();
    row.definition = problem_preset(v);
    row.definition.speed = s_.speed;
    const FirstStepProblem problem(model_, row.definition);
    std::vector<double> start = problem.nominal_start();
    const auto& names = problem.variable_names();
    const auto at = std::find(names.begin(), names.end(), "tf");
    if (at != names.end()) start[at - names.begin()] = tf;
    SolverOptions nm;
    nm.algorithm = Algorithm::nelder_mead;
    nm.constraints = ConstraintHandling::penalty;
    nm.max_evaluations = evaluations;
    nm.restarts = restarts;
    row.solution.search = solve_multistart(problem, {start}, nm, 1);
    row.solution.report = describe(problem, row.solution.search.best.x);
    return finished(model_, problem, std::move(row));
  }

  const FiveLinkModel& model_;
  const ReproductionSettings& s_;
  const std::function<void(const ReproductionRow&)>& progress_;
  MultiStartSettings starts_;
  std::vector<ReproductionRow> rows_;
};

}  // namespace

std::vector<ReproductionRow> run_reproduction(
    const FiveLinkModel& model, const ReproductionSettings& s,
    const std::function<void(const ReproductionRow&)>& progress) {
  validate(s);
  return ReproductionRunner(model, s, progress).run();
}

bool is_physical_step(const ReproductionRow& row, const PhysicalStep& physical) {
  // The lowest hip is read on the fine grid, but a hip-height bound holds
  // at the nodes only: between them the hip dips by up to h^2/8 max|y''|
  // (0.3 mm at 2.3 m/s: h = 9 ms, |y''| ~ 30 m/s^2). 1e-3 of the leg
  // (0.93 mm) admits that dip, and no more: it is no physical difference.
  constexpr double kNodeDipAllowance = 1e-3;
  return is_feasible(row.solution.search.best.status) &&
         row.lowest_hip_fraction >= physical.min_hip_fraction - kNodeDipAllowance &&
         row.shortest_step_fraction >= physical.min_step_fraction;
}

const ReproductionRow* closest_to_paper(const std::vector<ReproductionRow>& rows,
                                        ReproductionGroup group,
                                        const std::optional<PhysicalStep>& physical) {
  const ReproductionRow* best = nullptr;
  for (const ReproductionRow& r : rows) {
    if (r.group != group || !r.stable) continue;
    if (physical && !is_physical_step(r, *physical)) continue;
    const double gap = std::abs(r.solution.report.duration - kPaperDuration);
    if (!best || gap < std::abs(best->solution.report.duration - kPaperDuration) ||
        (gap == std::abs(best->solution.report.duration - kPaperDuration) &&
         r.claims.held() > best->claims.held())) {
      best = &r;
    }
  }
  return best;
}

}  // namespace gaitlab
