#include "options/option_values.hpp"

#include <gtest/gtest.h>

#include "io/file_error.hpp"
#include "options/integrator_options.hpp"
#include "options/option_error_text.hpp"

namespace gaitlab {
namespace {

po::variables_map parse(const po::options_description& o, std::vector<std::string> args) {
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(o).run(), vm);
  po::notify(vm);
  return vm;
}

TEST(OptionValues, ABadValueNamesItsOption) {
  const po::options_description o = replay_options(ReplaySettings{}, "Hz");
  try {
    replay_settings_from(parse(o, {"--rtol", "-1"}));
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.option(), "rtol");
    EXPECT_STREQ(e.what(), "--rtol must be in 1e-15 .. 0.1");
  }
  try {
    replay_settings_from(parse(o, {"--method", "rk4"}));
    FAIL();
  } catch (const OptionError& e) {
    EXPECT_EQ(e.option(), "method");
    EXPECT_NE(std::string(e.what()).find("unknown method 'rk4'"), std::string::npos);
  }
  EXPECT_THROW(replay_settings_from(parse(o, {"--points", "1"})), OptionError);
  EXPECT_THROW(replay_settings_from(parse(o, {"--stop-on", "touchdown"})), OptionError);
  const ReplaySettings s = replay_settings_from(parse(o, {"--input", "sampled", "--fs", "200"}));
  EXPECT_EQ(s.input, ReplayInput::sampled);
  EXPECT_EQ(s.sample_rate, 200);
}

TEST(OptionValues, BoostsPlaceholdersArePrintedNotExpanded) {
  // Boost 1.74's what() loops for ever when a substitution holds a
  // placeholder; safe_what prints it.
  const po::options_description o = replay_options(ReplaySettings{}, "Hz");
  try {
    parse(o, {"--rtol", "%value%"});
    FAIL();
  } catch (const po::error& e) {
    const std::string text = safe_what(e);
    EXPECT_NE(text.find("rtol"), std::string::npos) << text;
    EXPECT_EQ(text.find("%value%"), std::string::npos) << text;
  }
  try {
    parse(o, {"--%canonical_option%"});
    FAIL();
  } catch (const po::error& e) {
    EXPECT_FALSE(safe_what(e).empty());
  }
}

}  // namespace
}  // namespace gaitlab
