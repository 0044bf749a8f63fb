#include "voroswarm/density/internal/taylor_moments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace voroswarm::internal {
namespace {

constexpr double kMaxReachSqPerArea = 1e3;  // R² / A above this: slivers lose digits in M_ij
constexpr double kMaxLogSpread = 2.0;       // ℓ + s above this: no degree <= 8 reaches tol
constexpr double kMinLogMass = -600.0;      // below: deep tails, left to the exact kernel

using Tails = std::array<double, kMaxTaylorDegree + 1>;

// 1 / m for m = 1 … 16 (index m; division is the slow part of these recurrences).
constexpr auto kReciprocal = [] {
  std::array<double, 17> r{};
  for (std::size_t m = 1; m < r.size(); ++m) r[m] = 1.0 / static_cast<double>(m);
  return r;
}();

// τ_d >= Σ_{m>d} f_m for d = 0 … kMaxTaylorDegree, with f_m the t^m coefficients of
// exp(ℓ t + s t²): f_0 = 1, f_1 = ℓ, (m + 1) f_{m+1} = ℓ f_m + 2s f_{m−1}, summed exactly to
// m = N = kMaxTaylorDegree + 2. Beyond, with c = ℓ + 2s and g = max(f_{N−1}, f_N), each later pair
// shrinks by c/(N + 1) at least, so the rest is at most 2g·ρ/(1 − ρ), ρ = c/(N + 1) <= 4/11
// (ℓ + s <= kMaxLogSpread = 2).
Tails majorant_tails(double l, double s) {
  constexpr int N = kMaxTaylorDegree + 2;
  std::array<double, N + 1> f;
  f[0] = 1.0;
  f[1] = l;
  // The s-term is off the critical path of the chain: one multiply and one add per step.
  for (int m = 1; m < N; ++m) f[m + 1] = (l * kReciprocal[m + 1]) * f[m] + (2.0 * s * kReciprocal[m + 1]) * f[m - 1];
  const double rho = (l + 2.0 * s) / (N + 1);
  Tails tails;
  double sum = 2.0 * std::max(f[N - 1], f[N]) * rho / (1.0 - rho);
  for (int m = N; m > 0; --m) {
    sum += f[m];
    if (m - 1 <= kMaxTaylorDegree) tails[m - 1] = sum;
  }
  return tails;
}

// Adds scale × (Taylor coefficients of exp(−bᵀδ − ½ δᵀPδ) up to total degree D) to sum. From
// ∂f = (∂Q) f:  (i + 1) t_{i+1,j} = −b_x t_ij − P_xx t_{i−1,j} − P_xy t_{i,j−1},
//               (j + 1) t_{0,j+1} = −b_y t_0j − P_yy t_{0,j−1}.
// With P diagonal (isotropic or axis-aligned Σ) the exponential separates, t_ij = α_i β_j, each
// factor from the one-variable recurrence. D is a template parameter so the loops unroll.
template <int D>
void add_exp_quadratic(const Vec2& b, const Eigen::Matrix2d& P, double scale, MonomialTable& sum) {
  if (P(0, 1) == 0.0) {
    std::array<double, D + 1> alpha, beta;
    alpha[0] = scale;
    beta[0] = 1.0;
#pragma GCC unroll 16
    for (int n = 0; n < D; ++n) {
      alpha[n + 1] = (-b.x() * alpha[n] - (n >= 1 ? P(0, 0) * alpha[n - 1] : 0.0)) * kReciprocal[n + 1];
      beta[n + 1] = (-b.y() * beta[n] - (n >= 1 ? P(1, 1) * beta[n - 1] : 0.0)) * kReciprocal[n + 1];
    }
#pragma GCC unroll 16
    for (int i = 0; i <= D; ++i)
#pragma GCC unroll 16
      for (int j = 0; j <= D - i; ++j) sum[monomial_index(i + j, j)] += alpha[i] * beta[j];
    return;
  }
  MonomialTable t;
  t[0] = scale;
#pragma GCC unroll 16
  for (int m = 0; m < D; ++m) {  // fill degree m + 1 from degrees m and m − 1
#pragma GCC unroll 16
    for (int j = 0; j <= m; ++j) {
      const int i = m - j;
      double v = -b.x() * t[monomial_index(m, j)];
      if (i >= 1) v -= P(0, 0) * t[monomial_index(m - 1, j)];
      if (j >= 1) v -= P(0, 1) * t[monomial_index(m - 1, j - 1)];
      t[monomial_index(m + 1, j)] = v * kReciprocal[i + 1];
    }
    double v = -b.y() * t[monomial_index(m, m)];
    if (m >= 1) v -= P(1, 1) * t[monomial_index(m - 1, m - 1)];
    t[monomial_index(m + 1, m + 1)] = v * kReciprocal[m + 1];
  }
  for (int k = 0; k < monomial_count(D); ++k) sum[k] += t[k];
}

template <int... Ds>
void add_exp_quadratic_of_degree(int d, const Vec2& b, const Eigen::Matrix2d& P, double scale, MonomialTable& sum,
                                 std::integer_sequence<int, Ds...>) {
  ((d == Ds ? add_exp_quadratic<Ds>(b, P, scale, sum) : void()), ...);
}

struct Expansion {
  double log_scale;  // log a_k = log w_k − |u_c|²/2
  double spread;     // ℓ + s
  double l, s;
};

Expansion expansion_about(const Vec2& c, double reach_m, const Gaussian& g) {
  const Vec2 u_c = g.cholesky_inverse() * (c - g.mean_W());
  const double reach_u = reach_m / g.sigma_min();
  const double l = u_c.norm() * reach_u, s = 0.5 * reach_u * reach_u;
  return {g.log_weight() - 0.5 * u_c.squaredNorm(), l + s, l, s};
}

}  // namespace

