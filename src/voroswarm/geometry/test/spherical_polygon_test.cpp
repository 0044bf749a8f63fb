#include "voroswarm/geometry/sphere/spherical_polygon.hpp"

#include <gtest/gtest.h>

#include <array>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "voroswarm/geometry/sphere/spherical_cell.hpp"

namespace voroswarm::geometry::sphere {
namespace {

using Big = boost::multiprecision::cpp_bin_float_50;

// The reference: L'Huilier's theorem in 50 digits, the sides from 2 asin(|a − b| / 2), on the
// vertices as given, projected onto the sphere: tan²(E/4) = tan(s/2) tan((s−a)/2) ...
double lhuilier_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  // The vertices projected onto the sphere in 50 digits (as doubles they are unit to 1e-16 only).
  auto unit = [](const Vec3& p) {
    const Big r = sqrt(Big(p[0]) * p[0] + Big(p[1]) * p[1] + Big(p[2]) * p[2]);
    return std::array<Big, 3>{Big(p[0]) / r, Big(p[1]) / r, Big(p[2]) / r};
  };
  auto side = [&](const Vec3& p, const Vec3& q) {
    const std::array<Big, 3> u = unit(p), v = unit(q);
    Big d2 = 0;
    for (int i = 0; i < 3; ++i) d2 += (u[i] - v[i]) * (u[i] - v[i]);
    return 2 * asin(sqrt(d2) / 2);
  };
  const Big x = side(b, c), y = side(c, a), z = side(a, b), s = (x + y + z) / 2;
  const Big t = tan(s / 2) * tan((s - x) / 2) * tan((s - y) / 2) * tan((s - z) / 2);
  return static_cast<double>(4 * atan(sqrt(t)));
}

Vec3 on_sphere(double lon, double lat) { return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)}; }

// Tiny (sides down to 1e-7 rad: 1e-15 sr) and needle-shaped (height down to 1e-9 of the base,
// and no less than 1e-12 rad) triangles against the 50-digit reference: well-shaped ones to
// 1e-13 relative at any size, needles to their conditioning.
TEST(SphericalPolygon, TriangleAreasKeepTheirDigitsWhenTinyOrThin) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;  // relative, over the well-shaped triangles
  for (int trial = 0; trial < 300; ++trial) {
    // a and b on a great circle through a, heading e1; c off it to the left by thin × size.
    const Vec3 a = on_sphere(3.0 * u(rng), 1.4 * u(rng));
    const Vec3 e1 = a.cross(Vec3(u(rng), u(rng), u(rng))).normalized(), e2 = a.cross(e1);
    const double size = std::pow(10.0, -1.0 - 6.0 * std::abs(u(rng)));  // 1e-1 ... 1e-7 rad
    // Heights down to 1e-12 rad: below that c is a rounding of a point on the arc a b.
    const double thin = trial % 2 ? 1.0 : std::max(1e-12 / size, std::pow(10.0, -1.0 - 8.0 * std::abs(u(rng))));
    const Vec3 b = (a + size * e1).normalized(), c = (a + 0.5 * size * e1 + thin * size * e2).normalized();
    const double reference = lhuilier_area(a, b, c);
    ASSERT_GT(reference, 0.0);
    // Backward stable: the exact area of the triangle with each vertex moved by a few ulps, an
    // error of order ε L² for the longest side L, however thin the triangle.
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const double error = std::abs(triangle_area(a, b, c) - reference);
    EXPECT_LT(error, 1e-12 * reference + 1e-15 * longest * longest) << trial;
    if (thin == 1.0) worst = std::max(worst, error / reference);
    EXPECT_NEAR(triangle_area(a, c, b), -triangle_area(a, b, c), 1e-15 * reference);  // clockwise: negative
  }
  EXPECT_LT(worst, 1e-13);
}

// The octant x, y, z >= 0 is π/2 sr; ∫ x dA over it is (π/4)(1, 1, 1).
TEST(SphericalPolygon, TheOctantsAreaAndMomentAreTheClosedForms) {
  const SphericalPolygon octant{{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}};
  EXPECT_NEAR(triangle_area(Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(octant.area_around(Vec3(1, 1, 1).normalized()), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR((octant.first_moment() - std::numbers::pi / 4 * Vec3(1, 1, 1)).norm(), 0.0, 1e-15);
}

// The upper hemisphere: 2π sr, ∫ x dA = π ẑ; geodesic distances at full precision near 0 and π.
TEST(SphericalPolygon, TheHemisphereAndGeodesicDistances) {
  const SphericalPolygon up = SphericalPolygon::hemisphere(Vec3::UnitZ());
  EXPECT_NEAR(up.area_around(Vec3::UnitZ()), 2 * std::numbers::pi, 1e-14);
  EXPECT_NEAR((up.first_moment() - std::numbers::pi * Vec3::UnitZ()).norm(), 0.0, 1e-14);
  EXPECT_NEAR(geodesic_distance(on_sphere(0, 0), on_sphere(1e-9, 0)), 1e-9, 1e-24);
  EXPECT_NEAR(geodesic_distance(on_sphere(0, 0), on_sphere(std::numbers::pi - 1e-9, 0)), std::numbers::pi - 1e-9, 1e-15);
}

// Random sites on the upper hemisphere: their cells, each clipped from the hemisphere by the
// bisectors of all the others, tile it — areas summing to 2π and first moments to π ẑ — and a
// random point of the hemisphere lies in the cell of its nearest site (brute force).
TEST(SphericalCell, CellsOfTheHemisphereTileIt) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random_up = [&] {
    Vec3 v;
    do v = Vec3(u(rng), u(rng), std::abs(u(rng))); while (v.norm() > 1.0 || v.norm() < 0.1);
    return Vec3(v.normalized());
  };
  const SphericalPolygon up = SphericalPolygon::hemisphere(Vec3::UnitZ());
  for (const int n : {1, 2, 3, 7, 40, 300}) {
    std::vector<Vec3> sites(static_cast<std::size_t>(n));
    for (Vec3& s : sites) s = random_up();
    double area = 0.0;
    Vec3 moment = Vec3::Zero();
    std::vector<Vec3> others, scratch;
    std::vector<SphericalCell> cells(sites.size());
    for (std::size_t i = 0; i < sites.size(); ++i) {
      others.clear();
      for (std::size_t j = 0; j < sites.size(); ++j)
        if (j != i) others.push_back(sites[j]);
      voronoi_cell(sites[i], others, &up, cells[i], scratch);
      area += cells[i].area();
      moment += cells[i].polygon.first_moment();
    }
    EXPECT_NEAR(area, 2 * std::numbers::pi, 1e-12) << n;
    EXPECT_NEAR((moment - std::numbers::pi * Vec3::UnitZ()).norm(), 0.0, 1e-12) << n;
    for (int probe = 0; probe < 200; ++probe) {
      const Vec3 x = random_up();
      std::size_t nearest = 0;
      for (std::size_t i = 1; i < sites.size(); ++i)
        if (geodesic_distance(x, sites[i]) < geodesic_distance(x, sites[nearest])) nearest = i;
      const std::vector<Vec3>& v = cells[nearest].polygon.vertices;
      for (std::size_t k = 0; k < v.size(); ++k)  // inside every edge's great circle
        EXPECT_GE(v[k].cross(v[(k + 1) % v.size()]).dot(x), -1e-12) << n << " probe " << probe;
    }
  }
}

}  // namespace
}  // namespace voroswarm::geometry::sphere
