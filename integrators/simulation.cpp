#include "integrators/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>

#include "integrators/deviation_ode.hpp"
#include "model/dynamics.hpp"
#include "util/format_double.hpp"
#include "util/named_values.hpp"

namespace gaitlab {
namespace {

// More crossings than this means the state chatters on a threshold; the run
// keeps going but stops recording them.
constexpr std::size_t kMaxEvents = 1000;

}  // namespace

std::string simulation_status_name(SimulationStatus s) {
  static constexpr Named<SimulationStatus> kStatuses[] = {
      {SimulationStatus::completed, "completed"},
      {SimulationStatus::stopped_by_event, "stopped_by_event"},
      {SimulationStatus::integrator_failure, "integrator_failure"},
      {SimulationStatus::diverged, "diverged"}};
  return name_of(kStatuses, s);
}

std::vector<double> equally_spaced(double t0, double t1, int n) {
  if (n < 2) throw std::invalid_argument("need at least 2 output times");
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = i == n - 1 ? t1 : t0 + (t1 - t0) * i / (n - 1);
  return t;
}

namespace {

// Output times must increase and lie within the input's span (1e-12 s of
// slack for times computed from a rate).
void check_output_times(const std::vector<double>& times, const TorqueInput& input) {
  if (times.size() < 2) throw std::invalid_argument("a simulation needs at least 2 output times");
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) throw std::invalid_argument("output times must increase");
  }
  const double slack = 1e-12 * std::max(1.0, std::abs(input.end_time()));
  if (times.front() < input.start_time() - slack || times.back() > input.end_time() + slack) {
    throw std::invalid_argument("output times [" + std::to_string(times.front()) + ", " +
                                std::to_string(times.back()) + "] s leave the torque input's [" +
                                std::to_string(input.start_time()) + ", " +
                                std::to_string(input.end_time()) + "] s");
  }
}

// One run: the integrator stepped one internal step at a time, the outputs
// each step passes taken from its interpolant (what a normal-mode return
// per output would do, without the returns), and the roots turned into
// events.
class Run {
 public:
  Run(const FiveLinkModel& model, const TorqueInput& input, const Vector5& q0, const Vector5& qd0,
      const SimulationSettings& settings)
      : model_(model),
        input_(input),
        settings_(settings),
        times_(settings.output_times),
        ode_(model, input, settings.events, settings.feedback) {
    y_ << q0, qd0;
    IntegratorSettings integrator = settings.integrator;
    if (FeedbackLoop* loop = settings.feedback) {
      integrator = loop_integrator(integrator, loop->settings());
      const double delay = loop->settings().delay;
      if (delay > 0) {
        integrator.max_step =
            integrator.max_step > 0 ? std::min(integrator.max_step, delay) : delay;
      }
      if (delay > 0) {
        accept(times_.front(), y_, false);
        // The delayed state switches from the start to the history at t0 +
        // d, so the solution's derivatives jump there (the rates' second
        // at t0 + d, the third at t0 + 2d, ...): the integrator stops at
        // each, and the history's interpolant never spans one. Past 5d the
        // jump is in the sixth derivative, which its error already holds.
        for (int k = 1; k <= 5; ++k) {
          const double t = times_.front() + k * delay;
          if (t < times_.back() - 1e-9) breaks_.push_back(t);
        }
      }
      if (settings.deviation_coordinates) deviation_.emplace(ode_, *loop);
    }
    Eigen::Matrix<double, 10, 1> start = y_;
    if (deviation_) deviation_->to_deviation(times_.front(), y_.data(), start.data());
    integrator_ =
        make_integrator(deviation_ ? static_cast<OdeSystem&>(*deviation_) : ode_, times_.front(),
                        std::span<const double>(start.data(), 10), integrator);
    integrator_->set_stop_time(breaks_.empty() ? times_.back() : breaks_.front());
    result_.trajectory.reserve(times_.size() + 1);
  }

