#include "integrators/sensitivity.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <sundials/sundials_context.hpp>

#include "integrators/sundials_handles.hpp"
#include "integrators/walker_ode.hpp"
#include "model/dynamics.hpp"
#include "model/leg_swap.hpp"

namespace gaitlab {
namespace {

// What the callbacks reach: the walker (rhs, Jacobian) and what df/dp needs.
struct State : sundials_handles::CallbackState {
  const FiveLinkModel* model = nullptr;
  const TorqueInput* input = nullptr;
  const std::vector<SensitivityParameter>* parameters = nullptr;
  std::vector<FiveLinkModel> plus, minus;  // each model parameter stepped by +-relative_step
  double relative_step = 1e-4;
  long sensitivity_calls = 0;

  // A and df/dp at the last (t, y): the staggered corrector evaluates the
  // sensitivities' right-hand side several times at one converged state.
  double cached_t = 0;
  StateVector cached_y = StateVector::Constant(std::numeric_limits<double>::quiet_NaN());
  StateMatrix cached_a;
  std::vector<Vector5> forcing;  // dqdd/dp of each parameter

  void linearise(double t, const double* yv, const double* ydot) {
    const Eigen::Map<const StateVector> y(yv);
    if (t == cached_t && y == cached_y) return;
    system->jacobian(t, yv, cached_a.data());
    const Eigen::Map<const Vector5> q(yv), qd(yv + 5);
    const Eigen::Map<const Vector5> qdd(ydot + 5);
    const LinkTrig trig = link_trig(q);  // every parameter's model at this one state
    const Eigen::LLT<Matrix5> M(mass_matrix(*model, trig));
    const Vector5 torque = input->torque(t);
    forcing.resize(parameters->size());
    std::size_t model_index = 0;
    for (std::size_t k = 0; k < parameters->size(); ++k) {
      const SensitivityParameter& p = (*parameters)[k];
      switch (p.kind) {
        case SensitivityParameter::Kind::model: {
          // p dQ_id/dp by a central difference in ln p (exact for the
          // quadratic dependence, docs/sensitivity.md).
          const Vector5 dq = inverse_dynamics_generalized(plus[model_index], trig, qd, qdd) -
                             inverse_dynamics_generalized(minus[model_index], trig, qd, qdd);
          forcing[k] = -M.solve(dq / (2 * relative_step));
          ++model_index;
          break;
        }
        case SensitivityParameter::Kind::torque_bias:
          forcing[k] = M.solve(generalized_forces(Vector5::Unit(p.joint)));
          break;
        case SensitivityParameter::Kind::torque_gain:
          forcing[k] = M.solve(generalized_forces(Vector5::Unit(p.joint) * torque[p.joint]));
          break;
      }
    }
    cached_t = t;
    cached_y = y;
  }

