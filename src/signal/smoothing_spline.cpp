#include "signal/smoothing_spline.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>
#include "util/named_values.hpp"

namespace gaitlab {

namespace {
constexpr Named<SplineOrder> kOrders[] = {{SplineOrder::cubic, "cubic"},
                                          {SplineOrder::quintic, "quintic"}};
constexpr Named<SplineCriterion> kCriteria[] = {{SplineCriterion::gcv, "gcv"},
                                                {SplineCriterion::known_variance, "variance"},
                                                {SplineCriterion::fixed, "fixed"}};
}  // namespace

SplineOrder parse_spline_order(const std::string& name) {
  return parse_named(kOrders, name, "spline order");
}
std::string spline_order_name(SplineOrder order) { return name_of(kOrders, order); }
SplineCriterion parse_spline_criterion(const std::string& name) {
  return parse_named(kCriteria, name, "spline criterion");
}
std::string spline_criterion_name(SplineCriterion c) { return name_of(kCriteria, c); }

// The method, in index units (samples at u = 0 .. n-1, spacing 1; see the
// header for time units). With N = n - m:
//   D (N x n): m-th forward differences, row i the stencil from sample i;
//   G (N x N): Gram matrix of the cardinal B-splines N_m(u - i) (degree
//     m - 1, partition of unity), G_ij = N_2m(m + i - j);
//   K = D^T G^-1 D: integral (f^(m))^2 du = f^T K f for the natural spline
//     of degree 2m - 1 through f (Curry-Schoenberg: D f = G w, w the
//     B-spline coefficients of f^(m); for m = 2 Green & Silverman's Q R^-1 Q^T).
// The smoothing spline minimises |y - f|^2 + lambda f^T K f:
//   B w = D y, B = G + lambda D D^T (banded, half-bandwidth m, SPD),
//   (I - A) y = y - f = lambda D^T w,
//   tr(I - A) = lambda sum_{|i-j|<=m} (B^-1)_ij (D D^T)_ji
// (Reinsch 1967; Hutchinson & de Hoog 1985 for the band of B^-1). B is
// Toeplitz, so it is m + 1 numbers.
namespace {

// The difference stencil, G scaled by s to integers (s G: 6 G for cubic,
// 120 G for quintic), and constants for the lambda range, for order M.
template <int M>
struct Bands;

template <>
struct Bands<2> {
  static constexpr std::array<double, 3> stencil{1, -2, 1};
  static constexpr double scale = 6;
  static constexpr std::array<double, 3> scaled_gram{4, 1, 0};  // 6 (2/3, 1/6)
  // sup over frequency of K's symbol, (2 sin(w/2))^4 / G(w) at w = pi.
  static constexpr double max_eigenvalue = 48;
  // K's smallest nonzero eigenvalue ~ (c / (n - 1))^4, c = 4.730 the
  // free-free beam's first mode (cosh c cos c = 1).
  static constexpr double first_mode = 4.730;
  // The largest lambda searched, log10 in index units. The factorisation's
  // rounding grows with lambda; against a long-double run of the same
  // algorithm (n = 4800) the fit's values and accelerations and the
  // criterion stay within about 1e-6 relative up to 1e12 for cubic and 1e10
  // for quintic, 10 to 100 times worse a decade further. The cutoff
  // lambda^(-1/2m) rad per sample (where the spline's gain is about 1/2) is
  // then at least 1.6e-4 (cubic) or 3.4e-3 (quintic) times the sampling
  // rate: a floor that only long, heavily oversampled records meet.
  static constexpr double max_log_lambda = 12;
};

template <>
struct Bands<3> {
  static constexpr std::array<double, 4> stencil{-1, 3, -3, 1};
  static constexpr double scale = 120;
  static constexpr std::array<double, 4> scaled_gram{66, 26, 1, 0};  // 120 (66, 26, 1) / 120
  static constexpr double max_eigenvalue = 480;                      // 2^6 / (16 / 120)
  // (n - 1) min nonzero eig(K)^(1/6), measured: 6.16 (n = 50), 6.25 (n = 200).
  static constexpr double first_mode = 6.25;
  static constexpr double max_log_lambda = 10;  // see Bands<2>
};

template <int M>
constexpr std::array<double, M + 1> difference_gram() {  // (D D^T)_{i, i+d}
  std::array<double, M + 1> c{};
  for (int d = 0; d <= M; ++d) {
    for (int a = 0; a + d <= M; ++a) c[d] += Bands<M>::stencil[a] * Bands<M>::stencil[a + d];
  }
  return c;
}

// The LDL^T factors of s B for one lambda; they depend on n and lambda only.
struct Factor {
  double lambda = 0;         // index units, as used
  double scaled_lambda = 0;  // s lambda
  int rows = 0;
  // Row i at (M + 1) i: L_{i, i-M} .. L_{i, i-1} (0 for columns before 0),
  // then 1 / D_i, so that a pass reads one block per row; M rows of zeros
  // after the last, so the backward passes read L_{i+r, i} past the end as 0.
  std::vector<double> entries;
};

// One fit at one lambda.
struct Solution {
  double lambda = 0;  // index units
  // w / s with M zeros either side (w_i / s at M + i).
  std::vector<double> coefficients;
  std::vector<double> residual;  // (I - A) y, n values
  double residual_square = 0;    // |(I - A) y|^2
  double trace = 0;              // tr(I - A)
  double criterion = 0;
};

// The LDL^T factorisation of s B = s G + (s lambda) D D^T, B of size rows,
// s G integer (Bands::scale); with a difference vector D y also the forward
// substitution L z = D y into x, in the same pass so that its dependency
// chain runs beside the factorisation's. s lambda is rounded to 32
// significant bits (1e-10 relative; factor.lambda is the value used) so that
// every entry is exact in double: for 1e-3 <= s lambda and s lambda 4^m <
// 2^53 a sum needs at most 32 + 16 bits (below, B is G to 1e-3 and rounding
// is harmless). Rounded entries would perturb B by eps s lambda 4^m, which
// at large lambda costs ten times the factorisation's own rounding
// (measured against long double). The last M rows are carried in
// registers; for i < M, the rows before 0 act as rows with L = 0 and 1/D =
// 0, which makes their L_ij zero.
template <int M>
void factorize(double lambda, int rows, Factor& factor, const double* difference = nullptr,
               double* x = nullptr) {
  constexpr int S = M + 1;
  int exponent = 0;
  const double fraction = std::frexp(Bands<M>::scale * lambda, &exponent);
  const double scaled = std::ldexp(std::round(std::ldexp(fraction, 32)), exponent - 32);
  factor.scaled_lambda = scaled;
  factor.lambda = scaled / Bands<M>::scale;
  factor.rows = rows;
  constexpr std::array<double, M + 1> c = difference_gram<M>();
  std::array<double, M + 1> b;
  for (int d = 0; d <= M; ++d) b[d] = Bands<M>::scaled_gram[d] + scaled * c[d];
  factor.entries.resize(static_cast<std::size_t>(rows + M) * S);
  double* entries = factor.entries.data();
  std::fill(entries + static_cast<std::size_t>(rows) * S, entries + factor.entries.size(), 0.0);
  std::array<std::array<double, M>, M> previous{};  // rows i-M .. i-1 of L
  std::array<double, M> previous_inverse{};         // their 1 / D
  std::array<double, M> recent{};                   // z_{i-M} .. z_{i-1}
  for (int i = 0; i < rows; ++i) {
    // u_a = L_ij D_j for j = i - M + a, from B_ij - sum_k L_ik D_k L_jk;
    // D_i = B_ii - sum_a u_a^2 / D_j. Row i-1's 1/D enters last, so the
    // dependency chain from row to row is one multiply, one subtraction and
    // the division.
    std::array<double, M> u, l;
    double pivot = b[0];
    for (int a = 0; a < M; ++a) {
      double v = b[M - a];
      for (int k = 0; k < a; ++k) v -= u[k] * previous[a][k - a + M];
      u[a] = v;
      l[a] = v * previous_inverse[a];
      if (a + 1 < M) pivot -= v * l[a];
    }
    pivot -= (u[M - 1] * u[M - 1]) * previous_inverse[M - 1];
    double* row = entries + static_cast<std::size_t>(i) * S;
    for (int a = 0; a < M; ++a) row[a] = l[a];
    row[M] = 1 / pivot;
    for (int r = 0; r + 1 < M; ++r) {
      previous[r] = previous[r + 1];
      previous_inverse[r] = previous_inverse[r + 1];
    }
    previous[M - 1] = l;
    previous_inverse[M - 1] = row[M];
    if (difference) {
      double z = difference[i];
      for (int a = 0; a < M; ++a) z -= l[a] * recent[a];
      for (int a = 0; a + 1 < M; ++a) recent[a] = recent[a + 1];
      recent[M - 1] = x[i] = z;
    }
  }
}

// L z = D y into x with a factor already made.
template <int M>
void forward_substitute(const Factor& factor, const double* difference, double* x) {
  constexpr int S = M + 1;
  const double* entries = factor.entries.data();
  std::array<double, M> recent{};  // z_{i-M} .. z_{i-1}
  for (int i = 0; i < factor.rows; ++i) {
    const double* row = entries + static_cast<std::size_t>(i) * S;
    double z = difference[i];
    for (int a = 0; a < M; ++a) z -= row[a] * recent[a];
    for (int a = 0; a + 1 < M; ++a) recent[a] = recent[a + 1];
    recent[M - 1] = x[i] = z;
  }
}

// Back substitution w / s = L^-T D^-1 z in place in x and, with
// kTrace, tr(I - A) = lambda sum_{|i-j|<=m} (B^-1)_ij (D D^T)_ji = (s lambda)
// sum (s B)^-1 C in the same pass, the band of (s B)^-1 by the Hutchinson-
// de Hoog recursion (Takahashi's), for i = N-1 .. 0:
//   S_ij = -sum_{r=1..M} L_{i+r,i} S_{i+r,j}, j = i+1 .. i+M,
//   S_ii = 1/D_i - sum_{r=1..M} L_{i+r,i} S_{i,i+r},
// with S zero past the last row; window[r-1][d] = S_{i+r, i+r+d}. The
// terms from row i+1, computed last in the step before, are taken last,
// and each diagonal of the band has its own sum, so that the chains from
// row to row stay short. Returns the trace, or 0 without kTrace.
template <int M, bool kTrace>
double back_substitute(const Factor& factor, double* x) {
  constexpr int S = M + 1;
  constexpr std::array<double, M + 1> c = difference_gram<M>();
  const double* entries = factor.entries.data();
  std::array<double, M> later{};  // w_{i+1} .. w_{i+M}
  std::array<std::array<double, M>, M> window{};
  std::array<double, M + 1> sums{};  // sum_i S_{i, i+d}
  for (int i = factor.rows - 1; i >= 0; --i) {
    std::array<double, M> l;  // L_{i+r, i}, r = 1 .. M: column i below the diagonal
    for (int r = 1; r <= M; ++r) l[r - 1] = entries[static_cast<std::size_t>(i + r) * S + M - r];
    const double inverse_pivot = entries[static_cast<std::size_t>(i) * S + M];
    double w = x[i] * inverse_pivot;
    for (int r = M - 1; r >= 0; --r) w -= l[r] * later[r];
    for (int r = M - 1; r > 0; --r) later[r] = later[r - 1];
    later[0] = x[i] = w;
    if constexpr (kTrace) {
      std::array<double, M + 1> row;  // S_{i, i+d}
      for (int d = 1; d <= M; ++d) {
        double v = 0;
        for (int r = M; r >= 1; --r) {
          v -= l[r - 1] * (r <= d ? window[r - 1][d - r] : window[d - 1][r - d]);
        }
        row[d] = v;
      }
      double diagonal = inverse_pivot;
      for (int r = M; r >= 1; --r) diagonal -= l[r - 1] * row[r];
      row[0] = diagonal;
      for (int d = 0; d <= M; ++d) sums[d] += row[d];
      for (int r = M - 1; r > 0; --r) window[r] = window[r - 1];
      for (int d = 0; d < M; ++d) window[0][d] = row[d];
    }
  }
  double sum = c[0] * sums[0];
  for (int d = 1; d <= M; ++d) sum += 2 * c[d] * sums[d];
  return factor.scaled_lambda * sum;
}

// (I - A) y = lambda D^T w = (s lambda) D^T (w / s), w zero outside
// 0 .. N-1, from x = w / s (M zeros either side).
template <int M>
void residual(const Factor& factor, const double* x, Solution& s) {
  const int n = static_cast<int>(s.residual.size());
  for (int k = 0; k < n; ++k) {
    double r = 0;
    for (int a = 0; a <= M; ++a) r += Bands<M>::stencil[a] * x[k - a];
    s.residual[k] = factor.scaled_lambda * r;
  }
  std::array<double, 4> squares{};  // four sums, four independent chains
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    for (int j = 0; j < 4; ++j) squares[j] += s.residual[k + j] * s.residual[k + j];
  }
  for (; k < n; ++k) squares[0] += s.residual[k] * s.residual[k];
  s.lambda = factor.lambda;
  s.residual_square = (squares[0] + squares[1]) + (squares[2] + squares[3]);
}

// |(I - A) y|^2 for B factors at once: forward_substitute, back_substitute
// and residual for each, lane by lane in the same loops, so that the B
// dependency chains of the substitutions overlap (one alone leaves the core
// idle most of the time). The substitutions do the same arithmetic in the
// same order as those functions, so w is the same to the bit; the squares
// are summed in one chain per lane (residual() has four), a rounding
// apart. lanes: scratch, B (rows + 2M) values; x_b = w_b / s at
// lanes[B (M + i) + b], with M zero rows either side.
template <int M, int B>
void residual_squares(const std::array<const Factor*, B>& factors, const double* difference,
                      double* lanes, std::array<double, B>& squares) {
  constexpr int S = M + 1;
  const int rows = factors[0]->rows, n = rows + M;
  std::array<const double*, B> entries;
  for (int b = 0; b < B; ++b) entries[b] = factors[b]->entries.data();
  const auto x = [&](int i, int b) -> double& {
    return lanes[static_cast<std::size_t>(i + M) * B + b];
  };
  std::fill(lanes, lanes + M * B, 0.0);
  std::fill(lanes + static_cast<std::size_t>(rows + M) * B,
            lanes + static_cast<std::size_t>(rows + 2 * M) * B, 0.0);
  std::array<std::array<double, B>, M> recent{};  // z_{i-M} .. z_{i-1}
  for (int i = 0; i < rows; ++i) {
    const double* row[B];
    for (int b = 0; b < B; ++b) row[b] = entries[b] + static_cast<std::size_t>(i) * S;
    std::array<double, B> z;
    for (int b = 0; b < B; ++b) z[b] = difference[i];
    for (int a = 0; a < M; ++a) {
      for (int b = 0; b < B; ++b) z[b] -= row[b][a] * recent[a][b];
    }
    for (int a = 0; a + 1 < M; ++a) recent[a] = recent[a + 1];
    recent[M - 1] = z;
    for (int b = 0; b < B; ++b) x(i, b) = z[b];
  }
  std::array<std::array<double, B>, M> later{};  // w_{i+1} .. w_{i+M}
  for (int i = rows - 1; i >= 0; --i) {
    const double* row[B];
    for (int b = 0; b < B; ++b) row[b] = entries[b] + static_cast<std::size_t>(i) * S;
    std::array<double, B> w;
    for (int b = 0; b < B; ++b) w[b] = x(i, b) * row[b][M];
    for (int r = M - 1; r >= 0; --r) {  // L_{i+r+1, i} at row i + r + 1, column M - r - 1
      for (int b = 0; b < B; ++b) w[b] -= row[b][(r + 1) * S + M - r - 1] * later[r][b];
    }
    for (int r = M - 1; r > 0; --r) later[r] = later[r - 1];
    later[0] = w;
    for (int b = 0; b < B; ++b) x(i, b) = w[b];
  }
  std::array<double, B> sums{};
  for (int k = 0; k < n; ++k) {
    for (int b = 0; b < B; ++b) {
      double r = Bands<M>::stencil[0] * x(k, b);
      for (int a = 1; a <= M; ++a) r += Bands<M>::stencil[a] * x(k - a, b);
      sums[b] += r * r;
    }
  }
  for (int b = 0; b < B; ++b) {
    const double scaled = factors[b]->scaled_lambda;
    squares[b] = scaled * scaled * sums[b];
  }
}

// Brent's minimisation without derivatives (Brent 1973, ch. 5; the
// Forsythe-Malcolm-Moler fmin), seeded with the coarse grid's best point x
// and its two neighbours w, v, and with the bracket's width as the two
// previous steps, so the first steps can be parabolas through points
// already evaluated (Boost's brent_find_minima would start afresh from the
// bracket's end). Stops when the bracket [a, b] around x is within about
// 2 tol.
struct Point {
  double x, f;
};

template <typename F>
Point brent_minimum(F&& f, double a, double b, Point x, Point w, Point v, double tol) {
  constexpr double kGolden = 0.3819660112501051;  // (3 - sqrt 5) / 2
  double d = b - a, e = b - a;                    // the last step and the one before
  for (;;) {
    const double mid = 0.5 * (a + b);
    if (std::abs(x.x - mid) <= 2 * tol - 0.5 * (b - a)) return x;
    bool parabolic = false;
    if (std::abs(e) > tol) {
      double r = (x.x - w.x) * (x.f - v.f), q = (x.x - v.x) * (x.f - w.f);
      double p = (x.x - v.x) * q - (x.x - w.x) * r;
      q = 2 * (q - r);
      if (q > 0) p = -p;
      q = std::abs(q);
      const double before = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * before) && p > q * (a - x.x) && p < q * (b - x.x)) {
        d = p / q;
        const double u = x.x + d;
        if (u - a < 2 * tol || b - u < 2 * tol) d = std::copysign(tol, mid - x.x);
        parabolic = true;
      }
    }
    if (!parabolic) {
      e = (x.x >= mid ? a : b) - x.x;
      d = kGolden * e;
    }
    const double u = x.x + (std::abs(d) >= tol ? d : std::copysign(tol, d));
    const Point pu{u, f(u)};
    if (pu.f <= x.f) {
      (u >= x.x ? a : b) = x.x;
      v = w;
      w = x;
      x = pu;
    } else {
      (u < x.x ? a : b) = u;
      if (pu.f <= w.f || w.x == x.x) {
        v = w;
        w = pu;
      } else if (pu.f <= v.f || v.x == x.x || v.x == w.x) {
        v = pu;
      }
    }
  }
}

