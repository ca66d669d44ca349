// Numbers and lists of numbers as a user types them in an option or an INI
// key: one finite number, a comma- or space-separated list, a range
// LOWER:UPPER, steps FIRST:LAST:STEP. One parser for all, so every list in
// the lab reads the same. Errors name the setting: "levels: 'x' is not a
// finite number".
#pragma once

#include <string>
#include <vector>

namespace gaitlab {

// A finite number, the whole text (surrounding blanks allowed).
double parse_number(const std::string& text, const std::string& name);

// Items separated by commas or blanks (or both), each a finite number
// (parse_integer_list: each a whole number); an empty item between commas
// ("0,,1", "1,") is refused, naming the setting.
std::vector<double> parse_number_list(const std::string& text, const std::string& name);
std::vector<int> parse_integer_list(const std::string& text, const std::string& name);
// Words separated by blanks or commas.
std::vector<std::string> parse_word_list(const std::string& text);

struct NumberRange {
  double lower = 0;
  double upper = 0;
};
// "a:b" with a <= b.
NumberRange parse_number_range(const std::string& text, const std::string& name);

// "v" -> {v}; "a:b:c" -> a, a + c, ... <= b (at most 10000 values), each
// rounded to 12 significant digits so that 1.0 + 13 * 0.1 is the 2.3 a user
// types.
std::vector<double> parse_steps(const std::string& text, const std::string& name);

}  // namespace gaitlab
