// The small-cell path of the mixture moments: the cell's monomial moments against closed forms and
// brute force, and the Taylor expansion against the exact Green's-theorem kernel and brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "voroswarm/density/internal/gaussian_moments.hpp"
#include "voroswarm/density/internal/monomial_moments.hpp"
#include "voroswarm/density/internal/taylor_moments.hpp"
#include "voroswarm/density/test/brute_force.hpp"
#include "voroswarm/geometry/limited_cell.hpp"

namespace voroswarm::density {
namespace {

using internal::kMaxMonomialDegree;
using internal::monomial_index;
constexpr double kPi = std::numbers::pi;

geometry::Cell cell_of(const std::vector<Vec2>& domain, const std::vector<Vec2>& team, double range) {
  std::vector<geometry::NeighbourPosition> others;
  for (std::size_t j = 1; j < team.size(); ++j) others.push_back({static_cast<std::int32_t>(j), team[j]});
  geometry::CellWorkspace ws;
  geometry::Cell cell;
  geometry::build_cell(geometry::ConvexPolygon::from_vertices(domain), 0, team[0], others, range, ws, cell);
  return cell;
}

std::vector<Vec2> square(double half, const Vec2& centre = Vec2::Zero()) {
  return {centre + Vec2(-half, -half), centre + Vec2(half, -half), centre + Vec2(half, half),
          centre + Vec2(-half, half)};
}

internal::MonomialTable moments_of(const geometry::Cell& cell, int degree = kMaxMonomialDegree) {
  internal::MonomialTable m;
  internal::monomial_moments(cell, degree, m);
  return m;
}

// ∫_lo^hi t^n dt
double power_integral(double lo, double hi, int n) { return (std::pow(hi, n + 1) - std::pow(lo, n + 1)) / (n + 1); }

TEST(MonomialMoments, RectangleAboutAnOffCentrePoint) {
  const Vec2 c(0.3, -0.2);
  const auto m = moments_of(cell_of(square(1.0), {c}, geometry::kUnlimitedRange));
  for (int deg = 0; deg <= kMaxMonomialDegree; ++deg)
    for (int j = 0; j <= deg; ++j) {
      const int i = deg - j;
      const double exact = power_integral(-1 - c.x(), 1 - c.x(), i) * power_integral(-1 - c.y(), 1 - c.y(), j);
      EXPECT_NEAR(m[monomial_index(deg, j)], exact, 1e-13 * std::pow(1.3, deg) * 4) << i << "," << j;
    }
}

// ∫ cos^i sin^j over a quarter turn, B((i + 1)/2, (j + 1)/2) / 2.
double quarter_turn(int i, int j) {
  return 0.5 * std::exp(std::lgamma(0.5 * (i + 1)) + std::lgamma(0.5 * (j + 1)) - std::lgamma(0.5 * (i + j) + 1));
}

TEST(MonomialMoments, FullDiskAndQuarterDiskInClosedForm) {
  const double r = 1.7;
  const geometry::Cell disk = cell_of(square(10.0), {{0, 0}}, r);
  ASSERT_TRUE(disk.full_disk);
  const geometry::Cell quarter = cell_of({{0, 0}, {5, 0}, {5, 5}, {0, 5}}, {{0, 0}}, r);  // arc from (r, 0) to (0, r)
  const auto md = moments_of(disk), mq = moments_of(quarter);
  for (int deg = 0; deg <= kMaxMonomialDegree; ++deg)
    for (int j = 0; j <= deg; ++j) {
      const int i = deg - j;
      const double radial = std::pow(r, deg + 2) / (deg + 2);
      // A full turn is four quarter turns with signs (−1)^i, (−1)^j on the others: 0 if i or j is odd.
      const double full = (i % 2 == 0 && j % 2 == 0) ? 4.0 * quarter_turn(i, j) : 0.0;
      EXPECT_NEAR(md[monomial_index(deg, j)], radial * full, 1e-13 * radial) << "disk " << i << "," << j;
      EXPECT_NEAR(mq[monomial_index(deg, j)], radial * quarter_turn(i, j), 1e-13 * radial) << "quarter " << i << "," << j;
    }
}

TEST(MonomialMoments, AgreeWithBruteForceOnCellsWithEdgesAndArcs) {
  const std::vector<Vec2> domain = {{-0.6, -0.5}, {0.7, -0.6}, {0.8, 0.4}, {0.1, 0.8}, {-0.7, 0.5}};
  const std::vector<Vec2> team = {{0, 0}, {0.9, 0.2}, {-0.3, 0.9}, {-0.8, -0.6}, {0.4, -0.8}};
  for (const double range : {geometry::kUnlimitedRange, 0.5, 0.3}) {
    const geometry::Cell cell = cell_of(domain, team, range);
    const auto m = moments_of(cell);
    const double reach = internal::cell_reach(cell);
    for (int deg = 0; deg <= kMaxMonomialDegree; ++deg)
      for (int j = 0; j <= deg; j += 3) {
        const int i = deg - j;
        const double ref = testing::integrate_over(cell, [&](const Vec2& q) {
          return std::pow(q.x(), i) * std::pow(q.y(), j);
        });
        EXPECT_NEAR(m[monomial_index(deg, j)], ref, 1e-12 * std::pow(reach, deg + 2)) << range << ": " << i << "," << j;
      }
  }
}

// Small cells, 10^lo … 10^hi of σ across, at random places within 2σ of an isotropic and a skewed
// Gaussian.
struct SmallCell {
  geometry::Cell cell;
  Density density;
};

std::vector<SmallCell> small_cells(int count, double lo, double hi) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::Matrix2d skew;
  skew << 2.0, 0.7, 0.7, 0.5;
  std::vector<SmallCell> out;
  for (int k = 0; k < count; ++k) {
    const double size = std::pow(10.0, lo + (hi - lo) * unit(rng));  // cell across, in σ
    const Vec2 c = 4.0 * Vec2(unit(rng) - 0.5, unit(rng) - 0.5);
    std::vector<Vec2> team = {c};
    for (int j = 0; j < 6; ++j) {
      const double a = 2 * kPi * (j + unit(rng)) / 6;
      team.push_back(c + size * (0.6 + 0.4 * unit(rng)) * Vec2(std::cos(a), std::sin(a)));
    }
    const double range = k % 3 == 0 ? geometry::kUnlimitedRange : size * (0.25 + 0.3 * unit(rng));
    Density d;
    d.uniform_weight = k % 2 == 0 ? 0.0 : 0.05;
    d.gaussians = {Gaussian::isotropic({0, 0}, 1.0, 1.0), Gaussian::with_covariance({1.5, -0.5}, skew, 0.6),
                   Gaussian::isotropic({40, 40}, 1.0, 1.0)};  // the last one is negligible everywhere
    out.push_back({cell_of(square(10.0), team, range), d});
  }
  return out;
}

CellMoments exact_mixture(const geometry::Cell& cell, const Density& d, bool with_polar) {
  CellMoments total = uniform_moments(cell, d.uniform_weight);
  if (!with_polar) total.second = 0.0;
  for (const Gaussian& g : d.gaussians) total += internal::gaussian_moments(cell, internal::cell_reach(cell), g, with_polar);
  return total;
}

// Cells of 0.03 … 0.5 σ across (areas about 1e-3 … 0.2 σ², where the exact kernel meets 1e-10;
// it is the less accurate of the two here, by up to 3e-11 in the centroid and 6e-11 in the polar
// moment, whose Green's route cancels): the two algorithms agree, and the smaller of these cells
// take the expansion.
TEST(TaylorMoments, SmallCellsAgreeWithTheExactKernel) {
  int expanded = 0;
  const auto cells = small_cells(300, -1.5, -0.3);
  for (const SmallCell& s : cells) {
    const internal::TaylorMixture taylor(s.cell, internal::cell_reach(s.cell), s.density, true);
    if (taylor.degree() >= 0 && taylor.covers(0) && taylor.covers(1) && taylor.covers(2)) ++expanded;
    const CellMoments got = cell_moments(s.cell, s.density, true);
    const CellMoments ref = exact_mixture(s.cell, s.density, true);
    const double reach = internal::cell_reach(s.cell);
    // Without the polar moment the area moments are a by-product of the expansion (its M_00, M_10,
    // M_01): against the closed forms.
    const CellMoments area = density_and_area_moments(s.cell, s.density, false).area;
    const CellMoments closed = uniform_moments(s.cell);
    EXPECT_NEAR(area.mass, closed.mass, 1e-13 * closed.mass);
    EXPECT_NEAR((area.first - closed.first).norm(), 0.0, 1e-13 * closed.mass * reach);
    EXPECT_LE(std::abs(got.mass - ref.mass), 5e-11 * ref.mass);
    EXPECT_LE((got.centroid_W() - ref.centroid_W()).norm(), 5e-11 * reach);
    EXPECT_LE(std::abs(got.second - ref.second), 1e-10 * ref.second);
  }
  EXPECT_GT(expanded, 60);
}

// Down to 1e-4 σ across, where the edge terms of the exact kernel cancel to about 1e-9: the
// expansion is within its bound of brute force (truncation and rounding, 9e-11 in mass).
TEST(TaylorMoments, TinyCellsAgreeWithBruteForce) {
  const auto cells = small_cells(10, -4.0, -1.0);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const SmallCell& s = cells[k];
    EXPECT_GE(internal::TaylorMixture(s.cell, internal::cell_reach(s.cell), s.density, true).degree(), 0);
    const CellMoments got = cell_moments(s.cell, s.density, true);
    const auto ref = testing::brute_force_moments(s.cell, [&](const Vec2& q) { return s.density(q); });
    const double reach = internal::cell_reach(s.cell);
    EXPECT_LE(std::abs(got.mass - ref.mass), (internal::kTaylorTolerance + 1e-11) * ref.mass) << k;
    EXPECT_LE((got.centroid_W() - ref.centroid_W()).norm(), 1e-11 * reach) << k;
    EXPECT_LE(std::abs(got.second - ref.second), 1e-11 * ref.second) << k;
  }
}

