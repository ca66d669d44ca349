#include "experiments/sensitivity_report.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <memory>

#include "model/units.hpp"

namespace gaitlab {
namespace {

ParameterEffect effect(const SensitivityParameter& p, const Eigen::VectorXd& column, double t,
                       const std::string& at, const Vector5& torque_rms) {
  ParameterEffect e;
  e.parameter = p.name;
  e.at = at;
  e.t = t;
  // 1 % of a relative change is 0.01; of a bias, 1 % of the joint's RMS torque.
  const double percent =
      p.kind == SensitivityParameter::Kind::torque_bias ? 0.01 * torque_rms[p.joint] : 0.01;
  e.deg_per_percent = column.head<5>() * percent * kDegPerRad;
  e.largest = e.deg_per_percent.cwiseAbs().maxCoeff(&e.joint);
  return e;
}

}  // namespace

SensitivityReport sensitivity_report(const FiveLinkModel& model, const PlannedMotion& plan,
                                     const ReplaySettings& settings, const LinearSettings& linear) {
  SensitivityReport r;
  const PlanTorques exact(model, plan);
  std::unique_ptr<SampledTorques> sampled;
  if (settings.input == ReplayInput::sampled) {
    sampled = std::make_unique<SampledTorques>(
        sample_torques(exact, settings.sample_rate, settings.interpolation));
  }
  const TorqueInput& input = sampled ? static_cast<const TorqueInput&>(*sampled) : exact;
  const KinematicSample start = plan.at(0.0);
  r.replay = replay(ReplayCase{model, model, input, start.q, start.qd}, plan, settings);
  const Trajectory& run = r.replay.simulation.trajectory;
  for (const TrajectorySample& s : run) r.torque_rms += s.torque.cwiseAbs2();
  r.torque_rms = (r.torque_rms / static_cast<double>(run.size())).cwiseSqrt();

  // The output times and every event inside them.
  std::vector<double> times = r.replay.deviation.t;
  for (const Event& e : r.replay.simulation.events) {
    if (e.t > times.front() && e.t <= times.back()) times.push_back(e.t);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  SensitivitySettings ss;
  ss.integrator = linear.integrator;
  ss.output_times = times;
  r.run = forward_sensitivities(model, input, start.q, start.qd, ss);

  for (std::size_t i = 0; i < r.run.t.size(); ++i) {
    const Eigen::JacobiSVD<StateMatrix> svd(r.run.phi[i], Eigen::ComputeFullV);
    std::array<double, 10> s{};
    for (Eigen::Index k = 0; k < 10; ++k) s[static_cast<std::size_t>(k)] = svd.singularValues()[k];
    r.singular_values.push_back(s);
    r.ftle.push_back(r.run.t[i] > 0 ? std::log(s[0]) / r.run.t[i] : 0.0);
    if (i + 1 == r.run.t.size()) {
      r.amplified_direction = svd.matrixV().col(0);
      // A sign that reads: the largest component positive.
      Eigen::Index big = 0;
      r.amplified_direction.cwiseAbs().maxCoeff(&big);
      if (r.amplified_direction[big] < 0) r.amplified_direction = -r.amplified_direction;
    }
  }
  const auto effects_at = [&](std::size_t i, const std::string& at) {
    std::vector<ParameterEffect> out;
    for (std::size_t k = 0; k < r.run.parameters.size(); ++k) {
      out.push_back(effect(r.run.parameters[k], r.run.dxdp[i].col(static_cast<Eigen::Index>(k)),
                           r.run.t[i], at, r.torque_rms));
    }
    std::stable_sort(
        out.begin(), out.end(),
        [](const ParameterEffect& a, const ParameterEffect& b) { return a.largest > b.largest; });
    return out;
  };
  r.effects = effects_at(r.run.t.size() - 1, "end");
  for (const Event& e : r.replay.simulation.events) {
    const auto it = std::lower_bound(r.run.t.begin(), r.run.t.end(), e.t);
    if (it == r.run.t.end() || *it != e.t) continue;
    const auto at = effects_at(static_cast<std::size_t>(it - r.run.t.begin()), event_name(e.kind));
    r.effects.insert(r.effects.end(), at.begin(), at.end());
  }
  return r;
}

}  // namespace gaitlab
