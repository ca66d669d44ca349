#include "options/study_file.hpp"

#include <gtest/gtest.h>

#include <regex>

#include "io/file_error.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

using test::TempDir;
using test::write_text;

const char* kStudy =
    "[study]\n"
    "plan = results/first_step\n"
    "levels = 0, 0.01\n"
    "trials = 5\n"
    "seed = 3\n"
    "input = sampled\n"
    "rtol = 1e-10\n"
    "atol = 1e-12\n"
    "margin-before = 0.2\n"
    "[arm.noise]\n"
    "side = direct\n"
    "torque-noise = 1\n"
    "[arm.spline]\n"
    "side = inverse\n"
    "differentiate = spline\n"
    "spline-order = cubic\n";

TEST(StudyFile, LoadsEverySectionIntoTheDefinition) {
  TempDir dir;
  write_text(dir / "s.ini", kStudy);
  const StudyFile f = load_study_file(dir / "s.ini");
  const StudyDefinition& s = f.study;
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.levels, (std::vector<double>{0, 0.01}));
  EXPECT_EQ(s.trials, 5);
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.replay.input, ReplayInput::sampled);
  EXPECT_EQ(s.replay.integrator.rtol, 1e-10);
  EXPECT_EQ(s.replay.integrator.method, OdeMethod::erk);  // the default
  EXPECT_EQ(s.margins.before, 0.2);
  EXPECT_EQ(s.sample_rate, s.replay.sample_rate);
  ASSERT_EQ(s.arms.size(), 2u);
  EXPECT_EQ(s.arms[0].name, "noise");
  EXPECT_EQ(s.arms[0].direct.torque_noise, 1);
  EXPECT_EQ(s.arms[1].side, StudySide::inverse);
  EXPECT_EQ(s.arms[1].inverse.settings.spline.order, SplineOrder::cubic);
  EXPECT_EQ(*f.plan.directory, "results/first_step");
  EXPECT_FALSE(f.plan.speed);
}

// The Python module's dict: the same sections in memory load the same
// study, and their errors begin with the name given instead of a path.
TEST(StudyFile, SectionsInMemoryLoadAsTheFilesDo) {
  TempDir dir;
  write_text(dir / "s.ini", kStudy);
  const StudyFile from_file = load_study_file(dir / "s.ini");
  const IniSections memory(
      "study dict",
      {{"study",
        {{"plan", "results/first_step"},
         {"levels", "0, 0.01"},
         {"trials", "5"},
         {"seed", "3"},
         {"input", "sampled"},
         {"rtol", "1e-10"},
         {"atol", "1e-12"},
         {"margin-before", "0.2"}}},
       {"arm.noise", {{"side", "direct"}, {"torque-noise", "1"}}},
       {"arm.spline",
        {{"side", "inverse"}, {"differentiate", "spline"}, {"spline-order", "cubic"}}}});
  const StudyFile from_memory = load_study(memory, "s");
  const StudyDefinition &a = from_file.study, &b = from_memory.study;
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.levels, b.levels);
  EXPECT_EQ(a.trials, b.trials);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.replay.input, b.replay.input);
  EXPECT_EQ(a.replay.integrator.rtol, b.replay.integrator.rtol);
  EXPECT_EQ(a.replay.integrator.atol, b.replay.integrator.atol);
  EXPECT_EQ(a.margins.before, b.margins.before);
  ASSERT_EQ(b.arms.size(), 2u);
  EXPECT_EQ(b.arms[0].direct.torque_noise, 1);
  EXPECT_EQ(b.arms[1].inverse.settings.spline.order, SplineOrder::cubic);
  EXPECT_EQ(from_file.plan.directory, from_memory.plan.directory);

  const IniSections unknown_key("study dict",
                                {{"study", {{"levels", "0"}, {"plan", "p"}}},
                                 {"arm.a", {{"side", "direct"}, {"torque-nosie", "1"}}}});
  try {
    load_study(unknown_key, "s");
    FAIL() << "an unknown key was accepted";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()), "study dict: [arm.a] torque-nosie: not an option of [arm.a]");
  }
  const IniSections bad_value("study dict",
                              {{"study", {{"levels", "0"}, {"trials", "many"}, {"plan", "p"}}}});
  try {
    load_study(bad_value, "s");
    FAIL() << "trials = many was accepted";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("study dict: ", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("trials"), std::string::npos) << e.what();
  }
}

TEST(StudyFile, TheCommandLinesOverridesReplaceTrialsAndPlan) {
  TempDir dir;
  write_text(dir / "s.ini", kStudy);
  const StudyFile f = load_study_file(dir / "s.ini", {9, std::filesystem::path("elsewhere")});
  EXPECT_EQ(f.study.trials, 9);
  EXPECT_EQ(*f.plan.directory, "elsewhere");
}

// Each error is a FileError naming the file, the section and the key.
std::string error_of(const TempDir& dir, const std::string& text) {
  write_text(dir / "s.ini", text);
  try {
    load_study_file(dir / "s.ini");
  } catch (const FileError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(StudyFile, EveryErrorNamesTheFileSectionAndKey) {
  TempDir dir;
  const std::string file = (dir / "s.ini").string();
  std::string study = kStudy;
  EXPECT_EQ(error_of(dir, std::string(kStudy) + "sied = inverse\n"),
            file + ": [arm.spline] sied: not an option of [arm.spline]");
  EXPECT_EQ(error_of(dir, std::regex_replace(study, std::regex("side = direct"), "side = up")),
            file + ": [arm.noise] side: unknown side 'up' (choices: direct, inverse)");
  EXPECT_EQ(error_of(dir, std::regex_replace(study, std::regex("rtol = 1e-10"), "rtol = 0")),
            file + ": [study] rtol must be in 1e-15 .. 0.1");
  EXPECT_EQ(error_of(dir, std::regex_replace(study, std::regex("levels = 0, 0.01"), "levels = -1")),
            file + ": [study] levels must be in 0 .. 10, not -1");
  EXPECT_EQ(error_of(dir, std::regex_replace(study, std::regex("plan = .*\n"), "")),
            file + ": [study] needs exactly one of plan and speed");
  EXPECT_NE(error_of(dir, std::regex_replace(study, std::regex("levels = .*\n"), ""))
                .find(file + ": [study] "),
            std::string::npos);
  EXPECT_EQ(
      error_of(dir, std::regex_replace(study, std::regex("torque-noise = 1"), "torque-noise = -1")),
      file + ": [arm.noise] perturbation scales must be finite and not negative");
  EXPECT_NE(error_of(dir, "[study]\nplan = x\nlevels = 0.1\n").find("no [arm.NAME] sections"),
            std::string::npos);
  EXPECT_THROW(load_study_file(dir / "missing.ini"), FileError);
  EXPECT_THROW(load_study_file(dir.path()), FileError);  // a directory is no study file
}

}  // namespace
}  // namespace gaitlab
