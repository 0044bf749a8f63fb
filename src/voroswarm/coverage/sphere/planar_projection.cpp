#include "voroswarm/coverage/sphere/planar_projection.hpp"

#include <cmath>
#include <numbers>

#include "voroswarm/density/moments.hpp"
#include "voroswarm/geometry/team_cells.hpp"

namespace voroswarm::coverage::sphere {
namespace {

constexpr double kPi = std::numbers::pi;

// λ − λ₀ in (−π, π].
double longitude_offset(double lon, double lon0) {
  double d = std::remainder(lon - lon0, 2.0 * kPi);
  if (d <= -kPi) d += 2.0 * kPi;
  return d;
}

// ∫ f and ∫ f x over the triangle abc of the map, with f(x) = φ(map⁻¹(x)): N² = 4^s sub-triangles,
// the edge-midpoint rule on each.
void add_triangle(const Vec2& a, const Vec2& b, const Vec2& c, int subdivisions, const EquirectangularMap& map,
                  const density::sphere::SphericalDensity& phi, double& mass, Vec2& first) {
  const int n = 1 << subdivisions;
  const Vec2 u = (b - a) / n, v = (c - a) / n;
  const double w = std::abs(cross(b - a, c - a)) / (6.0 * n * n);  // a sub-triangle's area over 3
  auto add = [&](const Vec2& p, const Vec2& q, const Vec2& r) {
    for (const Vec2& m : {Vec2(0.5 * (p + q)), Vec2(0.5 * (q + r)), Vec2(0.5 * (r + p))}) {
      const double f = w * phi.at(map.to_sphere(m));
      mass += f, first += f * m;
    }
  };
  for (int i = 0; i < n; ++i)
    for (int j = 0; i + j < n; ++j) {
      const Vec2 p = a + i * u + j * v;
      add(p, p + u, p + v);                               // pointing like abc
      if (i + j + 1 < n) add(p + u, p + u + v, p + v);   // the one between, pointing the other way
    }
}

}  // namespace

Vec2 EquirectangularMap::to_plane(const Vec3& q) const {
  const double lat = std::atan2(q.z(), q.head<2>().norm()), lon = std::atan2(q.y(), q.x());
  return {longitude_offset(lon, lon0_rad) * std::cos(lat0_rad), lat - lat0_rad};
}

Vec3 EquirectangularMap::to_sphere(const Vec2& x) const {
  const double lat = lat0_rad + x.y(), lon = lon0_rad + x.x() / std::cos(lat0_rad);
  return {std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
}

geometry::ConvexPolygon EquirectangularMap::upper_hemisphere() const {
  const double half_width = kPi * std::cos(lat0_rad);
  return geometry::ConvexPolygon::rectangle(-half_width, -lat0_rad, half_width, 0.5 * kPi - lat0_rad);
}

double EquirectangularMap::area_distortion(double lat_rad) const { return std::cos(lat0_rad) / std::cos(lat_rad); }

std::vector<Vec3> projected_lloyd_step(std::span<const Vec3> sites, const EquirectangularMap& map) {
  std::vector<Vec2> planar;
  for (const Vec3& p : sites) planar.push_back(map.to_plane(p));
  std::vector<geometry::Cell> cells;
  geometry::build_team_cells(map.upper_hemisphere(), planar, geometry::kUnlimitedRange, cells);
  std::vector<Vec3> out(sites.begin(), sites.end());
  for (std::size_t i = 0; i < sites.size(); ++i)
    if (cells[i].vertices_W.size() >= 3) out[i] = map.to_sphere(density::uniform_moments(cells[i]).centroid_W());
  return out;
}

std::vector<Vec3> projected_lloyd_step(std::span<const Vec3> sites, const EquirectangularMap& map,
                                       const density::sphere::SphericalDensity& density, int subdivisions) {
  if (density.gaussians.empty()) return projected_lloyd_step(sites, map);
  std::vector<Vec2> planar;
  for (const Vec3& p : sites) planar.push_back(map.to_plane(p));
  std::vector<geometry::Cell> cells;
  geometry::build_team_cells(map.upper_hemisphere(), planar, geometry::kUnlimitedRange, cells);
  std::vector<Vec3> out(sites.begin(), sites.end());
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const std::vector<Vec2>& v = cells[i].vertices_W;
    double mass = 0.0;
    Vec2 first = Vec2::Zero();
    for (std::size_t k = 1; k + 1 < v.size(); ++k) add_triangle(v[0], v[k], v[k + 1], subdivisions, map, density, mass, first);
    if (mass > 0.0 && std::isfinite(mass)) out[i] = map.to_sphere(first / mass);  // no mass: the site stays
  }
  return out;
}

}  // namespace voroswarm::coverage::sphere
