// The reproduction study (docs/reproduction.md): the paper's 2.3 m/s case
// solved under every named reading of its problem, with the search box
// widened, and by Nelder-Mead runs as the paper's own might have been made,
// each compared with what the paper reports (tf = 0.61 s and four claims).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "experiments/first_step_analysis.hpp"
#include "optim/first_step_solution.hpp"

namespace gaitlab {

inline constexpr double kPaperDuration = 0.61;  // s, the paper's tf at 2.3 m/s

// The paper's four claims about its 2.3 m/s first step (spec: "Paper's
// result"), as tested on a plan's first step.
struct PaperClaims {
  // "Stance torques larger than swing torques": int (T1^2 + T2^2 + T6^2) dt
  // exceeds int (T3^2 + T4^2) dt (the cost's own measure of size).
  bool stance_exceeds_swing = false;
  // "Largest |T| is T1 near t = tf": T1 has the largest peak, at t >= 0.9 tf.
  bool largest_is_T1_near_touchdown = false;
  bool T4_smallest = false;  // T4 has the smallest peak
  // "th1 ~ th2 for more than half the step": |th2 - th1| < 1 deg on > 50 % of it.
  bool straight_stance_knee = false;
  int held() const {
    return stance_exceeds_swing + largest_is_T1_near_touchdown + T4_smallest + straight_stance_knee;
  }
};

// `plan`: the first step on a fine grid with its torques.
PaperClaims paper_claims(const Trajectory& plan, const FirstStepReport& report);

// The box widened by `scale`: Fourier coefficients, accelerations and
// terminal rates times scale; terminal angles 90 +- min(70 scale, 88) deg;
// the upper bound on each step's duration times scale.
SearchBounds widened(const SearchBounds& bounds, double scale);

// What counts as a physical step (docs/reproduction.md): the hip stays above
// min_hip_fraction of the leg (L1 + L2) throughout, and every step puts the
// swing foot at least min_step_fraction of the leg ahead of the stance foot
// (a hip bound alone admits "steps" that land the foot beside the other).
struct PhysicalStep {
  double min_hip_fraction = 0.85;
  double min_step_fraction = 0.25;
};

struct ReproductionSettings {
  double speed = 2.3;                 // m/s
  std::vector<std::string> variants;  // problem presets
  int starts = 24;                    // per solve, doubled until stable (ReproductionRow::stable)
  int max_starts = 192;               // the doubling's limit
  double spread = 0.1;
  std::uint64_t seed = 1;
  unsigned threads = 0;
  std::vector<std::string> bounds_variants;  // presets re-solved in wider boxes
  std::vector<double> bounds_scales;
  std::vector<std::string> fixed_tf_variants;      // presets re-solved with tf held fixed
  std::vector<double> fixed_tf_values;             // s
  std::vector<std::string> hip_bound_variants;     // presets re-solved with the hip bounded
  std::vector<double> hip_bound_values;            // the path bound, fractions of L1 + L2
  std::vector<std::string> torque_limit_variants;  // presets re-solved with |T_j| bounded
  std::vector<double> torque_limit_values;         // N m/kg, one limit for every joint
  std::vector<std::string> foot_height_variants;   // presets re-solved with the swing foot bounded
  std::vector<double> foot_height_values;          // m, the swing ankle's and toe's highest
  // The stance foot on the ground (docs/reproduction.md, "Ground contact"):
  // presets re-solved with contact on, at each friction coefficient (the
  // model's foot), and at each length of the stance foot's sole (heel0 and
  // L0 times the factor, the model's mu).
  std::vector<std::string> contact_variants;
  std::vector<double> friction_values;          // mu
  std::vector<double> foot_length_scales;       // times the model's heel0 and L0
  std::vector<std::string> paper_era_variants;  // presets run as the paper might have
  std::vector<int> paper_era_evaluations;       // Nelder-Mead evaluation limits
  std::vector<double> paper_era_start_tf;       // s, the start's duration
  std::vector<int> paper_era_restarts{0};       // simplex restarts within the budget
  PhysicalStep physical;
};

// Throws std::invalid_argument naming the setting (an unknown preset, an
// empty list, a scale below 1, ...).
void validate(const ReproductionSettings& settings);

// The study's groups of runs, each run by one function of run_reproduction.
enum class ReproductionGroup {
  variant,       // each reading as it is
  bounds,        // in a widened box
  fixed_tf,      // with tf held at each of fixed_tf_values
  hip_bound,     // with the hip's path bound at each of hip_bound_values
  paper_era,     // one early-stopped Nelder-Mead simplex
  torque_limit,  // with |T_j| <= each of torque_limit_values per kg, every joint
  foot_height,   // with the swing foot no higher than each of foot_height_values
  friction,      // contact on, mu at each of friction_values
  foot_length,   // contact on, the stance foot's sole scaled by each of foot_length_scales
};
std::string reproduction_group_name(ReproductionGroup g);  // "variant", ..., "paper_era"

struct ReproductionRow {
  ReproductionGroup group = ReproductionGroup::variant;
  std::string variant;  // the preset
  double bounds_scale = 1;
  int max_evaluations = 0;  // paper_era: the Nelder-Mead limit
  int restarts = 0;         // paper_era: its restarts
  double start_tf = 0;      // paper_era: the start's tf; fixed_tf: the fixed tf, s
  double hip_bound = 0;     // hip_bound: the path bound on the hip, of L1 + L2
  double torque_limit = 0;  // torque_limit: N m/kg, every joint
  double foot_height = 0;   // foot_height: m
  double friction = 0;      // friction: mu
  double foot_scale = 0;    // foot_length: the sole's factor
  // The model the row solves: the study's, with the friction and foot
  // scans' changes.
  ModelParameters parameters;
  FirstStepDefinition definition;
  FirstStepSolution solution;
  // Multi-start solves: the best of the first half of the starts is the best
  // of all of them (feasible, J within 1e-6 relative): doubling the starts
  // did not move it. Solves double their starts until stable or max_starts.
  bool stable = false;
  // Empty when the best came from a random start; else the run whose optimum
  // started it ("hip_height_path", "spec, box x2").
  std::string best_from;
  PaperClaims claims;
  double lowest_hip = 0;              // m, over every step
  double lowest_hip_fraction = 0;     // the same, of L1 + L2
  double shortest_step_fraction = 0;  // the shortest step's length, of L1 + L2
  FirstStepAnalysis analysis;         // plausibility; a continuation's steady step
  // With a periodic continuation: the largest Floquet multiplier's modulus
  // of its steady step (integrators/sensitivity.hpp).
  std::optional<double> largest_floquet;
  // "spec", "spec, box x4", "spec, tf = 0.61 s", "spec, NM 5000 evals from tf 0.6 s",
  // "spec, NM 5000 evals, 20 restarts, from tf 0.6 s"
  std::string label() const;
};

// Solves every run in order (the variants, the bounds study, the fixed-tf
// runs, the hip-bound scan, the torque-limit and foot-height scans, the
// paper-era runs), calling `progress` after each.
std::vector<ReproductionRow> run_reproduction(
    const FiveLinkModel& model, const ReproductionSettings& settings,
    const std::function<void(const ReproductionRow&)>& progress = {});

// The feasible, stable row of `group` whose tf is nearest the paper's,
// optionally only among physical steps; nullptr when none qualifies.
const ReproductionRow* closest_to_paper(const std::vector<ReproductionRow>& rows,
                                        ReproductionGroup group,
                                        const std::optional<PhysicalStep>& physical);

// Whether the row's optimum is feasible and a physical step.
bool is_physical_step(const ReproductionRow& row, const PhysicalStep& physical);

}  // namespace gaitlab
