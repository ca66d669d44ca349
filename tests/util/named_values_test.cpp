#include "util/named_values.hpp"

#include <gtest/gtest.h>

namespace gaitlab {
namespace {

enum class Fruit { apple, pear };
constexpr Named<Fruit> kFruits[] = {{Fruit::apple, "apple"}, {Fruit::pear, "pear"}};

TEST(NamedValues, NamesRoundTripAndUnknownOnesListTheChoices) {
  EXPECT_EQ(parse_named(kFruits, "pear", "fruit"), Fruit::pear);
  EXPECT_EQ(name_of(kFruits, Fruit::apple), "apple");
  try {
    parse_named(kFruits, "plum", "fruit");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown fruit 'plum' (choices: apple, pear)");
  }
}

}  // namespace
}  // namespace gaitlab
