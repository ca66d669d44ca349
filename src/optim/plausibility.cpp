#include "optim/plausibility.hpp"

#include <cstdio>
#include <numbers>

#include "model/units.hpp"

namespace gaitlab {
namespace {

// The upper ends of the human ranges (docs/optimizer.md, "Plausibility"):
// peak sagittal net joint moments of running at 2-4 m/s, the joint each
// actuator of the model stands for, T order (T1, T2, T3, T4, T6).
struct JointRange {
  const char* joint;
  double per_kg;
  const char* source;
};
constexpr JointRange kJointRanges[5] = {
    {"stance ankle", 2.5, "Novacheck 1998; Schache et al. 2011"},
    {"stance knee", 2.5, "Heiderscheit et al. 2011"},
    {"swing hip", 1.5, "Schache et al. 2011"},
    {"swing knee", 0.7, "Schache et al. 2011"},
    {"stance hip", 2.0, "Novacheck 1998; Schache et al. 2011"},
};
constexpr double kUpright = std::numbers::pi / 2;  // rad, th3 standing
constexpr double kFootHeight = 0.30;               // m, the swing ankle or toe in running
constexpr double kThighFlexion = 40.0;             // deg in front of vertical, running
constexpr double kThighExtension = 25.0;           // deg behind vertical, running
constexpr double kHipDrop = 0.10;                  // m below standing (running COM: 7.3 cm)
constexpr const char* kFootSource = "Winter 1992; Novacheck 1998";
constexpr const char* kThighSource = "Novacheck 1998; Perry 1992";
constexpr const char* kHipSource = "Lee & Farley 1998";
// The ground's reaction (docs/optimizer.md, "Ground contact"): the active
// peak of the vertical force in running at 3-5 m/s, 2.5-2.8 body weights;
// the friction a shoe has on a dry floor, 0.5-0.8 (the model's mu is the
// bound); the centre of pressure on the sole.
constexpr double kPeakNormalForce = 2.8;  // body weights
constexpr const char* kForceSource = "Munro et al. 1987";
constexpr const char* kFrictionSource = "model mu; Redfern et al. 2001: 0.5-0.8";
constexpr const char* kSoleSource = "the foot's sole (model heel0, L0)";

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

}  // namespace

int Plausibility::outside_count() const {
  int n = 0;
  for (const PlausibilityItem& i : items) n += i.outside ? 1 : 0;
  return n;
}

Plausibility plausibility(const FirstStepProblem& problem, const FirstStepReport& r) {
  const FiveLinkModel& model = problem.model();
  const ModelParameters& p = model.parameters();
  const double mass = model.total_mass();
  Plausibility out;
  // A bound the problem itself enforces holds to its tolerance (`slack`,
  // in the item's unit), and between the nodes to their dip.
  const auto add = [&](std::string key, std::string name, double value, double time,
                       const char* unit, double human, bool at_least, const char* source,
                       double slack = -1) {
    if (slack < 0) slack = at_least ? problem.constraint_tolerance() : 0.0;
    const bool outside = at_least ? value < human - slack : value > human + slack;
    out.items.push_back(
        {std::move(key), std::move(name), value, time, unit, human, at_least, outside, source});
  };
  for (Eigen::Index j = 0; j < 5; ++j) {
    const std::string T = "T" + std::to_string(kLinkNumber[j]);
    add("peak_" + T + "_per_kg", "peak |" + T + "| (" + kJointRanges[j].joint + ")",
        r.peak_torque[j].magnitude / mass, r.peak_torque[j].time, "N m/kg", kJointRanges[j].per_kg,
        false, kJointRanges[j].source);
  }
  add("highest_swing_ankle", "highest swing ankle", r.highest_ankle.minimum, r.highest_ankle.time,
      "m", kFootHeight, false, kFootSource);
  add("highest_swing_toe", "highest swing toe", r.highest_toe.minimum, r.highest_toe.time, "m",
      kFootHeight, false, kFootSource);
  add("lowest_toe_clearance", "lowest swing toe clearance", r.toe_clearance.minimum,
      r.toe_clearance.time, "m", 0.0, true, "Winter 1992 (1.3 cm in walking)");
  add("swing_thigh_flexion", "swing thigh in front of vertical",
      (r.thigh_highest.minimum - kUpright) / kRadPerDeg, r.thigh_highest.time, "deg", kThighFlexion,
      false, kThighSource);
  add("swing_thigh_extension", "swing thigh behind vertical",
      (kUpright - r.thigh_lowest.minimum) / kRadPerDeg, r.thigh_lowest.time, "deg", kThighExtension,
      false, kThighSource);
  add("hip_drop", "hip's drop below standing", p.L1 + p.L2 - r.lowest_hip.minimum,
      r.lowest_hip.time, "m", kHipDrop, false, kHipSource);
  // The contact items' slack: kPressureSlack (1 mm) for the centre of
  // pressure, 0.01 of body weight or in the friction coefficient: below
  // what a force plate resolves or a shoe's friction is known to, above the
  // rows' 1e-6 and the dip between their points (1.4e-3 in mu seen).
  const ContactReport& c = r.contact;
  const double weight = mass * p.g, fine = 0.01;
  add("least_normal_force", "least ground force Fy", c.least_normal_force.minimum / weight,
      c.least_normal_force.time, "BW", 0.0, true, "the foot stays on the ground", fine);
  add("peak_normal_force", "peak ground force Fy", c.peak_normal_force.minimum / weight,
      c.peak_normal_force.time, "BW", kPeakNormalForce, false, kForceSource);
  add("rearmost_pressure", "centre of pressure, rearmost", c.rearmost_pressure.minimum,
      c.rearmost_pressure.time, "m", -p.heel0, true, kSoleSource, kPressureSlack);
  add("foremost_pressure", "centre of pressure, foremost", c.foremost_pressure.minimum,
      c.foremost_pressure.time, "m", p.L0, false, kSoleSource, kPressureSlack);
  add("peak_friction", "friction needed |Fx|/Fy", c.peak_friction.minimum, c.peak_friction.time,
      "-", p.mu, false, kFrictionSource, fine);

  const FirstStepDefinition& d = problem.definition();
  if (d.torque_limits) {
    const Vector5 limit = torque_limits_in_newton_metres(*d.torque_limits, model);
    for (Eigen::Index j = 0; j < 5; ++j) {
      if (r.peak_torque[j].magnitude < limit(j) * (1 - 1e-3)) continue;
      out.active_limits.push_back("|T" + std::to_string(kLinkNumber[j]) + "| <= " +
                                  format("%.1f N m (%.3g N m/kg) at %.3g s", limit(j),
                                         limit(j) / mass, r.peak_torque[j].time));
    }
  }
  if (d.max_foot_height) {
    const double h = *d.max_foot_height;
    if (r.highest_ankle.minimum >= h - 1e-3)
      out.active_limits.push_back(
          format("swing ankle height <= %.3g m at %.3g s", h, r.highest_ankle.time));
    if (r.highest_toe.minimum >= h - 1e-3)
      out.active_limits.push_back(
          format("swing toe height <= %.3g m at %.3g s", h, r.highest_toe.time));
  }
  if (d.swing_thigh_range) {
    const double tolerance = 0.1 * kRadPerDeg;
    if (r.thigh_highest.minimum >= d.swing_thigh_range->upper - tolerance)
      out.active_limits.push_back(format("th3 <= %.4g deg at %.3g s",
                                         d.swing_thigh_range->upper / kRadPerDeg,
                                         r.thigh_highest.time));
    if (r.thigh_lowest.minimum <= d.swing_thigh_range->lower + tolerance)
      out.active_limits.push_back(format("th3 >= %.4g deg at %.3g s",
                                         d.swing_thigh_range->lower / kRadPerDeg,
                                         r.thigh_lowest.time));
  }
  if (d.contact) {
    // Within the rows' tolerance scale: 1e-3 of body weight, 1 mm, 1e-3 of mu.
    const double least = d.contact->min_normal_force * weight;
    if (c.least_normal_force.minimum <= least + 1e-3 * weight)
      out.active_limits.push_back(format("Fy >= %.3g BW at %.3g s", d.contact->min_normal_force,
                                         c.least_normal_force.time));
    if (c.rearmost_pressure.minimum <= -p.heel0 + 1e-3)
      out.active_limits.push_back(
          format("CoP >= %.3g m (heel) at %.3g s", -p.heel0, c.rearmost_pressure.time));
    if (c.foremost_pressure.minimum >= p.L0 - 1e-3)
      out.active_limits.push_back(
          format("CoP <= %.3g m (toe) at %.3g s", p.L0, c.foremost_pressure.time));
    if (c.peak_friction.minimum >= p.mu - 1e-3)
      out.active_limits.push_back(format("|Fx| <= %.3g Fy at %.3g s", p.mu, c.peak_friction.time));
  }
  if (d.hip_height_bound == HipHeightBound::path) {
    const double h = d.min_hip_height * (p.L1 + p.L2);
    if (r.lowest_hip.minimum <= h + 1e-3)
      out.active_limits.push_back(format("hip height >= %.4g m at %.3g s", h, r.lowest_hip.time));
  }
  return out;
}

}  // namespace gaitlab