// Search tolerance in log10 lambda: 0.02 decade moves the cutoff
// lambda^(-1/2m) by 0.8 % (quintic) or 1.2 % (cubic). Measured on
// gait-like signals (n = 60 .. 4800, noise 1e-4 .. 5e-2 of the range), the
// accelerations then differ from those at the criterion's exact minimum by
// at most 4 % of their own error against the truth (0.05 decade: 7 %).
constexpr double kLogLambdaTolerance = 0.02;

// The searched range in log10 lambda (index units): from where every mode
// shrinks by under 0.1 % (lambda max eig(K) = 1e-3) to where the slowest
// non-polynomial mode is shrunk 1000-fold (lambda min eig(K) = 1e3), capped.
template <int M>
std::pair<double, double> log_lambda_range(int n) {
  const double lo = std::log10(1e-3 / Bands<M>::max_eigenvalue);
  const double polynomial = 3 + 2 * M * std::log10((n - 1) / Bands<M>::first_mode);
  return {lo, std::max(lo + 1, std::min(polynomial, Bands<M>::max_log_lambda))};
}

// Coarse grid steps of 3m/4 decades change the cutoff lambda^(-1/2m) by
// 10^(3/8) = 2.4 per step for both orders: the criterion's basin (several
// decades wide) still lands between two grid neighbours, and Brent's
// method then needs 5 to 8 evaluations to the tolerance. (m/2 decades: two
// to four more grid points per fit for the same result on the signals
// above.)
template <int M>
int coarse_intervals(int n) {
  const auto [lo, hi] = log_lambda_range<M>(n);
  return std::max(2, static_cast<int>(std::ceil((hi - lo) / (0.75 * M))));
}

