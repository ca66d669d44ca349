#include "model/link_trig.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace gaitlab {
namespace {

// The memo of the last angles returns sincos's bits: the same angles again
// give the same values, new ones (even -0 after +0, equal under ==) are
// computed anew, and -0 is not taken for +0 (sin(-0) = -0: a memo
// comparing with == would hand back +0).
TEST(LinkTrig, TheMemoReturnsTheBitsOfSincos) {
  LinkTrigMemo memo;
  Vector5 q;
  q << 1.2, 1.9, 0.4, -0.3, 1.5707963267948966;
  const LinkTrig first = memo(q);
  for (Eigen::Index j = 0; j < 5; ++j) {
    EXPECT_EQ(first.sin_q(j), std::sin(q(j)));
    EXPECT_EQ(first.cos_q(j), std::cos(q(j)));
  }
  const LinkTrig& kept = memo(q);
  EXPECT_EQ(kept.sin_q, first.sin_q);
  EXPECT_EQ(kept.cos_q, first.cos_q);
  Vector5 other = q;
  other(2) = 0.0;
  EXPECT_FALSE(std::signbit(memo(other).sin_q(2)));
  other(2) = -0.0;
  EXPECT_TRUE(std::signbit(memo(other).sin_q(2)));
  const LinkTrig& again = memo(q);  // replaced in between: computed again, the same bits
  EXPECT_EQ(again.sin_q, first.sin_q);
  EXPECT_EQ(again.cos_q, first.cos_q);
}

// link_trig_rows is link_trig on every row, bit for bit, whatever repeats:
// a column held fixed (the case it copies for), a column that repeats then
// changes in its last bit, +0 followed by -0 (equal under ==, not in their
// sines), a repeated NaN, and rows that never repeat.
TEST(LinkTrig, RowsAreLinkTrigOfEachRowBitForBit) {
  const double pi_2 = 1.5707963267948966;
  Eigen::Matrix<double, Eigen::Dynamic, 5> Q(8, 5);
  for (Eigen::Index i = 0; i < Q.rows(); ++i) {
    const double s = static_cast<double>(i);
    Q(i, 0) = 0.3 + 0.1 * s;                           // never repeats
    Q(i, 1) = i < 4 ? 1.1 : std::nextafter(1.1, 2.0);  // repeats, then one ulp up
    Q(i, 2) = i % 2 == 0 ? 0.0 : -0.0;                 // +0, -0, +0, ...
    Q(i, 3) = i >= 5 ? std::nan("") : -0.7;            // repeats, then NaN repeated
    Q(i, 4) = pi_2;                                    // held fixed
  }
  std::vector<LinkTrig> rows;
  link_trig_rows(Q, rows);
  ASSERT_EQ(rows.size(), 8u);
  const auto same_bits = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (Eigen::Index i = 0; i < Q.rows(); ++i) {
    const LinkTrig expected = link_trig(Q.row(i).transpose());
    for (Eigen::Index j = 0; j < 5; ++j) {
      EXPECT_TRUE(same_bits(rows[i].sin_q(j), expected.sin_q(j))) << "row " << i << ", angle " << j;
      EXPECT_TRUE(same_bits(rows[i].cos_q(j), expected.cos_q(j))) << "row " << i << ", angle " << j;
    }
  }
  EXPECT_TRUE(std::signbit(rows[1].sin_q(2)));  // -0 after +0: not copied
  EXPECT_FALSE(std::signbit(rows[2].sin_q(2)));
}

}  // namespace
}  // namespace gaitlab
