// Issue 35's input defects, one test each (D5-D9): every input is a
// regular file of bounded size, every value is checked where it is read,
// and a bad one is refused with one line naming it, exit 1 for a file and 2
// for an option.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "io/json_file.hpp"
#include "support/gaitlab_command.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::gaitlab_within;
using test::lines;
using test::TempDir;

void expect_refused(const CommandResult& r, int status, const std::string& what,
                    const std::string& args) {
  EXPECT_EQ(r.status, status) << args << ": " << r.err;
  EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << args << ": " << r.err;
}

// D6: /dev/zero grew past 4 GB (inverse) or ended in std::bad_alloc
// (simulate, export-opensim); /dev/urandom hung. Each is refused at once
// (10 s is the limit a hang would hit), by kind, naming the path.
TEST(InputSafety, D6DevicesAreRefusedByKindAtOnce) {
  TempDir dir;
  const std::string out = (dir / "o.csv").string();
  for (const char* device : {"/dev/zero", "/dev/urandom"}) {
    const std::string d = device;
    for (const std::string& args :
         {"inverse --in " + d + " --out " + out,
          "inverse --in " + d + " --differentiate spline --out " + out,
          "simulate --torques " + d + " --out " + out,
          "export-opensim --trajectory " + d + " --out " + (dir / "x").string(),
          "optimize --params " + d + " --out " + (dir / "p").string()}) {
      expect_refused(gaitlab_within(dir, 10, args), 1, d + ": is a character device", args);
    }
  }
  EXPECT_FALSE(fs::exists(out));
}

// D5: one angle of 1e308 spun the spline past 120 s (the other methods
// refused it); every reader now bounds each schema column (io/
// trajectory_csv.cpp: +-1000 rad), so every method refuses it at once.
TEST(InputSafety, D5AnAbsurdAngleIsRefusedByEveryMethodAtOnce) {
  TempDir dir;
  std::string text = "t,th1,th2,th3,th4,th6\n";
  for (int i = 0; i < 20; ++i) {
    text += std::to_string(i * 0.01) + ",1.5,1.6,1.7,1.4," + (i == 3 ? "1e308" : "1.57") + "\n";
  }
  test::write_text(dir / "angles.csv", text);
  const std::string in = (dir / "angles.csv").string();
  for (const char* method : {"spline", "butterworth", "savgol", "central"}) {
    const std::string args =
        "inverse --in " + in + " --differentiate " + method + " --out " + (dir / "o.csv").string();
    expect_refused(gaitlab_within(dir, 10, args), 1,
                   in + ":5: column 'th6' = 1e+308 lies outside +-1000 rad", args);
  }
}

const fs::path kPlan = fs::path(GAITLAB_SOURCE_DIR) / "tests/report/fixtures/plan";

// The fixture plan with one change to its summary.json, as DIR/NAME.
fs::path changed_plan(const TempDir& dir, const std::string& name,
                      const std::function<void(Json&)>& change) {
  fs::copy(kPlan, dir / name, fs::copy_options::recursive);
  Json summary = read_json_file(dir / name / "summary.json");
  change(summary);
  test::write_text(dir / name / "summary.json", summary.dump());
  return dir / name;
}

// D7: absurd finite values reached the integrator or the writer and came
// back as a message about inf, a temporary, or no input at all. Each is
// now refused where it is read, naming the file (and key) or the option.
TEST(InputSafety, D7AbsurdValuesAreRefusedWhereTheyAreRead) {
  TempDir dir;
  const fs::path coefficient = changed_plan(
      dir, "coefficient", [](Json& s) { s["plan"]["coordinates"][1]["cosine"][0] = 1e300; });
  std::string args = "replay --plan " + coefficient.string() + " --out " + (dir / "r").string();
  expect_refused(gaitlab_within(dir, 10, args), 1,
                 "coordinates[1] (th2).cosine[0] (rad) = 1e+300 lies outside +-1000", args);
  const fs::path mass = changed_plan(dir, "mass", [](Json& s) { s["model"]["M6"] = 1e300; });
  args = "replay --plan " + mass.string() + " --out " + (dir / "r").string();
  expect_refused(gaitlab_within(dir, 10, args), 1, "model.M6 = 1e+300: must be at most 1e+05 kg",
                 args);
  args = "replay --plan " + kPlan.string() + " --atol 1e300 --out " + (dir / "r").string();
  expect_refused(gaitlab_within(dir, 10, args), 2, "atol", args);
  const std::string study = (dir / "s.ini").string();
  for (const auto& [key, what] : std::vector<std::pair<std::string, std::string>>{
           {"differentiate = savgol\nsavgol-window = 10", "[arm.a] savgol-window"},
           {"differentiate = butterworth\ncutoff = 0", "[arm.a] cutoff"}}) {
    test::write_text(study, "[study]\nplan = " + kPlan.string() +
                                "\nlevels = 0\ntrials = 1\n[arm.a]\nside = inverse\n" + key + "\n");
    args = "study " + study + " --out " + (dir / "st").string();
    expect_refused(gaitlab_within(dir, 10, args), 1, study + ": " + what, args);
  }
  test::write_text(study, "[study]\nplan = " + kPlan.string() +
                              "\nlevels = 1e300\ntrials = 1\n[arm.a]\nside = direct\n");
  args = "study " + study + " --out " + (dir / "st").string();
  expect_refused(gaitlab_within(dir, 10, args), 1, "levels must be in 0 .. 10, not 1e+300", args);
}

