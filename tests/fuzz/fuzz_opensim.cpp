// OpenSim's Storage files (.mot, .sto): the table reader and the motion and
// moment readers on top of it.
#include "fuzz_input.hpp"
#include "io/opensim_files.hpp"
#include "io/opensim_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitlab;
  static const std::filesystem::path file = fuzz::input_file("opensim", ".sto");
  fuzz::write_input(file, data, size);
  fuzz::read_or_refuse(file, [](const auto& p) { read_opensim_table(p); });
  fuzz::read_or_refuse(file, [](const auto& p) { read_opensim_angles(p); });
  fuzz::read_or_refuse(file, [](const auto& p) { read_opensim_moments(p); });
  return 0;
}
