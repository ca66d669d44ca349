// Noise through a linear time-varying system, dx/dt = A(t) x + B(t) u(t),
// with an input that is a linear combination of K random sample values,
// u_j(t) = sum_k c_k(t) w_kj, w_kj ~ N(0, sigma_j^2) independent (a sampled
// noise through an interpolation, docs/sensitivity.md). The state's
// covariance is P(t) = sum_k G_k(t) diag(sigma^2) G_k(t)', G_k the response
// to a unit w_k. On a grid s_0 < s_1 < ... each G_k is propagated interval by
// interval, G_k <- Phi_m G_k + Gamma_m c_k(mid_m), where (Phi_m, Gamma_m)
// solve Y' = A Y + [0 | B], Y(s_m) = [I | 0] by one classical Runge-Kutta
// step (A and B at s_m, the midpoint and s_m+1), and c_k is taken at the
// interval's midpoint. Short intervals keep each Phi_m well conditioned,
// however much the whole run amplifies: nothing is ever inverted.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

namespace gaitlab {

// a(i) and b(i): A and B at point i of the half grid (2 m: s_m, 2 m + 1: the
// midpoint, 2 m + 2: s_m+1). response(k, m): c_k at interval m's midpoint.
// Returns P at each s_m (the first N x N block only if `block` < N).
template <int N, int M, int Block = N, typename AFn, typename BFn>
std::vector<Eigen::Matrix<double, Block, Block>> propagate_sampled_noise(
    const std::vector<double>& grid, AFn&& a, BFn&& b, const Eigen::MatrixXd& response,
    const Eigen::Matrix<double, M, 1>& sigma) {
  using StateM = Eigen::Matrix<double, N, N>;
  using InputM = Eigen::Matrix<double, N, M>;
  using Y = Eigen::Matrix<double, N, N + M>;
  const std::size_t intervals = grid.size() - 1;
  const auto samples = static_cast<std::size_t>(response.rows());
  std::vector<InputM> G(samples, InputM::Zero());
  std::vector<bool> started(samples, false);
  std::vector<Eigen::Matrix<double, Block, Block>> covariance(
      grid.size(), Eigen::Matrix<double, Block, Block>::Zero());
  const Eigen::Matrix<double, M, 1> variance = sigma.cwiseAbs2();
  for (std::size_t m = 0; m < intervals; ++m) {
    const double h = grid[m + 1] - grid[m];
    const StateM A0 = a(2 * m), Ah = a(2 * m + 1), A1 = a(2 * m + 2);
    const InputM B0 = b(2 * m), Bh = b(2 * m + 1), B1 = b(2 * m + 2);
    Y y0;
    y0 << StateM::Identity(), InputM::Zero();
    const auto f = [](const StateM& am, const InputM& bm, const Y& y) {
      Y d = am * y;
      d.template rightCols<M>() += bm;
      return d;
    };
    const Y k1 = f(A0, B0, y0), k2 = f(Ah, Bh, y0 + 0.5 * h * k1),
            k3 = f(Ah, Bh, y0 + 0.5 * h * k2), k4 = f(A1, B1, y0 + h * k3);
    const Y y1 = y0 + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const StateM phi = y1.template leftCols<N>();
    const InputM gamma = y1.template rightCols<M>();
    auto& P = covariance[m + 1];
    for (std::size_t k = 0; k < samples; ++k) {
      const double c = response(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(m));
      if (!started[k]) {
        if (std::abs(c) < 1e-14) continue;  // its input has not begun
        started[k] = true;
      }
      G[k] = phi * G[k] + gamma * c;
      const Eigen::Matrix<double, Block, M> g = G[k].template topRows<Block>();
      P.noalias() += g * variance.asDiagonal() * g.transpose();
    }
  }
  return covariance;
}

}  // namespace gaitlab
