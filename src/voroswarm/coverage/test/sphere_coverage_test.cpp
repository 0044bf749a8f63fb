#include "voroswarm/coverage/sphere/sphere_coverage.hpp"
#include "voroswarm/coverage/sphere/planar_projection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace voroswarm::coverage::sphere {
namespace {

using geometry::sphere::SphericalPolygon;

constexpr double kPi = std::numbers::pi;

// The 12 icosahedron vertices are a centroidal tessellation of the sphere: one Lloyd step with
// exact centroids leaves them where they are.
TEST(SphereCoverage, TheIcosahedronIsAFixedPointOfLloyd) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> sites;
  for (int a : {-1, 1})
    for (int b : {-1, 1})
      for (const Vec3& v : {Vec3(0, a, b * phi), Vec3(a, b * phi, 0), Vec3(b * phi, 0, a)}) sites.push_back(v.normalized());
  const density::sphere::SphericalDensity uniform;
  SphereCoverage c;
  evaluate(sites, SphereCoverageProblem{nullptr, &uniform}, c);
  const std::vector<Vec3> next = lloyd_step(sites, c);
  for (std::size_t i = 0; i < sites.size(); ++i) EXPECT_LT((next[i] - sites[i]).norm(), 1e-12) << i;
  EXPECT_LT(c.cvt_error, 1e-12);
}

// k drones on one parallel of the upper hemisphere: each cell is the lune of width 2π/k from the
// equator to the pole, of area 2π/k and first moment ((π/2) sin(π/k), 0, π/k) in its own frame;
// at the latitude tan φ* = 2 / (k sin(π/k)) the drones sit on their centroids, and
// H = −(4π − 2k |F|).
TEST(SphereCoverage, DronesOnTheCentroidalParallelAreAFixedPointWithTheClosedFormEnergy) {
  const SphericalPolygon up = SphericalPolygon::hemisphere(Vec3::UnitZ());
  const density::sphere::SphericalDensity uniform;
  for (const int k : {3, 4, 6, 9, 12}) {
    const double lat = std::atan(2.0 / (k * std::sin(kPi / k)));
    std::vector<Vec3> sites;
    for (int i = 0; i < k; ++i) {
      const double lon = 2.0 * kPi * i / k + 0.3;
      sites.emplace_back(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
    }
    SphereCoverage c;
    evaluate(sites, SphereCoverageProblem{&up, &uniform}, c);
    const std::vector<Vec3> next = lloyd_step(sites, c);
    for (int i = 0; i < k; ++i) EXPECT_LT((next[static_cast<std::size_t>(i)] - sites[static_cast<std::size_t>(i)]).norm(), 1e-12) << k;
    const double first = std::hypot(0.5 * kPi * std::sin(kPi / k), kPi / k);
    EXPECT_NEAR(c.H, -(4.0 * kPi - 2.0 * k * first), 1e-12) << k;
    for (const auto& m : c.moments) EXPECT_NEAR(m.mass, 2.0 * kPi / k, 1e-13) << k;
  }
}

std::vector<Vec3> random_up(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Vec3> out;
  while (out.size() < n) {
    const Vec3 v(g(rng), g(rng), std::abs(g(rng)));
    if (v.norm() > 1e-3) out.push_back(v.normalized());
  }
  return out;
}

// From random starts the cost never increases from one Lloyd iteration to the next (uniform
// density: every moment exact).
TEST(SphereCoverage, LloydNeverIncreasesTheCost) {
  const SphericalPolygon up = SphericalPolygon::hemisphere(Vec3::UnitZ());
  const density::sphere::SphericalDensity uniform;
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    std::vector<Vec3> sites = random_up(6 + 3 * seed, seed);
    SphereCoverage c;
    evaluate(sites, SphereCoverageProblem{&up, &uniform}, c);
    double before = c.H;
    for (int it = 0; it < 40; ++it) {
      sites = lloyd_step(sites, c);
      evaluate(sites, SphereCoverageProblem{&up, &uniform}, c);
      EXPECT_GE(c.H, before - 1e-12) << "seed " << seed << " iteration " << it;
      before = c.H;
    }
    EXPECT_LT(c.cvt_error, 0.05 * static_cast<double>(sites.size()));  // and it has converged a good way
  }
}

