#include "io/result_record.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

TEST(ResultRecord, Sha1MatchesTheStandardsTestVectors) {
  // FIPS 180-2, Appendix A: "abc" and the empty message.
  EXPECT_EQ(sha1_hex("abc"), "a9993e364706816aba3e25717850c26c9cd0d89d");
  EXPECT_EQ(sha1_hex(""), "da39a3ee5e6b4b0d3255bfef95601890afd80709");
}

TEST(ResultRecord, AFileIsHashedInChunksToTheStandardsLongVector) {
  // FIPS 180-2, Appendix A.3: a million 'a's, read in 64 KiB chunks (15
  // whole ones and a part) by input_file.
  test::TempDir dir;
  test::write_text(dir / "a.txt", std::string(1000000, 'a'));
  EXPECT_EQ(input_file("plan", dir / "a.txt").sha1, "34aa973cd4c4daa4f61eeb2bdbad27316534016f");
  EXPECT_EQ(sha1_hex(std::string(1000000, 'a')), "34aa973cd4c4daa4f61eeb2bdbad27316534016f");
}

TEST(ResultRecord, RoundTripsThroughJsonAndHashesItsInputs) {
  test::TempDir dir;
  test::write_text(dir / "plan.json", "{}");
  ResultRecord r;
  r.version = "0.1.0 (test)";
  r.command = "replay";
  r.command_line = {"gaitlab", "replay", "--plan", "p"};
  r.config_file = "c.ini";
  r.seed = 7;
  r.settings = {{"rtol", 1e-9}};
  r.inputs = {input_file("plan", dir / "plan.json")};
  EXPECT_EQ(r.inputs[0].sha1, sha1_hex("{}"));
  const Json file = {{"record", record_json(r)}, {"other", 1}};
  const ResultRecord back = read_record(file, "x.json");
  EXPECT_EQ(back.version, r.version);
  EXPECT_EQ(back.command_line, r.command_line);
  EXPECT_EQ(back.config_file, r.config_file);
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.settings, r.settings);
  ASSERT_EQ(back.inputs.size(), 1u);
  EXPECT_EQ(back.inputs[0].sha1, r.inputs[0].sha1);
  EXPECT_EQ(provenance_text(back, "From gaitlab replay"),
            "From gaitlab replay, config c.ini; gaitlab 0.1.0 (test)");
}

TEST(ResultRecord, AFileWithoutOneIsNamed) {
  EXPECT_THROW(read_record(Json{{"x", 1}}, "old.json"), std::runtime_error);
  try {
    read_record(Json{{"x", 1}}, "old.json");
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("old.json: not a gaitlab result record", 0), 0u);
  }
  test::TempDir dir;
  EXPECT_THROW(input_file("plan", dir / "missing.json"), std::runtime_error);
}

}  // namespace
}  // namespace gaitlab