TaylorMixture::TaylorMixture(const Cell& cell, double reach_m, double area_m2, const Density& density,
                             bool with_polar) {
  moments_.origin_W = cell.center_W;
  const std::size_t count = std::min<std::size_t>(density.gaussians.size(), 64);
  if (count == 0 || !(area_m2 > 0.0) || !(reach_m * reach_m <= kMaxReachSqPerArea * area_m2)) return;

  // Lower bound of the mixture on the cell: e^{L*} with L* the largest log lower bound.
  double log_floor = density.uniform_weight > 0.0 ? std::log(density.uniform_weight)
                                                  : -std::numeric_limits<double>::infinity();
  std::array<Expansion, 64> expansions;
  for (std::size_t k = 0; k < density.gaussians.size(); ++k) {
    const Gaussian& g = density.gaussians[k];
    if (g.weight() == 0.0) continue;
    const Expansion e = expansion_about(cell.center_W, reach_m, g);
    if (k < count) expansions[k] = e;
    log_floor = std::max(log_floor, e.log_scale - e.spread);
  }
  if (log_floor < kMinLogMass) return;
  const double factor = with_polar ? std::max(1.0, 2.0 * std::numbers::pi * reach_m * reach_m / area_m2) : 1.0;
  const double log_budget = std::log(kTaylorTolerance / static_cast<double>(density.gaussians.size()) / factor) + log_floor;
  const double budget = std::exp(log_budget);  // >= e^{−650}: no underflow

  MonomialTable coefficients{};  // Σ_k a_k × Taylor polynomial of component k
  for (std::size_t k = 0; k < count; ++k) {
    const Gaussian& g = density.gaussians[k];
    if (g.weight() == 0.0) {
      covered_ |= std::uint64_t{1} << k;
      continue;
    }
    const Expansion& e = expansions[k];
    if (e.log_scale + e.spread <= log_budget) {  // at most a_k e^{ℓ+s}: negligible against the mixture
      covered_ |= std::uint64_t{1} << k;
      continue;
    }
    if (e.spread > kMaxLogSpread) continue;
    const Tails tails = majorant_tails(e.l, e.s);
    const double scale = std::exp(e.log_scale);  // a_k > 0: not negligible, so log a_k > −652
    int d = 0;
    while (d <= kMaxTaylorDegree && scale * tails[d] > budget) ++d;
    if (d > kMaxTaylorDegree) continue;
    const Vec2 b = g.precision() * (cell.center_W - g.mean_W());
    add_exp_quadratic_of_degree(d, b, g.precision(), scale, coefficients,
                                std::make_integer_sequence<int, kMaxTaylorDegree + 1>());
    degree_ = std::max(degree_, d);
    covered_ |= std::uint64_t{1} << k;
  }
  if (degree_ < 0) return;

  // ∫ δ^{(i,j)} p(δ) and its first and polar moments from the cell's monomial moments.
  MonomialTable M;
  monomial_moments(cell, degree_ + (with_polar ? 2 : 1), M);
  double mass = 0.0, first_x = 0.0, first_y = 0.0, second = 0.0;
  for (int m = 0; m <= degree_; ++m) {
    for (int j = 0; j <= m; ++j) {
      const double t = coefficients[monomial_index(m, j)];
      mass += t * M[monomial_index(m, j)];
      first_x += t * M[monomial_index(m + 1, j)];
      first_y += t * M[monomial_index(m + 1, j + 1)];
      if (with_polar) second += t * (M[monomial_index(m + 2, j)] + M[monomial_index(m + 2, j + 2)]);
    }
  }
  moments_.mass = mass;
  moments_.first = {first_x, first_y};
  moments_.second = second;
}

}  // namespace voroswarm::internal
