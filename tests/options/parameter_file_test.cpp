#include "options/parameter_file.hpp"

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

using test::error_of;
using test::TempDir;
using test::write_text;

TEST(ParameterFile, OverridesOnlyTheGivenKeys) {
  TempDir dir;
  write_text(dir / "p.ini", "# a heavier subject\n[model]\nM6 = 60.5\ng = 1.62\n[other]\nx = 1\n");
  const ModelParameters p = read_parameter_file(dir / "p.ini");
  EXPECT_EQ(p.M6, 60.5);
  EXPECT_EQ(p.g, 1.62);
  EXPECT_EQ(p.M1, ModelParameters{}.M1);
}

TEST(ParameterFile, UnknownKeyIsNamed) {
  TempDir dir;
  write_text(dir / "p.ini", "[model]\nM7 = 1\n");
  const std::string message = error_of([&] { read_parameter_file(dir / "p.ini"); });
  EXPECT_EQ(message.rfind((dir / "p.ini").string() + ": unknown model parameter 'model.M7'", 0), 0u)
      << message;
}

TEST(ParameterFile, NonNumberIsNamed) {
  TempDir dir;
  write_text(dir / "p.ini", "[model]\nL1 = long\n");
  const std::string message = error_of([&] { read_parameter_file(dir / "p.ini"); });
  EXPECT_NE(message.find("model.L1"), std::string::npos) << message;
  EXPECT_NE(message.find("long"), std::string::npos) << message;
}

TEST(ParameterFile, InvalidValueIsNamedWithTheFile) {
  TempDir dir;
  write_text(dir / "p.ini", "[model]\nD4 = 0.6\n");
  EXPECT_EQ(
      error_of([&] { read_parameter_file(dir / "p.ini"); }),
      (dir / "p.ini").string() + ": model.D4 = 0.6: COM distance beyond its link (L4 = 0.55)");
  write_text(dir / "p.ini", "[model]\nM2 = nan\n");
  EXPECT_EQ(error_of([&] { read_parameter_file(dir / "p.ini"); }),
            (dir / "p.ini").string() + ": model.M2 is not a finite number");
}

TEST(ParameterFile, DefaultsNoneRequiresEveryKey) {
  TempDir dir;
  std::string text = "[model]\ndefaults = none\n";
  for (const ParameterField& f : parameter_fields()) {
    if (std::string(f.key) != "I3") text += std::string(f.key) + " = 0.1\n";
  }
  write_text(dir / "p.ini", text);
  EXPECT_EQ(error_of([&] { read_parameter_file(dir / "p.ini"); }),
            (dir / "p.ini").string() +
                ": missing key model.I3 (swing thigh inertia about its COM, kg m^2), required "
                "because model.defaults = none");
  write_text(dir / "p.ini", text + "I3 = 0.2\n");
  const ModelParameters p = read_parameter_file(dir / "p.ini");
  EXPECT_EQ(p.M6, 0.1);
  EXPECT_EQ(p.I3, 0.2);
}

TEST(ParameterFile, MissingFileIsReported) {
  TempDir dir;
  EXPECT_EQ(error_of([&] { read_parameter_file(dir / "none.ini"); }),
            (dir / "none.ini").string() + ": cannot open parameter file (not a readable file)");
}

// Defect 7 of the reliability issue: a directory, a misspelt section and a
// binary file each passed as an empty file and gave the paper's values.
TEST(ParameterFile, Defect7BadFilesDoNotPassAsEmpty) {
  TempDir dir;
  EXPECT_EQ(error_of([&] { read_parameter_file(dir.path()); }),
            dir.path().string() +
                ": is a directory, not a regular file (gaitlab reads its inputs from regular "
                "files)");
  write_text(dir / "typo.ini", "[modle]\nM1 = 9\n");
  EXPECT_EQ(error_of([&] { read_parameter_file(dir / "typo.ini"); }),
            (dir / "typo.ini").string() + ": no [model] section (the parameters go there)");
  write_text(dir / "bin.ini", std::string("\x7f"
                                          "ELF\x02\x01\x01\0\0\0",
                                          10));
  EXPECT_EQ(error_of([&] { read_parameter_file(dir / "bin.ini"); }),
            (dir / "bin.ini").string() + ": no [model] section (the parameters go there)");
}

}  // namespace
}  // namespace gaitlab
