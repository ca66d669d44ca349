#include "integrators/ode_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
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

// Every method the lab offers, each through make_integrator.
struct Method {
  const char* label;
  OdeMethod method;
  ErkTable table = ErkTable::fehlberg_13_7_8;
  NonlinearIteration iteration = NonlinearIteration::fixed_point;
  JacobianSource jacobian = JacobianSource::analytic;
};
const Method kMethods[] = {{"erk fehlberg78", OdeMethod::erk},
                           {"erk dormand-prince45", OdeMethod::erk, ErkTable::dormand_prince_7_4_5},
                           {"erk verner65", OdeMethod::erk, ErkTable::verner_8_5_6},
                           {"adams fixed-point", OdeMethod::adams},
                           {"adams newton", OdeMethod::adams, {}, NonlinearIteration::newton},
                           {"bdf newton analytic", OdeMethod::bdf, {}, NonlinearIteration::newton},
                           {"bdf newton dq",
                            OdeMethod::bdf,
                            {},
                            NonlinearIteration::newton,
                            JacobianSource::difference_quotient}};

// Newton on a system without a Jacobian uses CVODE's difference quotients.
IntegratorSettings settings_for(const Method& m, const OdeSystem& system, double rtol = 1e-9) {
  IntegratorSettings s;
  s.method = m.method;
  s.table = m.table;
  s.iteration = m.iteration;
  s.jacobian = system.has_jacobian() ? m.jacobian : JacobianSource::difference_quotient;
  s.rtol = rtol;
  s.atol = rtol * 1e-3;
  return s;
}

using Kind = OdeIntegrator::Step::Kind;

TEST(OdeIntegrator, EveryMethodMatchesTheExactOscillation) {
  // Over 3 periods the global error stays within a few hundred times rtol
  // (error per step ~ rtol, accumulated over the ~hundreds of steps).
  for (const Method& m : kMethods) {
    Oscillator ode(2.0);
    const double y0[] = {1.0, 0.0};
    const auto integrator = make_integrator(ode, 0.0, y0, settings_for(m, ode));
    const double t = 3 * std::numbers::pi;  // three periods of 2 rad/s
    ASSERT_EQ(integrator->advance(t).kind, Kind::reached) << m.label;
    EXPECT_NEAR(integrator->state()[0], std::cos(2 * t), 1e-6) << m.label;
    EXPECT_NEAR(integrator->state()[1], -2 * std::sin(2 * t), 2e-6) << m.label;
    const IntegratorStats st = integrator->stats();
    EXPECT_GT(st.steps, 10) << m.label;
    EXPECT_GE(st.rhs_evaluations, st.steps) << m.label;
    if (m.iteration == NonlinearIteration::newton && m.jacobian == JacobianSource::analytic) {
      EXPECT_GT(st.jacobian_evaluations, 0) << m.label;
    }
  }
}

TEST(OdeIntegrator, TheEighthOrderErrorFallsWithTheTolerance) {
  // An embedded pair controls the local error per step; on a smooth,
  // non-stiff problem the global error then falls in proportion to rtol
  // (Hairer, Norsett & Wanner I, II.4: tolerance proportionality). From
  // rtol 1e-6 to 1e-10 it must fall by well over two of those four decades
  // (the step sequence changes with rtol, so not exactly four).
  const Method& fehlberg = kMethods[0];
  double error[2];
  const double rtols[] = {1e-6, 1e-10};
  for (int k = 0; k < 2; ++k) {
    Oscillator ode(2.0);
    const double y0[] = {1.0, 0.0};
    const auto integrator = make_integrator(ode, 0.0, y0, settings_for(fehlberg, ode, rtols[k]));
    const double t = 3 * std::numbers::pi;
    ASSERT_EQ(integrator->advance(t).kind, Kind::reached);
    error[k] = std::abs(integrator->state()[0] - std::cos(2 * t));
  }
  EXPECT_LT(error[0], 1e-3);
  EXPECT_LT(error[1], 1e-2 * error[0]) << error[0] << " -> " << error[1];
}

