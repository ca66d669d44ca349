#include "integrators/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include "model/dynamics.hpp"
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
      {SimulationStatus::integrator_failure, "integrator_failure"}};
  return name_of(kStatuses, s);
}

std::vector<double> equally_spaced(double t0, double t1, int n) {
  if (n < 2) throw std::invalid_argument("need at least 2 output times");
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = i == n - 1 ? t1 : t0 + (t1 - t0) * i / (n - 1);
  return t;
}

SimulationResult simulate(const FiveLinkModel& model, const TorqueInput& input, const Vector5& q0,
                          const Vector5& qd0, const SimulationSettings& settings) {
  const std::vector<double>& times = settings.output_times;
  if (times.size() < 2) throw std::invalid_argument("a simulation needs at least 2 output times");
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) throw std::invalid_argument("output times must increase");
  }
  // Inputs are defined on their own span only (1e-12 s of slack for times
  // computed from a rate).
  const double slack = 1e-12 * std::max(1.0, std::abs(input.end_time()));
  if (times.front() < input.start_time() - slack || times.back() > input.end_time() + slack) {
    throw std::invalid_argument("output times [" + std::to_string(times.front()) + ", " +
                                std::to_string(times.back()) + "] s leave the torque input's [" +
                                std::to_string(input.start_time()) + ", " +
                                std::to_string(input.end_time()) + "] s");
  }
  const auto began = std::chrono::steady_clock::now();
  WalkerOde ode(model, input, settings.events);
  Eigen::Matrix<double, 10, 1> y0;
  y0 << q0, qd0;
  const std::unique_ptr<OdeIntegrator> owner = make_integrator(
      ode, times.front(), std::span<const double>(y0.data(), 10), settings.integrator);
  OdeIntegrator& integrator = *owner;
  integrator.set_stop_time(times.back());

  SimulationResult result;
  result.trajectory.reserve(times.size() + 1);
  Eigen::Matrix<double, 10, 1> y;
  const auto record = [&](double t) {
    const Vector5 q = y.head<5>(), qd = y.tail<5>();
    const Vector5 T = input.torque(t);
    result.trajectory.push_back({{t, q, qd, forward_dynamics(model, q, qd, T)}, T});
  };
  const auto current = [&]() {
    const std::span<const double> s = integrator.state();
    std::copy(s.begin(), s.end(), y.data());
  };
  const auto stops = [&](EventKind kind) {
    return std::find(settings.events.stop_on.begin(), settings.events.stop_on.end(), kind) !=
           settings.events.stop_on.end();
  };

  y = y0;
  record(times.front());
  // One internal step at a time; the outputs a step passes are interpolated
  // (CVODE's own CV_NORMAL does the same, with a return per output).
  std::size_t next = 1;
  long steps_toward_next = 0;  // CV_NORMAL's mxstep, kept by hand in one-step mode
  while (next < times.size()) {
    OdeIntegrator::Step step = integrator.step(times.back());
    using Kind = OdeIntegrator::Step::Kind;
    if (step.kind != Kind::failure && ++steps_toward_next > settings.integrator.max_steps &&
        times[next] > step.t) {
      step.kind = Kind::failure;
      step.failure =
          "CV_TOO_MUCH_WORK: " + std::to_string(settings.integrator.max_steps) +
          " steps (max-steps) without reaching the output at t = " + std::to_string(times[next]) +
          " s";
    }
    const double reached = step.kind == Kind::reached ? times.back() : step.t;
    if (step.kind != Kind::failure) {
      for (; next < times.size() && times[next] <= reached; ++next) {
        if (next == times.size() - 1 && step.kind == Kind::reached) {
          current();  // exactly at the stop time
        } else {
          integrator.interpolate(times[next], std::span<double>(y.data(), 10));
        }
        record(times[next]);
        steps_toward_next = 0;
      }
    }
    if (step.kind == Kind::failure) {
      result.status = SimulationStatus::integrator_failure;
      result.message = ode_method_name(settings.integrator.method) +
                       " stopped at t = " + std::to_string(step.t) + " s: " + step.failure;
      current();
      record(step.t);
      break;
    }
    if (step.kind != Kind::root) continue;
    // Roots: record each; stop if one of them should end the run.
    current();
    bool stop = false;
    for (std::size_t r = 0; r < step.roots.size(); ++r) {
      if (step.roots[r] == 0) continue;
      const EventKind kind = ode.root_kind(static_cast<int>(r));
      if (result.events.size() < kMaxEvents) {
        result.events.push_back({kind, step.t, y.head<5>(), y.tail<5>()});
      }
      if (stops(kind) && !stop) {
        stop = true;
        result.message = event_name(kind) + " at t = " + std::to_string(step.t) + " s";
      }
    }
    if (stop) {
      result.status = SimulationStatus::stopped_by_event;
      if (result.trajectory.back().t < step.t) record(step.t);
      break;
    }
  }
  if (result.status == SimulationStatus::completed && settings.planned_touchdown) {
    const TrajectorySample& last = result.trajectory.back();
    result.events.push_back({EventKind::touchdown, times.back(), last.q, last.qd});
  }
  result.stats = integrator.stats();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

}  // namespace gaitlab
