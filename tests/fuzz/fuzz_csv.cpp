// The CSV readers: numbers under a header (every trajectory-schema reader on
// top of it) and the text tables of study results.
#include "fuzz_input.hpp"
#include "io/numeric_csv.hpp"
#include "io/text_csv.hpp"
#include "io/trajectory_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitlab;
  static const std::filesystem::path file = fuzz::input_file("csv", ".csv");
  fuzz::write_input(file, data, size);
  fuzz::read_or_refuse(file, [](const auto& p) { read_numeric_csv(p); });
  fuzz::read_or_refuse(file, [](const auto& p) { read_text_csv(p); });
  fuzz::read_or_refuse(file, [](const auto& p) { read_trajectory_csv(p); });
  fuzz::read_or_refuse(file, [](const auto& p) { read_kinematics_csv(p); });
  fuzz::read_or_refuse(file, [](const auto& p) { read_angles_csv(p); });
  fuzz::read_or_refuse(file, [](const auto& p) { read_torque_csv(p); });
  return 0;
}