// The fine grid's step, decades, at most (LambdaSearch::run): the cubic through
// the criterion at four nodes this far apart puts its minimum within 0.005
// decade (quintic, step 0.14) or 0.014 decade (cubic, 0.17 to 0.19) of the
// criterion's own, 0.001 and 0.003 on average, over 2,000 gait-like
// signals each (n = 100 .. 160, noise 1e-4 .. 1e-1 of the range, GCV and
// known variance); Brent's method to the tolerance above: 0.019 at most,
// 0.005 on average. So the tolerance holds, at one factorisation per fit
// instead of 9.
constexpr double kFineLogLambdaStep = 0.2;
// Bisection on the fine grid stops at nodes this far apart, decades: the
// cubic through four of them puts the minimum within 0.13 decade (quintic,
// spacing 0.56) or 0.06 decade (cubic, 0.37) of the criterion's own, under
// a fine step.
constexpr double kPredictionLogLambdaStep = 0.6;

// Value, rate and acceleration at the samples from a solution, in index
// units. f = y - (I - A) y; w are the B-spline coefficients of f^(m).
// scratch: n values.
template <int M>
void derivatives(std::span<const double> y, const Solution& s, SmoothingSplineFit& fit,
                 double* scratch);

// Cubic: f'' at sample k is w_{k-1} (0 at both ends, natural), and f' from
// the cubic piece on [k, k+1] (Green & Silverman 1994, eq. 2.4 form).
template <>
void derivatives<2>(std::span<const double> y, const Solution& s, SmoothingSplineFit& fit,
                    double*) {
  const int n = static_cast<int>(y.size());
  const double* w = s.coefficients.data() + 2;  // w / 6
  std::vector<double>&f = fit.value, &g = fit.acceleration;
  for (int k = 0; k < n; ++k) {
    f[k] = y[k] - s.residual[k];
    g[k] = Bands<2>::scale * w[k - 1];
  }
  constexpr double sixth = 1.0 / 6;  // multiplications: a division costs ten times more
  for (int k = 0; k + 1 < n; ++k) fit.rate[k] = f[k + 1] - f[k] - (2 * g[k] + g[k + 1]) * sixth;
  fit.rate[n - 1] = f[n - 1] - f[n - 2] + (g[n - 2] + 2 * g[n - 1]) * sixth;
}

