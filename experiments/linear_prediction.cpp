#include "experiments/linear_prediction.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>

#include "integrators/linear_propagation.hpp"
#include "integrators/replay.hpp"
#include "model/dynamics.hpp"
#include "model/units.hpp"
#include "signal/butterworth.hpp"
#include "signal/noise.hpp"
#include "trajectory/trajectory.hpp"

namespace gaitlab {
namespace {

using InputMatrix = Eigen::Matrix<double, 10, 5>;

// B = df/dT: the accelerations' response to each joint torque at q.
InputMatrix input_matrix(const FiveLinkModel& model, const Vector5& q) {
  const Eigen::LLT<Matrix5> M(mass_matrix(model, q));
  InputMatrix B = InputMatrix::Zero();
  for (Eigen::Index j = 0; j < 5; ++j) {
    B.block<5, 1>(5, j) = M.solve(generalized_forces(Vector5::Unit(j)));
  }
  return B;
}

// The sorted union of two increasing lists (equal times once).
std::vector<double> merged(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> out;
  std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::size_t index_of(const std::vector<double>& sorted, double t) {
  return static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), t) -
                                  sorted.begin());
}

// The angle block of the torque-noise covariance at each fine grid time
// (integrators/linear_propagation.hpp), on the states the sensitivity run
// recorded at the half grid.
std::vector<Matrix5> noise_covariance(const FiveLinkModel& model, const TorqueInput& input,
                                      const SensitivityResult& run, const std::vector<double>& half,
                                      const std::vector<double>& fine,
                                      const Eigen::MatrixXd& response, const Vector5& sigma) {
  std::vector<std::size_t> at(half.size());
  for (std::size_t i = 0; i < half.size(); ++i) at[i] = index_of(run.t, half[i]);
  return propagate_sampled_noise<10, 5, 5>(
      fine,
      [&](std::size_t i) { return walker_jacobian(model, input, run.t[at[i]], run.x[at[i]]); },
      [&](std::size_t i) { return input_matrix(model, run.x[at[i]].head<5>()); }, response, sigma);
}

// c_k(t) at each interval's midpoint: the study's interpolation of a unit
// sample k (through its low-pass and scaling when band-limited).
Eigen::MatrixXd sample_responses(const StudyDefinition& study, const DirectPerturbation& p,
                                 const std::vector<double>& times,
                                 const std::vector<double>& fine) {
  const std::size_t K = times.size(), N = fine.size() - 1;
  Eigen::MatrixXd C(static_cast<Eigen::Index>(K), static_cast<Eigen::Index>(N));
  for (std::size_t k = 0; k < K; ++k) {
    std::vector<Vector5> unit(K, Vector5::Zero());
    unit[k].setOnes();
    const SampledTorques basis(times, std::move(unit), study.replay.interpolation);
    for (std::size_t m = 0; m < N; ++m) {
      C(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(m)) =
          basis.torque(0.5 * (fine[m] + fine[m + 1]))[0];
    }
  }
  if (p.torque_cutoff <= 0) return C;
  // Band-limited: the samples are scale * lowpass(z); z_l's response is
  // sum_k F(k, l) c_k with F's columns the filtered unit impulses.
  const double scale = 1 / band_limited_rms_gain(p.torque_cutoff, study.sample_rate);
  Eigen::MatrixXd F(static_cast<Eigen::Index>(K), static_cast<Eigen::Index>(K));
  for (std::size_t l = 0; l < K; ++l) {
    std::vector<double> impulse(K, 0.0);
    impulse[l] = 1.0;
    const std::vector<double> filtered =
        zero_lag_lowpass(impulse, p.torque_cutoff, study.sample_rate);
    for (std::size_t k = 0; k < K; ++k) {
      F(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(l)) = scale * filtered[k];
    }
  }
  return F.transpose() * C;
}

// Only the parameters the arm perturbs: each sensitivity costs CVODES about
// as much as a state (noise and initial error need Phi alone).
std::vector<SensitivityParameter> parameters_of(const DirectPerturbation& p) {
  std::vector<SensitivityParameter> out;
  for (SensitivityParameter& sp : sensitivity_parameters()) {
    const bool wanted = (sp.kind == SensitivityParameter::Kind::model && p.model_error > 0) ||
                        (sp.kind == SensitivityParameter::Kind::torque_bias && p.torque_bias > 0) ||
                        (sp.kind == SensitivityParameter::Kind::torque_gain && p.torque_gain > 0);
    if (wanted) out.push_back(std::move(sp));
  }
  return out;
}

