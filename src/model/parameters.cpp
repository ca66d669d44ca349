#include "model/parameters.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "util/format_double.hpp"

namespace gaitlab {
namespace {

using P = ModelParameters;
// The rigid-body fields, then the contact fields: one table, two views.
constexpr std::size_t kRigidBodyFields = 22;
constexpr std::array<ParameterField, kRigidBodyFields + 3> kFields{{
    {"L0", &P::L0, "m", "stance foot length (ankle to toe)"},
    {"L1", &P::L1, "m", "stance shank length (ankle to knee)"},
    {"L2", &P::L2, "m", "stance thigh length (knee to hip)"},
    {"L3", &P::L3, "m", "swing thigh length (hip to knee)"},
    {"L4", &P::L4, "m", "swing shank length (knee to ankle)"},
    {"L5", &P::L5, "m", "swing foot length (ankle to toe)"},
    {"D1", &P::D1, "m", "stance shank COM distance from the ankle"},
    {"D2", &P::D2, "m", "stance thigh COM distance from the knee"},
    {"D3", &P::D3, "m", "swing thigh COM distance from the hip"},
    {"D4", &P::D4, "m", "swing shank COM distance from the knee"},
    {"D6", &P::D6, "m", "HAT COM distance from the hip"},
    {"M1", &P::M1, "kg", "stance shank mass"},
    {"M2", &P::M2, "kg", "stance thigh mass"},
    {"M3", &P::M3, "kg", "swing thigh mass"},
    {"M4", &P::M4, "kg", "swing shank mass"},
    {"M6", &P::M6, "kg", "HAT mass"},
    {"I1", &P::I1, "kg m^2", "stance shank inertia about its COM"},
    {"I2", &P::I2, "kg m^2", "stance thigh inertia about its COM"},
    {"I3", &P::I3, "kg m^2", "swing thigh inertia about its COM"},
    {"I4", &P::I4, "kg m^2", "swing shank inertia about its COM"},
    {"I6", &P::I6, "kg m^2", "HAT inertia about its COM"},
    {"g", &P::g, "m/s^2", "gravitational acceleration"},
    {"heel0", &P::heel0, "m", "stance foot, ankle back to the heel"},
    {"heel5", &P::heel5, "m", "swing foot, ankle back to the heel"},
    {"mu", &P::mu, "-", "friction coefficient of foot and ground"},
}};

[[noreturn]] void reject(const char* key, double value, const std::string& why) {
  throw std::invalid_argument("model." + std::string(key) + " = " + format_double(value) + ": " +
                              why);
}

}  // namespace

std::span<const ParameterField> parameter_fields() {
  return std::span(kFields).first(kRigidBodyFields);
}
std::span<const ParameterField> contact_parameter_fields() {
  return std::span(kFields).subspan(kRigidBodyFields);
}
std::span<const ParameterField> all_parameter_fields() { return kFields; }

void validate(const ModelParameters& p) {
  for (const ParameterField& f : parameter_fields()) {
    const double v = p.*f.member;
    if (!std::isfinite(v)) {
      throw std::invalid_argument("model." + std::string(f.key) + " is not a finite number");
    }
    const bool may_be_zero = f.key[0] == 'g';  // g = 0 is a legitimate test setting
    if (may_be_zero ? v < 0.0 : v <= 0.0) {
      reject(f.key, v, may_be_zero ? "must not be negative" : "must be positive");
    }
  }
  // Upper bounds that keep the dynamics' products finite (issue 35, D7:
  // 1e300 reached the integrator): a 100 m link, 1e5 kg, 1e5 kg m^2, 1e3
  // m/s^2 are far beyond any body, and C = sum m L^2 <= 1e9, the gravity
  // moments <= 1e10, stay far inside the doubles squared.
  for (const ParameterField& f : parameter_fields()) {
    const double v = p.*f.member;
    const char k = f.key[0];
    const double bound = k == 'L' || k == 'D' ? 100 : k == 'g' ? 1e3 : 1e5;
    if (v > bound) {
      reject(f.key, v, "must be at most " + format_double(bound) + " " + f.unit);
    }
  }
  // A COM must lie on its link; the HAT's length is not modelled, so D6 is
  // only required to be positive.
  const struct {
    const char* key;
    double distance;
    double length;
    const char* link;
  } com_on_link[] = {{"D1", p.D1, p.L1, "L1"},
                     {"D2", p.D2, p.L2, "L2"},
                     {"D3", p.D3, p.L3, "L3"},
                     {"D4", p.D4, p.L4, "L4"}};
  for (const auto& c : com_on_link) {
    if (c.distance > c.length) {
      reject(c.key, c.distance,
             std::string("COM distance beyond its link (") + c.link + " = " +
                 format_double(c.length) + ")");
    }
  }
  // A heel of 0 is a foot that pivots at the ankle; beyond 1 m no foot.
  for (const ParameterField& f : contact_parameter_fields()) {
    const double v = p.*f.member;
    if (!std::isfinite(v)) {
      throw std::invalid_argument("model." + std::string(f.key) + " is not a finite number");
    }
  }
  if (p.heel0 < 0 || p.heel0 > 1) reject("heel0", p.heel0, "must be in 0 .. 1 m");
  if (p.heel5 < 0 || p.heel5 > 1) reject("heel5", p.heel5, "must be in 0 .. 1 m");
  if (!(p.mu > 0 && p.mu <= 10)) reject("mu", p.mu, "must be in (0, 10]");
}

}  // namespace gaitlab
