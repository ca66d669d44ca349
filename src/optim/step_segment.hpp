// One single-stance step of a walking NLP: five coordinates, each a quintic
// plus Fourier series whose weights come from the decision vector, on its
// own duration. It integrates the performance index over its nodes by
// Simpson's rule and appends its path constraints, each with analytic
// gradients. The first step and the steady step of the periodic continuation
// are both segments (docs/optimizer.md, docs/reproduction.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "model/five_link_model.hpp"
#include "model/ground_reaction.hpp"
#include "model/link_trig.hpp"
#include "optim/coordinate_weights.hpp"
#include "optim/nlp_problem.hpp"
#include "trajectory/planned_motion.hpp"

namespace gaitlab {

// th1..th4 come from the decision vector; th6 is held at 90 deg (constraint 2).
inline constexpr int kFreeCoordinates = 4;

struct SegmentSettings {
  int fourier_terms = 2;
  int intervals = 100;                   // Simpson intervals (even)
  int constraint_refinement = 1;         // path-constraint points per interval
  bool absolute_work = false;            // integrand sum |T w| (smoothed) instead of sum T^2
  double power_smoothing = 1.0;          // W
  bool toe_clearance = false;            // also -toe height <= 0 on the path
  std::optional<double> min_hip_height;  // m: also h - hip height <= 0 on the path
  // Physiological bounds (docs/optimizer.md, "Physiological bounds"), each
  // off when empty. The swing foot's ankle and toe no higher than this, m:
  std::optional<double> max_foot_height;
  // The swing thigh's angle th3 within [min, max], rad:
  std::optional<double> min_thigh_angle, max_thigh_angle;
  // |T_j| <= limit_j, N m in T order (T1, T2, T3, T4, T6), as
  // (T_j / limit_j)^2 - 1 <= 0 at both ends and every interior constraint
  // point (the peak |T| of a step is often at touchdown).
  std::optional<Vector5> torque_limit;
  // The stance foot on the ground (docs/optimizer.md, "Ground contact"):
  // the five rows of contact_constraints() (it stays down, its centre of
  // pressure within the sole, friction within mu) at the same points.
  std::optional<ContactLimits> contact;
  // A speed-tracking integral int (dX1/dt - v)^2 dt, for a steady step whose
  // hip should move at v throughout (the least-squares reading of constraint 1).
  std::optional<double> tracked_speed;  // v, m/s
};

class StepSegment {
 public:
  // `duration_variable` indexes the segment's duration in x, or is -1 for the
  // fixed `duration`.
  StepSegment(const FiveLinkModel& model, const SegmentSettings& settings,
              std::array<CoordinateWeights, 5> coordinates, int duration_variable, double duration);

  const SegmentSettings& settings() const { return settings_; }
  const CoordinateWeights& coordinate(Eigen::Index j) const { return coordinates_[j]; }
  int duration_variable() const { return duration_variable_; }
  double duration(std::span<const double> x) const {
    return duration_variable_ >= 0 ? x[duration_variable_] : fixed_duration_;
  }

  // Per interior constraint point: th1 - th2, th4 - th3, -Y1, then when
  // enabled -toe height, h - hip height, ankle height - max, toe height -
  // max, th3 - max, min - th3.
  int constraints_per_point() const;
  int constraint_points() const {
    return settings_.intervals * settings_.constraint_refinement - 1;
  }
  // The load rows follow the points' rows, at the load points (the
  // constraint points and both ends, t = 0 first, t = duration last): five
  // torque rows per point, then five contact rows per point.
  int load_points() const {
    return settings_.torque_limit || settings_.contact ? constraint_points() + 2 : 0;
  }
  int torque_rows() const { return settings_.torque_limit ? 5 * load_points() : 0; }
  int contact_rows() const { return settings_.contact ? kContactRows * load_points() : 0; }
  int inequality_count() const {
    return constraints_per_point() * constraint_points() + torque_rows() + contact_rows();
  }
  // "Y1 >= 0 at t = 0.41 s" for the segment's inequality i (t from the segment's start).
  std::string inequality_name(std::size_t i, double duration) const;

