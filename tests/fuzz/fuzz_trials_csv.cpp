// The study readers merge relies on: trials.csv and deviation_curves.csv.
#include "fuzz_input.hpp"
#include "results/trials_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitlab;
  static const std::filesystem::path file = fuzz::input_file("trials", ".csv");
  fuzz::write_input(file, data, size);
  fuzz::read_or_refuse(file, [](const auto& p) {
    std::vector<TrialRecord> records = read_trials_csv(p);
    read_deviation_curves_csv(p, records);
  });
  fuzz::read_or_refuse(file, [](const auto& p) {
    std::vector<TrialRecord> records(1);
    records[0].arm = "noise";
    read_deviation_curves_csv(p, records);
  });
  return 0;
}
