#include "trajectory/sample_motion.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "support/compare.hpp"

namespace gaitlab {
namespace {

using test::matrices_near;

TEST(SampleMotion, StartsUprightAndHasTheRequestedSamples) {
  const SampleMotion motion;  // 1 s at 100 Hz
  const Kinematics k = sample_motion(motion);
  ASSERT_EQ(k.size(), 101u);
  EXPECT_EQ(k.front().t, 0.0);
  EXPECT_EQ(k.back().t, 1.0);
  EXPECT_TRUE(matrices_near(k.front().q, Vector5::Constant(std::numbers::pi / 2), 1e-15));
}

TEST(SampleMotion, DerivativesAreExact) {
  // Central differences, h = 1e-5: truncation h^2/6 |th'''| with
  // |th'''| <= A w^3 ~ 130 rad/s^3 gives 2e-9; roundoff eps |th| / h ~ 3e-11.
  const SampleMotion motion;
  const double h = 1e-5;
  for (double t : {0.0, 0.13, 0.5, 0.77}) {
    const KinematicSample s = sample_motion_at(motion, t);
    const KinematicSample plus = sample_motion_at(motion, t + h);
    const KinematicSample minus = sample_motion_at(motion, t - h);
    EXPECT_TRUE(matrices_near(s.qd, (plus.q - minus.q) / (2 * h), 1e-8));
    EXPECT_TRUE(matrices_near(s.qdd, (plus.qd - minus.qd) / (2 * h), 1e-7));
  }
}

TEST(SampleMotion, RefusesNonPositiveSettings) {
  SampleMotion motion;
  motion.rate = 0;
  EXPECT_THROW(sample_motion(motion), std::invalid_argument);
  motion = {};
  motion.duration = -1;
  EXPECT_THROW(sample_motion(motion), std::invalid_argument);
  motion = {};
  motion.period = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sample_motion(motion), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
