#include "integrators/walker_ode.hpp"

#include <gtest/gtest.h>

#include "model/dynamics.hpp"
#include "support/compare.hpp"
#include "support/motion_torques.hpp"

namespace gaitlab {
namespace {

using test::matrices_near;

TEST(WalkerOde, RightHandSideIsTheForwardDynamics) {
  const FiveLinkModel model;
  const test::MotionTorques input(model, SampleMotion{}, 1.0);
  WalkerOde ode(model, input, EventSettings{});
  const KinematicSample s = sample_motion_at(SampleMotion{}, 0.3);
  Eigen::Matrix<double, 10, 1> state;
  state << s.q, s.qd;
  const double* y = state.data();
  double ydot[10];
  ASSERT_TRUE(ode.rhs(0.3, y, ydot));
  EXPECT_TRUE(matrices_near(Eigen::Map<Vector5>(ydot), s.qd, 0.0));
  // The torques are the motion's own, so qdd comes back (round trip, 1e-9).
  EXPECT_TRUE(matrices_near(Eigen::Map<Vector5>(ydot + 5), s.qdd, 1e-9));
}

TEST(WalkerOde, AnalyticJacobianMatchesCentralDifferences) {
  // h = 1e-6 on qdd ~ 1e2: truncation h^2/6 f''' ~ 1e-10, roundoff eps |f| / h
  // ~ 2e-8; bound 1e-5.
  const FiveLinkModel model;
  const test::MotionTorques input(model, SampleMotion{}, 1.0);
  WalkerOde ode(model, input, EventSettings{});
  const KinematicSample s = sample_motion_at(SampleMotion{}, 0.6);
  Eigen::Matrix<double, 10, 1> y;
  y << s.q + Vector5::Constant(0.05), s.qd;
  Eigen::Matrix<double, 10, 10> J, fd;
  ode.jacobian(0.6, y.data(), J.data());
  const double h = 1e-6;
  for (int k = 0; k < 10; ++k) {
    Eigen::Matrix<double, 10, 1> yp = y, ym = y, fp, fm;
    yp(k) += h;
    ym(k) -= h;
    ode.rhs(0.6, yp.data(), fp.data());
    ode.rhs(0.6, ym.data(), fm.data());
    fd.col(k) = (fp - fm) / (2 * h);
  }
  EXPECT_TRUE(matrices_near(J, fd, 1e-5));
}

TEST(WalkerOde, EventNamesRoundTrip) {
  for (EventKind k :
       {EventKind::ankle_scuff, EventKind::toe_scuff, EventKind::stance_knee_hyperextension,
        EventKind::swing_knee_hyperextension, EventKind::trunk_tilt, EventKind::fall,
        EventKind::touchdown, EventKind::heel_rise, EventKind::toe_lift, EventKind::lift_off,
        EventKind::slip, EventKind::early_touchdown}) {
    EXPECT_EQ(parse_event_kind(event_name(k)), k);
  }
  EXPECT_THROW(parse_event_kind("trip"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
