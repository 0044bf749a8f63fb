#include "voroswarm/density/internal/monomial_moments.hpp"

#include <Eigen/Core>
#include <boost/math/quadrature/gauss.hpp>
#include <cstring>
#include <numbers>
#include <utility>

#include "voroswarm/density/internal/unroll.hpp"

namespace voroswarm::density::internal {
namespace {

constexpr int kMaxNodes = kMaxMonomialDegree / 2 + 1;
constexpr int kMaxPairs = (kMaxNodes + 1) / 2;
using Pair = Eigen::Array2d;  // two quadrature nodes at once (one SSE2 register)
using PairTable = std::array<Pair, monomial_count(kMaxMonomialDegree)>;

// Gauss–Legendre rules on [0, 1] with 1 … kMaxNodes nodes (exact to degree 2n − 1), stored as
// pairs of nodes and padded with nodes of weight 0.
struct UnitRule {
  std::array<Pair, kMaxPairs> t, w;
};

template <int N>
UnitRule unit_rule() {
  const auto& x = boost::math::quadrature::gauss<double, N>::abscissa();  // non-negative half
  const auto& w = boost::math::quadrature::gauss<double, N>::weights();
  std::array<double, 2 * kMaxPairs> t{}, weight{};
  int size = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    t[size] = 0.5 * (1.0 + x[k]);
    weight[size++] = 0.5 * w[k];
    if (x[k] != 0.0) {
      t[size] = 0.5 * (1.0 - x[k]);
      weight[size++] = 0.5 * w[k];
    }
  }
  UnitRule rule;
  for (int p = 0; p < kMaxPairs; ++p) {
    rule.t[p] = Pair(t[2 * p], t[2 * p + 1]);
    rule.w[p] = Pair(weight[2 * p], weight[2 * p + 1]);
  }
  return rule;
}

// Namespace scope rather than a function-local static: the hot loop reads it without a guard.
const std::array<UnitRule, kMaxNodes> kRules = {unit_rule<1>(), unit_rule<2>(), unit_rule<3>(), unit_rule<4>(),
                                                unit_rule<5>(), unit_rule<6>(), unit_rule<7>(), unit_rule<8>()};
static_assert(kMaxNodes == 8);

const UnitRule& rule_exact_to(int degree) { return kRules[static_cast<std::size_t>(degree / 2)]; }

// 1 / (m + 2) for the degree m of each monomial_index.
constexpr auto kInverseDegreePlusTwo = [] {
  MonomialTable inv{};
  for (int m = 0; m <= kMaxMonomialDegree; ++m)
    for (int j = 0; j <= m; ++j) inv[monomial_index(m, j)] = 1.0 / (m + 2);
  return inv;
}();

// Triangle (c, a, b), a and b relative to c, times (m + 2): (a × b) ∫_0^1 δ^{(i,j)} dt, added
// into two lanes (one per node of a pair) that the caller sums. The degree is a template
// parameter so that the compiler unrolls the whole table (this is the hot loop of the moments).
template <int Degree>
void add_triangle(const Vec2& a, const Vec2& b, PairTable& lanes) {
  const double twice_area = cross(a, b);
  if (twice_area == 0.0) return;
  const UnitRule& rule = rule_exact_to(Degree);
  constexpr int kPairs = (Degree / 2 + 2) / 2;  // the rule's ⌊Degree/2⌋ + 1 nodes, two per pair
  // Powers of x (with the weight folded in) and of y at every node, then each product summed over
  // the nodes before it touches the table: with the loops unrolled every index is a constant.
  std::array<std::array<Pair, Degree + 1>, kPairs> xw, yp;
  VOROSWARM_UNROLL(4)
  for (int p = 0; p < kPairs; ++p) {
    const Pair x = a.x() + rule.t[p] * (b.x() - a.x()), y = a.y() + rule.t[p] * (b.y() - a.y());
    xw[p][0] = twice_area * rule.w[p];
    yp[p][0] = Pair::Ones();
    VOROSWARM_UNROLL(16)
    for (int k = 1; k <= Degree; ++k) {
      xw[p][k] = xw[p][k - 1] * x;
      yp[p][k] = yp[p][k - 1] * y;
    }
  }
  VOROSWARM_UNROLL(16)
  for (int i = 0; i <= Degree; ++i)
    VOROSWARM_UNROLL(16)
    for (int j = 0; j <= Degree - i; ++j) {
      Pair sum = xw[0][i] * yp[0][j];
      VOROSWARM_UNROLL(4)
      for (int p = 1; p < kPairs; ++p) sum += xw[p][i] * yp[p][j];
      lanes[monomial_index(i + j, j)] += sum;
    }
}

template <int... Degrees>
void add_triangle_of_degree(int degree, const Vec2& a, const Vec2& b, PairTable& lanes,
                            std::integer_sequence<int, Degrees...>) {
  ((degree == Degrees ? add_triangle<Degrees>(a, b, lanes) : void()), ...);
}

// Sector of radius r from direction (c0, s0) counter-clockwise over `sweep` to (c1, s1), times
// (m + 2): r^{m+2} J_ij, added into the first lane. J_ij = ∫ cos^i sin^j dθ by the reduction
// formulas, with E_pq = [cos^p sin^q] between the ends:
//   J_1j = E_{0,j+1} / (j + 1),
//   J_0j = (−E_{1,j−1} + (j − 1) J_{0,j−2}) / j,
//   J_ij = ( E_{i−1,j+1} + (i − 1) J_{i−2,j}) / (i + j)   (i >= 2).
// Unrolled in every build, the sanitizers' included: it is small, and with its loops rolled GCC
// cannot see that the reduction formulas' indices stay >= 0 (a false -Warray-bounds).
#define VOROSWARM_SECTOR_UNROLL _Pragma("GCC unroll 16")
template <int Degree>
void add_sector(double r, double c0, double s0, double c1, double s1, double sweep, PairTable& lanes) {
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
      lanes[monomial_index(m, j)](0) += r_power * value;
    }
  }
}