  SimulationResult run() && {
    if (!record(times_.front())) {
      throw std::invalid_argument(
          "the accelerations at the start (t = " + std::to_string(times_.front()) +
          " s) are not finite: the model's parameters or the torques are out of range");
    }
    using Kind = OdeIntegrator::Step::Kind;
    while (next_ < times_.size() && !diverged()) {
      OdeIntegrator::Step step = integrator_->step(times_.back());
      const bool at_break = step.kind == Kind::reached && next_break_ < breaks_.size();
      if (at_break) {
        step.kind = Kind::stepped;
        ++next_break_;
        integrator_->set_stop_time(next_break_ < breaks_.size() ? breaks_[next_break_]
                                                                : times_.back());
      }
      // Only a delayed loop reads the history.
      if (delayed() && step.kind != Kind::failure) accept_step(step.t, at_break);
      limit_work(step);
      if (step.kind != Kind::failure) record_outputs_passed(step);
      if (diverged()) break;
      if (step.kind == Kind::failure) {
        fail(step);
        break;
      }
      if (step.kind == Kind::root && record_events(step)) break;
    }
    if (result_.status == SimulationStatus::completed && settings_.planned_touchdown) {
      const TrajectorySample& last = result_.trajectory.back();
      result_.events.push_back({EventKind::touchdown, times_.back(), last.q, last.qd});
    }
    result_.stats = integrator_->stats();
    return std::move(result_);
  }

 private:
  // Appends the sample at t, or, when its state, torques or accelerations
  // are not finite, ends the run as diverged (the trajectory keeps the last
  // finite sample) and returns false.
  bool record(double t) {
    if (diverged()) return false;
    const Vector5 q = y_.head<5>(), qd = y_.tail<5>();
    const LinkTrig trig = link_trig(q);
    Vector5 T;
    AppliedTorque applied;
    if (settings_.feedback) {
      applied = settings_.feedback->torque(t, y_.data(), &trig);
      T = applied.total;
    } else {
      T = input_.torque(t);
    }
    const Vector5 qdd = forward_dynamics(model_, trig, qd, T);
    if (!(q.allFinite() && qd.allFinite() && T.allFinite() && qdd.allFinite())) {
      if (result_.trajectory.empty()) return false;
      result_.status = SimulationStatus::diverged;
      result_.message = "the state left the doubles (inf or NaN) after t = " +
                        format_double(result_.trajectory.back().t) +
                        " s, where the trajectory ends (its last finite sample)";
      return false;
    }
    result_.trajectory.push_back({{t, q, qd, qdd}, T});
    if (settings_.feedback) {
      result_.feedback_torque.push_back(applied.feedback);
      result_.saturated.push_back(applied.saturated);
    }
    return true;
  }

  // Tells the loop an accepted state (its derivative from the right-hand side).
  void accept(double t, const Eigen::Matrix<double, 10, 1>& y, bool at_break) {
    Eigen::Matrix<double, 10, 1> ydot;
    ode_.rhs(t, y.data(), ydot.data());
    settings_.feedback->accept(t, y.data(), ydot.data(), at_break);
    last_accepted_ = t;
  }

  bool delayed() const { return settings_.feedback && settings_.feedback->settings().delay > 0; }

  // The step that just ended at t: its end state joins the loop's history
  // (the loop interpolates between step ends, feedback.cpp). The method's
  // dense output would cost ARKODE two right-hand sides per call.
  void accept_step(double t, bool at_break) {
    settings_.feedback->forget_before(last_accepted_);
    Eigen::Matrix<double, 10, 1> y;
    state_now(y);
    accept(t, y, at_break);
  }

  bool diverged() const { return result_.status == SimulationStatus::diverged; }

  // The integrator's state (into y_, or y), and its interpolant at t, as x = (q, qd).
  void load_state() { state_now(y_); }
  void state_now(Eigen::Matrix<double, 10, 1>& y) const {
    const std::span<const double> s = integrator_->state();
    std::copy(s.begin(), s.end(), y.data());
    if (deviation_) deviation_->to_state(integrator_->time(), y.data(), y.data());
  }
  void interpolate(double t, Eigen::Matrix<double, 10, 1>& y) const {
    integrator_->interpolate(t, std::span<double>(y.data(), 10));
    if (deviation_) deviation_->to_state(t, y.data(), y.data());
  }

  // The normal mode's step limit between two outputs, kept by hand in
  // one-step mode, with its name.
  void limit_work(OdeIntegrator::Step& step) {
    using Kind = OdeIntegrator::Step::Kind;
    if (step.kind != Kind::failure && ++steps_toward_next_ > settings_.integrator.max_steps &&
        times_[next_] > step.t) {
      step.kind = Kind::failure;
      step.failure =
          "CV_TOO_MUCH_WORK: " + std::to_string(settings_.integrator.max_steps) +
          " steps (max-steps) without reaching the output at t = " + std::to_string(times_[next_]) +
          " s";
    }
  }