// The Thomas algorithm's 1 / pivot for the quintic's system below, row by
// row: -1, 1/5, then 1 / (4 - the previous), which reaches 2 - sqrt 3 in
// double after a few rows and stays; the same for every n.
const std::vector<double>& thomas_reciprocals() {
  static const std::vector<double> table = [] {
    std::vector<double> t{-1.0};
    for (;;) {
      const double next = 1 / (4 - t.back());
      if (next == t.back() || (t.size() > 1 && next == t[t.size() - 2]) || t.size() == 64) break;
      t.push_back(next);
    }
    return t;
  }();
  return table;
}

// Quintic: g = f'' is a cubic spline with g''(k) = f''''(k) = M_k = w_{k-1}
// - w_{k-2} (0 at both ends). Its knot values solve a tridiagonal system:
// integrating f'' = g twice over [k-1, k+1],
//   (g_{k-1} + 4 g_k + g_{k+1}) / 6 = f_{k-1} - 2 f_k + f_{k+1}
//                                     + (7 M_{k-1} + 16 M_k + 7 M_{k+1}) / 360,
// closed by the natural f''' = g' = 0 at both ends:
//   g_1 - g_0 = (2 M_0 + M_1) / 6,  g_{n-1} - g_{n-2} = -(M_{n-2} + 2 M_{n-1}) / 6.
// Then f'_k = f_{k+1} - f_k - integral_0^1 (1 - u) g(k + u) du.
template <>
void derivatives<3>(std::span<const double> y, const Solution& s, SmoothingSplineFit& fit,
                    double* scratch) {
  const int n = static_cast<int>(y.size());
  const double* w = s.coefficients.data() + 3;  // w / 120
  std::vector<double>&f = fit.value, &g = fit.acceleration;
  double* c = scratch;  // M_k
  for (int k = 0; k < n; ++k) {
    f[k] = y[k] - s.residual[k];
    c[k] = Bands<3>::scale * (w[k - 1] - w[k - 2]);
  }
  // Thomas algorithm; interior rows scaled by 6 (1, 4, 1), end rows -1, 1.
  // The eliminated super-diagonal over the pivot is 1 / pivot (the table);
  // the last pivot 1 + 1/pivot > 0. The right-hand sides first, in a loop
  // of their own that vectorises; the elimination's chain is then one
  // subtraction and one multiply per row. Constant divisors are
  // multiplications (a division costs ten times more).
  constexpr double third = 1.0 / 3, sixth = 1.0 / 6, sixtieth = 1.0 / 60, per360 = 1.0 / 360;
  const std::vector<double>& reciprocal = thomas_reciprocals();
  const int steady = static_cast<int>(reciprocal.size()) - 1;
  const auto super = [&](int k) { return reciprocal[std::min(k, steady)]; };
  std::vector<double>& rhs = g;
  rhs[0] = (2 * c[0] + c[1]) * sixth * super(0);
  for (int k = 1; k + 1 < n; ++k) {
    rhs[k] =
        6 * (f[k - 1] - 2 * f[k] + f[k + 1]) + (7 * c[k - 1] + 16 * c[k] + 7 * c[k + 1]) * sixtieth;
  }
  for (int k = 1; k + 1 < n; ++k) rhs[k] = (rhs[k] - rhs[k - 1]) * super(k);
  const double pivot = 1 + super(n - 2);
  rhs[n - 1] = (-(c[n - 2] + 2 * c[n - 1]) * sixth + rhs[n - 2]) / pivot;
  for (int k = n - 2; k >= 0; --k) g[k] = rhs[k] - super(k) * g[k + 1];
  for (int k = 0; k + 1 < n; ++k) {
    fit.rate[k] =
        f[k + 1] - f[k] - g[k] * third - g[k + 1] * sixth + (8 * c[k] + 7 * c[k + 1]) * per360;
  }
  fit.rate[n - 1] = f[n - 1] - f[n - 2] + g[n - 2] * sixth + g[n - 1] * third -
                    (7 * c[n - 2] + 8 * c[n - 1]) * per360;
}

