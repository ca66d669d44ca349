#include "options/option_error_text.hpp"

namespace gaitlab {
namespace {

namespace po = boost::program_options;

// A copy of the error whose substitutions are its own to sanitise: what()
// replaces each placeholder by its substitution until none is left, so a
// substitution that holds a placeholder never ends (Boost 1.74's
// error_with_option_name::replace_token).
struct Sanitised : po::error_with_option_name {
  explicit Sanitised(const po::error_with_option_name& e) : po::error_with_option_name(e) {
    for (auto& [name, value] : m_substitutions) value = escaped(value);
    for (auto& [name, pair] : m_substitution_defaults) pair.second = escaped(pair.second);
  }
  // Each '%' as the fullwidth percent sign U+FF05, which reads the same and
  // is no placeholder.
  static std::string escaped(const std::string& text) {
    std::string out;
    for (char c : text) out += c == '%' ? std::string("\xEF\xBC\x85") : std::string(1, c);
    return out;
  }
};

}  // namespace

std::string safe_what(const po::error& e) {
  if (const auto* named = dynamic_cast<const po::error_with_option_name*>(&e)) {
    return Sanitised(*named).what();
  }
  return e.what();
}

}  // namespace gaitlab
