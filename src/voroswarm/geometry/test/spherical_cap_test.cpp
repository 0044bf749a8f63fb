#include "voroswarm/geometry/sphere/spherical_cap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "voroswarm/geometry/sphere/spherical_cell.hpp"

namespace voroswarm::geometry::sphere {
namespace {

constexpr double kPi = std::numbers::pi;

// The upper hemisphere above the elevation e is the cap of h = sin e: area 2π (1 − sin e),
// first moment π cos² e ẑ.
TEST(SphericalCap, TheHemisphereAboveAnElevationIsTheWholeCap) {
  for (const double e : {0.0, 0.1, 0.5, 1.2}) {
    CappedPolygon part;
    clip_to_cap(SphericalPolygon::hemisphere(Vec3::UnitZ()), SphericalCap{Vec3::UnitZ(), std::sin(e)}, part);
    if (e == 0.0) {  // the hemisphere's rim is the cap's circle: its corners, every side a great circle
      EXPECT_FALSE(part.whole_cap);
      EXPECT_NEAR(part.area(), 2 * kPi, 1e-13);
      continue;
    }
    EXPECT_TRUE(part.whole_cap) << e;
    EXPECT_NEAR(part.area(), 2 * kPi * (1 - std::sin(e)), 1e-13) << e;
    EXPECT_LT((part.first_moment() - kPi * std::pow(std::cos(e), 2) * Vec3::UnitZ()).norm(), 1e-13) << e;
  }
}

// A lune of the hemisphere of width 2π/k about the x axis, above the elevation e: area
// (2π/k)(1 − sin e), first moment (2 sin(π/k) ((π/2 − e)/2 − sin 2e / 4), 0, (π/k) cos² e) by
// integrating cos²(el) cos(az) and sin(el) cos(el) over the strip.
TEST(SphericalCap, ALuneAboveAnElevationHasTheClosedFormMoments) {
  for (const int k : {3, 6, 12})
    for (const double e : {0.05, 0.4, 1.0}) {
      const double w = kPi / k;
      SphericalPolygon lune;
      lune.vertices = {Vec3(std::cos(-w), std::sin(-w), 0), Vec3(std::cos(w), std::sin(w), 0), Vec3::UnitZ()};
      CappedPolygon part;
      clip_to_cap(lune, SphericalCap{Vec3::UnitZ(), std::sin(e)}, part);
      EXPECT_NEAR(part.area(), 2 * w * (1 - std::sin(e)), 1e-13) << k << " " << e;
      const Vec3 expected(2 * std::sin(w) * ((kPi / 2 - e) / 2 - std::sin(2 * e) / 4), 0, w * std::pow(std::cos(e), 2));
      EXPECT_LT((part.first_moment() - expected).norm(), 1e-13) << k << " " << e;
    }
}

// Random cells (a site among random neighbours) against caps about random poles: the area and
// first moment against the same of the boundary sampled every 2·10⁻⁴ rad along the circle, a
// polygon of great-circle sides measured by SphericalPolygon's own formulas (a second method,
// short of the exact by the sampled segments, O(step²)).
TEST(SphericalCap, RandomCellsAgreeWithTheFinelySampledBoundary) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  auto direction = [&] { return Vec3(g(rng), g(rng), g(rng)).normalized(); };
  int checked = 0, segments = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 site = direction();
    std::vector<Vec3> neighbours;
    for (int k = 0; k < 8; ++k) neighbours.push_back((site + 0.8 * direction()).normalized());
    SphericalCell cell;
    std::vector<Vec3> scratch;
    voronoi_cell(site, neighbours, nullptr, cell, scratch);
    if (cell.polygon.empty()) continue;
    const SphericalCap cap{(site + 0.5 * direction()).normalized(), std::uniform_real_distribution<double>(0.0, 0.95)(rng)};
    CappedPolygon part;
    clip_to_cap(cell.polygon, cap, part);
    segments += part.corners.size() == 2;
    SphericalPolygon fine;
    part.sampled(2e-4, fine);
    const double a = part.area();
    if (part.empty()) {
      EXPECT_EQ(a, 0.0);
      continue;
    }
    Vec3 inside = Vec3::Zero();
    for (const Vec3& v : fine.vertices) inside += v;
    EXPECT_NEAR(a, fine.area_around(inside.normalized()), 1e-7) << trial;
    EXPECT_LT((part.first_moment() - fine.first_moment()).norm(), 1e-7) << trial;
    EXPECT_LE(a, cell.polygon.area_around(site) + 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(segments, 0);  // a side dipping into the cap between two corners (whole and empty parts: the tests above and below)
}

Vec3 direction(double elevation, double azimuth) {
  return Vec3(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
}

// Corners exactly on the cap's circle: a triangle with one corner on it and the rest below has
// no part above; a diamond with its side corners on it keeps its upper half, bounded below by the
// circle between them (against the finely sampled boundary).
TEST(SphericalCap, CornersOnTheCircleLeaveAndReturnAlongIt) {
  const double e = 0.5;
  const SphericalCap cap{Vec3::UnitZ(), std::sin(e)};
  SphericalPolygon triangle{{direction(0.0, -0.1), direction(0.0, 0.1), direction(e, 0.0)}};
  ASSERT_GT(triangle.area_around(triangle.vertex_mean()), 0.0);  // counter-clockwise seen from outside
  CappedPolygon part;
  clip_to_cap(triangle, cap, part);
  EXPECT_NEAR(part.area(), 0.0, 1e-15);
  SphericalPolygon diamond{{direction(e - 0.2, 0.0), direction(e, 0.3), direction(e + 0.3, 0.0), direction(e, -0.3)}};
  ASSERT_GT(diamond.area_around(diamond.vertex_mean()), 0.0);
  clip_to_cap(diamond, cap, part);
  SphericalPolygon fine;
  part.sampled(1e-4, fine);
  EXPECT_GT(part.area(), 0.0);
  EXPECT_LT(part.area(), diamond.area_around(diamond.vertex_mean()));
  EXPECT_NEAR(part.area(), fine.area_around(fine.first_moment().normalized()), 1e-9);
  EXPECT_LT((part.first_moment() - fine.first_moment()).norm(), 1e-9);
}

// A cap centred on the hemisphere's rim: the rim cuts it in half, along one side between two
// corners when no corner of the hemisphere's polygon falls in the cap. Area π (1 − cos ρ); first
// moment ½ π sin² ρ ĉ (half the whole cap's, by the reflection in the rim's plane) plus
// ∫ z dA = ∫₀^ρ sin² t dt ∫₀^π sin φ dφ = ρ − sin ρ cos ρ along ẑ.
TEST(SphericalCap, ACapCutByOneSideIsTheSegmentBetweenTwoCorners) {
  for (const double rho : {0.05, 0.3, 1.2}) {
    const Vec3 c(std::cos(0.7), std::sin(0.7), 0.0);
    CappedPolygon part;
    clip_to_cap(SphericalPolygon::hemisphere(Vec3::UnitZ()), SphericalCap{c, std::cos(rho)}, part);
    if (rho < 0.5) {
      EXPECT_EQ(part.corners.size(), 2u) << rho;
    }
    EXPECT_FALSE(part.empty());
    EXPECT_NEAR(part.area(), kPi * (1 - std::cos(rho)), 1e-13) << rho;
    const Vec3 expected = 0.5 * kPi * std::pow(std::sin(rho), 2) * c + (rho - std::sin(rho) * std::cos(rho)) * Vec3::UnitZ();
    EXPECT_LT((part.first_moment() - expected).norm(), 1e-13) << rho;
  }
}

TEST(SphericalCap, AHeightOutsideZeroToOneIsRefused) {
  CappedPolygon part;
  EXPECT_THROW(clip_to_cap(SphericalPolygon::hemisphere(Vec3::UnitZ()), SphericalCap{Vec3::UnitZ(), 1.0}, part), std::invalid_argument);
  EXPECT_THROW(clip_to_cap(SphericalPolygon::hemisphere(Vec3::UnitZ()), SphericalCap{Vec3::UnitZ(), -0.1}, part), std::invalid_argument);
}

}  // namespace
}  // namespace voroswarm::geometry::sphere