// The minimiser of the criterion near grid node j, from its values at the
// nodes j + k by (NaN where not evaluated; j - by, j, j + by evaluated, j
// no worse than those two), in steps of by from j, within [-1, 1]: the
// minimum of the cubic through four consecutive nodes with the interval of
// the smaller neighbour in the middle (the other side if a node there is
// missing), else the vertex of the parabola through j - by, j, j + by; 0
// when neither curves upwards there. The cubic's error is third order in
// the spacing, the parabola's second (kFineLogLambdaStep).
double interpolated_minimum(const std::vector<double>& values, int j, int by) {
  const int last = static_cast<int>(values.size()) - 1;
  const auto value = [&](int k) {  // at j + k by, NaN outside the grid
    const int g = j + k * by;
    return g >= 0 && g <= last ? values[g] : std::numeric_limits<double>::quiet_NaN();
  };
  const double before = value(-1), here = value(0), after = value(1);
  int first = before < after ? -2 : -1;  // f_u at j + (first + u) by
  if (std::isnan(value(first)) || std::isnan(value(first + 3))) first = first == -2 ? -1 : -2;
  if (!std::isnan(value(first)) && !std::isnan(value(first + 3))) {
    // p(u) = f0 + b u + c u (u - 1) + d u (u - 1) (u - 2) through u = 0 .. 3;
    // p'(u) = 3 d u^2 + (2 c - 6 d) u + (b - c + 2 d), whose root with p''
    // > 0 is the local minimum, taken in the form without cancellation.
    const std::array<double, 4> f{value(first), value(first + 1), value(first + 2),
                                  value(first + 3)};
    const double b = f[1] - f[0], c = (f[2] - 2 * f[1] + f[0]) / 2;
    const double d = (f[3] - 3 * f[2] + 3 * f[1] - f[0]) / 6;
    const double qa = 3 * d, qb = 2 * c - 6 * d, qc = b - c + 2 * d;
    const double discriminant = qb * qb - 4 * qa * qc;
    if (discriminant >= 0) {
      const double root = std::sqrt(discriminant);
      const double u = qb > 0 ? -2 * qc / (qb + root) : (root - qb) / (2 * qa);
      const double t = u + first;
      if (t >= -1 && t <= 1) return t;
    }
  }
  const double curvature = before - 2 * here + after;
  return curvature > 0 ? 0.5 * (before - after) / curvature : 0;
}

