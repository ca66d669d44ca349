// The joint torques that drive a direct-dynamics simulation, behind one
// interface: a plan's exact inverse-dynamics torques at any time, or a
// sampled table (a measured torque history, a torque file) interpolated
// between its samples.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/five_link_model.hpp"
#include "trajectory/planned_motion.hpp"

namespace gaitlab {

class TorqueInput {
 public:
  virtual ~TorqueInput() = default;
  // T (T1, T2, T3, T4, T6), N m, at time t within [start_time(), end_time()].
  virtual Vector5 torque(double t) const = 0;
  virtual double start_time() const = 0;
  virtual double end_time() const = 0;
};

// The inverse dynamics of a planned motion, evaluated exactly at every t.
// The last 16 answers are kept per thread (integrators/recent_by_time.hpp)
// and returned for a time with the same bits: the value a new evaluation
// gives. The memo is hidden, not a workspace the caller passes: torque() is
// a const function of t behind TorqueInput, one PlanTorques is shared by a
// study's threads, and of the inputs only this one is costly, so a
// workspace would burden every caller of every input (the walker, the
// feedback loop, the sensitivities, sample_torques) for one of them.
class PlanTorques final : public TorqueInput {
 public:
  PlanTorques(FiveLinkModel model, PlannedMotion plan);
  Vector5 torque(double t) const override;
  double start_time() const override { return 0.0; }
  double end_time() const override { return plan_.duration(); }

 private:
  Vector5 evaluate(double t) const;

  FiveLinkModel model_;
  PlannedMotion plan_;
  // Names this model and plan for the per-thread memo; copies share it, as
  // they share the answers.
  std::uint64_t identity_;
};

class CubicBSplines;  // integrators/cubic_b_splines.hpp

enum class Interpolation {
  zero_order_hold,  // the last sample's value until the next (a DAC)
  linear,
  cubic,  // cubic B-spline through the samples; uniform times only
};
Interpolation parse_interpolation(const std::string& name);  // "zoh", "linear", "cubic"
std::string interpolation_name(Interpolation i);

// A torque table: times strictly increasing, one T per time.
class SampledTorques final : public TorqueInput {
 public:
  // Throws std::invalid_argument for fewer than 2 samples, sizes that differ,
  // times that do not increase, or cubic interpolation on non-uniform times.
  SampledTorques(std::vector<double> times, std::vector<Vector5> torques,
                 Interpolation interpolation);
  ~SampledTorques() override;
  SampledTorques(SampledTorques&&) noexcept;

  Vector5 torque(double t) const override;
  double start_time() const override { return times_.front(); }
  double end_time() const override { return times_.back(); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<Vector5>& torques() const { return torques_; }

 private:
  std::vector<double> times_;
  std::vector<Vector5> torques_;
  Interpolation interpolation_;
  std::unique_ptr<CubicBSplines> splines_;  // the five joints' splines, for cubic
};

// The most sampling intervals of a torque table (48 bytes a sample, 0.5 GB):
// the longest plan (100 s) at the highest fs (100 kHz).
inline constexpr long kMaxTorqueSamples = 10'000'000;

// `source` sampled at t0 + i / fs (a measurement's clock) over its span;
// std::invalid_argument beyond kMaxTorqueSamples. When
// the span is not a whole number of periods, zoh and linear tables add the
// end time as a last sample; cubic tables, which need uniform times, add one
// more period whose sample is the source's value at its end.
SampledTorques sample_torques(const TorqueInput& source, double rate, Interpolation interpolation);

}  // namespace gaitlab
