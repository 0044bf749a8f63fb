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

}  // namespace voroswarm::coverage::sphere