// The grid's factors are kept up to this size (about 32,000 samples quintic,
// 27,000 cubic): the factorisation is over half of a grid point's cost.
constexpr std::size_t kKeptFactorBytes = std::size_t{8} << 20;
// The fine grid's factors are kept if they fit in this: all of them up to
// 280 quintic or 490 cubic samples (0.55 MB for 150 quintic ones);
// longer records get fewer fine steps per coarse one (2,000 samples: two,
// 0.96 MB quintic) and Brent's method after them.
constexpr std::size_t kFineFactorBytes = std::size_t{1} << 20;
// Per-fit scratch is kept per thread up to this length.
constexpr int kKeptWorkspaceSamples = 2048;
// Nodes evaluated together (residual_squares): four lanes keep the core
// busy; eight cost twice four.
constexpr int kLanes = 4;

}  // namespace

// The grid stage of the search, fixed by n and the order: the grid of
// log10 lambda (index units), tr(I - A) at each node (it does not depend
// on the signal) and, for short records, the factors themselves. The
// coarse grid (coarse_intervals) is every stride-th node; for short
// records the nodes between are cached as well and the search bisects down
// to them.
struct SmoothingSplineSearch {
  std::vector<double> log_lambda;
  std::vector<double> trace;
  std::vector<Factor> factors;  // empty for long records
  int stride = 1;               // fine steps per coarse one, a power of two
  double step = 0;              // decades between nodes
  bool interpolate = false;     // step <= kFineLogLambdaStep, factors kept
};

namespace {

template <int M>
SmoothingSplineSearch make_search(int n) {
  SmoothingSplineSearch search;
  const auto [lo, hi] = log_lambda_range<M>(n);
  const int intervals = coarse_intervals<M>(n);
  const std::size_t node_bytes = static_cast<std::size_t>(n) * (M + 1) * sizeof(double);
  int stride = 1;
  while ((hi - lo) / (intervals * stride) > kFineLogLambdaStep) stride *= 2;
  while (stride > 1 &&
         (static_cast<std::size_t>(intervals) * stride + 1) * node_bytes > kFineFactorBytes) {
    stride /= 2;
  }
  const int nodes = intervals * stride + 1;
  const bool keep = static_cast<std::size_t>(nodes) * node_bytes <= kKeptFactorBytes;
  search.stride = stride;
  search.step = (hi - lo) / (intervals * stride);
  search.interpolate = keep && search.step <= kFineLogLambdaStep;
  search.log_lambda.resize(nodes);
  for (int g = 0; g < nodes; ++g) search.log_lambda[g] = lo + (hi - lo) * g / (intervals * stride);
  Factor factor;
  std::vector<double> x(n + M, 0.0);  // the trace's pass also back-substitutes
  for (double log_lambda : search.log_lambda) {
    factorize<M>(std::pow(10.0, log_lambda), n - M, factor);
    search.trace.push_back(back_substitute<M, true>(factor, x.data() + M));
    if (keep) search.factors.push_back(factor);
  }
  return search;
}

// Per-fit scratch; one per thread is kept for short records, so that a fit
// allocates only its results.
struct Workspace {
  std::vector<double> difference;  // D y
  std::vector<double> lanes;       // residual_squares' scratch
  std::vector<double> values;      // the criterion at the grid's nodes, NaN if not evaluated
  std::vector<double> derivative;  // derivatives' scratch
  Solution best, trial;
  Factor factor;  // for lambdas off the cached grid
};

// One fit's search for lambda: the criterion at nodes of the grid (kLanes
// at a time where their factors are cached, factorised one by one
// otherwise) and at lambdas off it (factorised), the best solution kept.
template <int M>
class LambdaSearch {
 public:
  LambdaSearch(int n, const SmoothingSplineSettings& settings, double variance,
               const SmoothingSplineSearch* grid, std::span<const double> y, Workspace& work)
      : n_(n), rows_(n - M), settings_(settings), variance_(variance), grid_(grid), work_(work) {
    work.difference.resize(rows_);  // D y
    for (int i = 0; i < rows_; ++i) {
      double v = 0;
      for (int a = 0; a <= M; ++a) v += Bands<M>::stencil[a] * y[i + a];
      work.difference[i] = v;
    }
    for (Solution* s : {&work.best, &work.trial}) {
      s->coefficients.assign(rows_ + 2 * M, 0.0);
      s->residual.resize(n);
    }
    work.values.assign(grid ? grid->log_lambda.size() : 0,
                       std::numeric_limits<double>::quiet_NaN());
    cached_ = grid && !grid->factors.empty();
  }

  // The criterion at lambda (index units), solved in full.
  double at(double lambda) { return solve(-1, lambda); }
  // The search over [min_lambda, max_lambda] (see run()).
  void run();

  const Solution& best() const { return work_.best; }
  int evaluations() const { return evaluations_; }
  int factorizations() const { return factorizations_; }

 private:
  double criterion(double residual_square, double trace) const {
    if (settings_.criterion == SplineCriterion::known_variance) {
      return residual_square / n_ - 2 * variance_ * trace / n_ + variance_;
    }
    return n_ * residual_square / (trace * trace);
  }
  // The criterion at node g, or at lambda when g < 0, solved in full into
  // trial; the solution is kept as best when it improves on it.
  double solve(int g, double lambda);
  // The criterion alone at grid nodes, into work_.values: kLanes at a time
  // when cached.
  void evaluate(const int* nodes, int count);
  // The first node with the least value among those evaluated at from,
  // from + by, ... up to to, within the grid; -1 if none.
  int least(int from, int to, int by) const {
    int best = -1;
    for (int g = from; g <= to; g += by) {
      if (known(g) && (best < 0 || work_.values[g] < work_.values[best])) best = g;
    }
    return best;
  }
  bool known(int g) const {
    return g >= 0 && g < static_cast<int>(work_.values.size()) && !std::isnan(work_.values[g]);
  }

