// A torque input that makes the model follow an analytic motion: the inverse
// dynamics of SampleMotion at every t. Driving the model with it from the
// motion's initial state reproduces the motion up to integration error.
#pragma once

#include "integrators/torque_input.hpp"
#include "model/dynamics.hpp"
#include "trajectory/sample_motion.hpp"

namespace gaitlab::test {

class MotionTorques final : public TorqueInput {
 public:
  MotionTorques(const FiveLinkModel& model, SampleMotion motion, double end)
      : model_(model), motion_(std::move(motion)), end_(end) {}
  Vector5 torque(double t) const override {
    const KinematicSample s = sample_motion_at(motion_, t);
    return inverse_dynamics(model_, s.q, s.qd, s.qdd);
  }
  double start_time() const override { return 0.0; }
  double end_time() const override { return end_; }

 private:
  const FiveLinkModel& model_;
  SampleMotion motion_;
  double end_;
};

}  // namespace gaitlab::test
