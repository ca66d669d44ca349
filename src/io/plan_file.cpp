#include "io/plan_file.hpp"

#include <fstream>
#include <stdexcept>

#include "model/types.hpp"
#include "util/format_double.hpp"

namespace gaitlab {
namespace {

Json state_json(const BoundaryState& s) { return Json::array({s.value, s.rate, s.acceleration}); }

BoundaryState state_from(const Json& j) {
  if (!j.is_array() || j.size() != 3)
    throw std::runtime_error("expected [value, rate, acceleration]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

PlannedMotion plan_from(const Json& plan, const char* key) {
  try {
    const double duration = plan.at("duration").get<double>();
    // A step lasts tenths of a second; anything outside 1 ms .. 100 s is no
    // plan of this lab (and 1e308 would overflow every sample count).
    if (!(duration >= 1e-3 && duration <= 100)) {
      throw std::runtime_error("duration " + format_double(duration) +
                               " s lies outside 0.001 .. 100 s");
    }
    const Json& c = plan.at("coordinates");
    if (!c.is_array() || c.size() != 5) throw std::runtime_error("coordinates: expected 5 entries");
    const auto coordinate = [&](std::size_t j) {
      return QuinticFourier(state_from(c[j].at("start")), state_from(c[j].at("end")),
                            c[j].at("cosine").get<std::vector<double>>(),
                            c[j].at("sine").get<std::vector<double>>(), duration);
    };
    return PlannedMotion(
        {coordinate(0), coordinate(1), coordinate(2), coordinate(3), coordinate(4)});
  } catch (const Json::exception& e) {
    throw std::runtime_error(std::string(key) + ": " + json_error_text(e));
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(key) + ": " + e.what());
  }
}

}  // namespace

Json plan_json(const PlannedMotion& plan) {
  Json coordinates = Json::array();
  for (Eigen::Index j = 0; j < 5; ++j) {
    const QuinticFourier& c = plan.coordinate(j);
    coordinates.push_back({{"name", "th" + std::to_string(kLinkNumber[j])},
                           {"start", state_json(c.start())},
                           {"end", state_json(c.end())},
                           {"cosine", c.cosine()},
                           {"sine", c.sine()}});
  }
  return {{"duration", plan.duration()}, {"coordinates", coordinates}};
}

PlanFile read_plan_file(const std::filesystem::path& path) {
  const std::filesystem::path file =
      std::filesystem::is_directory(path) ? path / "summary.json" : path;
  std::ifstream in(file);
  if (!in || !std::filesystem::is_regular_file(file))
    throw FileError(file.string() + ": cannot open plan (summary.json of gaitlab optimize)");
  return named_with_file(file, [&] {
    const Json summary = Json::parse(in);
    PlanFile out{file, ModelParameters{}, plan_from(summary.at("plan"), "plan"), std::nullopt};
    if (summary.contains("steady_plan")) {
      out.continuation = plan_from(summary.at("steady_plan"), "steady_plan");
    }
    const Json& model = summary.at("model");
    for (const ParameterField& f : parameter_fields())
      out.model.*f.member = model.at(f.key).get<double>();
    // A plan written before the feet had contact parameters has the
    // defaults (docs/spec-extensions.md, "Ground contact").
    for (const ParameterField& f : contact_parameter_fields()) {
      if (model.contains(f.key)) out.model.*f.member = model.at(f.key).get<double>();
    }
    validate(out.model);
    return out;
  });
}

}  // namespace gaitlab
