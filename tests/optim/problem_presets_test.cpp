#include "optim/problem_presets.hpp"

#include <gtest/gtest.h>

#include <set>

#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

TEST(ProblemPresets, SpecIsTheSpecsFirstStep) {
  const FirstStepProblem spec(FiveLinkModel(), problem_preset("spec"));
  const FirstStepProblem plain(FiveLinkModel(), FirstStepDefinition{});
  EXPECT_EQ(spec.variable_names(), plain.variable_names());
  EXPECT_EQ(spec.equality_names(), plain.equality_names());
  EXPECT_EQ(spec.inequality_count(), plain.inequality_count());
}

TEST(ProblemPresets, EveryPresetIsASolvableProblemWithADistinctName) {
  std::set<std::string> names;
  for (const ProblemPreset& p : problem_presets()) {
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_NO_THROW(FirstStepProblem(FiveLinkModel(), p.definition())) << p.name;
  }
  EXPECT_TRUE(names.count(kDefaultProblem));
  EXPECT_EQ(problem_preset("periodic3").steady_steps, 3);
  EXPECT_EQ(problem_preset("hip_height_path").hip_height_bound, HipHeightBound::path);
  EXPECT_NE(test::error_of([] { problem_preset("paper"); }).find("unknown problem 'paper'"),
            std::string::npos);
}

}  // namespace
}  // namespace gaitlab