TEST(TaylorMoments, CellsLargeAgainstSigmaGoToTheExactKernel) {
  const geometry::Cell big = cell_of(square(3.0), {{0.2, 0.1}, {2.0, 0.5}}, geometry::kUnlimitedRange);  // several σ across
  Density d;
  d.uniform_weight = 0.0;
  d.gaussians = {Gaussian::isotropic({0.5, 0.5}, 1.0, 1.0)};
  const internal::TaylorMixture taylor(big, internal::cell_reach(big), d, false);
  EXPECT_EQ(taylor.degree(), -1);
  EXPECT_FALSE(taylor.covers(0));
  const CellMoments got = cell_moments(big, d, false);
  const CellMoments ref = exact_mixture(big, d, false);
  EXPECT_EQ(got.mass, ref.mass);
  EXPECT_EQ(got.first, ref.first);
}

TEST(TaylorMoments, ErrorBoundHoldsAsTheCellGrows) {
  // One Gaussian, a square cell growing from 1e-3 σ to the size where the expansion gives up:
  // whenever it is used, it is within its bound of the exact kernel.
  Density d;
  d.uniform_weight = 0.0;
  d.gaussians = {Gaussian::isotropic({0.7, -0.4}, 1.0, 2.0)};
  int used = 0;
  for (double half = 1e-3; half < 2.0; half *= 1.25) {
    const geometry::Cell cell = cell_of(square(half, {0.1, 0.2}), {{0.1 + 0.3 * half, 0.2}}, geometry::kUnlimitedRange);
    const internal::TaylorMixture taylor(cell, internal::cell_reach(cell), d, false);
    if (taylor.degree() < 0) continue;
    ++used;
    const CellMoments ref = exact_mixture(cell, d, false);
    EXPECT_LE(std::abs(taylor.moments().mass - ref.mass), (internal::kTaylorTolerance + 1e-14) * ref.mass)
        << "half " << half << " degree " << taylor.degree();
  }
  EXPECT_GT(used, 10);
}

