// The paper's trajectory parameterization (eqs. 2-4): each joint angle is a
// quintic polynomial plus a K-term Fourier series on [0, tf], with the
// quintic fixed by the angle, rate and acceleration at both ends.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace gaitlab {

// Angle, rate and acceleration of one coordinate at one end of the interval
// (rad, rad/s, rad/s^2; any units for a non-angular coordinate).
struct BoundaryState {
  double value = 0;
  double rate = 0;
  double acceleration = 0;
};

// The basis on normalized time tau = t / tf in [0, 1]. A trajectory is
//   x(tau) = sum_m w_m phi_m(tau),  m = 0 .. 6 + 2K - 1,
// with weights w = (x0, x0' tf, x0'' tf^2, x1, x1' tf, x1'' tf^2, a_1..a_K,
// b_1..b_K): the boundary values in tau units, then the Fourier coefficients.
// phi_0..5 are the quintic Hermite functions (each carries one boundary
// value, the other five are zero); the Fourier functions are
//   cos(2 pi k tau) and sin(2 pi k tau) minus the quintic that matches their
// own boundary values, so they vanish with two derivatives at both ends and
// the boundary values are exactly the first six weights. This is eqs. 2-4
// rewritten: P_i absorbs F_i's boundary values, as the paper requires.
class QuinticFourierBasis {
 public:
  explicit QuinticFourierBasis(int fourier_terms);

  int fourier_terms() const { return fourier_terms_; }
  int size() const { return 6 + 2 * fourier_terms_; }

  // The basis functions and their first and second tau-derivatives at tau,
  // each written to a vector of size().
  template <typename V>
  void evaluate(double tau, V& value, V& d1, V& d2) const {
    evaluate(tau, value.data(), d1.data(), d2.data());
  }
  void evaluate(double tau, double* value, double* d1, double* d2) const;

 private:
  int fourier_terms_;
};

// Basis weights from time-domain boundary states and Fourier coefficients.
Eigen::VectorXd quintic_fourier_weights(const BoundaryState& start, const BoundaryState& end,
                                        const std::vector<double>& cosine,
                                        const std::vector<double>& sine, double duration);

// One coordinate's trajectory on [0, duration] (s), evaluated analytically.
class QuinticFourier {
 public:
  // cosine and sine hold a_k and b_k, k = 1..K (equal sizes).
  QuinticFourier(const BoundaryState& start, const BoundaryState& end, std::vector<double> cosine,
                 std::vector<double> sine, double duration);

  double duration() const { return duration_; }
  const BoundaryState& start() const { return start_; }
  const BoundaryState& end() const { return end_; }
  const std::vector<double>& cosine() const { return cosine_; }
  const std::vector<double>& sine() const { return sine_; }

  // Value, rate (per s) and acceleration (per s^2) at time t.
  BoundaryState at(double t) const;

 private:
  BoundaryState start_;
  BoundaryState end_;
  std::vector<double> cosine_;
  std::vector<double> sine_;
  double duration_;
  QuinticFourierBasis basis_;
  Eigen::VectorXd weights_;
};

}  // namespace gaitlab