  int n_, rows_;
  const SmoothingSplineSettings& settings_;
  double variance_;
  const SmoothingSplineSearch* grid_;
  Workspace& work_;
  bool cached_ = false;
  bool solved_ = false;  // best holds a solution
  int evaluations_ = 0, factorizations_ = 0;
};

template <int M>
double LambdaSearch<M>::solve(int g, double lambda) {
  ++evaluations_;
  Solution &best = work_.best, &trial = work_.trial;
  double* x = trial.coefficients.data() + M;
  const Factor* f = &work_.factor;
  if (g >= 0 && cached_) {
    f = &grid_->factors[g];
    forward_substitute<M>(*f, work_.difference.data(), x);
  } else {
    factorize<M>(lambda, rows_, work_.factor, work_.difference.data(), x);
    ++factorizations_;
  }
  if (g >= 0) {
    back_substitute<M, false>(*f, x);
    trial.trace = grid_->trace[g];
  } else {
    trial.trace = back_substitute<M, true>(*f, x);
  }
  residual<M>(*f, x, trial);
  trial.criterion = criterion(trial.residual_square, trial.trace);
  const double value = trial.criterion;
  if (g >= 0) work_.values[g] = value;
  if (!solved_ || value < best.criterion) {
    std::swap(best, trial);
    solved_ = true;
  }
  return value;
}

template <int M, int B>
void node_squares(const SmoothingSplineSearch& grid, const int* nodes, const double* difference,
                  double* lanes, double* squares) {
  std::array<const Factor*, B> factors;
  for (int b = 0; b < B; ++b) factors[b] = &grid.factors[nodes[b]];
  std::array<double, B> out;
  residual_squares<M, B>(factors, difference, lanes, out);
  std::copy(out.begin(), out.end(), squares);
}

template <int M>
void LambdaSearch<M>::evaluate(const int* nodes, int count) {
  if (!cached_) {
    for (int k = 0; k < count; ++k) solve(nodes[k], std::pow(10.0, grid_->log_lambda[nodes[k]]));
    return;
  }
  work_.lanes.resize(static_cast<std::size_t>(rows_ + 2 * M) * kLanes);
  const double* difference = work_.difference.data();
  double* lanes = work_.lanes.data();
  for (int k = 0; k < count; k += kLanes) {
    const int* part = nodes + k;
    std::array<double, kLanes> squares;
    switch (std::min(kLanes, count - k)) {
      case 1:
        node_squares<M, 1>(*grid_, part, difference, lanes, squares.data());
        break;
      case 2:
        node_squares<M, 2>(*grid_, part, difference, lanes, squares.data());
        break;
      case 3:
        node_squares<M, 3>(*grid_, part, difference, lanes, squares.data());
        break;
      default:
        node_squares<M, 4>(*grid_, part, difference, lanes, squares.data());
    }
    for (int b = 0; b < std::min(kLanes, count - k); ++b) {
      work_.values[part[b]] = criterion(squares[b], grid_->trace[part[b]]);
    }
  }
  evaluations_ += count;
}

// The coarse grid first, then bisection over the nodes between (if cached):
// the best node so far and those half as far on either side, the best of
// them next. With the minimum between the coarse best's neighbours, it
// stays between the current best's neighbours at each step. Where the fine
// grid is fine enough to interpolate (SmoothingSplineSearch::interpolate),
// bisection stops with nodes kPredictionLogLambdaStep apart, the cubic
// through them places the minimum to within a fine step, and four fine
// nodes around that place (more if the best is at their edge) take the place
// of the last bisection steps; the cubic through the best fine node and its
// neighbours then gives lambda, factorised once. Otherwise Brent's method
// between the best node's neighbours, as on the coarse grid alone. At an
// end of the range, the interval to its neighbour (the end itself may be
// the answer).
template <int M>
void LambdaSearch<M>::run() {
  const SmoothingSplineSearch& grid = *grid_;
  const std::vector<double>& values = work_.values;
  const int last = static_cast<int>(grid.log_lambda.size()) - 1, stride = grid.stride;
  std::array<int, 64> nodes;  // a batch
  int count = 0;
  const auto add = [&](int g) {
    if (g >= 0 && g <= last && !known(g)) nodes[count++] = g;
    if (count == static_cast<int>(nodes.size())) {
      evaluate(nodes.data(), count);
      count = 0;
    }
  };
  const auto flush = [&] {
    evaluate(nodes.data(), count);
    count = 0;
  };
  for (int g = 0; g <= last; g += stride) add(g);
  flush();
  int at = least(0, last, stride);
  int s = stride / 2;
  for (; s >= 1; s /= 2) {
    if (grid.interpolate && 2 * s * grid.step <= kPredictionLogLambdaStep) break;
    add(at - s);
    add(at + s);
    flush();
    at = least(at - s, at + s, s);
  }
  if (s >= 1) {  // the window
    const int spacing = 2 * s, from = at - spacing, to = at + spacing;
    const double predicted = at + spacing * interpolated_minimum(values, at, spacing);
    const int first = static_cast<int>(std::floor(predicted)) - 1;
    const auto inside = [&](int g) { return g > from && g < to; };
    for (int g = first; g < first + 4; ++g) {
      if (inside(g)) add(g);
    }
    flush();
    // The best's neighbours and the node beyond the smaller one (for the
    // cubic), should the best be at the window's edge.
    const auto missing = [&](int g) { return inside(g) && g >= 0 && g <= last && !known(g); };
    for (at = least(from, to, 1);; at = least(from, to, 1)) {
      if (!missing(at - 1) && !missing(at + 1)) {
        if (at == 0 || at == last || !missing(values[at - 1] < values[at + 1] ? at - 2 : at + 2)) {
          break;
        }
      }
      for (int g : {at - 2, at - 1, at + 1, at + 2}) {
        if (missing(g)) add(g);
      }
      flush();
    }
  }
  if (grid.interpolate) {
    if (at > 0 && at < last) {
      const double t = interpolated_minimum(values, at, 1);
      if (t != 0) solve(-1, std::pow(10.0, grid.log_lambda[at] + t * grid.step));
    }
  } else {
    const int left = std::max(at - 1, 0), right = std::min(at + 1, last);
    const int second = at == 0 ? 1 : at - 1;
    const int third = at == 0 ? 2 : at == last ? last - 2 : at + 1;
    add(second);
    add(third);
    flush();
    const std::vector<double>& x = grid.log_lambda;
    brent_minimum([&](double u) { return solve(-1, std::pow(10.0, u)); }, x[left], x[right],
                  {x[at], values[at]}, {x[second], values[second]}, {x[third], values[third]},
                  kLogLambdaTolerance);
  }
  // The best node, solved in full unless a solution off the grid beats it.
  const int node = least(0, last, 1);
  if (!solved_ || values[node] < work_.best.criterion) {
    solve(node, std::pow(10.0, grid.log_lambda[node]));
  }
}

template <int M>
SmoothingSplineFit fit_spline(int n, double h, const SmoothingSplineSettings& settings,
                              double variance, const SmoothingSplineSearch* grid,
                              std::span<const double> y) {
  thread_local Workspace kept;
  Workspace fresh;
  Workspace& work = n <= kKeptWorkspaceSamples ? kept : fresh;
  LambdaSearch<M> search(n, settings, variance, grid, y, work);
  const double time_scale = std::pow(h, 2 * M - 1);  // lambda_time = lambda_index h^(2m-1)
  if (settings.criterion == SplineCriterion::fixed) {
    search.at(settings.lambda / time_scale);
  } else if (settings.criterion == SplineCriterion::known_variance && variance == 0) {
    // Noise-free: the estimated error |y - f|^2 / n is least, 0, at lambda
    // = 0, the natural interpolating spline (B = G, f = y).
    search.at(0);
  } else {
    search.run();
  }
  const Solution& best = search.best();
  SmoothingSplineFit fit;
  fit.value.resize(n);
  fit.rate.resize(n);
  fit.acceleration.resize(n);
  work.derivative.resize(n);
  derivatives<M>(y, best, fit, work.derivative.data());
  const double per_h = 1 / h, per_h2 = 1 / (h * h);
  for (int k = 0; k < n; ++k) {
    fit.rate[k] *= per_h;
    fit.acceleration[k] *= per_h2;
  }
  fit.lambda = best.lambda * time_scale;
  fit.effective_dof = n - best.trace;
  fit.residual_variance = best.trace > 0 ? best.residual_square / best.trace : 0;
  fit.criterion = best.criterion;
  fit.evaluations = search.evaluations();
  fit.factorizations = search.factorizations();
  return fit;
}

}  // namespace