// Cells on one component's flank, where it falls e-fold and more across the cell: the mass's
// budget rests on the component's mean over the cell (Jensen's inequality), e^{ℓ} above its least
// value there. Within that budget of the exact kernel, which agrees with brute force to 1e-15 here.
TEST(TaylorMoments, CellsOnAFlankStayWithinTheirBudget) {
  const Density d{0.0, {Gaussian::isotropic({0, 0}, 1.0, 1.0)}};
  int compared = 0;
  for (const double distance : {1.0, 2.0, 3.0})
    for (const double reach : {0.3, 0.6, 0.9})
      for (int k = 0; k < 8; ++k) {
        const double angle = 2 * kPi * k / 8;
        const Vec2 c = distance * Vec2(std::cos(angle), std::sin(angle));
        std::vector<Vec2> team = {c};
        for (int j = 0; j < 6; ++j) {
          const double a = 2 * kPi * (j + 0.15 * (j % 3)) / 6 + 0.3 * k;
          team.push_back(c + 1.9 * reach * Vec2(std::cos(a), std::sin(a)));
        }
        const geometry::Cell cell = cell_of(square(50.0), team, geometry::kUnlimitedRange);
        const double r = internal::cell_reach(cell);
        if (internal::TaylorMixture(cell, r, d, false).degree() < 0) continue;
        const CellMoments got = cell_moments(cell, d, false);
        const CellMoments ref = internal::gaussian_moments(cell, r, d.gaussians[0], false);
        EXPECT_LE(std::abs(got.mass - ref.mass), (internal::kTaylorTolerance + 1e-12) * ref.mass) << distance << " " << reach;
        EXPECT_LE((got.centroid_W() - ref.centroid_W()).norm(), (internal::kTaylorTolerance + 1e-12) * r) << distance << " " << reach;
        ++compared;
      }
  EXPECT_EQ(compared, 72);
}

