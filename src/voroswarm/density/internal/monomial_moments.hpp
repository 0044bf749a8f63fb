#pragma once
// Monomial moments of a cell about its centre c:  M_ij = ∫_cell (q − c)_x^i (q − c)_y^j dq.
// Pure geometry, exact for every degree (no Gaussian in sight), so a cell computes them once and
// every density component that is a polynomial near c reuses them (see taylor_moments.hpp).
// Fan from c: a straight piece a→b adds the triangle (c, a, b), an arc the sector it subtends
// (arcs are centred on c). With a, b relative to c, the triangle's moments of degree m follow
// from those of degree m − 1 by a three-term recurrence in barycentric coordinates (see
// add_triangle), O(1) per moment;
//   ∫_sector x^i y^j = r^{m+2} / (m + 2) · ∫_θ0^θ1 cos^i θ sin^j θ dθ,
// whose angular integrals follow from the classical reduction formulas in closed form.
#include <array>

#include "voroswarm/geometry/cell.hpp"

namespace voroswarm::density::internal {

inline constexpr int kMaxMonomialDegree = 30;

/// Index of x^(m − j) y^j in a table ordered by total degree m, then by the power j of y.
constexpr int monomial_index(int m, int j) { return m * (m + 1) / 2 + j; }
constexpr int monomial_count(int degree) { return monomial_index(degree + 1, 0); }

/// 1 / m for m = 1 … kMaxMonomialDegree + 1 (index m), for the recurrences here and in the Taylor
/// expansion, whose degrees stay below it (division is their slow part).
inline constexpr auto kReciprocal = [] {
  std::array<double, kMaxMonomialDegree + 2> r{};
  for (std::size_t m = 1; m < r.size(); ++m) r[m] = 1.0 / static_cast<double>(m);
  return r;
}();

/// Moments (in monomial_index order) or coefficients (the Taylor path keeps them by rows) of
/// bivariate monomials up to kMaxMonomialDegree.
using MonomialTable = std::array<double, monomial_count(kMaxMonomialDegree)>;

/// M_ij for every i + j <= degree (<= kMaxMonomialDegree); entries above degree are left unset.
void monomial_moments(const geometry::Cell& cell, int degree, MonomialTable& moments);
/// The same about another point o_W, for a cell without arcs: ∫ (q − o)_x^i (q − o)_y^j dq.
void monomial_moments(const geometry::Cell& cell, const Vec2& o_W, int degree, MonomialTable& moments);

}  // namespace voroswarm::density::internal
