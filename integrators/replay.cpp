#include "integrators/replay.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "model/kinematics.hpp"
#include "model/units.hpp"
#include "util/named_values.hpp"

namespace gaitlab {

namespace {
constexpr Named<ReplayInput> kInputs[] = {{ReplayInput::exact, "exact"},
                                          {ReplayInput::sampled, "sampled"}};

// The trapezoid rule's weights on the samples' times.
std::vector<double> trapezoid_weights(const Trajectory& samples) {
  std::vector<double> w(samples.size(), 0.0);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double h = samples[i].t - samples[i - 1].t;
    w[i - 1] += h / 2;
    w[i] += h / 2;
  }
  return w;
}

// Against the plan's own torques (on the planned model), whatever the input.
FeedbackSummary summarize_feedback(const SimulationResult& run, const TorqueInput& plan_torques) {
  FeedbackSummary f;
  const Trajectory& s = run.trajectory;
  const std::vector<double> w = trapezoid_weights(s);
  double fb = 0, plan = 0;
  for (std::size_t i = 0; i < s.size() && i < run.feedback_torque.size(); ++i) {
    fb += w[i] * run.feedback_torque[i].squaredNorm();
    plan += w[i] * plan_torques.torque(s[i].t).squaredNorm();
    f.peak_feedback = std::max(f.peak_feedback, run.feedback_torque[i].cwiseAbs().maxCoeff());
    for (std::size_t j = 0; j < 5; ++j) f.saturated_share[j] += run.saturated[i][j] ? 1.0 : 0.0;
  }
  f.torque_share = plan > 0 ? std::sqrt(fb / plan) : 0.0;
  for (double& v : f.saturated_share) v /= static_cast<double>(std::max<std::size_t>(1, s.size()));
  return f;
}

}  // namespace

ReplayInput parse_replay_input(const std::string& name) {
  return parse_named(kInputs, name, "replay input");
}
std::string replay_input_name(ReplayInput i) { return name_of(kInputs, i); }

ReplayDeviation deviation_from_plan(const FiveLinkModel& planned, const FiveLinkModel& simulated,
                                    const PlannedMotion& plan, const Trajectory& trajectory) {
  ReplayDeviation d;
  for (const TrajectorySample& s : trajectory) {
    const KinematicSample p = plan.at(s.t);
    const Landmarks xs = landmark_positions(simulated, s.q), xp = landmark_positions(planned, p.q);
    d.t.push_back(s.t);
    d.angle.push_back(s.q - p.q);
    d.hip.push_back(xs.hip - xp.hip);
    d.swing_ankle.push_back(xs.swing_ankle - xp.swing_ankle);
  }
  return d;
}

ReplayResult replay(const FiveLinkModel& model, const PlannedMotion& plan,
                    const ReplaySettings& settings) {
  const PlanTorques exact(model, plan);
  std::unique_ptr<SampledTorques> sampled;
  if (settings.input == ReplayInput::sampled) {
    sampled = std::make_unique<SampledTorques>(
        sample_torques(exact, settings.sample_rate, settings.interpolation));
  }
  const TorqueInput& input = sampled ? static_cast<const TorqueInput&>(*sampled) : exact;
  const KinematicSample start = plan.at(0.0);
  return replay(ReplayCase{model, model, input, start.q, start.qd}, plan, settings);
}

ReplayResult replay(const ReplayCase& c, const PlannedMotion& plan,
                    const ReplaySettings& settings) {
  SimulationSettings sim;
  sim.integrator = settings.integrator;
  sim.events = settings.events;
  sim.output_times = equally_spaced(0.0, plan.duration(), settings.output_points);
  sim.planned_touchdown = true;
  std::unique_ptr<FeedbackLoop> loop;
  if (settings.feedback.active()) {
    loop = std::make_unique<FeedbackLoop>(
        settings.feedback.controller_knows_simulated_model ? c.simulated : c.planned, plan, c.input,
        settings.feedback);
    sim.feedback = loop.get();
  }

  ReplayResult r;
  r.simulation = simulate(c.simulated, c.input, c.q0, c.qd0, sim);
  if (loop) r.feedback = summarize_feedback(r.simulation, PlanTorques(c.planned, plan));
  r.deviation = deviation_from_plan(c.planned, c.simulated, plan, r.simulation.trajectory);

  const ReplayDeviation& d = r.deviation;
  std::vector<double> worst(d.t.size());
  for (std::size_t i = 0; i < d.t.size(); ++i) worst[i] = d.angle[i].cwiseAbs().maxCoeff();
  if (!worst.empty()) {
    r.max_angle_deviation = *std::max_element(worst.begin(), worst.end());
    r.final_angle_deviation = worst.back();
  }
  for (std::size_t k = 0; k < kDeviationThresholdsDeg.size(); ++k) {
    const double limit = radians(kDeviationThresholdsDeg[k]);
    for (std::size_t i = 1; i < worst.size(); ++i) {
      if (worst[i] > limit) {
        // Linear between the samples on either side of the crossing.
        const double w = (limit - worst[i - 1]) / (worst[i] - worst[i - 1]);
        r.first_exceeds[k] = d.t[i - 1] + std::clamp(w, 0.0, 1.0) * (d.t[i] - d.t[i - 1]);
        break;
      }
    }
  }
  return r;
}

NumericalFloor numerical_floor(const FiveLinkModel& model, const PlannedMotion& plan,
                               const ReplaySettings& settings, double factor) {
  ReplaySettings exact = settings;
  exact.input = ReplayInput::exact;
  exact.events.stop_on.clear();
  NumericalFloor f;
  f.factor = factor;
  const ReplayResult at_settings = replay(model, plan, exact);
  exact.integrator = tightened(exact.integrator, factor);
  const ReplayResult tight = replay(model, plan, exact);
  f.final_deviation = at_settings.final_angle_deviation;
  f.max_deviation = at_settings.max_angle_deviation;
  f.tight_final_deviation = tight.final_angle_deviation;
  f.tight_max_deviation = tight.max_angle_deviation;
  return f;
}

double angle_difference(const ReplayResult& run, const ReplayResult& other) {
  const Trajectory& a = run.simulation.trajectory;
  const Trajectory& b = other.simulation.trajectory;
  double worst = 0;
  // Output samples share their times; a stopping event's extra sample is
  // compared only where both have it at the same time.
  for (std::size_t i = 0; i < std::min(a.size(), b.size()) && a[i].t == b[i].t; ++i) {
    worst = std::max(worst, (a[i].q - b[i].q).cwiseAbs().maxCoeff());
  }
  return worst;
}

}  // namespace gaitlab