// The three centroids on the same cells: with a Gaussian so wide that φ is flat, the subdivided
// integral (5.9–5.11) converges to the exact first moment, at second order in the triangle size;
// the vertex average (5.7) is a cruder approximation of the same point.
TEST(SphereCoverage, SubdividedGaussianCentroidsConvergeToTheExactOnes) {
  const SphericalPolygon up = SphericalPolygon::hemisphere(Vec3::UnitZ());
  const std::vector<Vec3> sites = random_up(9, 42);
  const density::sphere::SphericalDensity uniform;
  density::sphere::SphericalDensity flat{0.0, {{Vec3::UnitZ(), 1e8, 1.0}}};
  SphereCoverage exact, vertex, coarse, fine;
  evaluate(sites, SphereCoverageProblem{&up, &uniform}, exact);
  evaluate(sites, SphereCoverageProblem{&up, &uniform, 4, CentroidMethod::vertex_mean}, vertex);
  evaluate(sites, SphereCoverageProblem{&up, &flat, 3}, coarse);
  evaluate(sites, SphereCoverageProblem{&up, &flat, 5}, fine);
  double coarse_error = 0.0, fine_error = 0.0, vertex_error = 0.0;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    EXPECT_NEAR(fine.moments[i].mass, exact.moments[i].mass, 1e-12);  // exact areas: the mass is exact
    coarse_error = std::max(coarse_error, (coarse.centroids[i] - exact.centroids[i]).norm());
    fine_error = std::max(fine_error, (fine.centroids[i] - exact.centroids[i]).norm());
    vertex_error = std::max(vertex_error, (vertex.centroids[i] - exact.centroids[i]).norm());
  }
  EXPECT_LT(fine_error, 1e-4);
  EXPECT_LT(fine_error, coarse_error / 10.0);  // four times finer twice over: about 16 times closer
  EXPECT_GT(vertex_error, 10.0 * fine_error);
}

// One drone alone under a geodesic Gaussian at the pole (eq. 5.8): its cell is the hemisphere,
// whose mass ∫ exp(−θ²/2σ²) 2π sin θ dθ and first moment ∫ exp(−θ²/2σ²) cos θ 2π sin θ dθ over
// θ ∈ [0, π/2] a 1-D Simpson rule gives independently; the subdivided scheme converges to them.
TEST(SphereCoverage, AGeodesicGaussiansMomentsMatchTheOneDimensionalIntegral) {
  const SphericalPolygon up = SphericalPolygon::hemisphere(Vec3::UnitZ());
  const double sigma = 0.4;
  const density::sphere::SphericalDensity phi{0.0, {{Vec3::UnitZ(), sigma, 1.0}}};
  auto simpson = [&](auto&& f) {
    const int n = 20000;
    const double h = 0.5 * kPi / n;
    double sum = f(0.0) + f(0.5 * kPi);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(i * h);
    return sum * h / 3.0;
  };
  const double mass = simpson([&](double t) { return std::exp(-0.5 * t * t / (sigma * sigma)) * 2.0 * kPi * std::sin(t); });
  const double first = simpson([&](double t) { return std::exp(-0.5 * t * t / (sigma * sigma)) * std::cos(t) * 2.0 * kPi * std::sin(t); });
  const std::vector<Vec3> one = {Vec3(0.1, 0.0, 1.0).normalized()};
  SphereCoverage c;
  evaluate(one, SphereCoverageProblem{&up, &phi, 7}, c);
  EXPECT_NEAR(c.moments[0].mass / mass, 1.0, 1e-5);
  EXPECT_NEAR(c.moments[0].first.z() / first, 1.0, 1e-5);
  EXPECT_NEAR(c.moments[0].first.head<2>().norm(), 0.0, 1e-5 * first);
}

// A drone alone on the whole sphere under a geodesic Gaussian: its cell is the sphere, of mass
// ∫₀^π exp(−θ²/2σ²) 2π sin θ dθ (1-D Simpson), and its centroid is the Gaussian's mean.
TEST(SphereCoverage, ALoneDroneOnTheWholeSphereWeighsTheWholeGaussian) {
  const double sigma = 0.8;
  const Vec3 mean = Vec3(1, 2, 2).normalized();
  const density::sphere::SphericalDensity phi{0.0, {{mean, sigma, 1.0}}};
  const int steps = 20000;
  const double h = kPi / steps;
  auto f = [&](double t) { return std::exp(-0.5 * t * t / (sigma * sigma)) * 2.0 * kPi * std::sin(t); };
  double mass = f(0.0) + f(kPi);
  for (int i = 1; i < steps; ++i) mass += (i % 2 ? 4.0 : 2.0) * f(i * h);
  mass *= h / 3.0;
  const std::vector<Vec3> one = {Vec3::UnitZ()};
  SphereCoverage c;
  evaluate(one, SphereCoverageProblem{nullptr, &phi, 7}, c);
  ASSERT_TRUE(c.cells[0].whole_sphere);
  EXPECT_NEAR(c.moments[0].mass / mass, 1.0, 1e-5);
  EXPECT_LT((c.centroids[0] - mean).norm(), 1e-5);
}

