// The linear theory of a direct arm of a study (docs/sensitivity.md): every
// perturbation the arm applies, taken to first order along its unperturbed
// run, as a Gaussian on the joint angles' deviation from the plan,
//   dq(t) = mu(t) + level * L(t) z,   z ~ N(0, I),
// with mu the unperturbed run's own deviation (the sampled input's and the
// integrator's, measured by a replay at the study's settings) and
// P = L L' the sum of
//   initial state:  Phi P0 Phi'                  (CVODES, integrators/sensitivity)
//   model error:    S_model Sigma_p S_model'     (each parameter p (1 + m e))
//   torque bias:    S_bias diag(b s_j)^2 S_bias'
//   torque gain:    S_gain diag(g)^2 S_gain'
//   torque noise:   sum_k G_k diag(c s_j)^2 G_k', G_k the response to a unit
//                   noise on torque sample k through the study's interpolation
//                   (and its low-pass, when band-limited), propagated on a
//                   fine grid by the interval transition matrices.
// The deviation the studies report, max_j |dq_j| in deg, is then predicted by
// drawing z at each time: its median and 5-95 % band over time, and from
// them its first passage of 1 deg.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "experiments/trial.hpp"
#include "integrators/sensitivity.hpp"

namespace gaitlab {

// The covariance of each component, to report which one matters.
enum class LinearComponent { initial_state, model, bias, gain, noise };
inline constexpr int kLinearComponents = 5;
const char* linear_component_name(LinearComponent c);

struct LinearResponse {
  std::vector<double> t;            // the replay's output times
  std::vector<Vector5> mean;        // rad: the unperturbed run's deviation from the plan
  std::vector<Matrix5> covariance;  // rad^2, at level 1, all components
  std::vector<std::array<double, kLinearComponents>> component_rms;  // rad, sqrt(trace) each
  double seconds = 0;
};

// Throws std::invalid_argument for an inverse arm.
LinearResponse linear_response(const StudyContext& context, std::size_t arm,
                               const LinearSettings& settings = {});

struct DeviationPrediction {
  double level = 0;
  std::vector<double> t;
  std::vector<double> median, p05, p95;  // deg, of max_j |dq_j| at each time
  // First passage of 1 deg, from the marginals: the largest share of draws
  // at or above 1 deg at one time, and the first time the median reaches it
  // (empty if it never does). For deviations that grow monotonically, as
  // they do here after the first tens of ms, these are the passage
  // probability and the median passage time; otherwise the share is a lower
  // bound. (Drawing paths would need the covariance across times; one z
  // through per-time factors L(t) is not a path: docs/sensitivity.md.)
  double rate_exceeds_1deg = 0;
  std::optional<double> median_time_to_1deg;
};
DeviationPrediction predict_deviation(const LinearResponse& response, double level,
                                      const LinearSettings& settings = {});

// One direct arm's linear theory: its response and a prediction per level.
struct ArmPrediction {
  std::string arm;
  LinearResponse response;
  std::vector<DeviationPrediction> levels;
};
// Each direct arm of the context's study, at each of its levels.
std::vector<ArmPrediction> predict_direct_arms(const StudyContext& context,
                                               const LinearSettings& settings);

}  // namespace gaitlab
