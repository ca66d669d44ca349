#include "io/number_lists.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace gaitlab {
namespace {

TEST(NumberLists, ListsReadCommasAndBlanksAlike) {
  EXPECT_EQ(parse_number_list("0, 0.001,0.01  0.05", "levels"),
            (std::vector<double>{0, 0.001, 0.01, 0.05}));
  EXPECT_EQ(parse_integer_list("2000 5000", "evals"), (std::vector<int>{2000, 5000}));
  EXPECT_EQ(parse_word_list(" spec, periodic1  default "),
            (std::vector<std::string>{"spec", "periodic1", "default"}));
  EXPECT_TRUE(parse_number_list("", "levels").empty());
}

TEST(NumberLists, BadItemsNameTheSetting) {
  try {
    parse_number_list("0.1, x", "levels");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "levels: 'x' is not a finite number");
  }
  EXPECT_THROW(parse_number_list("nan", "levels"), std::invalid_argument);
  EXPECT_THROW(parse_number_list("1e400", "levels"), std::invalid_argument);
  EXPECT_THROW(parse_integer_list("2.5", "evals"), std::invalid_argument);
  EXPECT_THROW(parse_number(" 3 m", "speed"), std::invalid_argument);
  EXPECT_EQ(parse_number(" 2.3 ", "speed"), 2.3);
}

// Issue 35, D8: "0,,1" read as 0, 1. An empty item is a typo.
TEST(NumberLists, AnEmptyItemIsRefused) {
  for (const char* text : {"0,,1", "0, ,1", ",1", "1,", "1, 2,"}) {
    try {
      parse_number_list(text, "levels");
      ADD_FAILURE() << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "levels: '" + std::string(text) + "' has an empty item");
    }
    EXPECT_THROW(parse_integer_list(text, "evals"), std::invalid_argument) << text;
  }
  EXPECT_EQ(parse_number_list("0, 1 ,2 3", "levels"), (std::vector<double>{0, 1, 2, 3}));
}

TEST(NumberLists, RangesAndStepsAreTheTypedValues) {
  const NumberRange r = parse_number_range("0.2:1.5", "--tf-bounds");
  EXPECT_EQ(r.lower, 0.2);
  EXPECT_EQ(r.upper, 1.5);
  EXPECT_THROW(parse_number_range("1:0.5", "--tf-bounds"), std::invalid_argument);
  EXPECT_THROW(parse_number_range("1", "--tf-bounds"), std::invalid_argument);
  // 1.0 + 13 * 0.1 is the 2.3 a user types, not 2.3000000000000003.
  const std::vector<double> v = parse_steps("1.0:2.5:0.1", "--speeds");
  ASSERT_EQ(v.size(), 16u);
  EXPECT_EQ(v[13], 2.3);
  EXPECT_EQ(v.back(), 2.5);
  EXPECT_EQ(parse_steps("2.3", "--speeds"), std::vector<double>{2.3});
  EXPECT_THROW(parse_steps("1:2:0", "--speeds"), std::invalid_argument);
  EXPECT_THROW(parse_steps("0:1e9:1e-3", "--speeds"), std::invalid_argument);  // > 10000 values
}

}  // namespace
}  // namespace gaitlab
