#include "voroswarm/density/internal/taylor_moments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <type_traits>
#include <utility>

#include "voroswarm/density/internal/unroll.hpp"

namespace voroswarm::density::internal {
namespace {

constexpr double kMaxReachSqPerArea = 1e3;  // R² / A above this: slivers lose digits in M_ij
constexpr double kMaxLogSpread = 2.0;       // ℓ + s above this: the majorant's degrees run high, its terms cancel
constexpr double kMinLogMass = -600.0;      // below: deep tails, left to the exact kernel

// log(kTaylorTolerance / K), tabled for K <= kMaxExpandedComponents so that a cell evaluates no
// logarithm for it (namespace scope: read without a guard).
const auto kLogShare = [] {
  std::array<double, kMaxExpandedComponents + 1> t{};
  for (std::size_t k = 1; k < t.size(); ++k) t[k] = std::log(kTaylorTolerance / static_cast<double>(k));
  return t;
}();

double log_tolerance_share(std::size_t components) {
  return components < kLogShare.size() ? kLogShare[components]
                                       : std::log(kTaylorTolerance / static_cast<double>(components));
}

// The lowest degree d <= kMaxTaylorDegree with scale · τ_d <= budget, or −1. τ_d = Σ_{m>d} f_m,
// with f_m the t^m coefficients of exp(ℓ t + s t²): f_0 = 1, f_1 = ℓ,
// (m + 1) f_{m+1} = ℓ f_m + 2s f_{m−1}. Bounded going forward, without summing a tail: with
// c = ℓ + 2s, each term beyond f_{d+2} is at most c/(d + 3) = q times the larger of the two before
// it, so every later pair shrinks by q and, for q < ½,
//   τ_d <= f_{d+1} + f_{d+2} + 2 max(f_{d+1}, f_{d+2}) q / (1 − q) <= f_{d+1} + f_{d+2} + 4 max(…) q.
int lowest_degree(double l, double s, double scale, double budget) {
  const double c = l + 2.0 * s;
  double f1 = l, f2 = 0.5 * (l * l + 2.0 * s);  // f_{d+1}, f_{d+2} at d = 0
  for (int d = 0; d <= kMaxTaylorDegree; ++d) {
    const double q = c * kReciprocal[d + 3];
    if (q < 0.5 && scale * (f1 + f2 + 4.0 * std::max(f1, f2) * q) <= budget) return d;
    const double f3 = (l * f2 + 2.0 * s * f1) * kReciprocal[d + 3];
    f1 = f2;
    f2 = f3;
  }
  return -1;
}

// Hermite bound (isotropic or axis-aligned Σ). In whitened coordinates v = L⁻¹δ, |v| <= ρ = R/σ_min,
// the degree-N part of w e^{−|u_c + v|²/2} is w e^{−|u_c|²/2} Σ_{i+j=N} He_i(u_x) He_j(u_y)
// (−v_x)^i (−v_y)^j / (i! j!), and Cramér's inequality |He_n(x)| <= K √n! e^{x²/4} (K < 1.0865) with
// Cauchy–Schwarz over i + j = N bounds it, and the sum of its terms' magnitudes, by
//   w K² e^{−|u_c|²/4} h_N,   h_N = √((N + 1)/N!) ρ^N.
// Unlike the majorant series this does not grow with the distance to the component: a cell small
// against σ expands every component to the same degree, however far in its tails. The ratio
// h_{N+1}/h_N = ρ √(N + 2)/(N + 1) falls with N, so τ_d <= h_{d+1} / (1 − ratio at d + 1). Along
// each ray of the fan from the origin |v| grows linearly to at most ρ, so ∫|v|^N <= 2ρ^N/(N + 2)
// times the fan's area: integrated, the tail is within 2/(d + 3) of its pointwise bound.
// Rounding: every term is a few roundings from exact, so the error is within kRoundingUlps ulps
// of the sum of the terms' magnitudes, which is at most the smaller of the Hermite sum
// Σ_{N<=d} h_N and the majorant's e^{ℓ+s} (both in units of w K² e^{−|u_c|²/4}), times the fan's
// total area; it has its own share of the accuracy, kRoundingTolerance.
constexpr double kLogHermiteFactor = 0.16580;  // > 2 log K
constexpr double kRoundingUlps = 64.0;
constexpr double kRoundingTolerance = 1e-11;
constexpr int kMajorantIsLow = 6;  // a majorant degree the Hermite bound is not tried against

const auto kHermiteRatio = [] {  // √(N + 2)/(N + 1)
  std::array<double, kMaxTaylorDegree + 2> r{};
  for (std::size_t n = 0; n < r.size(); ++n) r[n] = std::sqrt(static_cast<double>(n + 2)) / static_cast<double>(n + 1);
  return r;
}();

// The lowest degree d <= kMaxTaylorDegree whose truncation error stays within budget_ratio and
// whose terms' magnitudes within magnitude_limit (both in units of w K² e^{−|u_c|²/4}; majorant:
// the majorant's bound on the magnitudes in those units), or −1.
int lowest_hermite_degree(double rho, double budget_ratio, double magnitude_limit, double majorant) {
  double h = 1.0, magnitudes = 0.0;  // h_d, Σ_{N<=d} h_N
  for (int d = 0; d <= kMaxTaylorDegree; ++d) {
    magnitudes += h;
    if (std::min(magnitudes, majorant) > magnitude_limit) return -1;
    h *= rho * kHermiteRatio[d];  // h_{d+1}
    const double ratio = rho * kHermiteRatio[d + 1];
    if (ratio < 1.0 && 2.0 * kReciprocal[d + 3] * h <= budget_ratio * (1.0 - ratio)) return d;
  }
  return -1;
}

// The coefficient table is laid out by rows: x^i y^j at row_start(i) + j, each row i long enough
// for j <= kMaxTaylorDegree − i, so that adding a separable component's α_i β_j is one
// contiguous multiply-add per row, which the compiler vectorises.
constexpr int row_start(int i) { return i * (kMaxTaylorDegree + 1) - i * (i - 1) / 2; }

// Sets the entries of total degree <= to to zero.
void zero_up_to_degree(int to, MonomialTable& rows) {
  for (int i = 0; i <= to; ++i) std::fill(rows.begin() + row_start(i), rows.begin() + row_start(i) + (to - i) + 1, 0.0);
}

// Taylor coefficients of exp(−bᵀδ − ½ δᵀPδ) up to total degree D. From ∂f = (∂Q) f:
//   (i + 1) t_{i+1,j} = −b_x t_ij − P_xx t_{i−1,j} − P_xy t_{i,j−1},
//   (j + 1) t_{0,j+1} = −b_y t_0j − P_yy t_{0,j−1}.
// With P diagonal (isotropic or axis-aligned Σ) the exponential separates, t_ij = α_i β_j, each
// factor from the one-variable recurrence (separable_factors), and the table takes their outer
// product (add_outer_product).

// Isotropic or axis-aligned: exp(Q) separates, and the Hermite bound applies.
bool separable(const Gaussian& g) { return g.precision()(0, 1) == 0.0; }

// One component's term of the expansion: a_k × exp(Q) to degree d.
struct Term {
  const Gaussian* gaussian;
  Vec2 b;
  double scale;
  int degree;
  bool separable() const { return internal::separable(*gaussian); }
};

using Factor = std::array<double, kMaxTaylorDegree + 1>;

// α (scaled by a_k) and β of `Count` separable terms to degree `to`. Each recurrence is a chain of
// dependent multiplies: several in one loop keep the pipeline full, and the state is carried in
// locals, not read back from the arrays, so that each step waits on its multiplies alone.
template <std::size_t Count>
void separable_factors(const std::array<const Term*, Count>& terms, int to, std::array<Factor, Count>& alpha,
                       std::array<Factor, Count>& beta) {
  std::array<double, Count> minus_bx, minus_by, pxx, pyy, a, a_before, b, b_before;
  for (std::size_t c = 0; c < Count; ++c) {
    minus_bx[c] = -terms[c]->b.x();
    minus_by[c] = -terms[c]->b.y();
    pxx[c] = terms[c]->gaussian->precision()(0, 0);
    pyy[c] = terms[c]->gaussian->precision()(1, 1);
    alpha[c][0] = a[c] = terms[c]->scale;
    beta[c][0] = b[c] = 1.0;
    a_before[c] = b_before[c] = 0.0;  // P·0 = 0: the first step is −b f_0 alone
  }
  for (int n = 0; n < to; ++n) {
    for (std::size_t c = 0; c < Count; ++c) {
      const double a_next = (minus_bx[c] * a[c] - pxx[c] * a_before[c]) * kReciprocal[n + 1];
      const double b_next = (minus_by[c] * b[c] - pyy[c] * b_before[c]) * kReciprocal[n + 1];
      alpha[c][n + 1] = a_next;
      beta[c][n + 1] = b_next;
      a_before[c] = a[c], a[c] = a_next;
      b_before[c] = b[c], b[c] = b_next;
    }
  }
}

// Adds α_i β_j for i + j <= D to the rows. D is a template parameter so the loops unroll.
template <int D>
void add_outer_product(const Factor& alpha, const Factor& beta, MonomialTable& rows) {
  for (int i = 0; i <= D; ++i) {
    double* row = rows.data() + row_start(i);
    const double a = alpha[i];
    for (int j = 0; j <= D - i; ++j) row[j] += a * beta[j];
  }
}

// Adds the coefficients of a term with a full Σ⁻¹ (the two-variable recurrence) to the rows.
template <int D>
void add_correlated(const Vec2& b, const Eigen::Matrix2d& P, double scale, MonomialTable& rows) {
  MonomialTable t;
  t[0] = scale;
  VOROSWARM_UNROLL(16)
  for (int m = 0; m < D; ++m) {  // fill degree m + 1 from degrees m and m − 1
    VOROSWARM_UNROLL(16)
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
  for (int m = 0; m <= D; ++m)
    for (int j = 0; j <= m; ++j) rows[row_start(m - j) + j] += t[monomial_index(m, j)];
}

// ∫ p(δ), ∫ δ p(δ) and (with_polar) ∫ |δ|² p(δ) for the degree-D polynomial p with coefficients
// in rows, from the monomial moments M.
template <int D>
void contract(bool with_polar, const MonomialTable& rows, const MonomialTable& M, CellMoments& out) {
  double mass = 0.0, first_x = 0.0, first_y = 0.0, second = 0.0;
  for (int i = 0; i <= D; ++i) {
    const double* row = rows.data() + row_start(i);
    for (int j = 0; j <= D - i; ++j) {
      const int m = i + j;
      mass += row[j] * M[monomial_index(m, j)];
      first_x += row[j] * M[monomial_index(m + 1, j)];
      first_y += row[j] * M[monomial_index(m + 1, j + 1)];
      if (with_polar) second += row[j] * (M[monomial_index(m + 2, j)] + M[monomial_index(m + 2, j + 2)]);
    }
  }
  out.mass = mass;
  out.first = {first_x, first_y};
  out.second = second;
}

// Each kernel for the runtime degree d <= kMaxTaylorDegree, fully unrolled for its degree: a jump
// through a table rather than a chain of tests.
template <int... Ds>
constexpr auto add_outer_product_table(std::integer_sequence<int, Ds...>) {
  return std::array{&add_outer_product<Ds>...};
}
template <int... Ds>
constexpr auto add_correlated_table(std::integer_sequence<int, Ds...>) {
  return std::array{&add_correlated<Ds>...};
}
template <int... Ds>
constexpr auto contract_table(std::integer_sequence<int, Ds...>) {
  return std::array{&contract<Ds>...};
}
constexpr auto kAddOuterProduct = add_outer_product_table(std::make_integer_sequence<int, kMaxTaylorDegree + 1>());
constexpr auto kAddCorrelated = add_correlated_table(std::make_integer_sequence<int, kMaxTaylorDegree + 1>());
constexpr auto kContract = contract_table(std::make_integer_sequence<int, kMaxTaylorDegree + 1>());

// Adds every term's coefficients to the rows, in the terms' order; separable ones two at a time.
void add_terms(std::span<const Term> terms, MonomialTable& rows) {
  std::array<Factor, 2> alpha, beta;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const Term& t = terms[k];
    const auto d = static_cast<std::size_t>(t.degree);
    if (!t.separable()) {
      kAddCorrelated[d](t.b, t.gaussian->precision(), t.scale, rows);
      continue;
    }
    if (k + 1 < terms.size() && terms[k + 1].separable()) {
      const Term& u = terms[k + 1];
      separable_factors<2>({&t, &u}, std::max(t.degree, u.degree), alpha, beta);
      kAddOuterProduct[d](alpha[0], beta[0], rows);
      kAddOuterProduct[static_cast<std::size_t>(u.degree)](alpha[1], beta[1], rows);
      ++k;
      continue;
    }
    std::array<Factor, 1> one_alpha, one_beta;
    separable_factors<1>({&t}, t.degree, one_alpha, one_beta);
    kAddOuterProduct[d](one_alpha[0], one_beta[0], rows);
  }
}

struct Expansion {
  double log_scale;  // log a_k = log w_k − |u_c|²/2
  double spread;     // ℓ + s
  double l, s;
  double centre_sq;  // |u_c|²
  double rho;        // R / σ_min
  Vec2 b;            // Σ⁻¹(c − μ)
};

Expansion expansion_about(const Vec2& c, double reach_m, const Gaussian& g) {
  const Vec2 u_c = g.cholesky_inverse() * (c - g.mean_W());
  const double reach_u = reach_m / g.sigma_min();
  const double l = u_c.norm() * reach_u, s = 0.5 * reach_u * reach_u;
  return {g.log_weight() - 0.5 * u_c.squaredNorm(), l + s, l, s, u_c.squaredNorm(), reach_u, g.precision() * (c - g.mean_W())};
}

// log of a lower bound on the component's mean over the cell. Pointwise it is at least
// a_k e^{−ℓ−s}; on average, by Jensen's inequality (exp is convex), at least e^{mean of log φ_k}:
//   mean Q = −bᵀδ̄ − ½ tr(Σ⁻¹ S),   δ̄ = ∫δ / A,  S = ∫δδᵀ / A,
// which spares the factor e^{−ℓ} of the pointwise bound on a cell on a component's flank. As
// |bᵀδ̄| <= ℓ, it is at most log a_k + ℓ.
double log_mean_floor(const Expansion& e, const Gaussian& g, const CellSpread& spread) {
  const Eigen::Matrix2d& P = g.precision();
  const double mean_q = -e.b.dot(spread.mean) -
                        0.5 * (P(0, 0) * spread.second(0, 0) + 2.0 * P(0, 1) * spread.second(0, 1) + P(1, 1) * spread.second(1, 1));
  return e.log_scale + mean_q;
}

// The mean floor is worth the cell's moments only where it can raise the pointwise one by more
// than this [nats].
constexpr double kMeanFloorWorthwhile = 0.25;

// δ̄ and S about o from the cell's monomial moments up to degree 2, or nothing when the area is
// not a usable divisor (a degenerate cell).
std::optional<CellSpread> spread_about(const geometry::Cell& cell, const Vec2& o_W) {
  MonomialTable M;
  monomial_moments(cell, o_W, 2, M);
  const double area = M[0];
  if (!(area > 0.0) || !std::isfinite(area)) return std::nullopt;
  CellSpread spread;
  spread.mean = Vec2(M[monomial_index(1, 0)], M[monomial_index(1, 1)]) / area;
  spread.second << M[monomial_index(2, 0)], M[monomial_index(2, 1)], M[monomial_index(2, 1)], M[monomial_index(2, 2)];
  spread.second /= area;
  if (!spread.mean.allFinite() || !spread.second.allFinite()) return std::nullopt;
  return spread;
}

// The expansion's origin: for a polygon the centre of its bounding box when that is nearer every
// vertex than the cell centre is (the degree a component needs grows with the reach), else the
// cell centre, from which the arcs' sectors fan. reach_m is the reach about the cell centre.
struct ExpansionOrigin {
  Vec2 o_W;
  double reach_m;
};

ExpansionOrigin expansion_origin(const geometry::Cell& cell, double reach_m) {
  if (cell.has_arcs()) return {cell.center_W, reach_m};
  Vec2 lo = cell.vertices_W[0], hi = lo;
  for (const Vec2& v : cell.vertices_W) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec2 mid = 0.5 * (lo + hi);
  double reach_sq = 0.0;
  for (const Vec2& v : cell.vertices_W) reach_sq = std::max(reach_sq, (v - mid).squaredNorm());
  return reach_sq < reach_m * reach_m ? ExpansionOrigin{mid, std::sqrt(reach_sq)} : ExpansionOrigin{cell.center_W, reach_m};
}

// The area A and the fan's total |area| from o (A when o is inside), for the bounds that need them.
std::pair<double, double> area_and_fan_area(const geometry::Cell& cell, const Vec2& o_W) {
  const double r = cell.radius_m;
  if (cell.full_disk) return {std::numbers::pi * r * r, std::numbers::pi * r * r};
  double area = 0.0, fan = 0.0;
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    const double piece = cell.is_arc(k) ? 0.5 * r * r * geometry::arc_sweep(cell, k)
                                        : 0.5 * cross(cell.piece_start(k) - o_W, cell.piece_end(k) - o_W);
    area += piece;
    fan += std::abs(piece);
  }
  return {area, fan};
}

}  // namespace

