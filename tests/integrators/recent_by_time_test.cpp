#include "integrators/recent_by_time.hpp"

#include <gtest/gtest.h>

namespace gaitlab {
namespace {

TEST(RecentByTime, KeepsTheLastNTimesByTheirBytes) {
  RecentByTime<int, 3> kept;
  EXPECT_EQ(kept.find(0.0), nullptr);
  kept.add(0.0) = 10;
  kept.add(0.5) = 20;
  EXPECT_EQ(kept.find(-0.0), nullptr);  // -0 is another time
  ASSERT_NE(kept.find(0.5), nullptr);
  EXPECT_EQ(*kept.find(0.5), 20);
  kept.add(1.0) = 30;
  kept.add(1.5) = 40;  // the fourth replaces the oldest, 0.0
  EXPECT_EQ(kept.find(0.0), nullptr);
  EXPECT_EQ(*kept.find(0.5), 20);
  EXPECT_EQ(*kept.find(1.5), 40);
  kept.clear();
  EXPECT_EQ(kept.find(1.5), nullptr);
}

}  // namespace
}  // namespace gaitlab
