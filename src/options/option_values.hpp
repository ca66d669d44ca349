// What every option declaration shares: Boost.Program_options under one
// name, a number option whose default prints in shortest form, and the
// error a bad option value raises, which names the option so that the
// command line can say where it came from (the command line: usage, exit 2;
// a --config file: that file's section and key, exit 1).
#pragma once

#include <boost/program_options.hpp>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace gaitlab {

namespace po = boost::program_options;

// A bad value of option `option` (its name without dashes); what() is the
// whole message, naming the option ("--starts must be at least 1").
class OptionError : public std::invalid_argument {
 public:
  OptionError(std::string option, const std::string& message)
      : std::invalid_argument(message), option_(std::move(option)) {}
  const std::string& option() const { return option_; }

 private:
  std::string option_;
};

// Throws OptionError("name", "--name " + what) unless ok.
inline void require(bool ok, const std::string& name, const std::string& what) {
  if (!ok) throw OptionError(name, "--" + name + " " + what);
}

// f(), a std::invalid_argument from it (an unknown name, a malformed list)
// turned into OptionError naming the option.
template <typename F>
auto for_option(const std::string& option, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const OptionError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw OptionError(option, "--" + option + ": " + e.what());
  }
}

// f(), a std::invalid_argument from it, whose message already names the
// option ("--speeds: ..."), turned into OptionError as it is.
template <typename F>
auto as_option_error(const std::string& option, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const OptionError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw OptionError(option, e.what());
  }
}

// The option's string value through `parse` (parse_ode_method, ...).
template <typename Parse>
auto parsed(const po::variables_map& vm, const std::string& option, Parse&& parse) {
  return for_option(option, [&] { return parse(vm[option].as<std::string>()); });
}

// A seed or a thread count, read from its text: Boost would take "-1" for
// 2^64 - 1 (or 4294967295 threads). Seeds are decimal digits only, thread
// counts 0 (all cores) .. 1024.
po::typed_value<std::string>* seed_with_default(std::uint64_t value);
std::uint64_t seed_from(const po::variables_map& vm, const std::string& option);
po::typed_value<std::string>* threads_with_default(unsigned value);
unsigned threads_from(const po::variables_map& vm, const std::string& option);

// A double option with its default shown in shortest form ("2.3", not
// Boost's "2.2999999999999998").
po::typed_value<double>* number_with_default(double value);

}  // namespace gaitlab
