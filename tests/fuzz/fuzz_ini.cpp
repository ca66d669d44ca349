// The INI readers: a --config file's [optimize] section through a command's
// options, a study file's [study] and [arm.NAME] sections, and a gain-scan
// file's [scan] section.
#include "fuzz_input.hpp"
#include "options/first_step_options.hpp"
#include "options/ini_sections.hpp"
#include "options/study_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitlab;
  static const std::filesystem::path file = fuzz::input_file("ini", ".ini");
  fuzz::write_input(file, data, size);
  fuzz::read_or_refuse(file, [](const auto& p) { load_study_file(p); });
  fuzz::read_or_refuse(file, [](const auto& p) { load_gain_scan_file(p); });
  fuzz::read_or_refuse(file, [](const auto& p) {
    po::options_description options;
    options.add(first_step_problem_options()).add(solver_options());
    po::variables_map vm;
    store_config_section(p, "optimize", options, vm);
  });
  return 0;
}