TaylorMixture::TaylorMixture(const geometry::Cell& cell, double reach_m, const Density& density, bool with_polar) {
  moments_.origin_W = area_.origin_W = cell.center_W;
  if (density.gaussians.empty() || cell.empty()) return;
  // 2πR²/A bounds the polar moment's lower bound against A; the fan's total |area| against A
  // scales the Hermite bound's integrated errors. Each is computed only when its bound is used.
  const ExpansionOrigin origin = expansion_origin(cell, reach_m);
  const Vec2 origin_W = origin.o_W;
  const double reach_o = origin.reach_m;
  auto fan_ratio = [&cell, origin_W, ratio = 0.0]() mutable {
    if (ratio == 0.0) {
      const auto [area, fan] = area_and_fan_area(cell, origin_W);
      ratio = std::max(1.0, fan / area);
    }
    return ratio;
  };
  double polar_factor = 1.0;
  if (with_polar) {  // otherwise M_00, M_10, M_01 give the area moments after
    area_ = uniform_moments(cell);
    area_known_ = true;
    polar_factor = std::max(1.0, 2.0 * std::numbers::pi * reach_o * reach_o / area_.mass);
    if (!(polar_factor < kMaxReachSqPerArea * 2.0 * std::numbers::pi)) return;
  }
  // The mass's budget may rest on the mixture's mean over the cell; the polar moment's, weighted
  // by |δ|², keeps the pointwise floor.
  auto mean_spread = [&cell, origin_W, with_polar]() -> std::optional<CellSpread> {
    return with_polar ? std::nullopt : spread_about(cell, origin_W);
  };
  MonomialTable coefficients;  // Σ_k a_k × Taylor polynomial of component k, zeroed up to degree_ by expand()
  expand(origin_W, reach_o, density, polar_factor, mean_spread, fan_ratio, coefficients);
  if (degree_ < 0) return;

  MonomialTable M;
  monomial_moments(cell, origin_W, degree_ + (with_polar ? 2 : 1), M);
  if (!(reach_o * reach_o <= kMaxReachSqPerArea * M[0])) {  // a sliver: M_ij lose digits, go exact
    covered_ = 0;
    degree_ = -1;
    return;
  }
  moments_.origin_W = origin_W;
  kContract[static_cast<std::size_t>(degree_)](with_polar, coefficients, M, moments_);
  moments_.move_origin(cell.center_W);
  if (!with_polar) moments_.second = 0.0;
  if (!area_known_) {
    area_.origin_W = origin_W;
    area_.mass = M[0];
    area_.first = {M[monomial_index(1, 0)], M[monomial_index(1, 1)]};
    area_.move_origin(cell.center_W);
    area_.second = 0.0;
    area_known_ = true;
  }
}

