#include "voroswarm/density/internal/monomial_moments.hpp"

#include <Eigen/Core>
#include <cassert>
#include <cstring>
#include <numbers>
#include <optional>
#include <utility>

#include "voroswarm/density/internal/unroll.hpp"

namespace voroswarm::density::internal {
namespace {

// i/m and j/m for x^i y^j of total degree m = i + j >= 1, in monomial_index order (division is
// the slow part of the recurrence).
struct DegreeShares {
  MonomialTable x{}, y{};
};
constexpr DegreeShares kShares = [] {
  DegreeShares s;
  for (int m = 1; m <= kMaxMonomialDegree; ++m)
    for (int j = 0; j <= m; ++j) {
      s.x[monomial_index(m, j)] = static_cast<double>(m - j) / m;
      s.y[monomial_index(m, j)] = static_cast<double>(j) / m;
    }
  return s;
}();

// 1 / ((m + 1)(m + 2)) for the degree m of each monomial_index.
constexpr auto kTriangleScale = [] {
  MonomialTable scale{};
  for (int m = 0; m <= kMaxMonomialDegree; ++m)
    for (int j = 0; j <= m; ++j) scale[monomial_index(m, j)] = 1.0 / ((m + 1.0) * (m + 2.0));
  return scale;
}();

using Pair = Eigen::Array2d;  // two triangles at once, one per lane (one SSE2 register)
using PairTable = std::array<Pair, monomial_count(kMaxMonomialDegree)>;

// Triangles (c, a, b), a and b relative to c, two at once (one per lane), before the factor
// 1/((m + 1)(m + 2)): in barycentric coordinates ∫ x^i y^j = (a × b) i! j! / (m + 2)! · C_ij,
// where C_ij, the sum over every way of taking k of the i x-factors and l of the j y-factors from
// a and the rest from b with weight binom(k + l, k) binom(m − k − l, i − k), has the generating
// function 1 / ((1 − a_x s − a_y t)(1 − b_x s − b_y t)). With D_ij = (a × b) C_ij i! j! / m!,
//   D_ij = (i a_x D_{i−1,j} + j a_y D_{i,j−1}) / m + (a × b) b_x^i b_y^j,   D_00 = a × b,
// one degree from the one below, three multiply-adds an entry, no cancellation beyond the sum's.
template <int Degree>
void add_triangles(const Pair& ax, const Pair& ay, const Pair& bx, const Pair& by, PairTable& sums) {
  std::array<Pair, Degree + 1> px, py;  // (a × b) b_x^i and b_y^j
  px[0] = ax * by - ay * bx;
  py[0] = Pair::Ones();
  VOROSWARM_UNROLL(16)
  for (int k = 1; k <= Degree; ++k) {
    px[k] = px[k - 1] * bx;
    py[k] = py[k - 1] * by;
  }
  std::array<Pair, monomial_count(Degree)> D;
  D[0] = px[0];
  sums[0] += D[0];
  VOROSWARM_UNROLL(16)
  for (int m = 1; m <= Degree; ++m) {
    VOROSWARM_UNROLL(16)
    for (int j = 0; j <= m; ++j) {
      const int i = m - j, at = monomial_index(m, j);
      Pair v = px[i] * py[j];
      if (i > 0) v += kShares.x[at] * ax * D[monomial_index(m - 1, j)];
      if (j > 0) v += kShares.y[at] * ay * D[monomial_index(m - 1, j - 1)];
      D[at] = v;
      sums[at] += v;
    }
  }
}

template <int... Degrees>
void add_triangles_of_degree(int degree, const Vec2& a0, const Vec2& b0, const Vec2& a1, const Vec2& b1, PairTable& sums,
                             std::integer_sequence<int, Degrees...>) {
  using Kernel = void (*)(const Pair&, const Pair&, const Pair&, const Pair&, PairTable&);
  static constexpr Kernel kKernels[] = {&add_triangles<Degrees>...};  // a jump, not a chain of tests
  const Pair ax(a0.x(), a1.x()), ay(a0.y(), a1.y()), bx(b0.x(), b1.x()), by(b0.y(), b1.y());
  kKernels[degree](ax, ay, bx, by, sums);
}

// Sector of radius r from direction (c0, s0) counter-clockwise over `sweep` to (c1, s1), times
// (m + 1)(m + 2) like the triangles: (m + 1) r^{m+2} J_ij. J_ij = ∫ cos^i sin^j dθ by the reduction
// formulas, with E_pq = [cos^p sin^q] between the ends:
//   J_1j = E_{0,j+1} / (j + 1),
//   J_0j = (−E_{1,j−1} + (j − 1) J_{0,j−2}) / j,
//   J_ij = ( E_{i−1,j+1} + (i − 1) J_{i−2,j}) / (i + j)   (i >= 2).
// Unrolled in every build, the sanitizers' included: it is small, and with its loops rolled GCC
// cannot see that the reduction formulas' indices stay >= 0 (a false -Warray-bounds).
#define VOROSWARM_SECTOR_UNROLL _Pragma("GCC unroll 16")
template <int Degree>
void add_sector(double r, double c0, double s0, double c1, double s1, double sweep, PairTable& sums) {
  std::array<double, Degree + 2> cp0, sp0, cp1, sp1;
  cp0[0] = sp0[0] = cp1[0] = sp1[0] = 1.0;
  VOROSWARM_SECTOR_UNROLL
  for (int k = 1; k <= Degree; ++k) {
    cp0[k] = cp0[k - 1] * c0;
    sp0[k] = sp0[k - 1] * s0;
    cp1[k] = cp1[k - 1] * c1;
    sp1[k] = sp1[k - 1] * s1;
  }
  auto E = [&](int p, int q) { return cp1[p] * sp1[q] - cp0[p] * sp0[q]; };
  MonomialTable J;
  double r_power = r * r;  // r^{m+2}
  VOROSWARM_SECTOR_UNROLL
  for (int m = 0; m <= Degree; ++m, r_power *= r) {
    VOROSWARM_SECTOR_UNROLL
    for (int j = 0; j <= m; ++j) {
      const int i = m - j;
      double value;
      if (m == 0) {
        value = sweep;
      } else if (i == 1) {
        value = E(0, j + 1) * kReciprocal[j + 1];
      } else if (i == 0) {
        value = m == 1 ? -E(1, 0) : (-E(1, j - 1) + (j - 1) * J[monomial_index(m - 2, j - 2)]) * kReciprocal[j];
      } else {
        value = (E(i - 1, j + 1) + (i - 1) * J[monomial_index(m - 2, j)]) * kReciprocal[m];
      }
      J[monomial_index(m, j)] = value;
      sums[monomial_index(m, j)](0) += (m + 1) * r_power * value;
    }
  }
}

template <int... Degrees>
void add_sector_of_degree(int degree, double r, const Vec2& from, const Vec2& to, double sweep, PairTable& sums,
                          std::integer_sequence<int, Degrees...>) {
  const double c0 = from.x() / r, s0 = from.y() / r, c1 = to.x() / r, s1 = to.y() / r;
  using Kernel = void (*)(double, double, double, double, double, double, PairTable&);
  static constexpr Kernel kKernels[] = {&add_sector<Degrees>...};
  kKernels[degree](r, c0, s0, c1, s1, sweep, sums);
}

}  // namespace

void monomial_moments(const geometry::Cell& cell, int degree, MonomialTable& moments) {
  monomial_moments(cell, cell.center_W, degree, moments);
}

void monomial_moments(const geometry::Cell& cell, const Vec2& o_W, int degree, MonomialTable& moments) {
  assert(o_W == cell.center_W || !cell.has_arcs());  // a sector fans from its arc's centre
  const auto count = static_cast<std::size_t>(monomial_count(degree));
  PairTable sums;  // every piece adds (m + 1)(m + 2) M_ij into one lane; zeroed as bytes
  std::memset(static_cast<void*>(sums.data()), 0, count * sizeof(Pair));
  constexpr auto kDegrees = std::make_integer_sequence<int, kMaxMonomialDegree + 1>();
  const double r = cell.radius_m;
  if (cell.full_disk) add_sector_of_degree(degree, r, {r, 0.0}, {r, 0.0}, 2.0 * std::numbers::pi, sums, kDegrees);
  std::optional<std::pair<Vec2, Vec2>> waiting;  // a triangle for the second lane
  for (std::size_t k = 0; !cell.empty() && k < cell.piece_count(); ++k) {
    const Vec2 a = cell.piece_start(k) - o_W, b = cell.piece_end(k) - o_W;
    if (cell.is_arc(k)) {
      add_sector_of_degree(degree, r, a, b, geometry::arc_sweep(cell, k), sums, kDegrees);
    } else if (!waiting) {
      waiting.emplace(a, b);
    } else {
      add_triangles_of_degree(degree, waiting->first, waiting->second, a, b, sums, kDegrees);
      waiting.reset();
    }
  }
  if (waiting) add_triangles_of_degree(degree, waiting->first, waiting->second, Vec2::Zero(), Vec2::Zero(), sums, kDegrees);
  for (std::size_t k = 0; k < count; ++k) moments[k] = (sums[k](0) + sums[k](1)) * kTriangleScale[k];
}

}  // namespace voroswarm::density::internal
