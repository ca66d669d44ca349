#include "model/link_trig.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace gaitlab {
namespace {

// The memo of the last two answers returns sincos's bits: the same angles
// again (and again after another call in between) give the same values,
// and -0 is not taken for +0 (sin(-0) = -0: a memo comparing with == would
// hand back +0).
TEST(LinkTrig, TheMemoReturnsTheBitsOfSincos) {
  Vector5 q;
  q << 1.2, 1.9, 0.4, -0.3, 1.5707963267948966;
  const LinkTrig first = recent_link_trig(q);
  for (Eigen::Index j = 0; j < 5; ++j) {
    EXPECT_EQ(first.sin_q(j), std::sin(q(j)));
    EXPECT_EQ(first.cos_q(j), std::cos(q(j)));
  }
  Vector5 other = q;
  other(2) = 0.0;
  const LinkTrig plus_zero = recent_link_trig(other);
  EXPECT_FALSE(std::signbit(plus_zero.sin_q(2)));
  other(2) = -0.0;
  const LinkTrig minus_zero = recent_link_trig(other);
  EXPECT_TRUE(std::signbit(minus_zero.sin_q(2)));
  const LinkTrig again = recent_link_trig(q);  // two calls later: recomputed or kept, the same
  EXPECT_EQ(again.sin_q, first.sin_q);
  EXPECT_EQ(again.cos_q, first.cos_q);
}

}  // namespace
}  // namespace gaitlab
