// The model parameter file (--params): a [model] section of numbers.
#include "fuzz_input.hpp"
#include "options/parameter_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitlab;
  static const std::filesystem::path file = fuzz::input_file("params", ".ini");
  fuzz::write_input(file, data, size);
  fuzz::read_or_refuse(file, [](const auto& p) { read_parameter_file(p); });
  return 0;
}