template <class MeanSpread, class FanRatio>
void TaylorMixture::expand(const Vec2& c, double reach_m, const Density& density, double polar_factor,
                           MeanSpread& mean_spread, FanRatio& fan_ratio, MonomialTable& coefficients) {
  const std::size_t count = std::min(density.gaussians.size(), kMaxExpandedComponents);
  // Lower bound of the mixture's mean on the cell: e^{L*} with L* the largest log lower bound.
  double log_floor = density.uniform_weight > 0.0 ? std::log(density.uniform_weight)
                                                  : -std::numeric_limits<double>::infinity();
  double log_ceiling = -std::numeric_limits<double>::infinity();  // no component's mean floor exceeds it
  std::array<Expansion, kMaxExpandedComponents> expansions;
  for (std::size_t k = 0; k < density.gaussians.size(); ++k) {
    const Gaussian& g = density.gaussians[k];
    if (g.weight() == 0.0) continue;
    const Expansion e = expansion_about(c, reach_m, g);
    if (k < count) expansions[k] = e;
    log_floor = std::max(log_floor, e.log_scale - e.spread);
    log_ceiling = std::max(log_ceiling, e.log_scale + e.l);
  }
  if (log_ceiling - log_floor > kMeanFloorWorthwhile)
    if (const std::optional<CellSpread> spread = mean_spread())
      for (std::size_t k = 0; k < count; ++k)
        if (density.gaussians[k].weight() != 0.0)  // the larger of two lower bounds; NaN-safe
          log_floor = std::max(log_floor, log_mean_floor(expansions[k], density.gaussians[k], *spread));
  if (log_floor < kMinLogMass) return;
  const double log_budget = log_floor + log_tolerance_share(density.gaussians.size()) -
                            (polar_factor == 1.0 ? 0.0 : std::log(polar_factor));
  const double budget = std::exp(log_budget);  // >= e^{−660}: no underflow
  std::array<Term, kMaxExpandedComponents> terms;
  std::size_t expanded = 0;

  for (std::size_t k = 0; k < count; ++k) {
    const Gaussian& g = density.gaussians[k];
    const Expansion& e = expansions[k];
    // Zero weight, or at most a_k e^{ℓ+s} on the cell: negligible against the mixture.
    if (g.weight() == 0.0 || e.log_scale + e.spread <= log_budget) {
      covered_ |= std::uint64_t{1} << k;
      continue;
    }
    const double scale = std::exp(e.log_scale);  // not negligible, so log a_k > log_budget − 2
    int d = e.spread <= kMaxLogSpread ? lowest_degree(e.l, e.s, scale, budget) : -1;
    if ((d < 0 || d > kMajorantIsLow) && separable(g)) {
      const double log_unit = e.log_scale + 0.25 * e.centre_sq + kLogHermiteFactor;  // log w K² e^{−|u_c|²/4}
      const double budget_ratio = std::exp(log_budget - log_unit);
      const double magnitude_limit = budget_ratio * (kRoundingTolerance / kTaylorTolerance) /
                                     (kRoundingUlps * std::numeric_limits<double>::epsilon() * fan_ratio());
      const int h = lowest_hermite_degree(e.rho, budget_ratio / fan_ratio(), magnitude_limit, std::exp(e.log_scale + e.spread - log_unit));
      if (h >= 0 && (d < 0 || h < d)) d = h;
    }
    if (d < 0) continue;
    terms[expanded++] = Term{&g, e.b, scale, d};
    degree_ = std::max(degree_, d);
    covered_ |= std::uint64_t{1} << k;
  }
  if (degree_ < 0) return;
  zero_up_to_degree(degree_, coefficients);
  add_terms({terms.data(), expanded}, coefficients);
}

}  // namespace voroswarm::density::internal
