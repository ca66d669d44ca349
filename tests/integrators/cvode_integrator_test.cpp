#include "integrators/cvode_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace gaitlab {
namespace {

// x'' = -w^2 x as y = (x, v): exact x = cos(w t), with its Jacobian.
class Oscillator final : public OdeSystem {
 public:
  explicit Oscillator(double w) : w_(w) {}
  int size() const override { return 2; }
  bool rhs(double, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -w_ * w_ * y[0];
    return true;
  }
  bool has_jacobian() const override { return true; }
  void jacobian(double, const double*, double* J) override {
    J[0] = 0;  // column-major: J(0,0), J(1,0), J(0,1), J(1,1)
    J[1] = -w_ * w_;
    J[2] = 1;
    J[3] = 0;
  }

 private:
  double w_;
};

// A ball dropped from 20 m: y'' = -9.81, root where y = 0 (falling).
class Ball final : public OdeSystem {
 public:
  int size() const override { return 2; }
  bool rhs(double, const double* y, double* ydot) override {
    ydot[0] = y[1];
    ydot[1] = -9.81;
    return true;
  }
  int root_count() const override { return 1; }
  void roots(double, const double* y, double* g) override { g[0] = y[0]; }
  const int* root_directions() const override { return &kFalling; }

 private:
  static constexpr int kFalling = -1;
};

class Throwing final : public OdeSystem {
 public:
  int size() const override { return 1; }
  bool rhs(double t, const double*, double* ydot) override {
    if (t > 0.5) throw std::runtime_error("input ran out");
    ydot[0] = 1;
    return true;
  }
};

TEST(CvodeIntegrator, EveryMethodMatchesTheExactOscillation) {
  // Over 3 periods the global error stays within a few hundred times rtol
  // (error per step ~ rtol, accumulated over the ~hundreds of steps).
  struct Case {
    OdeMethod method;
    NonlinearIteration iteration;
    JacobianSource jacobian;
  } cases[] = {{OdeMethod::bdf, NonlinearIteration::newton, JacobianSource::analytic},
               {OdeMethod::bdf, NonlinearIteration::newton, JacobianSource::difference_quotient},
               {OdeMethod::adams, NonlinearIteration::newton, JacobianSource::analytic},
               {OdeMethod::adams, NonlinearIteration::fixed_point, JacobianSource::analytic}};
  for (const Case& c : cases) {
    Oscillator ode(2.0);
    CvodeSettings s;
    s.method = c.method;
    s.iteration = c.iteration;
    s.jacobian = c.jacobian;
    s.rtol = 1e-9;
    s.atol = 1e-12;
    const double y0[] = {1.0, 0.0};
    CvodeIntegrator integrator(ode, 0.0, y0, s);
    const double t = 3 * std::numbers::pi;  // three periods of 2 rad/s
    ASSERT_EQ(integrator.advance(t).kind, CvodeIntegrator::Step::Kind::reached);
    EXPECT_NEAR(integrator.state()[0], std::cos(2 * t), 1e-6) << ode_method_name(c.method);
    EXPECT_NEAR(integrator.state()[1], -2 * std::sin(2 * t), 2e-6) << ode_method_name(c.method);
    const IntegratorStats st = integrator.stats();
    EXPECT_GT(st.steps, 10);
    EXPECT_GE(st.rhs_evaluations, st.steps);
    if (c.iteration == NonlinearIteration::newton && c.jacobian == JacobianSource::analytic) {
      EXPECT_GT(st.jacobian_evaluations, 0);
    }
  }
}

TEST(CvodeIntegrator, RootFindingStopsAtTheFall) {
  // sqrt(2 h / g) = sqrt(40 / 9.81) s; the root is located to CVODE's root
  // tolerance (~1e-12 s here), the state there to the integration error.
  Ball ball;
  const double y0[] = {20.0, 0.0};
  CvodeIntegrator integrator(ball, 0.0, y0, CvodeSettings{});
  const CvodeIntegrator::Step step = integrator.advance(5.0);
  ASSERT_EQ(step.kind, CvodeIntegrator::Step::Kind::root);
  EXPECT_NEAR(step.t, std::sqrt(40 / 9.81), 1e-9);
  EXPECT_EQ(step.roots, std::vector<int>{-1});
  EXPECT_NEAR(integrator.state()[0], 0.0, 1e-7);
}

TEST(CvodeIntegrator, InterpolationInsideAStepIsAsAccurateAsTheSteps) {
  // One-step mode plus CVODE's interpolant (what CV_NORMAL does per output)
  // meets the exact solution to the same accuracy as the normal mode: both
  // within 1e-6 of cos(2t) at rtol 1e-8, atol 1e-10 (as above).
  Oscillator a(2.0), b(2.0);
  const double y0[] = {1.0, 0.0};
  CvodeIntegrator normal(a, 0.0, y0, CvodeSettings{}), stepping(b, 0.0, y0, CvodeSettings{});
  stepping.set_stop_time(10.0);
  double inside = 0;
  while (stepping.time() < 1.0) {
    const double before = stepping.time();
    stepping.step(10.0);
    if (stepping.time() >= 1.0) inside = 0.5 * (before + stepping.time());
  }
  ASSERT_EQ(normal.advance(inside).kind, CvodeIntegrator::Step::Kind::reached);
  double y[2];
  stepping.interpolate(inside, y);
  EXPECT_NEAR(y[0], std::cos(2 * inside), 1e-6);
  EXPECT_NEAR(normal.state()[0], std::cos(2 * inside), 1e-6);
}

TEST(CvodeIntegrator, AFailureIsAResultWithTheFlagName) {
  Oscillator ode(2.0);
  CvodeSettings s;
  s.max_steps = 3;
  const double y0[] = {1.0, 0.0};
  CvodeIntegrator integrator(ode, 0.0, y0, s);
  const CvodeIntegrator::Step step = integrator.advance(100.0);
  EXPECT_EQ(step.kind, CvodeIntegrator::Step::Kind::failure);
  EXPECT_NE(step.failure.find("CV_TOO_MUCH_WORK"), std::string::npos) << step.failure;
}

TEST(CvodeIntegrator, AnExceptionInTheRightHandSideReachesTheCaller) {
  Throwing ode;
  const double y0[] = {0.0};
  CvodeIntegrator integrator(ode, 0.0, y0, CvodeSettings{});
  EXPECT_THROW(integrator.advance(1.0), std::runtime_error);
}

TEST(CvodeIntegrator, BadSettingsNameTheProblem) {
  Oscillator ode(1.0);
  const double y0[] = {1.0, 0.0};
  CvodeSettings s;
  s.rtol = -1;
  EXPECT_THROW(CvodeIntegrator(ode, 0.0, y0, s), std::invalid_argument);
  const double short_state[] = {1.0};
  EXPECT_THROW(CvodeIntegrator(ode, 0.0, short_state, CvodeSettings{}), std::invalid_argument);
  EXPECT_THROW(parse_ode_method("rk4"), std::invalid_argument);
}

TEST(CvodeIntegrator, MovesOwnership) {
  Oscillator ode(2.0);
  const double y0[] = {1.0, 0.0};
  CvodeIntegrator a(ode, 0.0, y0, CvodeSettings{});
  CvodeIntegrator b = std::move(a);
  EXPECT_EQ(b.advance(1.0).kind, CvodeIntegrator::Step::Kind::reached);
}

}  // namespace
}  // namespace gaitlab
