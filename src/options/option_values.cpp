#include "options/option_values.hpp"

#include <charconv>

#include "io/numeric_csv.hpp"

namespace gaitlab {

po::typed_value<std::string>* seed_with_default(std::uint64_t value) {
  return po::value<std::string>()->default_value(std::to_string(value));
}

std::uint64_t seed_from(const po::variables_map& vm, const std::string& option) {
  const std::string text = vm[option].as<std::string>();
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  require(!text.empty() && ec == std::errc() && end == text.data() + text.size(), option,
          "must be a whole number 0 .. 18446744073709551615, not '" + text + "'");
  return seed;
}

po::typed_value<std::string>* threads_with_default(unsigned value) {
  return po::value<std::string>()->default_value(std::to_string(value));
}

unsigned threads_from(const po::variables_map& vm, const std::string& option) {
  const std::string text = vm[option].as<std::string>();
  unsigned threads = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), threads);
  require(!text.empty() && ec == std::errc() && end == text.data() + text.size() && threads <= 1024,
          option, "must be a whole number 0 (all cores) .. 1024, not '" + text + "'");
  return threads;
}

po::typed_value<double>* number_with_default(double value) {
  return po::value<double>()->default_value(value, format_double(value));
}

}  // namespace gaitlab