  void record_outputs_passed(const OdeIntegrator::Step& step) {
    using Kind = OdeIntegrator::Step::Kind;
    const double reached = step.kind == Kind::reached ? times_.back() : step.t;
    for (; next_ < times_.size() && times_[next_] <= reached; ++next_) {
      if (next_ == times_.size() - 1 && step.kind == Kind::reached) {
        load_state();  // exactly at the stop time
      } else {
        interpolate(times_[next_], y_);
      }
      record(times_[next_]);
      steps_toward_next_ = 0;
    }
  }

  void fail(const OdeIntegrator::Step& step) {
    load_state();
    if (!record(step.t)) return;  // a failure because the state blew up: diverged
    result_.status = SimulationStatus::integrator_failure;
    result_.message = ode_method_name(settings_.integrator.method) +
                      " stopped at t = " + std::to_string(step.t) + " s: " + step.failure;
  }

  // Records each root's event; true when one of them ends the run.
  bool record_events(const OdeIntegrator::Step& step) {
    load_state();
    if (!y_.allFinite()) return !record(step.t);  // diverged: no event from a NaN state
    const std::vector<EventKind>& stop_on = settings_.events.stop_on;
    bool stop = false;
    for (std::size_t r = 0; r < step.roots.size(); ++r) {
      if (step.roots[r] == 0) continue;
      EventKind kind = ode_.root_kind(static_cast<int>(r));
      // The swing foot reaching the ground just before a planned touchdown
      // ends the step early: its own outcome, and the end of the run.
      const bool early = early_touchdown(kind, step.t);
      if (early) kind = EventKind::early_touchdown;
      if (result_.events.size() < kMaxEvents) {
        result_.events.push_back({kind, step.t, y_.head<5>(), y_.tail<5>()});
      }
      if (!stop && (early || std::find(stop_on.begin(), stop_on.end(), kind) != stop_on.end())) {
        stop = true;
        result_.message = event_name(kind) + " at t = " + std::to_string(step.t) + " s";
      }
    }
    if (stop) {
      result_.status = SimulationStatus::stopped_by_event;
      if (result_.trajectory.back().t < step.t && !record(step.t)) return true;
    }
    return stop;
  }

  bool early_touchdown(EventKind kind, double t) const {
    if (!settings_.planned_touchdown) return false;
    if (kind != EventKind::ankle_scuff && kind != EventKind::toe_scuff) return false;
    const double start = times_.front(), end = times_.back();
    return t >= end - settings_.events.early_touchdown_window * (end - start);
  }

  const FiveLinkModel& model_;
  const TorqueInput& input_;
  const SimulationSettings& settings_;
  const std::vector<double>& times_;
  WalkerOde ode_;
  std::optional<DeviationOde> deviation_;  // what the integrator integrates, with feedback
  Eigen::Matrix<double, 10, 1> y_;
  std::unique_ptr<OdeIntegrator> integrator_;
  SimulationResult result_;
  double last_accepted_ = 0;    // the feedback loop's last history time
  std::vector<double> breaks_;  // a delayed loop's breaking points, t0 + k d
  std::size_t next_break_ = 0;  // the integrator's next stop among them
  std::size_t next_ = 1;        // the next output time to record
  long steps_toward_next_ = 0;  // steps since the last output
};

}  // namespace

SimulationResult simulate(const FiveLinkModel& model, const TorqueInput& input, const Vector5& q0,
                          const Vector5& qd0, const SimulationSettings& settings) {
  check_output_times(settings.output_times, input);
  const IntegratorSettings& is = settings.integrator;
  if (settings.feedback && is.method != OdeMethod::erk &&
      is.iteration == NonlinearIteration::newton && is.jacobian == JacobianSource::analytic) {
    throw std::invalid_argument(
        "feedback: the analytic Jacobian is the open loop's; use --jacobian dq with newton");
  }
  const auto began = std::chrono::steady_clock::now();
  SimulationResult result = Run(model, input, q0, qd0, settings).run();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

}  // namespace gaitlab