// The map of eq. 5.15 and its inverse 5.16 round-trip, and a small map square's image on the
// sphere has the map area over cos φ₀ / cos φ (the spherical polygon's exact area).
TEST(PlanarProjection, RoundTripsAndDistortsAreasAsCosinesSay) {
  const EquirectangularMap map{0.5, 1.0};
  for (const Vec3& q : random_up(200, 8)) {
    if (q.z() > 0.999) continue;  // the pole's longitude is arbitrary
    EXPECT_LT((map.to_sphere(map.to_plane(q)) - q).norm(), 1e-14);
  }
  const double h = 1e-4;
  for (const double lat : {0.1, 0.5, 1.0, 1.3}) {
    const Vec2 x(0.3, lat - map.lat0_rad);
    const SphericalPolygon patch{{map.to_sphere(x), map.to_sphere(x + Vec2(h, 0)), map.to_sphere(x + Vec2(h, h)), map.to_sphere(x + Vec2(0, h))}};
    const double sphere_area = patch.area_around(map.to_sphere(x + Vec2(h / 2, h / 2)));
    EXPECT_NEAR(h * h / sphere_area, map.area_distortion(lat + h / 2), 1e-4) << lat;
  }
}

// Under a density, each site moves to the φ-weighted centroid of its map cell: against a brute
// force that finds the cells by the nearest site at each point of a fine grid over the map's
// rectangle and sums φ(map⁻¹(x)) there. Without Gaussians, the area-centroid step bit for bit.
TEST(PlanarProjection, UnderADensityTheSitesGoToTheWeightedCentroidsOfTheirMapCells) {
  const EquirectangularMap map{0.5, 0.0};
  const std::vector<Vec3> sites = random_up(7, 4242);
  const density::sphere::SphericalDensity uniform;
  EXPECT_EQ(projected_lloyd_step(sites, map, uniform, 3), projected_lloyd_step(sites, map));
  const density::sphere::SphericalDensity phi{0.2, {{Vec3(1, 0.5, 1).normalized(), 0.4, 1.0}}};
  const std::vector<Vec3> moved = projected_lloyd_step(sites, map, phi, 5);
  std::vector<Vec2> planar;
  for (const Vec3& p : sites) planar.push_back(map.to_plane(p));
  const geometry::ConvexPolygon box = map.upper_hemisphere();
  const int nx = 1200, ny = 400;
  std::vector<double> mass(sites.size(), 0.0);
  std::vector<Vec2> first(sites.size(), Vec2::Zero());
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy) {
      const Vec2 x = box.box_lo() + Vec2((ix + 0.5) / nx * (box.box_hi() - box.box_lo()).x(), (iy + 0.5) / ny * (box.box_hi() - box.box_lo()).y());
      std::size_t nearest = 0;
      for (std::size_t i = 1; i < planar.size(); ++i)
        if ((x - planar[i]).squaredNorm() < (x - planar[nearest]).squaredNorm()) nearest = i;
      const double f = phi.at(map.to_sphere(x));
      mass[nearest] += f, first[nearest] += f * x;
    }
  const std::vector<Vec3> by_area = projected_lloyd_step(sites, map);
  double pulled = 0.0;  // how far φ moved a centroid from the area centroid, at most
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const Vec2 expected = first[i] / mass[i];
    EXPECT_LT((map.to_plane(moved[i]) - expected).norm(), 2e-3) << i;  // the grid's spacing is 5e-3
    pulled = std::max(pulled, (map.to_plane(moved[i]) - map.to_plane(by_area[i])).norm());
  }
  EXPECT_GT(pulled, 0.05) << "the density made no difference";
}

// Thesis 5.3.3.3: Lloyd in the map converges to a planar CVT of the map, not to a spherical one.
// Measured intrinsically (the true spherical cells), its final configurations stay farther from
// their centroids than the intrinsic method's, for 6, 9 and 12 drones over seeded starts.
TEST(PlanarProjection, ItsFixedPointsAreNotCentroidalOnTheSphere) {
  const SphericalPolygon up = SphericalPolygon::hemisphere(Vec3::UnitZ());
  const density::sphere::SphericalDensity uniform;
  const EquirectangularMap map{0.5, 0.0};
  for (const std::size_t n : {6u, 9u, 12u}) {
    double intrinsic = 0.0, projected = 0.0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      std::vector<Vec3> a = random_up(n, 100 * n + seed), b = a;
      SphereCoverage c;
      for (int it = 0; it < 150; ++it) {
        evaluate(a, SphereCoverageProblem{&up, &uniform}, c);
        a = lloyd_step(a, c);
        b = projected_lloyd_step(b, map);
      }
      evaluate(a, SphereCoverageProblem{&up, &uniform}, c);
      intrinsic += c.cvt_error;
      evaluate(b, SphereCoverageProblem{&up, &uniform}, c);
      projected += c.cvt_error;
    }
    EXPECT_LT(intrinsic, 1e-3) << n;  // converged: Σ ‖p − Ĉ‖ over five runs
    EXPECT_GT(projected, 20.0 * intrinsic + 0.01) << n;
  }
}

}  // namespace
}  // namespace voroswarm::coverage::sphere
