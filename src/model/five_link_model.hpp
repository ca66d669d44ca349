// The five-link model as a value: validated parameters plus the constant
// coefficients that kinematics and dynamics are built from (spec: "Links",
// "Generalized coordinates"). Immutable after construction.
#pragma once

#include "model/parameters.hpp"
#include "model/types.hpp"

namespace gaitlab {

// Every point of the model is a fixed linear combination of the unit vectors
// u(th_j) = (cos th_j, sin th_j): with the stance ankle at the origin,
//   c_b = sum_j com_levers()(b, j) u(th_j)       (COM of body b, spec "COMs").
// Bodies and coordinates are both in q order. From the levers follow
//   M_jk(q) = inertia_coupling()(j, k) cos(th_j - th_k)
//   V(q)    = sum_j gravity_moments()(j) sin(th_j),
// which is all the dynamics needs (docs/model.md derives both).
class FiveLinkModel {
 public:
  FiveLinkModel();  // the paper's Appendix values
  // Throws std::invalid_argument naming the key of an invalid value.
  explicit FiveLinkModel(const ModelParameters& parameters);

  const ModelParameters& parameters() const { return parameters_; }
  double total_mass() const { return total_mass_; }                      // kg
  const Vector5& masses() const { return masses_; }                      // kg, bodies in q order
  const Vector5& inertias() const { return inertias_; }                  // kg m^2, about each COM
  const Matrix5& com_levers() const { return com_levers_; }              // m
  const Matrix5& inertia_coupling() const { return inertia_coupling_; }  // kg m^2
  const Vector5& gravity_moments() const { return gravity_moments_; }    // N m
  // sum_b m_b com_levers()(b, j), kg m: the body's COM times its mass is
  // total_mass() c = sum_j mass_levers()(j) u(th_j), so its rate of
  // momentum is the second derivative of that sum (the ground's reaction).
  const Vector5& mass_levers() const { return mass_levers_; }

 private:
  ModelParameters parameters_;
  double total_mass_;
  Vector5 masses_;
  Vector5 inertias_;
  Matrix5 com_levers_;
  Matrix5 inertia_coupling_;
  Vector5 gravity_moments_;
  Vector5 mass_levers_;
};

}  // namespace gaitlab
