#include "integrators/torque_input.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include "integrators/cubic_b_splines.hpp"
#include "integrators/recent_by_time.hpp"
#include "model/dynamics.hpp"
#include "util/format_double.hpp"
#include "util/named_values.hpp"

namespace gaitlab {

namespace {
std::atomic<std::uint64_t> next_plan_torques_identity{1};
}  // namespace

PlanTorques::PlanTorques(FiveLinkModel model, PlannedMotion plan)
    : model_(std::move(model)), plan_(std::move(plan)), identity_(next_plan_torques_identity++) {}

Vector5 PlanTorques::evaluate(double t) const {
  const KinematicSample s = plan_.at(std::clamp(t, 0.0, plan_.duration()));
  return inverse_dynamics(model_, s.q, s.qd, s.qdd);
}

Vector5 PlanTorques::torque(double t) const {
  // Per thread: the object is shared read-only (torque_input.hpp says why
  // the memo is not the caller's).
  thread_local struct {
    std::uint64_t owner = 0;
    RecentByTime<Vector5, 16> kept;  // a step's 13 stage times fit
  } memo;
  if (memo.owner != identity_) {
    memo.owner = identity_;
    memo.kept.clear();
  }
  if (const Vector5* kept = memo.kept.find(t)) return *kept;
  const Vector5 T = evaluate(t);  // before add(): a throw keeps no slot for t
  return memo.kept.add(t) = T;
}

namespace {
constexpr Named<Interpolation> kInterpolations[] = {{Interpolation::zero_order_hold, "zoh"},
                                                    {Interpolation::linear, "linear"},
                                                    {Interpolation::cubic, "cubic"}};
}  // namespace

Interpolation parse_interpolation(const std::string& name) {
  return parse_named(kInterpolations, name, "interpolation");
}
std::string interpolation_name(Interpolation i) { return name_of(kInterpolations, i); }

SampledTorques::SampledTorques(std::vector<double> times, std::vector<Vector5> torques,
                               Interpolation interpolation)
    : times_(std::move(times)), torques_(std::move(torques)), interpolation_(interpolation) {
  if (times_.size() < 2) throw std::invalid_argument("a torque table needs at least 2 samples");
  if (times_.size() != torques_.size()) {
    throw std::invalid_argument("a torque table needs one torque per time");
  }
  for (std::size_t i = 1; i < times_.size(); ++i) {
    if (!(times_[i] > times_[i - 1])) {
      throw std::invalid_argument("torque table times must increase (sample " + std::to_string(i) +
                                  ")");
    }
  }
  if (interpolation_ == Interpolation::cubic) {
    const double h = (times_.back() - times_.front()) / (times_.size() - 1);
    for (std::size_t i = 1; i < times_.size(); ++i) {
      // Uniform to roundoff of the times themselves.
      if (std::abs(times_[i] - times_[i - 1] - h) > 1e-9 * h) {
        throw std::invalid_argument(
            "cubic interpolation needs uniformly spaced times; use linear, or resample the table");
      }
    }
    // End derivatives estimated from the data, as Boost's spline does.
    splines_ = std::make_unique<CubicBSplines>(torques_, times_.front(), h);
  }
}

SampledTorques::~SampledTorques() = default;
SampledTorques::SampledTorques(SampledTorques&&) noexcept = default;

Vector5 SampledTorques::torque(double t) const {
  t = std::clamp(t, times_.front(), times_.back());
  if (interpolation_ == Interpolation::cubic) return (*splines_)(t);
  // The interval [t_k, t_k+1) holding t.
  const auto upper = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t k = std::min<std::size_t>(
      std::max<std::ptrdiff_t>(upper - times_.begin() - 1, 0), times_.size() - 2);
  if (interpolation_ == Interpolation::zero_order_hold) {
    return t >= times_.back() ? torques_.back() : torques_[k];
  }
  const double w = (t - times_[k]) / (times_[k + 1] - times_[k]);
  return (1 - w) * torques_[k] + w * torques_[k + 1];
}

SampledTorques sample_torques(const TorqueInput& source, double rate, Interpolation interpolation) {
  if (!(rate > 0) || !std::isfinite(rate))
    throw std::invalid_argument("sample rate must be positive");
  const double t0 = source.start_time(), t1 = source.end_time();
  const double count = std::floor((t1 - t0) * rate + 1e-9);
  if (!(count >= 0 && count <= kMaxTorqueSamples)) {
    throw std::invalid_argument("sampling " + format_double(t1 - t0) + " s at " +
                                format_double(rate) + " Hz gives more than the limit of " +
                                std::to_string(kMaxTorqueSamples) + " torque samples");
  }
  const long intervals = static_cast<long>(count);
  std::vector<double> times;
  std::vector<Vector5> torques;
  for (long i = 0; i <= intervals; ++i) times.push_back(t0 + i / rate);
  // A span that is not a whole number of periods still has to be covered:
  // zoh and linear tables end with a last, shorter sample at the end itself;
  // cubic ones, which need uniform times, with one more whole period, whose
  // sample repeats the source's end value (a measurement running on after
  // touchdown would hold it too).
  if (t1 - times.back() > 1e-9 / rate) {
    times.push_back(interpolation == Interpolation::cubic ? t0 + (intervals + 1) / rate : t1);
  }
  for (double t : times) torques.push_back(source.torque(std::min(t, t1)));
  return SampledTorques(std::move(times), std::move(torques), interpolation);
}

}  // namespace gaitlab
