#include "integrators/torque_input.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <thread>

#include "support/compare.hpp"
#include "support/plans.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

// T_j(t) = sin(2 pi t + j), sampled at 100 Hz on [0, 1].
SampledTorques table(Interpolation interpolation, double rate = 100) {
  std::vector<double> t;
  std::vector<Vector5> T;
  for (int i = 0; i <= static_cast<int>(rate); ++i) {
    t.push_back(i / rate);
    Vector5 v;
    for (int j = 0; j < 5; ++j) v(j) = std::sin(2 * std::numbers::pi * t.back() + j);
    T.push_back(v);
  }
  return SampledTorques(t, T, interpolation);
}

double worst_error(const SampledTorques& s, double from, double to) {
  double worst = 0;
  for (double t = from; t <= to; t += 0.00037) {
    for (int j = 0; j < 5; ++j)
      worst = std::max(worst, std::abs(s.torque(t)(j) - std::sin(2 * std::numbers::pi * t + j)));
  }
  return worst;
}

TEST(TorqueInput, SamplesAreReproducedByEveryInterpolation) {
  for (Interpolation i :
       {Interpolation::zero_order_hold, Interpolation::linear, Interpolation::cubic}) {
    const SampledTorques s = table(i);
    EXPECT_NEAR(s.torque(0.37)(2), std::sin(2 * std::numbers::pi * 0.37 + 2), 1e-12)
        << interpolation_name(i);
  }
}

TEST(TorqueInput, InterpolationErrorsHaveTheirOrders) {
  // h = 10 ms, T'' up to (2 pi)^2: linear interpolation errs by at most
  // h^2/8 max|T''| = 4.9e-4; zero-order hold by h max|T'| = 0.063; the cubic
  // spline by O(h^4) ~ 5/384 h^4 (2 pi)^4 = 2e-7 inside (looser near the ends,
  // where Boost estimates the end derivatives).
  const double h = 0.01, w = 2 * std::numbers::pi;
  EXPECT_LE(worst_error(table(Interpolation::linear), 0, 1), h * h / 8 * w * w);
  EXPECT_GT(worst_error(table(Interpolation::linear), 0, 1), 1e-4);
  EXPECT_LT(worst_error(table(Interpolation::zero_order_hold), 0, 1), 0.063);
  EXPECT_LT(worst_error(table(Interpolation::cubic), 0.1, 0.9), 1e-6);
}

TEST(TorqueInput, ZeroOrderHoldKeepsTheLastSample) {
  const SampledTorques s = table(Interpolation::zero_order_hold);
  EXPECT_EQ(s.torque(0.0149)(0), s.torque(0.01)(0));
  EXPECT_NE(s.torque(0.0149)(0), s.torque(0.02)(0));
}

TEST(TorqueInput, SamplingAPlanHitsTheClockAndKeepsTheEnd) {
  const SampledTorques source = table(Interpolation::linear);
  const SampledTorques resampled = sample_torques(source, 30.0, Interpolation::linear);
  EXPECT_EQ(resampled.times().size(), 31u);  // 0, 1/30, ..., 30/30 = 1: whole periods
  const SampledTorques odd = sample_torques(source, 7.5, Interpolation::linear);
  EXPECT_EQ(odd.times().back(), 1.0);  // 0, 1/7.5, ..., 7/7.5, then the end
  EXPECT_EQ(odd.times().size(), 9u);
}

// PlanTorques keeps its last answers per thread, because a Runge-Kutta step
// asks for some times twice. A repeated time must give what a fresh
// evaluation gives, bit for bit; another plan's or model's answers must
// never come back; a neighbouring double is another time; and two threads
// on one object each get the right answers.
TEST(TorqueInput, PlanTorquesRepeatsAreFreshEvaluationsBitForBit) {
  const PlannedMotion plan = test::rough_plan();
  ModelParameters heavier;
  heavier.M2 *= 1.5;
  // Times as a step asks for them: new ones, then some again, 1 to 12 back,
  // and the neighbouring double of one.
  std::vector<double> times;
  for (int k = 0; k < 24; ++k) times.push_back(0.011 * k);
  for (int back : {1, 4, 11, 12, 3}) times.push_back(times[times.size() - back]);
  // Its neighbouring double, and a time 1e-13 s on, where T moves ~1e-9
  // N m, some 10^5 ulp: a memo matching times approximately returns t's.
  times.push_back(std::nextafter(times[5], 1.0));
  times.push_back(times[5] + 1e-13);
  times.push_back(times[5]);
  const auto bytes_equal = [](const Vector5& x, const Vector5& y) {
    return std::memcmp(x.data(), y.data(), sizeof(double) * 5) == 0;
  };
  // Expected values from a new object per time: nothing kept to reuse.
  const auto fresh = [&](const FiveLinkModel& model) {
    std::vector<Vector5> out;
    for (double t : times) out.push_back(PlanTorques(model, plan).torque(t));
    return out;
  };
  const std::vector<Vector5> light = fresh(FiveLinkModel()), heavy = fresh(FiveLinkModel(heavier));
  ASSERT_FALSE(bytes_equal(light[10], heavy[10]));               // the models differ there
  ASSERT_FALSE(bytes_equal(light[5], light[light.size() - 2]));  // and t, t + 1e-13

  const PlanTorques a(FiveLinkModel(), plan), b(FiveLinkModel(heavier), plan);
  const auto run = [&](const PlanTorques& input, const std::vector<Vector5>& expected) {
    int wrong = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      wrong += !bytes_equal(input.torque(times[i]), expected[i]);
    }
    return wrong;
  };
  EXPECT_EQ(run(a, light), 0);
  EXPECT_EQ(run(b, heavy), 0);  // b after a, at a's times
  EXPECT_EQ(run(a, light), 0);
  const PlanTorques copy = a;  // a copy answers as the original
  EXPECT_EQ(run(copy, light), 0);
  int wrong_on_threads[2] = {0, 0};
  std::thread other([&] { wrong_on_threads[1] = run(a, light) + run(b, heavy); });
  wrong_on_threads[0] = run(b, heavy) + run(a, light);
  other.join();
  EXPECT_EQ(wrong_on_threads[0] + wrong_on_threads[1], 0);
}

// Reliability defect 1: floor(tf fs) of a huge span was cast to long (UB
// for 1e308 s, a negative count, then back() of an empty vector) or grew
// memory without bound (1e10 s). The count is now checked as a double first.
TEST(TorqueInput, Defect1SamplingAHugeSpanIsRefusedBeforeAllocating) {
  for (double end : {1e308, 1e10}) {
    const SampledTorques source({0.0, end}, {Vector5::Zero(), Vector5::Ones()},
                                Interpolation::linear);
    const std::string message =
        test::error_of([&] { sample_torques(source, 100.0, Interpolation::linear); });
    EXPECT_NE(message.find("more than the limit of 10000000 torque samples"), std::string::npos)
        << message;
  }
}

TEST(TorqueInput, RefusesBadTables) {
  EXPECT_THROW(SampledTorques({0.0}, {Vector5::Zero()}, Interpolation::linear),
               std::invalid_argument);
  EXPECT_THROW(
      SampledTorques({0.0, 0.0}, {Vector5::Zero(), Vector5::Zero()}, Interpolation::linear),
      std::invalid_argument);
  EXPECT_THROW(SampledTorques({0.0, 0.1, 0.3}, {Vector5::Zero(), Vector5::Zero(), Vector5::Zero()},
                              Interpolation::cubic),
               std::invalid_argument);
  EXPECT_THROW(parse_interpolation("quadratic"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
