// The linearisation of a replay along its run (docs/sensitivity.md): the
// state-transition matrix Phi(t, 0) = dx(t)/dx(0) and the parameter
// sensitivities dx(t)/dp, by CVODES' forward sensitivity analysis of the
// walker's ODE (x = (q, qd), 10 states). The variational equations
//   dPhi/dt = A(t) Phi,  Phi(0) = I,
//   dS_k/dt = A(t) S_k + df/dp_k,  S_k(0) = 0,
// with A = df/dx the walker's analytic Jacobian, are integrated alongside
// the state (staggered corrector, sensitivities in the error test).
// df/dp: for a model parameter, -M^-1 dQ_id/dp at the current (q, qd, qdd),
// where Q_id is the inverse dynamics in generalized forces: a polynomial of
// degree at most two in any one parameter, so its central difference is
// exact but for rounding; for a torque bias on joint j, M^-1 dQ/dT_j.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "integrators/ode_integrator.hpp"
#include "integrators/torque_input.hpp"
#include "model/five_link_model.hpp"
#include "trajectory/planned_motion.hpp"

namespace gaitlab {

using StateVector = Eigen::Matrix<double, 10, 1>;
using StateMatrix = Eigen::Matrix<double, 10, 10>;

// One parameter of the sensitivities: a model parameter (its dx/dp is per
// unit relative change, p dx/dp: a 1 % error moves x by 0.01 of it), or a
// constant bias on one joint's torque (per N m), or a gain on it (per unit
// relative change of T_j(t)).
struct SensitivityParameter {
  enum class Kind { model, torque_bias, torque_gain };
  Kind kind;
  std::string name;                           // "M6", "bias_T1", "gain_T1"
  const char* unit;                           // of one unit of the sensitivity: "relative", "N m"
  double ModelParameters::*member = nullptr;  // model
  Eigen::Index joint = 0;                     // torque_bias, torque_gain: index in T order
};
// Every length, COM distance, mass and inertia (the fields a model-error
// study perturbs: all but g), then a bias and a gain per joint: 31.
std::vector<SensitivityParameter> sensitivity_parameters();

struct SensitivitySettings {
  IntegratorSettings integrator;     // adams or bdf (CVODES); rtol and atol also the sensitivities'
  std::vector<double> output_times;  // increasing, from the start time
  double relative_step = 1e-4;       // of the central difference in dQ_id/dp
  // The sensitivities' own tolerances in the error test (0: the state's).
  double sensitivity_rtol = 0;
  double sensitivity_atol = 0;
};

struct SensitivityResult {
  std::vector<double> t;
  std::vector<StateVector> x;
  std::vector<StateMatrix> phi;       // dx(t)/dx(0)
  std::vector<Eigen::MatrixXd> dxdp;  // 10 x P, P = parameters.size(), units above
  std::vector<SensitivityParameter> parameters;
  IntegratorStats stats;
  long sensitivity_rhs_evaluations = 0;
  double seconds = 0;
};

// Integrates `model` driven by `input` from (q0, qd0) with its
// sensitivities to x(0) and to `parameters`. Throws std::invalid_argument
// for an erk method (CVODES integrates adams and bdf) or bad output times,
// std::runtime_error if CVODES fails (naming the flag and time).
SensitivityResult forward_sensitivities(
    const FiveLinkModel& model, const TorqueInput& input, const Vector5& q0, const Vector5& qd0,
    const SensitivitySettings& settings,
    std::vector<SensitivityParameter> parameters = sensitivity_parameters());

// A = df/dx of the walker at (t, x) (the analytic Jacobian the integrators use).
StateMatrix walker_jacobian(const FiveLinkModel& model, const TorqueInput& input, double t,
                            const StateVector& x);

// The stability of a periodic gait: the monodromy matrix of one steady step
// composed with the leg swap, M = S Phi(T, 0), where S relabels the state
// at touchdown (model/leg_swap.hpp; the continuation lands the swing foot at
// rest, so the swap is the whole transition), and its eigenvalues, the
// Floquet multipliers. A multiplier of modulus above 1 grows a deviation
// step after step; the largest says how fast.
struct FloquetResult {
  double period = 0;  // s, the steady step's duration
  StateMatrix monodromy;
  std::vector<std::complex<double>> multipliers;  // by modulus, largest first
  double largest_modulus = 0;
};
// Along the exact replay of `steady` (its own inverse-dynamics torques) on
// `model`; throws what forward_sensitivities throws.
FloquetResult floquet_multipliers(const FiveLinkModel& model, const PlannedMotion& steady,
                                  const IntegratorSettings& integrator);

// The settings of the linear theory built on these sensitivities
// (experiments/linear_prediction.hpp).
struct LinearSettings {
  // CVODES for Phi and dx/dp; adams/newton at 1e-8 keeps Phi within ~1e-4
  // of a 1e-12 run on the default plan (docs/sensitivity.md).
  IntegratorSettings integrator = [] {
    IntegratorSettings s;
    s.method = OdeMethod::adams;
    s.iteration = NonlinearIteration::newton;
    s.rtol = 1e-8;
    s.atol = 1e-10;
    return s;
  }();
  int substeps = 8;  // fine intervals per torque sample, for the noise
  int draws = 2000;  // of z, for the deviation's quantiles and first passage
  std::uint64_t seed = 1;
};

}  // namespace gaitlab