template <int... Degrees>
void add_sector_of_degree(int degree, double r, const Vec2& from, const Vec2& to, double sweep, PairTable& lanes,
                          std::integer_sequence<int, Degrees...>) {
  const double c0 = from.x() / r, s0 = from.y() / r, c1 = to.x() / r, s1 = to.y() / r;
  ((degree == Degrees ? add_sector<Degrees>(r, c0, s0, c1, s1, sweep, lanes) : void()), ...);
}

}  // namespace

void monomial_moments(const geometry::Cell& cell, int degree, MonomialTable& moments) {
  const auto count = static_cast<std::size_t>(monomial_count(degree));
  PairTable lanes;  // every piece adds into these; zeroed as bytes (a loop of Pair stores costs more)
  std::memset(static_cast<void*>(lanes.data()), 0, count * sizeof(Pair));
  constexpr auto kDegrees = std::make_integer_sequence<int, kMaxMonomialDegree + 1>();
  const double r = cell.radius_m;
  if (cell.full_disk) add_sector_of_degree(degree, r, {r, 0.0}, {r, 0.0}, 2.0 * std::numbers::pi, lanes, kDegrees);
  for (std::size_t k = 0; !cell.empty() && k < cell.piece_count(); ++k) {
    const Vec2 a = cell.piece_start(k) - cell.center_W, b = cell.piece_end(k) - cell.center_W;
    if (cell.is_arc(k)) {
      add_sector_of_degree(degree, r, a, b, geometry::arc_sweep(cell, k), lanes, kDegrees);
    } else {
      add_triangle_of_degree(degree, a, b, lanes, kDegrees);
    }
  }
  for (std::size_t k = 0; k < count; ++k) moments[k] = (lanes[k](0) + lanes[k](1)) * kInverseDegreePlusTwo[k];
}

}  // namespace voroswarm::density::internal