SmoothingSpline::SmoothingSpline(int n, double h, const SmoothingSplineSettings& settings)
    : n_(n), h_(h), settings_(settings) {
  const int m = static_cast<int>(settings.order);
  if (m != 2 && m != 3) throw std::invalid_argument("spline order must be cubic or quintic");
  if (n <= m) {
    throw std::invalid_argument("a " + spline_order_name(settings.order) +
                                " smoothing spline needs more than " + std::to_string(m) +
                                " samples, got " + std::to_string(n));
  }
  if (!(h > 0) || !std::isfinite(h)) {
    throw std::invalid_argument("sample spacing must be positive and finite");
  }
  switch (settings.criterion) {
    case SplineCriterion::known_variance:
      if (!(settings.noise_variance > 0) || !std::isfinite(settings.noise_variance)) {
        throw std::invalid_argument("noise_variance must be positive and finite");
      }
      break;
    case SplineCriterion::fixed:
      if (!(settings.lambda > 0) || !std::isfinite(settings.lambda)) {
        throw std::invalid_argument("lambda must be positive and finite");
      }
      break;
    case SplineCriterion::gcv:
      break;
  }
  if (settings.criterion != SplineCriterion::fixed) {
    search_ = std::make_shared<const SmoothingSplineSearch>(m == 2 ? make_search<2>(n)
                                                                   : make_search<3>(n));
  }
}

SmoothingSplineFit SmoothingSpline::operator()(std::span<const double> y) const {
  return fit(y, settings_.noise_variance);
}

SmoothingSplineFit SmoothingSpline::fit(std::span<const double> y, double noise_variance) const {
  if (static_cast<int>(y.size()) != n_) {
    throw std::invalid_argument("signal has " + std::to_string(y.size()) + " samples, the spline " +
                                std::to_string(n_));
  }
  for (std::size_t k = 0; k < y.size(); ++k) {
    if (!std::isfinite(y[k])) {
      throw std::invalid_argument("signal sample " + std::to_string(k) + " is not finite");
    }
  }
  if (settings_.criterion == SplineCriterion::known_variance &&
      (!(noise_variance >= 0) || !std::isfinite(noise_variance))) {
    throw std::invalid_argument("noise variance must be finite and not negative");
  }
  return settings_.order == SplineOrder::cubic
             ? fit_spline<2>(n_, h_, settings_, noise_variance, search_.get(), y)
             : fit_spline<3>(n_, h_, settings_, noise_variance, search_.get(), y);
}

double SmoothingSpline::min_lambda() const {
  const int m = static_cast<int>(settings_.order);
  const double lo = m == 2 ? log_lambda_range<2>(n_).first : log_lambda_range<3>(n_).first;
  return std::pow(10.0, lo) * std::pow(h_, 2 * m - 1);
}

double SmoothingSpline::max_lambda() const {
  const int m = static_cast<int>(settings_.order);
  const double hi = m == 2 ? log_lambda_range<2>(n_).second : log_lambda_range<3>(n_).second;
  return std::pow(10.0, hi) * std::pow(h_, 2 * m - 1);
}

}  // namespace gaitlab