// D8: values that were silently accepted.
TEST(InputSafety, D8SilentlyAcceptedValuesAreRefused) {
  TempDir dir;
  const fs::path renamed =
      changed_plan(dir, "renamed", [](Json& s) { s["plan"]["coordinates"][0]["name"] = "th9"; });
  std::string args = "replay --plan " + renamed.string() + " --out " + (dir / "r").string();
  expect_refused(gaitlab_within(dir, 10, args), 1, "named \"th9\", expected \"th1\"", args);
  const std::string study = (dir / "s.ini").string();
  test::write_text(study, "[study]\nplan = " + kPlan.string() +
                              "\nlevels = 0\ntrials = 1\n[arm.a]\nside = direct\n"
                              "[arms.white]\nside = direct\n");
  args = "study " + study + " --out " + (dir / "st").string();
  expect_refused(gaitlab_within(dir, 10, args), 1, "[arms.white]: not a section of a study file",
                 args);
  test::write_text(study, "[study]\nplan = " + kPlan.string() +
                              "\nlevels = 0,,1\ntrials = 1\n[arm.a]\nside = direct\n");
  expect_refused(gaitlab_within(dir, 10, args), 1, "'0,,1' has an empty item", args);
  for (const char* bad : {"optimize --torque-limit-unit=bogus", "replay --scuff-depth=-1",
                          "replay --hyperextension-deg=-1", "replay --tilt-deg=-5",
                          "reproduce --fixed-tf-variants spec --fixed-tf-values=1e308"}) {
    args =
        std::string(bad) +
        (std::string(bad).rfind("replay", 0) == 0 ? " --plan " + kPlan.string() : std::string()) +
        " --out " + (dir / "x").string();
    const CommandResult r = gaitlab_within(dir, 30, args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  }
  const fs::path zero = changed_plan(dir, "zero", [](Json& s) { s["plan"]["duration"] = 0; });
  const fs::path light = changed_plan(dir, "light", [](Json& s) { s["model"]["M1"] = 0; });
  for (const fs::path& plan : {zero, light}) {
    for (const std::string& command : {std::string("tables "), std::string("plot ")}) {
      args = command + plan.string() + " --out " + (dir / "t").string();
      const CommandResult r = gaitlab_within(dir, 30, args);
      EXPECT_EQ(r.status, 1) << args << ": " << r.err;
      EXPECT_NE(r.err.find((plan / "summary.json").string()), std::string::npos) << r.err;
    }
  }
}

// D9: --starts had no upper limit.
TEST(InputSafety, D9StartsAreBounded) {
  TempDir dir;
  const std::string args = "optimize --starts=1000000000 --out " + (dir / "o").string();
  expect_refused(gaitlab_within(dir, 10, args), 2, "starts", args);
}

// D11: a study file with a UTF-8 byte-order mark was refused while the CSV
// and .mot readers skipped one.
TEST(InputSafety, D11AByteOrderMarkIsSkippedInIniFiles) {
  TempDir dir;
  const std::string study = (dir / "s.ini").string();
  test::write_text(study, "\xEF\xBB\xBF[study]\nplan = " + kPlan.string() +
                              "\nlevels = 0\ntrials = 1\n[arm.a]\nside = direct\n");
  const CommandResult r =
      gaitlab_within(dir, 60, "study " + study + " --out " + (dir / "st").string());
  EXPECT_EQ(r.status, 0) << r.err;
}

// D11: a JSON that is an array (or nested arrays a thousand deep) came back
// as nlohmann's "cannot use at() with array", naming no key; a reader's
// error inside another file's read named both files; an unwritable --out of
// plot was blamed on the input.
TEST(InputSafety, D11JsonAndNestedErrorsNameTheRightFile) {
  TempDir dir;
  fs::create_directories(dir / "array");
  test::write_text(dir / "array" / "summary.json", std::string(1000, '[') + std::string(1000, ']'));
  std::string args = "replay --plan " + (dir / "array").string() + " --out " + (dir / "r").string();
  expect_refused(gaitlab_within(dir, 10, args), 1,
                 (dir / "array" / "summary.json").string() + ": not a JSON object", args);
  fs::create_directories(dir / "half");
  fs::copy(kPlan / "summary.json", dir / "half" / "summary.json");  // no trajectory.csv
  args = "plot " + (dir / "half").string() + " --out " + (dir / "f").string();
  const CommandResult r = gaitlab_within(dir, 10, args);
  expect_refused(r, 1, (dir / "half" / "trajectory.csv").string() + ": cannot open", args);
  EXPECT_EQ(r.err.find("summary.json"), std::string::npos) << r.err;
  args = "plot " + kPlan.string() + " --out /proc/gaitlab_figures";
  const CommandResult unwritable = gaitlab_within(dir, 10, args);
  expect_refused(unwritable, 1, "/proc/gaitlab_figures", args);
  EXPECT_EQ(unwritable.err.find("summary.json"), std::string::npos) << unwritable.err;
}

}  // namespace
}  // namespace gaitlab