// The q-quantile of v, linear between order statistics (as a full sort
// would give it), by selection: v is reordered.
double quantile(std::vector<double>& v, double q) {
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::ptrdiff_t>(std::floor(at));
  std::nth_element(v.begin(), v.begin() + lo, v.end());
  const double below = v[static_cast<std::size_t>(lo)];
  if (lo + 1 >= static_cast<std::ptrdiff_t>(v.size())) return below;
  const double above = *std::min_element(v.begin() + lo + 1, v.end());
  return below + (at - static_cast<double>(lo)) * (above - below);
}

}  // namespace

const char* linear_component_name(LinearComponent c) {
  switch (c) {
    case LinearComponent::initial_state:
      return "initial_state";
    case LinearComponent::model:
      return "model";
    case LinearComponent::bias:
      return "bias";
    case LinearComponent::gain:
      return "gain";
    case LinearComponent::noise:
      return "noise";
  }
  return "?";
}

LinearResponse linear_response(const StudyContext& context, std::size_t arm_index,
                               const LinearSettings& settings) {
  const auto began = std::chrono::steady_clock::now();
  const StudyDefinition& study = context.study();
  const StudyArm& arm = study.arms.at(arm_index);
  if (arm.side != StudySide::direct) {
    throw std::invalid_argument("linear: arm." + arm.name + " is on the inverse side");
  }
  const DirectPerturbation& p = arm.direct;
  const FiveLinkModel& model = context.model();
  const PlannedMotion& plan = context.plan();
  const PlanTorques exact(model, plan);
  std::unique_ptr<SampledTorques> sampled;
  if (study.replay.input == ReplayInput::sampled) {
    sampled = std::make_unique<SampledTorques>(context.torque_times(), context.torque_samples(),
                                               study.replay.interpolation);
  }
  const TorqueInput& input = sampled ? static_cast<const TorqueInput&>(*sampled) : exact;
  const KinematicSample start = plan.at(0.0);

  // mu: the unperturbed run at the study's own settings (its floor).
  const ReplayResult unperturbed =
      replay(ReplayCase{model, model, input, start.q, start.qd}, plan, study.replay);
  LinearResponse out;
  out.t = unperturbed.deviation.t;
  out.mean = unperturbed.deviation.angle;
  const double end = out.t.back();

  const bool noise = p.torque_noise > 0;
  std::vector<double> fine, half;
  if (noise) {
    const auto intervals =
        static_cast<std::size_t>(std::ceil(end * study.sample_rate * settings.substeps - 1e-9));
    for (std::size_t m = 0; m <= intervals; ++m) fine.push_back(end * m / intervals);
    for (std::size_t m = 0; m <= 2 * intervals; ++m) half.push_back(end * m / (2 * intervals));
  }
  SensitivitySettings ss;
  ss.integrator = settings.integrator;
  ss.output_times = merged(out.t, half);
  const SensitivityResult run =
      forward_sensitivities(model, input, start.q, start.qd, ss, parameters_of(p));

  const Vector5 scale = p.torque_absolute ? Vector5::Ones() : context.torque_rms();
  std::vector<Matrix5> noise_p;
  if (noise) {
    noise_p = noise_covariance(model, input, run, half, fine,
                               sample_responses(study, p, context.torque_times(), fine),
                               p.torque_noise * scale);
  }
  const double model_variance =
      p.model_uniform ? p.model_error * p.model_error / 3 : p.model_error * p.model_error;
  for (double t : out.t) {
    const std::size_t i = index_of(run.t, t);
    const StateMatrix& phi = run.phi[i];
    const Eigen::MatrixXd& S = run.dxdp[i];
    std::array<Matrix5, kLinearComponents> c;
    for (Matrix5& m : c) m.setZero();
    Eigen::Matrix<double, 10, 1> initial;
    initial << Vector5::Constant(p.initial_angle * p.initial_angle),
        Vector5::Constant(p.initial_rate * p.initial_rate);
    c[0] = (phi * initial.asDiagonal() * phi.transpose()).topLeftCorner<5, 5>();
    for (std::size_t k = 0; k < run.parameters.size(); ++k) {
      const SensitivityParameter& sp = run.parameters[k];
      const Vector5 s = S.col(static_cast<Eigen::Index>(k)).head<5>();
      switch (sp.kind) {
        case SensitivityParameter::Kind::model:
          c[1] += model_variance * s * s.transpose();
          break;
        case SensitivityParameter::Kind::torque_bias: {
          const double b = p.torque_bias * scale[sp.joint];
          c[2] += b * b * s * s.transpose();
          break;
        }
        case SensitivityParameter::Kind::torque_gain:
          c[3] += p.torque_gain * p.torque_gain * s * s.transpose();
          break;
      }
    }
    if (noise) {
      // Linear in time between the fine grid's points.
      const auto it = std::upper_bound(fine.begin(), fine.end(), t);
      const std::size_t hi = std::min<std::size_t>(it - fine.begin(), fine.size() - 1);
      const std::size_t lo = hi == 0 ? 0 : hi - 1;
      const double w = hi == lo ? 0 : (t - fine[lo]) / (fine[hi] - fine[lo]);
      c[4] = (1 - w) * noise_p[lo] + w * noise_p[hi];
    }
    Matrix5 total = Matrix5::Zero();
    std::array<double, kLinearComponents> rms{};
    for (int k = 0; k < kLinearComponents; ++k) {
      total += c[static_cast<std::size_t>(k)];
      rms[static_cast<std::size_t>(k)] =
          std::sqrt(std::max(0.0, c[static_cast<std::size_t>(k)].trace()));
    }
    out.covariance.push_back(total);
    out.component_rms.push_back(rms);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return out;
}

DeviationPrediction predict_deviation(const LinearResponse& response, double level,
                                      const LinearSettings& settings) {
  DeviationPrediction out;
  out.level = level;
  out.t = response.t;
  const auto draws = static_cast<std::size_t>(std::max(1, settings.draws));
  std::mt19937_64 rng(settings.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Vector5> z(draws);
  for (Vector5& v : z) {
    for (Eigen::Index j = 0; j < 5; ++j) v[j] = normal(rng);
  }
  std::vector<double> d(draws);
  for (std::size_t i = 0; i < response.t.size(); ++i) {
    // L = V sqrt(max(lambda, 0)): P is positive semidefinite up to rounding.
    // Only the marginal at each time is drawn (no path through time).
    const Eigen::SelfAdjointEigenSolver<Matrix5> eigen(response.covariance[i]);
    const Matrix5 L =
        eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
    std::size_t above = 0;
    for (std::size_t n = 0; n < draws; ++n) {
      d[n] = (response.mean[i] + level * (L * z[n])).cwiseAbs().maxCoeff() * kDegPerRad;
      if (d[n] >= 1.0) ++above;
    }
    out.rate_exceeds_1deg =
        std::max(out.rate_exceeds_1deg, static_cast<double>(above) / static_cast<double>(draws));
    out.median.push_back(quantile(d, 0.5));
    out.p05.push_back(quantile(d, 0.05));
    out.p95.push_back(quantile(d, 0.95));
    // The median's first crossing, linear between this output time and the last.
    if (!out.median_time_to_1deg && out.median.back() >= 1.0) {
      const double m0 = i == 0 ? 0.0 : out.median[i - 1], m1 = out.median.back();
      out.median_time_to_1deg =
          i == 0 ? response.t[0]
                 : response.t[i - 1] + (1.0 - m0) / (m1 - m0) * (response.t[i] - response.t[i - 1]);
    }
  }
  return out;
}

std::vector<ArmPrediction> predict_direct_arms(const StudyContext& context,
                                               const LinearSettings& settings) {
  const StudyDefinition& study = context.study();
  std::vector<ArmPrediction> predictions;
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    if (study.arms[a].side != StudySide::direct) continue;
    ArmPrediction p{study.arms[a].name, linear_response(context, a, settings), {}};
    for (double level : study.levels)
      p.levels.push_back(predict_deviation(p.response, level, settings));
    predictions.push_back(std::move(p));
  }
  return predictions;
}

}  // namespace gaitlab