// Cells up to about one σ in reach, from a component's mean to far in its tails (where another
// component near the cell carries the mass, as in a coverage map), for an isotropic and an
// axis-aligned Gaussian: the expansion (Cramér's bound on the Hermite coefficients) takes both,
// to the exact kernel's digits.
TEST(TaylorMoments, CellsInAComponentsTailsExpandToTheExactKernelsDigits) {
  Eigen::Matrix2d axis_aligned;
  axis_aligned << 1.0, 0.0, 0.0, 4.0;
  const std::vector<Gaussian> components = {Gaussian::isotropic({0, 0}, 1.0, 3.0),
                                            Gaussian::with_covariance({0, 0}, axis_aligned, 0.5)};
  int compared = 0;
  for (const Gaussian& g : components)
    for (const double distance : {0.0, 1.5, 3.0, 5.0, 8.0, 12.0})
      for (const double reach : {0.05, 0.3, 0.6, 0.9}) {
        const Vec2 c = distance * Vec2(std::cos(0.7), std::sin(0.7));
        std::vector<Vec2> team = {c};  // a hexagon of about the given reach around c, a little uneven
        for (int j = 0; j < 6; ++j) {
          const double a = 2 * kPi * (j + 0.1 * (j % 3)) / 6;
          team.push_back(c + 1.9 * reach * Vec2(std::cos(a), std::sin(a)));
        }
        const geometry::Cell cell = cell_of(square(50.0), team, geometry::kUnlimitedRange);
        const double r = internal::cell_reach(cell);
        const Density d{0.0, {Gaussian::isotropic(c + Vec2(0.8, -0.3), 1.5, 1.0), g}};
        for (const bool polar : {false, true}) {
          const internal::TaylorMixture taylor(cell, r, d, polar);
          ASSERT_GE(taylor.degree(), 0) << distance << " " << reach;
          ASSERT_TRUE(taylor.covers(0) && taylor.covers(1)) << distance << " " << reach;
          const CellMoments got = cell_moments(cell, d, polar);
          CellMoments ref = internal::gaussian_moments(cell, r, d.gaussians[0], polar);
          ref += internal::gaussian_moments(cell, r, g, polar);
          EXPECT_LE(std::abs(got.mass - ref.mass), 2e-11 * ref.mass) << distance << " " << reach;
          EXPECT_LE((got.centroid_W() - ref.centroid_W()).norm(), 2e-11 * r) << distance << " " << reach;
          if (polar) {
            EXPECT_LE(std::abs(got.second - ref.second), 5e-11 * ref.second) << distance << " " << reach;
          }
          ++compared;
        }
      }
  EXPECT_EQ(compared, 96);
}

}  // namespace
}  // namespace voroswarm::density
