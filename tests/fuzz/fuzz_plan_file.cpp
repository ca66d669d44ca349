// The JSON readers: a plan (summary.json of gaitlab optimize) and the
// record every result file carries.
#include "fuzz_input.hpp"
#include "io/json_file.hpp"
#include "io/plan_file.hpp"
#include "io/result_record.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitlab;
  static const std::filesystem::path file = fuzz::input_file("plan", ".json");
  fuzz::write_input(file, data, size);
  fuzz::read_or_refuse(file, [](const auto& p) { read_plan_file(p); });
  fuzz::read_or_refuse(file, [](const auto& p) {
    named_with_file(p, [&] { read_record(read_json_file(p), p.string()); });
  });
  return 0;
}
