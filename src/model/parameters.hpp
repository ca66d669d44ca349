// The five-link model's physical parameters (spec: "Links"), with the paper's
// Appendix values as the default set, and the one place they are validated.
#pragma once

#include <span>

namespace gaitlab {

// Every field is in SI units. Names follow the paper's nomenclature: L_i the
// length of link i, D_i the distance from the joint link i shares with link
// i-1 to its centre of mass (for the HAT, from the hip), M_i the mass, I_i the
// moment of inertia about the centre of mass. The feet (links 0 and 5) are
// massless; only their lengths appear: L0 and L5 from the ankle forward to
// the toe (the paper's foot length), heel0 and heel5 from the ankle back to
// the heel (docs/spec-extensions.md, "Ground contact").
struct ModelParameters {
  double L0 = 0.20;  // m, stance foot: ankle to toe
  double L1 = 0.55;  // m, stance shank (ankle to knee)
  double L2 = 0.40;  // m, stance thigh (knee to hip)
  double L3 = 0.40;  // m, swing thigh (hip to knee)
  double L4 = 0.55;  // m, swing shank (knee to ankle)
  double L5 = 0.20;  // m, swing foot (ankle to toe)

  double D1 = 0.290;  // m, stance-shank COM from the ankle
  double D2 = 0.227;  // m, stance-thigh COM from the knee
  double D3 = 0.173;  // m, swing-thigh COM from the hip
  double D4 = 0.260;  // m, swing-shank COM from the knee
  double D6 = 0.325;  // m, HAT COM from the hip

  double M1 = 4.876;   // kg
  double M2 = 7.994;   // kg
  double M3 = 7.994;   // kg
  double M4 = 4.876;   // kg
  double M6 = 54.200;  // kg

  double I1 = 0.135;  // kg m^2 (the paper prints kg-m^4; spec: it is kg m^2)
  double I2 = 0.133;  // kg m^2
  double I3 = 0.133;  // kg m^2
  double I4 = 0.135;  // kg m^2
  double I6 = 3.591;  // kg m^2

  double g = 9.81;  // m/s^2, along -y

  // The feet on the ground (docs/spec-extensions.md, "Ground contact"): a
  // fifth of a 0.25 m foot behind the ankle, and the friction coefficient
  // of a shoe on a dry floor.
  double heel0 = 0.05;  // m, stance foot: ankle back to the heel
  double heel5 = 0.05;  // m, swing foot: ankle back to the heel
  double mu = 0.6;      // friction coefficient, |Fx| <= mu Fy
};

// One row per field: how files, the CLI and perturbation studies address a
// parameter by the name users see ("L1", "M6", "g") without a string switch.
struct ParameterField {
  const char* key;
  double ModelParameters::*member;
  const char* unit;
  const char* meaning;
};
// The rigid-body parameters (lengths, COM distances, masses, inertias, g):
// what the dynamics depend on, what model-error studies perturb and
// sensitivities rank.
std::span<const ParameterField> parameter_fields();
// The feet's contact with the ground (heel0, heel5, mu): what a plan's
// contact constraints and a replay's contact events read; the dynamics of
// the pinned model do not depend on them.
std::span<const ParameterField> contact_parameter_fields();
// Both, rigid-body first: every key of a parameter file or a plan's model.
std::span<const ParameterField> all_parameter_fields();

// Throws std::invalid_argument naming the offending key (e.g. "model.D2")
// when a value is not finite, a length, mass or inertia is not positive, a
// COM distance lies outside its link, gravity is negative, a heel length
// is negative or beyond 1 m, or mu is not in (0, 10].
void validate(const ModelParameters& parameters);

}  // namespace gaitlab
