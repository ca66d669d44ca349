// gaitlab replay and gaitlab simulate with --feedback, end to end.
#include <gtest/gtest.h>

#include "io/json_file.hpp"
#include "support/gaitlab_command.hpp"

namespace gaitlab {
namespace {

using test::CommandResult;
using test::gaitlab;
using test::lines;
using test::read_text;
using test::TempDir;

TEST(CliFeedback, ReplayAndSimulateCloseTheLoopAndSayHow) {
  TempDir dir;
  const std::string plan = (dir / "plan").string();
  CommandResult r = gaitlab(dir, "optimize --out " + plan);
  ASSERT_EQ(r.status, 0) << r.err;

  // Open loop: the record has no feedback, as before.
  r = gaitlab(dir, "replay --plan " + plan + " --input sampled --out " + (dir / "open").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Json open = Json::parse(read_text(dir / "open" / "replay.json"));
  EXPECT_FALSE(open.contains("feedback"));
  EXPECT_FALSE(open["record"]["settings"]["replay"].contains("feedback"));

  // Computed torque around the sampled torques holds the step; the record
  // says the law and the loop's share of the torque.
  r = gaitlab(dir, "replay --plan " + plan +
                       " --input sampled --feedback computed_torque --omega 15 --delay 0.02 "
                       "--torque-limit 1000 --out " +
                       (dir / "closed").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Json closed = Json::parse(read_text(dir / "closed" / "replay.json"));
  EXPECT_EQ(closed["record"]["settings"]["replay"]["feedback"]["law"], "computed_torque");
  EXPECT_EQ(closed["record"]["settings"]["replay"]["feedback"]["delay_s"], 0.02);
  EXPECT_GT(closed["feedback"]["torque_share"].get<double>(), 0.0);
  EXPECT_LT(closed["deviation"]["max_angle_deg"].get<double>(),
            open["deviation"]["max_angle_deg"].get<double>());
  EXPECT_EQ(closed["simulation"]["status"], "completed");

  // simulate tracks a plan given with --plan.
  const std::string torques = (dir / "open" / "replay.csv").string();
  r = gaitlab(dir, "simulate --torques " + torques + " --feedback pd --omega 10 --plan " + plan +
                       " --out " + (dir / "sim.csv").string());
  EXPECT_EQ(r.status, 0) << r.err;

  // Bad input: one line naming the option, exit 2.
  for (const std::string& bad :
       {"replay --plan " + plan + " --omega 5", "replay --plan " + plan + " --feedback pid",
        "replay --plan " + plan + " --feedback pd --delay 2",
        "replay --plan " + plan + " --feedback pd --method bdf --iteration newton",
        "simulate --torques " + torques + " --feedback pd --out " + (dir / "x.csv").string()}) {
    r = gaitlab(dir, bad);
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_EQ(lines(r.err), 1) << bad << ": " << r.err;
  }
}

}  // namespace
}  // namespace gaitlab
