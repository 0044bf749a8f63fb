#include "voroswarm/geometry/sphere/spherical_polygon.hpp"

#include <cmath>
#include <numbers>

namespace voroswarm::geometry::sphere {

double geodesic_distance(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double triple = a.dot((b - a).cross(c - a));
  return 2.0 * std::atan2(triple, 1.0 + a.dot(b) + b.dot(c) + c.dot(a));
}

SphericalPolygon SphericalPolygon::hemisphere(const Vec3& pole) {
  const Vec3 z = pole.normalized();
  // Any unit vector orthogonal to the pole, then the rim counter-clockwise about it.
  const Vec3 helper = std::abs(z.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 x = z.cross(helper).normalized(), y = z.cross(x);
  return SphericalPolygon{{x, y, -x, -y}};
}

double SphericalPolygon::area_around(const Vec3& inside) const {
  const Vec3 centre = fan_centre(inside);
  double area = 0.0;
  for (std::size_t k = 0; k < vertices.size(); ++k)
    area += triangle_area(centre, vertices[k], vertices[k + 1 == vertices.size() ? 0 : k + 1]);
  return area;
}

Vec3 SphericalPolygon::fan_centre(const Vec3& inside) const {
  for (const Vec3& v : vertices)
    if (v.dot(inside) < -0.5) return first_moment().normalized();
  return inside;
}

Vec3 SphericalPolygon::first_moment() const { return polygon_first_moment(vertices); }

Vec3 polygon_first_moment(std::span<const Vec3> vertices) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    const Vec3& a = vertices[k];
    const Vec3& b = vertices[k + 1 == vertices.size() ? 0 : k + 1];
    const Vec3 normal = a.cross(b);
    const double length = normal.norm();
    if (length > 0.0) sum += std::atan2(length, a.dot(b)) / length * normal;
  }
  return 0.5 * sum;
}

Vec3 SphericalPolygon::vertex_mean() const { return polygon_vertex_mean(vertices); }

Vec3 polygon_vertex_mean(std::span<const Vec3> vertices) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& v : vertices) sum += v;
  return sum.norm() > 0.0 ? Vec3(sum.normalized()) : sum;
}

void clip(SphericalPolygon& polygon, const Vec3& normal, std::vector<Vec3>& scratch, double tolerance) {
  std::vector<Vec3>& in = polygon.vertices;
  const std::size_t n = in.size();
  if (n == 0) return;
  const Vec3 unit = normal.normalized();
  scratch.clear();
  // The new edge, from where the boundary left the kept side to where it came back, runs along
  // the clipping circle counter-clockwise about `unit`. Two great circles meet in antipodal
  // points, so it may span up to π: a point at its middle keeps every edge the shorter arc.
  auto bridge = [&](const Vec3& from, const Vec3& to) {
    // A convex polygon within a hemisphere meets a great circle in at most a half circle, so the
    // angle lies in [0, π]: a negative one is a rounding of π or else, with `from` and `to` a
    // rounding out of order (many planes through one point), of 0.
    double angle = std::atan2(unit.dot(from.cross(to)), from.dot(to));
    if (angle < 0.0) angle = angle < 1e-6 - std::numbers::pi ? angle + 2.0 * std::numbers::pi : 0.0;
    if (angle >= 0.5 * std::numbers::pi)
      scratch.push_back((std::cos(0.5 * angle) * from + std::sin(0.5 * angle) * unit.cross(from)).normalized());
  };
  bool left = false;  // the boundary went outside after the last point kept
  // Points closer than 100 tolerances are one: a vertex just inside the plane and the crossing
  // next to it, or the many roundings of one point that bisectors through it give (co-circular
  // sites), would otherwise leave spikes of edges without a direction.
  const double merge_sq = 1e4 * tolerance * tolerance;
  auto keep = [&](const Vec3& v) {
    // One with the last point kept: where the boundary left, it comes back (it touched the
    // plane), and nothing is to be bridged.
    if (!scratch.empty() && (v - scratch.back()).squaredNorm() <= merge_sq) return void(left = false);
    if (left && !scratch.empty()) bridge(scratch.back(), v);
    left = false;
    scratch.push_back(v);
  };
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 &a = in[k], &b = in[k + 1 == n ? 0 : k + 1];
    const double da = unit.dot(a), db = unit.dot(b);
    if (da >= -tolerance) keep(a);
    // The edge crosses the plane strictly: |da| b + |db| a is on it, between a and b.
    if ((da > tolerance && db < -tolerance) || (da < -tolerance && db > tolerance)) keep((std::abs(da) * b + std::abs(db) * a).normalized());
    if (db < -tolerance && da >= -tolerance) left = true;
  }
  while (scratch.size() > 1 && (scratch.front() - scratch.back()).squaredNorm() <= merge_sq) scratch.pop_back();
  if (left && scratch.size() > 1) bridge(scratch.back(), scratch.front());
  in.swap(scratch);
  if (in.size() < 3) in.clear();
}

void drop_straight_vertices(SphericalPolygon& polygon, double tolerance) {
  std::vector<Vec3>& v = polygon.vertices;
  for (std::size_t k = 0; v.size() > 3 && k < v.size();) {
    const Vec3& before = v[k == 0 ? v.size() - 1 : k - 1];
    const Vec3& after = v[k + 1 == v.size() ? 0 : k + 1];
    if (before.dot(after) > -0.5 && std::abs(before.cross(after).normalized().dot(v[k])) < tolerance)
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(k));
    else
      ++k;
  }
}

}  // namespace voroswarm::geometry::sphere
