#include "io/plan_file.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "io/input_file_check.hpp"
#include "model/types.hpp"
#include "util/format_double.hpp"

namespace gaitlab {
namespace {

Json state_json(const BoundaryState& s) { return Json::array({s.value, s.rate, s.acceleration}); }

// The ranges the trajectory readers accept (io/trajectory_csv.cpp, docs/
// reliability.md "Limits"): a plan beyond them would overflow its samples
// (issue 35, D7: a coefficient of 1e300 reached the writer as inf).
constexpr double kMaxAngle = 1e3, kMaxRate = 1e5, kMaxAcceleration = 1e7;

double bounded(const Json& j, double bound, const std::string& what) {
  const double v = j.get<double>();
  if (!(std::abs(v) <= bound)) {
    throw std::runtime_error(what + " = " + format_double(v) + " lies outside +-" +
                             format_double(bound));
  }
  return v;
}

BoundaryState state_from(const Json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3)
    throw std::runtime_error(what + ": expected [value, rate, acceleration]");
  return {bounded(j[0], kMaxAngle, what + " value (rad)"),
          bounded(j[1], kMaxRate, what + " rate (rad/s)"),
          bounded(j[2], kMaxAcceleration, what + " acceleration (rad/s^2)")};
}

std::vector<double> coefficients_from(const Json& j, const std::string& what) {
  if (!j.is_array() || j.size() > 50) {
    throw std::runtime_error(what + ": expected at most 50 Fourier coefficients");
  }
  std::vector<double> v;
  for (std::size_t k = 0; k < j.size(); ++k) {
    v.push_back(bounded(j[k], kMaxAngle, what + "[" + std::to_string(k) + "] (rad)"));
  }
  return v;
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
      // Each named for its place, in q order (issue 35, D8: "th9" or a
      // second "th1" passed).
      const std::string name = "th" + std::to_string(kLinkNumber[j]);
      if (c[j].contains("name") && c[j].at("name") != name) {
        throw std::runtime_error("coordinates[" + std::to_string(j) + "]: named " +
                                 c[j].at("name").dump() + ", expected \"" + name +
                                 "\" (th1, th2, th3, th4, th6 in that order)");
      }
      const std::string what = "coordinates[" + std::to_string(j) + "] (" + name + ")";
      const std::vector<double> cosine = coefficients_from(c[j].at("cosine"), what + ".cosine");
      const std::vector<double> sine = coefficients_from(c[j].at("sine"), what + ".sine");
      if (cosine.size() != sine.size()) {
        throw std::runtime_error(what + ": as many sine as cosine coefficients needed");
      }
      return QuinticFourier(state_from(c[j].at("start"), what + ".start"),
                            state_from(c[j].at("end"), what + ".end"), cosine, sine, duration);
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
  require_input_file(file, kMaxDocumentBytes);
  std::ifstream in(file);
  if (!in || !std::filesystem::is_regular_file(file))
    throw FileError(file.string() + ": cannot open plan (summary.json of gaitlab optimize)");
  return named_with_file(file, [&] {
    const Json summary = Json::parse(in);
    if (!summary.is_object()) {
      throw std::runtime_error(std::string("not a JSON object (gaitlab optimize's summary.json), "
                                           "but ") +
                               summary.type_name());
    }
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
