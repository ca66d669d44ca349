#include "io/number_lists.hpp"

#include <cmath>
#include <stdexcept>

namespace gaitlab {
namespace {

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at; (at = text.find(separator, start)) != std::string::npos; start = at + 1) {
    parts.push_back(text.substr(start, at - start));
  }
  parts.push_back(text.substr(start));
  return parts;
}

bool blank(char c) { return c == ' ' || c == '\t'; }

}  // namespace

double parse_number(const std::string& text, const std::string& name) {
  std::size_t first = 0, last = text.size();
  while (first < last && blank(text[first])) ++first;
  while (last > first && blank(text[last - 1])) --last;
  const std::string core = text.substr(first, last - first);
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(core, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != core.size() || !std::isfinite(v)) {
    throw std::invalid_argument(name + ": '" + text + "' is not a finite number");
  }
  return v;
}

std::vector<std::string> parse_word_list(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (char c : text + " ") {
    if (blank(c) || c == ',') {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  return words;
}

namespace {

// A list's commas separate items: "0,,1", ",1" or "1," has an empty one
// (issue 35, D8: it read as 0, 1), which is a typo, not a list.
void require_no_empty_item(const std::string& text, const std::string& name) {
  bool item = false, comma = false;
  for (char c : text) {
    if (c == ',') {
      if (!item) throw std::invalid_argument(name + ": '" + text + "' has an empty item");
      item = false;
      comma = true;
    } else if (!blank(c)) {
      item = true;
    } else if (item) {
      comma = false;  // a blank ends an item as a comma would
    }
  }
  if (comma && !item) throw std::invalid_argument(name + ": '" + text + "' has an empty item");
}

}  // namespace

std::vector<double> parse_number_list(const std::string& text, const std::string& name) {
  require_no_empty_item(text, name);
  std::vector<double> values;
  for (const std::string& w : parse_word_list(text)) values.push_back(parse_number(w, name));
  return values;
}

std::vector<int> parse_integer_list(const std::string& text, const std::string& name) {
  require_no_empty_item(text, name);
  std::vector<int> values;
  for (const std::string& w : parse_word_list(text)) {
    const double v = parse_number(w, name);
    if (v != std::floor(v) || std::abs(v) > 2e9) {
      throw std::invalid_argument(name + ": '" + w + "' is not an integer");
    }
    values.push_back(static_cast<int>(v));
  }
  return values;
}

NumberRange parse_number_range(const std::string& text, const std::string& name) {
  const std::vector<std::string> parts = split(text, ':');
  if (parts.size() != 2) {
    throw std::invalid_argument(name + ": '" + text + "' is not LOWER:UPPER");
  }
  const NumberRange r{parse_number(parts[0], name), parse_number(parts[1], name)};
  if (r.lower > r.upper) {
    throw std::invalid_argument(name + ": lower bound " + parts[0] + " exceeds upper bound " +
                                parts[1]);
  }
  return r;
}

std::vector<double> parse_steps(const std::string& text, const std::string& name) {
  const std::vector<std::string> parts = split(text, ':');
  if (parts.size() == 1) return {parse_number(parts[0], name)};
  if (parts.size() != 3) {
    throw std::invalid_argument(name + ": '" + text + "' is not FIRST:LAST:STEP");
  }
  const double first = parse_number(parts[0], name), last = parse_number(parts[1], name),
               step = parse_number(parts[2], name);
  if (!(step > 0) || last < first) {
    throw std::invalid_argument(name + ": need FIRST <= LAST and STEP > 0");
  }
  // Index-based, with a tiny allowance for roundoff at the last value.
  const double count = std::floor((last - first) / step + 1e-9) + 1;
  if (count > 10000) throw std::invalid_argument(name + ": more than 10000 values");
  std::vector<double> values;
  for (long i = 0; i < static_cast<long>(count); ++i) {
    const double v = first + i * step;
    const double scale = std::pow(10.0, 11 - std::floor(std::log10(std::abs(v) + 1e-300)));
    values.push_back(v == 0 ? 0.0 : std::round(v * scale) / scale);
  }
  return values;
}

}  // namespace gaitlab