  struct Integrals {
    double energy = 0;             // int phi dt: the performance index's integrand
    double speed_error = 0;        // int (dX1/dt - v)^2 dt when tracked_speed is set
    std::vector<double> d_energy;  // gradients in x (with gradients)
    std::vector<double> d_speed_error;
  };
  // The integrals, and the path constraints appended to out.inequality (and
  // their rows to out.inequality_jacobian, `dim` columns, with gradients).
  // Values first (the integrands' node partials alongside, with gradients),
  // then the derivatives in x, as Crocoddyl's calc / calcDiff.
  void evaluate(std::span<const double> x, bool gradients, int dim, Integrals& integrals,
                NlpEvaluation& out) const;

  // Boundary states in time units.
  Vector5 start_angles(std::span<const double> x) const;
  Vector5 end_angles(std::span<const double> x) const;
  Vector5 end_rates(std::span<const double> x) const;

  PlannedMotion motion(std::span<const double> x) const;

 private:
  using NodeMatrix = Eigen::Matrix<double, Eigen::Dynamic, 5>;  // a row per node, q order
  // One evaluation's node values and partials (step_segment.cpp).
  struct Workspace;

  // evaluate()'s steps, in order.
  Workspace node_kinematics(std::span<const double> x) const;
  double index_integral(Workspace& ws, bool gradients) const;
  double speed_error_integral(Workspace& ws, bool gradients) const;
  void append_path_constraints(Workspace& ws, std::vector<double>& g) const;
  void append_torque_constraints(const Workspace& ws, std::vector<double>& g) const;
  void append_contact_constraints(const Workspace& ws, std::vector<double>& g) const;
  void integral_gradient(const Workspace& ws, std::span<const double> x, int dim,
                         const NodeMatrix& gq, const NodeMatrix& gqd, const NodeMatrix* gqdd,
                         double explicit_tf, double value, std::vector<double>& grad) const;
  // Each fills its rows from `row` (out.inequality_jacobian already sized).
  void append_path_constraint_jacobian(const Workspace& ws, std::span<const double> x, int dim,
                                       std::size_t row, NlpEvaluation& out) const;
  void append_torque_constraint_jacobian(const Workspace& ws, std::span<const double> x, int dim,
                                         std::size_t row, NlpEvaluation& out) const;
  void append_contact_constraint_jacobian(const Workspace& ws, std::span<const double> x, int dim,
                                          std::size_t row, NlpEvaluation& out) const;
  // Load point p's angles, rates, accelerations and trig (p = 0: t = 0).
  struct PointKinematics {
    Vector5 q, qd, qdd;
    const LinkTrig* trig;
    // The basis and its tau-derivatives there: row `row` of each.
    const Eigen::MatrixXd *value, *d1, *d2;
    Eigen::Index row;
    int node = -1;  // the quadrature node it is, or -1 between nodes
  };
  PointKinematics load_point(const Workspace& ws, int p) const;
  // A row's gradient in x from its partials in (q, qd, qdd) at load point
  // k: through the basis rows there to each free coordinate's weights, and
  // through tf where qd and qdd carry it. Adds `scale` times it to g.
  void add_load_row_gradient(const Workspace& ws, std::span<const double> x,
                             const PointKinematics& k, const Eigen::Matrix<double, 1, 5>& d_q,
                             const Eigen::Matrix<double, 1, 5>& d_qd,
                             const Eigen::Matrix<double, 1, 5>& d_qdd, double scale,
                             double* g) const;

  FiveLinkModel model_;  // a copy: problems holding segments may be moved
  SegmentSettings settings_;
  std::array<CoordinateWeights, 5> coordinates_;
  int duration_variable_;
  double fixed_duration_;
  QuinticFourierBasis basis_;
  // Basis functions and tau-derivatives at the nodes (rows), the basis at the
  // interior path-constraint points, and Simpson's weights on [0, 1].
  Eigen::MatrixXd basis_value_, basis_d1_, basis_d2_;
  Eigen::MatrixXd constraint_basis_, constraint_basis_d1_, constraint_basis_d2_;
  Eigen::VectorXd simpson_unit_;
};

}  // namespace gaitlab
