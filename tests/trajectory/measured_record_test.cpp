#include "trajectory/measured_record.hpp"

#include <gtest/gtest.h>

#include "support/plans.hpp"

#include <stdexcept>

#include "model/leg_swap.hpp"
#include "optim/first_step_problem.hpp"

namespace gaitlab {
namespace {

using test::rough_plan;

TEST(MeasuredRecord, TheRestSegmentIsExactlyAtRestAndTheStepIsThePlan) {
  const PlannedMotion plan = rough_plan();
  const MeasuredRecord r = measured_record(plan, nullptr, 100, {0.3, 0.2});
  ASSERT_EQ(r.before_source, "rest");
  ASSERT_EQ(r.after_source, "none");  // no continuation: the record ends at touchdown
  const Vector5 start = plan.at(0.0).q;
  ASSERT_EQ(r.step_begin, 30u);  // 0.3 s at 100 Hz
  for (std::size_t i = 0; i < r.step_begin; ++i) {
    EXPECT_LT(r.t[i], 0.0);
    EXPECT_EQ(r.q[i], start) << "sample " << i;  // bit for bit: the model stands still
  }
  // The step's samples are t = i / fs, 0 <= t <= tf, exactly the plan there.
  EXPECT_EQ(r.t[r.step_begin], 0.0);
  for (std::size_t i = r.step_begin; i < r.step_end; ++i) {
    EXPECT_LE(r.t[i], plan.duration());
    EXPECT_EQ(r.q[i], plan.at(r.t[i]).q);
  }
  EXPECT_EQ(r.step_end, r.t.size());
  for (std::size_t i = 1; i < r.t.size(); ++i) EXPECT_NEAR(r.t[i] - r.t[i - 1], 0.01, 1e-15);
}

TEST(MeasuredRecord, AfterTouchdownTheContinuationRunsInTheFirstStepsLabels) {
  // The k-th steady step after touchdown is in coordinates swapped k + 1
  // times: the first swapped, the second not, and so on.
  const PlannedMotion plan = rough_plan(), steady = rough_plan(1.5);
  const double T = steady.duration();
  const MeasuredRecord r = measured_record(plan, &steady, 100, {0.0, 1.5 * T});
  EXPECT_EQ(r.before_source, "none");
  EXPECT_EQ(r.after_source, "continuation");
  EXPECT_EQ(r.step_begin, 0u);
  for (std::size_t i = r.step_end; i < r.t.size(); ++i) {
    const double u = r.t[i] - plan.duration();
    if (u < T) {
      EXPECT_EQ(r.q[i], swap_legs(steady.at(u).q)) << "t = " << r.t[i];
    } else {
      EXPECT_EQ(r.q[i], steady.at(u - T).q) << "t = " << r.t[i];
    }
  }
}

TEST(MeasuredRecord, NoMarginsIsTheStepAlone) {
  const PlannedMotion plan = rough_plan();
  const MeasuredRecord r = measured_record(plan, nullptr, 100, {0.0, 0.0});
  EXPECT_EQ(r.step_begin, 0u);
  EXPECT_EQ(r.step_end, r.t.size());
  EXPECT_EQ(r.after_source, "none");
}

TEST(MeasuredRecord, RefusesBadRatesMarginsAndSizes) {
  const PlannedMotion plan = rough_plan();
  EXPECT_THROW(measured_record(plan, nullptr, 0, {}), std::invalid_argument);
  EXPECT_THROW(measured_record(plan, nullptr, std::numeric_limits<double>::infinity(), {}),
               std::invalid_argument);
  EXPECT_THROW(measured_record(plan, nullptr, 100, {-0.1, 0}), std::invalid_argument);
  EXPECT_THROW(measured_record(plan, nullptr, 100, {0, std::nan("")}), std::invalid_argument);
  EXPECT_THROW(measured_record(plan, nullptr, 1e9, {}, 1000), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
