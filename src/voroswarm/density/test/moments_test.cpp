#include "voroswarm/density/moments.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <sstream>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <utility>

#include "voroswarm/density/test/brute_force.hpp"
#include "voroswarm/geometry/limited_cell.hpp"

namespace voroswarm::density {
namespace {

constexpr double kPi = std::numbers::pi;

geometry::Cell make_cell(const std::vector<Vec2>& domain, const std::vector<Vec2>& team, double range, double scale) {
  std::vector<Vec2> q_scaled, t_scaled;
  for (const Vec2& v : domain) q_scaled.push_back(scale * v);
  for (const Vec2& v : team) t_scaled.push_back(scale * v);
  std::vector<geometry::NeighbourPosition> others;
  for (std::size_t j = 1; j < t_scaled.size(); ++j) others.push_back({static_cast<std::int32_t>(j), t_scaled[j]});
  geometry::CellWorkspace ws;
  geometry::Cell cell;
  geometry::build_cell(geometry::ConvexPolygon::from_vertices(q_scaled), 0, t_scaled[0], others, range * scale, ws, cell);
  return cell;
}

// Unit-size shapes: a Voronoi polygon, a polygon cut by arcs, a full disk, a one-chord cell.
std::vector<geometry::Cell> shapes(double scale) {
  const std::vector<Vec2> domain = {{-0.6, -0.5}, {0.7, -0.6}, {0.8, 0.4}, {0.1, 0.8}, {-0.7, 0.5}};
  const std::vector<Vec2> team = {{0, 0}, {0.9, 0.2}, {-0.3, 0.9}, {-0.8, -0.6}, {0.4, -0.8}};
  return {make_cell(domain, team, geometry::kUnlimitedRange, scale), make_cell(domain, team, 0.5, scale),
          make_cell(domain, {{0, 0}}, 0.3, scale), make_cell(domain, {{0.1, 0.35}}, 0.5, scale)};
}

double diameter(const geometry::Cell& cell) {
  if (cell.full_disk) return 2 * cell.radius_m;
  double d = 0;
  for (const Vec2& a : cell.vertices_W)
    for (const Vec2& b : cell.vertices_W) d = std::max(d, (a - b).norm());
  return std::max(d, 1e-300);
}

// Mass and polar moment to relative tolerances, the centroid to a fraction of the cell's diameter.
void expect_moments_near(const CellMoments& got, const CellMoments& ref, double diam, double rel_mass, double rel_centroid,
                         double rel_polar, const std::string& what) {
  ASSERT_GT(ref.mass, 0.0) << what;
  EXPECT_LE(std::abs(got.mass - ref.mass), rel_mass * ref.mass) << what << " mass " << got.mass << " vs " << ref.mass;
  EXPECT_LE((got.centroid_W() - ref.centroid_W()).norm(), rel_centroid * diam)
      << what << " centroid " << got.centroid_W().transpose() << " vs " << ref.centroid_W().transpose();
  EXPECT_LE(std::abs(got.second - ref.second), rel_polar * ref.second) << what << " polar " << got.second << " vs " << ref.second;
}

void expect_moments_near(const CellMoments& got, const CellMoments& ref, double diam, double rel, const std::string& what) {
  expect_moments_near(got, ref, diam, rel, rel, rel, what);
}

// An agent far outside a tiny domain: its unlimited cell is the whole 1e-9 m square, seen from
// 1 m away. Its moments are those of the square (closed form: area a², centroid the centre,
// polar moment about the agent a² |c − p|² + a⁴/6), uniform and with a Gaussian on it.
TEST(CellMoments, ACellFarFromItsAgentKeepsItsMoments) {
  const double a = 1e-9;
  const std::vector<Vec2> square = {{0, 0}, {a, 0}, {a, a}, {0, a}};
  const geometry::Cell cell = make_cell(square, {{1.0, 1.0}, {-3.0, 2.0}}, geometry::kUnlimitedRange, 1.0);
  ASSERT_FALSE(cell.empty());
  const Vec2 c(0.5 * a, 0.5 * a), p(1.0, 1.0);
  const CellMoments m = cell_moments(cell, Density::uniform(), true);
  EXPECT_NEAR(m.mass, a * a, 1e-12 * a * a);
  EXPECT_LE((m.centroid_W() - c).norm(), 1e-12 * a);
  const double polar = a * a * (c - p).squaredNorm() + a * a * a * a / 6.0;
  EXPECT_NEAR(m.polar_moment_about(p), polar, 1e-12 * polar);
  Density peaked;
  peaked.uniform_weight = 0.0;
  peaked.gaussians.push_back(Gaussian::isotropic(c, 10.0 * a, 1.0));  // nearly flat over the square
  const CellMoments g = cell_moments(cell, peaked, true);
  EXPECT_NEAR(g.mass, a * a * std::exp(-0.5 * 0.0), 0.01 * a * a);  // φ within 0.5 % of 1 on the square
  EXPECT_LE((g.centroid_W() - c).norm(), 1e-6 * a);                   // symmetric about the centre
}

TEST(UniformMoments, ClosedFormsOfSquareDiskAndSector) {
  const std::vector<Vec2> square = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const geometry::Cell sq = make_cell(square, {{0, 0}}, geometry::kUnlimitedRange, 1.0);
  const CellMoments m = uniform_moments(sq);
  EXPECT_NEAR(m.mass, 4.0, 1e-14);
  EXPECT_NEAR(m.second, 16.0 / 6.0, 1e-14);  // a⁴/6 for side a = 2
  EXPECT_NEAR(m.polar_moment_about({1, 1}), 16.0 / 6.0 + 4.0 * 2.0, 1e-13);  // parallel axis
  const geometry::Cell disk = make_cell(square, {{0, 0}}, 0.5, 1.0);
  ASSERT_TRUE(disk.full_disk);
  EXPECT_NEAR(uniform_moments(disk, 3.0).mass, 3.0 * kPi * 0.25, 1e-14);
  const geometry::Cell quarter = make_cell({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 0}}, 1.0, 1.0);
  const CellMoments q = uniform_moments(quarter);
  EXPECT_NEAR(q.mass, kPi / 4, 1e-14);
  EXPECT_NEAR(q.centroid_W().x(), 4.0 / (3.0 * kPi), 1e-14);  // quarter-disk centroid 4r/3π
  EXPECT_NEAR(q.second, kPi / 8, 1e-14);
}

TEST(UniformMoments, AgreeWithBruteForceOnEveryShape) {
  for (const double scale : {0.03, 3.0}) {
    for (const geometry::Cell& cell : shapes(scale)) {
      const auto ref = testing::brute_force_moments(cell, [](const Vec2&) { return 2.5; });
      expect_moments_near(uniform_moments(cell, 2.5), ref, diameter(cell), 1e-11, "uniform");
    }
  }
}

// The target: relative error <= 1e-10 for cells of 1e-3 .. 1e3 σ², Gaussians centred
// inside, on an edge, on a vertex, and far outside the cell.
TEST(GaussianMoments, AgreeWithBruteForceAcrossSizesAndPlacements) {
  Eigen::Matrix2d skew;
  skew << 2.0, 0.7, 0.7, 0.5;
  for (const double scale : {0.03, 0.3, 3.0, 30.0}) {
    const auto cells = shapes(scale);
    for (std::size_t s = 0; s < cells.size(); ++s) {
      const geometry::Cell& cell = cells[s];
      Vec2 mean_vertex = cell.center_W;
      for (const Vec2& v : cell.vertices_W) mean_vertex += v;
      mean_vertex /= static_cast<double>(cell.vertices_W.size() + 1);
      std::vector<std::pair<std::string, Vec2>> centres = {{"inside", mean_vertex}};
      if (!cell.full_disk) {
        std::size_t edge = 0;
        while (cell.is_arc(edge)) ++edge;
        centres.emplace_back("edge", 0.5 * (cell.piece_start(edge) + cell.piece_end(edge)));
        centres.emplace_back("vertex", cell.vertices_W[0]);
      }
      const double reach = diameter(cell);
      for (const double sigmas_out : {3.0, 6.0}) centres.emplace_back("far" + std::to_string(int(sigmas_out)),
          mean_vertex + Vec2(0.6, 0.8) * (reach + sigmas_out * std::sqrt(2.2)));
      for (const auto& [where, mu] : centres) {
        for (const bool full : {false, true}) {
          const Gaussian g = full ? Gaussian::with_covariance(mu, skew, 1.7) : Gaussian::isotropic(mu, 1.0, 1.7);
          const auto start = std::chrono::steady_clock::now();
          const auto ref = testing::brute_force_moments(cell, [&](const Vec2& q) { return g(q); });
          if (std::getenv("VOROSWARM_TIMING"))
            std::printf("scale %g shape %zu %s %d: %.3f s\n", scale, s, where.c_str(), int(full),
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
          std::ostringstream what;
          what << "scale " << scale << " shape " << s << " centre " << where << (full ? " full-cov" : " iso");
          expect_moments_near(gaussian_moments(cell, g), ref, reach, 1e-10, what.str());
        }
      }
    }
  }
}

TEST(GaussianMoments, MixtureIsTheSumOfItsParts) {
  const geometry::Cell cell = shapes(1.0)[1];
  Density d;
  d.uniform_weight = 0.2;
  d.gaussians = {Gaussian::isotropic({0.1, 0.1}, 0.3, 1.0), Gaussian::isotropic({-0.2, 0.3}, 0.5, 0.4)};
  const auto ref = testing::brute_force_moments(cell, [&](const Vec2& q) { return d(q); });
  expect_moments_near(cell_moments(cell, d), ref, diameter(cell), 1e-10, "mixture");
}

// Just past the far form's threshold (the centre one σ to 1.6 σ from the boundary), where its
// flux has poles about one unit from the edges: a Voronoi hexagon of 0.6 σ reach, the Gaussian
// placed all round it. Short edges are then integrated at nodes fit for their distance to those
// poles; the mass keeps every digit the brute force has.
TEST(GaussianMoments, JustBeyondTheFarFormsThresholdKeepsItsDigits) {
  const double sigma = 45.0;
  geometry::Cell cell;
  cell.radius_m = geometry::kUnlimitedRange;
  cell.vertices_W = {{17.4, 9.2}, {-15.9, 12.1}, {-18.5, 7.1}, {-14.4, -9.9}, {13.6, -4.6}, {15.9, 0.2}};
  cell.labels.assign(cell.vertices_W.size(), geometry::kDomainEdge);
  for (const Vec2& v : cell.vertices_W) cell.center_W += v / static_cast<double>(cell.vertices_W.size());
  for (const double distance_sigmas : {1.26, 1.4, 1.6})
    for (int k = 0; k < 24; ++k) {
      const double angle = 2.0 * kPi * k / 24;
      const Vec2 mu = cell.center_W + distance_sigmas * sigma * Vec2(std::cos(angle), std::sin(angle));
      const Gaussian g = Gaussian::isotropic(mu, sigma, 1.0);
      const double reference = testing::integrate_over(cell, [&](const Vec2& q) { return g(q); });
      EXPECT_NEAR(gaussian_moments(cell, g).mass, reference, 5e-12 * reference)
          << "centre " << distance_sigmas << " σ from the cell's centre at " << angle << " rad";
    }
}

TEST(GaussianMoments, WholePlaneLimitIsTheNormalisingConstant) {
  // A disk of radius 40σ around the mean holds all of 2πσ² w to double precision.
  const geometry::Cell disk = make_cell({{-100, -100}, {100, -100}, {100, 100}, {-100, 100}}, {{0, 0}}, 40.0, 1.0);
  const CellMoments m = gaussian_moments(disk, Gaussian::isotropic({0.3, -0.2}, 1.0, 1.0));
  EXPECT_NEAR(m.mass, 2 * kPi, 1e-12);
  EXPECT_NEAR(m.centroid_W().x(), 0.3, 1e-12);
  EXPECT_NEAR(m.polar_moment_about({0.3, -0.2}), 2 * 2 * kPi, 1e-11);  // ∫|u|² g = 2·2π
}

// Elongated Gaussians (correlation up to ±0.999) placed 0 to 45 Mahalanobis units from the
// agent along their narrow and their wide axis, with weights from 1e-200 to 1e200, on a full
// disk, a limited cell with arcs and edges, and an unlimited polygon. The reference is the brute
// force on e^{c₀ − ρ²/2} (c₀ = ρ²/2 at the agent, so it neither underflows nor overflows), scaled
// by w e^{−c₀} in logarithms.
TEST(GaussianMoments, ElongatedGaussiansKeepTheirDigitsAtAnyMahalanobisDistanceAndWeight) {
  const std::vector<Vec2> domain = {{-2000, -2000}, {2000, -2000}, {2000, 2000}, {-2000, 2000}};
  const std::vector<geometry::Cell> cells = {
      make_cell(domain, {{0, 0}}, 1.0, 1.0),
      make_cell(domain, {{0, 0}, {1.2, 0.3}, {-0.4, -1.5}}, 1.0, 1.0),
      make_cell(domain, {{0, 0}, {2, 0.1}, {-0.2, 2}, {-2, -0.3}, {0.1, -2}}, geometry::kUnlimitedRange, 1.0)};
  int compared = 0;
  for (const double rho : {0.99, 0.999, -0.999}) {
    Eigen::Matrix2d cov;
    cov << 36.0, 36.0 * rho, 36.0 * rho, 36.0;
    const double sign = rho > 0 ? 1.0 : -1.0;
    const std::array<std::pair<Vec2, double>, 2> axes = {{{Vec2(1, -sign) / std::sqrt(2.0), 6.0 * std::sqrt(1 - std::abs(rho))},
                                                          {Vec2(1, sign) / std::sqrt(2.0), 6.0 * std::sqrt(1 + std::abs(rho))}}};
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const geometry::Cell& cell = cells[c];
      for (const auto& [axis, sigma] : axes) {
        for (const double distance : {0.0, 2.0, 5.0, 8.0, 14.0, 25.0, 40.0, 45.0}) {
          const Vec2 mu = cell.center_W + axis * (sigma * distance);
          const Gaussian unit = Gaussian::with_covariance(mu, cov, 1.0);
          const double c0 = 0.5 * distance * distance;
          const CellMoments ref0 = testing::brute_force_moments(cell, [&](const Vec2& q) {
            return std::exp(c0 - 0.5 * (unit.cholesky_inverse() * (q - mu)).squaredNorm());
          });
          for (const double weight : {1e-200, 1.0, 1e200}) {
            const Gaussian g = Gaussian::with_covariance(mu, cov, weight);
            std::ostringstream what;
            what << "rho " << rho << " cell " << c << " axis sigma " << sigma << " distance " << distance << " weight " << weight;
            const double log_scale = std::log(weight) - c0;
            for (const bool mixture : {false, true}) {
              const CellMoments got = mixture ? cell_moments(cell, Density{0.0, {g}}) : gaussian_moments(cell, g);
              ASSERT_TRUE(std::isfinite(got.mass) && got.first.allFinite() && std::isfinite(got.second)) << what.str();
              EXPECT_GE(got.mass, 0.0) << what.str();
              if (log_scale + std::log(ref0.mass) < -690.0) {  // the truth is below 1e-300: rounding to 0 is right
                EXPECT_LE(got.mass, 1e-290) << what.str();
                continue;
              }
              CellMoments ref = ref0;
              ref.mass = std::exp(log_scale + std::log(ref0.mass));
              ref.first = ref0.centroid_W() - ref0.origin_W;
              ref.first *= ref.mass;
              ref.second = std::exp(log_scale + std::log(ref0.second));
              // Far in the tails the first and polar moments are differences of terms |δ|/diam and
              // |δ|²/diam² larger (δ: mean to cell, up to 4 cell diameters here): at 45 units they
              // keep 8 and 7.7 digits, the mass 10.
              expect_moments_near(got, ref, 2.0, 1e-10, 5e-9, 2e-8, what.str() + (mixture ? " mixture" : " kernel"));
              EXPECT_TRUE(geometry::cell_contains(cell, got.centroid_W())) << what.str() << " centroid " << got.centroid_W().transpose();
              ++compared;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 300);
}

// Mixtures of many narrow components, as coverage maps have them: 32 of σ in [40, 50] m and 256
// of σ in [10, 20] m on a 1024 m square, plus heavy components far outside it; unlimited cells
// (with the polar moment, as the observer's H needs) and limited cells of r = 128 m, from teams
// of 32 and 512 (cells from about 5σ down to under 1σ across), against brute force.
TEST(MixtureMoments, ManyNarrowComponentsAgreeWithBruteForce) {
  const std::vector<Vec2> square = {{0, 0}, {1024, 0}, {1024, 1024}, {0, 1024}};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> in_map(0.0, 1024.0), unit(0.0, 1.0);
  for (const auto& [count, sigma_lo] : {std::pair{32, 40.0}, std::pair{256, 10.0}}) {
    Density d{0.0, {}};
    for (int k = 0; k < count; ++k)
      d.gaussians.push_back(Gaussian::isotropic({in_map(rng), in_map(rng)}, sigma_lo + sigma_lo / 4 * unit(rng), 0.5 + unit(rng)));
    for (const Vec2& far : {Vec2(-3000, 500), Vec2(512, 5000)}) d.gaussians.push_back(Gaussian::isotropic(far, 50.0, 1e6));
    for (const int n : {32, 512}) {
      std::vector<Vec2> team(static_cast<std::size_t>(n));
      for (Vec2& p : team) p = {in_map(rng), in_map(rng)};
      for (int sample = 0; sample < 2; ++sample) {
        std::swap(team[0], team[static_cast<std::size_t>(sample) * (team.size() / 2)]);
        for (const double range : {geometry::kUnlimitedRange, 128.0}) {
          const geometry::Cell cell = make_cell(square, team, range, 1.0);
          const bool polar = !std::isfinite(range);
          const CellMoments ref = testing::brute_force_moments(cell, [&](const Vec2& q) { return d(q); });
          CellMoments got = density_and_area_moments(cell, d, polar).density;
          if (!polar) got.second = ref.second;  // not asked for
          std::ostringstream what;
          what << count << " components, n " << n << " sample " << sample << " range " << range;
          expect_moments_near(got, ref, diameter(cell), 1e-10, what.str());
        }
      }
    }
  }
}

TEST(GaussianMoments, UnderflowingComponentContributesZeroNotNaN) {
  const geometry::Cell cell = shapes(1.0)[0];
  const CellMoments m = gaussian_moments(cell, Gaussian::isotropic({500, 500}, 1.0, 1.0));
  EXPECT_EQ(m.mass, 0.0);
  EXPECT_TRUE(m.first.allFinite());
}

}  // namespace
}  // namespace voroswarm::density