TEST(OdeIntegrator, RootFindingStopsAtTheFall) {
  // sqrt(2 h / g) = sqrt(40 / 9.81) s; the root is located to the root
  // tolerance (~1e-12 s here), the state there to the integration error.
  for (const Method& m : kMethods) {
    Ball ball;
    const double y0[] = {20.0, 0.0};
    const auto integrator = make_integrator(ball, 0.0, y0, settings_for(m, ball));
    const OdeIntegrator::Step step = integrator->advance(5.0);
    ASSERT_EQ(step.kind, Kind::root) << m.label;
    EXPECT_NEAR(step.t, std::sqrt(40 / 9.81), 1e-9) << m.label;
    EXPECT_EQ(step.roots, std::vector<int>{-1}) << m.label;
    EXPECT_NEAR(integrator->state()[0], 0.0, 1e-7) << m.label;
  }
}

TEST(OdeIntegrator, InterpolationInsideAStepIsAsAccurateAsTheSteps) {
  // One-step mode plus the method's interpolant (what the normal mode does
  // per output) meets the exact solution to the same accuracy as the normal
  // mode: both within 1e-6 of cos(2t) at rtol 1e-9 (as above).
  for (const Method& m : kMethods) {
    Oscillator a(2.0), b(2.0);
    const double y0[] = {1.0, 0.0};
    const auto normal = make_integrator(a, 0.0, y0, settings_for(m, a));
    const auto stepping = make_integrator(b, 0.0, y0, settings_for(m, b));
    stepping->set_stop_time(10.0);
    double inside = 0;
    while (stepping->time() < 1.0) {
      const double before = stepping->time();
      stepping->step(10.0);
      if (stepping->time() >= 1.0) inside = 0.5 * (before + stepping->time());
    }
    ASSERT_EQ(normal->advance(inside).kind, Kind::reached) << m.label;
    double y[2];
    stepping->interpolate(inside, y);
    EXPECT_NEAR(y[0], std::cos(2 * inside), 1e-6) << m.label;
    EXPECT_NEAR(normal->state()[0], std::cos(2 * inside), 1e-6) << m.label;
  }
}

TEST(OdeIntegrator, AFailureIsAResultWithTheFlagName) {
  for (const Method& m : kMethods) {
    Oscillator ode(2.0);
    IntegratorSettings s = settings_for(m, ode);
    s.max_steps = 3;
    const double y0[] = {1.0, 0.0};
    const auto integrator = make_integrator(ode, 0.0, y0, s);
    const OdeIntegrator::Step step = integrator->advance(100.0);
    EXPECT_EQ(step.kind, Kind::failure) << m.label;
    EXPECT_NE(step.failure.find("TOO_MUCH_WORK"), std::string::npos) << step.failure;
  }
}

TEST(OdeIntegrator, AnExceptionInTheRightHandSideReachesTheCaller) {
  for (const Method& m : kMethods) {
    Throwing ode;
    const double y0[] = {0.0};
    const auto integrator = make_integrator(ode, 0.0, y0, settings_for(m, ode));
    EXPECT_THROW(integrator->advance(1.0), std::runtime_error) << m.label;
  }
}

TEST(OdeIntegrator, BadSettingsNameTheProblem) {
  Oscillator ode(1.0);
  const double y0[] = {1.0, 0.0};
  for (double bad : {-1.0, 0.0, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    IntegratorSettings s;
    s.rtol = bad;
    EXPECT_THROW(make_integrator(ode, 0.0, y0, s), std::invalid_argument) << bad;
    s = IntegratorSettings{};
    s.atol = bad;
    EXPECT_THROW(make_integrator(ode, 0.0, y0, s), std::invalid_argument) << bad;
  }
  const double short_state[] = {1.0};
  for (const Method& m : kMethods) {
    EXPECT_THROW(make_integrator(ode, 0.0, short_state, settings_for(m, ode)),
                 std::invalid_argument);
  }
  EXPECT_THROW(parse_ode_method("rk4"), std::invalid_argument);
  EXPECT_THROW(parse_erk_table("heun"), std::invalid_argument);
  EXPECT_EQ(parse_erk_table(erk_table_name(ErkTable::verner_8_5_6)), ErkTable::verner_8_5_6);
}

TEST(OdeIntegrator, TightenedDividesBothTolerances) {
  IntegratorSettings s;
  const IntegratorSettings t = tightened(s, 100);
  EXPECT_EQ(t.rtol, s.rtol / 100);
  EXPECT_EQ(t.atol, s.atol / 100);
  EXPECT_EQ(t.method, s.method);
}

}  // namespace
}  // namespace gaitlab