  // ySdot_i = A yS_i + df/dp_i for every sensitivity: the 10 columns of
  // Phi first, then the parameters.
  static int sensitivity_rhs(int count, sunrealtype t, N_Vector y, N_Vector ydot, N_Vector* yS,
                             N_Vector* ySdot, void* data, N_Vector, N_Vector) {
    return guarded(data, [&](CallbackState& base) {
      State& s = static_cast<State&>(base);
      ++s.sensitivity_calls;
      s.linearise(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
      for (int i = 0; i < count; ++i) {
        const Eigen::Map<const StateVector> si(N_VGetArrayPointer(yS[i]));
        Eigen::Map<StateVector> out(N_VGetArrayPointer(ySdot[i]));
        out.noalias() = s.cached_a * si;
        if (i >= 10) out.tail<5>() += s.forcing[static_cast<std::size_t>(i - 10)];
      }
      return 0;
    });
  }
};

}  // namespace

std::vector<SensitivityParameter> sensitivity_parameters() {
  std::vector<SensitivityParameter> out;
  for (const ParameterField& f : parameter_fields()) {
    if (f.key[0] == 'g') continue;  // gravity is not a body property
    out.push_back({SensitivityParameter::Kind::model, f.key, "relative", f.member, 0});
  }
  for (Eigen::Index j = 0; j < 5; ++j) {
    out.push_back({SensitivityParameter::Kind::torque_bias,
                   "bias_T" + std::to_string(kLinkNumber[j]), "N m", nullptr, j});
  }
  for (Eigen::Index j = 0; j < 5; ++j) {
    out.push_back({SensitivityParameter::Kind::torque_gain,
                   "gain_T" + std::to_string(kLinkNumber[j]), "relative", nullptr, j});
  }
  return out;
}

FloquetResult floquet_multipliers(const FiveLinkModel& model, const PlannedMotion& steady,
                                  const IntegratorSettings& integrator) {
  FloquetResult f;
  f.period = steady.duration();
  const PlanTorques input(model, steady);
  const KinematicSample start = steady.at(0.0);
  SensitivitySettings s;
  s.integrator = integrator;
  s.output_times = {0.0, f.period};
  const SensitivityResult run = forward_sensitivities(model, input, start.q, start.qd, s, {});
  StateMatrix swap = StateMatrix::Zero();
  for (Eigen::Index j = 0; j < 5; ++j) {
    swap(swapped_coordinate(j), j) = 1;
    swap(5 + swapped_coordinate(j), 5 + j) = 1;
  }
  f.monodromy = swap * run.phi.back();
  const Eigen::EigenSolver<StateMatrix> eigen(f.monodromy, false);
  for (Eigen::Index k = 0; k < 10; ++k) f.multipliers.push_back(eigen.eigenvalues()[k]);
  std::sort(f.multipliers.begin(), f.multipliers.end(),
            [](const auto& a, const auto& b) { return std::abs(a) > std::abs(b); });
  f.largest_modulus = std::abs(f.multipliers.front());
  return f;
}

StateMatrix walker_jacobian(const FiveLinkModel& model, const TorqueInput& input, double t,
                            const StateVector& x) {
  WalkerOde ode(model, input, EventSettings{});
  StateMatrix A;
  ode.jacobian(t, x.data(), A.data());
  return A;
}

SensitivityResult forward_sensitivities(const FiveLinkModel& model, const TorqueInput& input,
                                        const Vector5& q0, const Vector5& qd0,
                                        const SensitivitySettings& settings,
                                        std::vector<SensitivityParameter> parameters) {
  using namespace sundials_handles;
  const IntegratorSettings& is = settings.integrator;
  if (is.method == OdeMethod::erk) {
    throw std::invalid_argument("sensitivities: CVODES integrates adams and bdf, not erk");
  }
  const std::vector<double>& times = settings.output_times;
  if (times.empty()) throw std::invalid_argument("sensitivities: no output times");
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) {
      throw std::invalid_argument("sensitivities: output times must increase");
    }
  }
  const auto began = std::chrono::steady_clock::now();
  WalkerOde ode(model, input, EventSettings{});
  State s;
  s.system = &ode;
  s.model = &model;
  s.input = &input;
  s.parameters = &parameters;
  s.relative_step = settings.relative_step;
  for (const SensitivityParameter& p : parameters) {
    if (p.kind != SensitivityParameter::Kind::model) continue;
    ModelParameters up = model.parameters(), down = model.parameters();
    up.*p.member *= 1 + settings.relative_step;
    down.*p.member *= 1 - settings.relative_step;
    s.plus.emplace_back(up);
    s.minus.emplace_back(down);
  }

  sundials::Context context;
  StateVector x0;
  x0 << q0, qd0;
  const double t0 = times.front();
  Vector y = serial_vector(10, context, x0.data());
  const Memory memory =
      owned_memory(kCvode, CVodeCreate(is.method == OdeMethod::bdf ? CV_BDF : CV_ADAMS, context),
                   "the CVODES memory");
  void* mem = memory.get();
  const auto check = [&](int flag, const char* call) {
    sundials_handles::check(kCvode, flag, call, s.last_message);
  };
  CallbackState* state = &s;
  check(CVodeSetErrHandlerFn(mem, &CallbackState::error_text, state), "CVodeSetErrHandlerFn");
  check(CVodeInit(mem, &CallbackState::rhs, t0, y.get()), "CVodeInit");
  check(CVodeSetUserData(mem, state), "CVodeSetUserData");
  check(CVodeSStolerances(mem, is.rtol, is.atol), "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(mem, is.max_steps), "CVodeSetMaxNumSteps");
  if (is.max_step > 0) check(CVodeSetMaxStep(mem, is.max_step), "CVodeSetMaxStep");
  Matrix matrix;
  LinearSolver linear_solver;
  NonlinearSolver nonlinear_solver, sensitivity_solver;
  if (is.iteration == NonlinearIteration::fixed_point) {
    nonlinear_solver =
        owned<NonlinearSolverDeleter>(SUNNonlinSol_FixedPoint(y.get(), 0, context), "a solver");
    check(CVodeSetNonlinearSolver(mem, nonlinear_solver.get()), "CVodeSetNonlinearSolver");
  } else {
    matrix = owned<MatrixDeleter>(SUNDenseMatrix(10, 10, context), "a dense matrix");
    linear_solver = owned<LinearSolverDeleter>(SUNLinSol_Dense(y.get(), matrix.get(), context),
                                               "a dense linear solver");
    check(CVodeSetLinearSolver(mem, linear_solver.get(), matrix.get()), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(mem, &CallbackState::jacobian), "CVodeSetJacFn");
  }

  const int count = 10 + static_cast<int>(parameters.size());
  VectorArray yS(count, y.get());
  for (int i = 0; i < count; ++i) {
    N_VConst(0.0, yS.get()[i]);
    if (i < 10) yS.data(i)[i] = 1.0;  // Phi(t0, t0) = I
  }
  check(CVodeSensInit(mem, count, CV_STAGGERED, &State::sensitivity_rhs, yS.get()),
        "CVodeSensInit");
  if (is.iteration == NonlinearIteration::fixed_point) {
    sensitivity_solver = owned<NonlinearSolverDeleter>(
        SUNNonlinSol_FixedPointSens(count, y.get(), 0, context), "a sensitivity solver");
    check(CVodeSetNonlinearSolverSensStg(mem, sensitivity_solver.get()),
          "CVodeSetNonlinearSolverSensStg");
  }
  // The sensitivities' tolerances are the state's: Phi and p dx/dp are in
  // the state's units per unit of x(0) or of a relative change.
  const double rtol_s = settings.sensitivity_rtol > 0 ? settings.sensitivity_rtol : is.rtol;
  const double atol_s = settings.sensitivity_atol > 0 ? settings.sensitivity_atol : is.atol;
  const std::vector<double> abstol(static_cast<std::size_t>(count), atol_s);
  check(CVodeSensSStolerances(mem, rtol_s, const_cast<double*>(abstol.data())),
        "CVodeSensSStolerances");
  check(CVodeSetSensErrCon(mem, SUNTRUE), "CVodeSetSensErrCon");

  SensitivityResult r;
  r.parameters = parameters;
  const auto record = [&](double t) {
    r.t.push_back(t);
    r.x.push_back(Eigen::Map<const StateVector>(N_VGetArrayPointer(y.get())));
    StateMatrix phi;
    Eigen::MatrixXd dxdp(10, static_cast<Eigen::Index>(parameters.size()));
    for (int i = 0; i < count; ++i) {
      const Eigen::Map<const StateVector> si(yS.data(i));
      if (i < 10) {
        phi.col(i) = si;
      } else {
        dxdp.col(i - 10) = si;
      }
    }
    r.phi.push_back(phi);
    r.dxdp.push_back(std::move(dxdp));
  };
  record(t0);
  for (std::size_t k = 1; k < times.size(); ++k) {
    s.begin_call();
    sunrealtype t = 0;
    const int flag = CVode(mem, times[k], y.get(), &t, CV_NORMAL);
    s.end_call();
    if (flag < 0) {
      throw std::runtime_error("sensitivities: CVODES failed at t = " + std::to_string(t) + ": " +
                               flag_name(kCvode, flag) +
                               (s.last_message.empty() ? "" : " (" + s.last_message + ")"));
    }
    check(CVodeGetSens(mem, &t, yS.get()), "CVodeGetSens");
    record(t);
  }
  long v = 0;
  CVodeGetNumSteps(mem, &v);
  r.stats.steps = v;
  CVodeGetNumRhsEvals(mem, &v);
  r.stats.rhs_evaluations = v;
  CVodeGetNumErrTestFails(mem, &v);
  r.stats.error_test_failures = v;
  if (linear_solver) {
    CVodeGetNumJacEvals(mem, &v);
    r.stats.jacobian_evaluations = v;
  }
  r.sensitivity_rhs_evaluations = s.sensitivity_calls;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return r;
}

}  // namespace gaitlab
