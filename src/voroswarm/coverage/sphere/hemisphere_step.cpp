#include "voroswarm/coverage/sphere/hemisphere_step.hpp"

#include <cmath>
#include <numbers>

namespace voroswarm::coverage::sphere {
namespace {

using geometry::sphere::SphericalPolygon;

const SphericalPolygon& upper_hemisphere() {
  static const SphericalPolygon up = SphericalPolygon::hemisphere(Vec3::UnitZ());
  return up;
}

// Ĉ of the drone's part of the hemisphere, from its moments: under φ (eq. 5.6) while it holds
// mass, else its area centroid, so that drones where φ vanishes still spread out; the vertex mean
// (eq. 5.7) when asked for.
Vec3 centroid(const HemisphereProblem& problem, const density::sphere::SphericalMoments& m, const Vec3& area_first, const Vec3& vertex_mean,
              const Vec3& site) {
  if (problem.method == CentroidMethod::vertex_mean) return vertex_mean;
  if (std::isnormal(m.mass) && m.first.norm() > 0.0) return m.first.normalized();
  return area_first.norm() > 0.0 ? area_first.normalized() : site;
}

// The part of the drone's cell that counts (above the minimum elevation, or within its sensing
// cap), its centroid and mass; false when it is empty.
bool part_centroid(const HemisphereProblem& problem, const Vec3& u, HemisphereWorkspace& ws, Vec3& c, double& mass) {
  static const density::sphere::SphericalDensity uniform;
  const density::sphere::SphericalDensity& phi = problem.density ? *problem.density : uniform;
  const bool sensing_cap = problem.sensing_angle_rad < 0.5 * std::numbers::pi;
  if (!(problem.min_elevation_rad > 0.0) && !sensing_cap) {
    if (ws.cell.polygon.empty()) return false;
    const density::sphere::SphericalMoments m = density::sphere::cell_moments(ws.cell.polygon, u, phi, problem.subdivisions);
    mass = m.mass;
    c = centroid(problem, m, ws.cell.polygon.first_moment(), ws.cell.polygon.vertex_mean(), u);
    return true;
  }
  if (ws.cell.polygon.empty()) return false;
  const geometry::sphere::SphericalCap cap = sensing_cap ? geometry::sphere::SphericalCap{u, std::cos(problem.sensing_angle_rad)}
                                                         : geometry::sphere::SphericalCap{Vec3::UnitZ(), std::sin(problem.min_elevation_rad)};
  geometry::sphere::clip_to_cap(ws.cell.polygon, cap, ws.part);
  if (ws.part.empty()) return false;
  const density::sphere::SphericalMoments m = density::sphere::capped_moments(ws.part, phi, problem.subdivisions);
  mass = m.mass;
  c = centroid(problem, m, ws.part.first_moment(), ws.part.vertex_mean(), u);
  return true;
}

// The point of the lowest parallel (elevation e) nearest a direction below it (straight down: any, east).
Vec3 nearest_on_rim(const Vec3& u, double e) {
  const Vec3 flat(u.x(), u.y(), 0.0);
  const Vec3 out = flat.norm() > 0.0 ? Vec3(flat.normalized()) : Vec3::UnitX();
  return (std::cos(e) * out + std::sin(e) * Vec3::UnitZ()).normalized();
}

}  // namespace

Vec3 direction_from_centre(const Vec3& p_W, const Vec3& centre_W) {
  const Vec3 d = p_W - centre_W;
  const double r = d.norm();
  return r > 0.0 && std::isfinite(r) ? Vec3(d / r) : Vec3::UnitZ();
}

HemisphereCommand hemisphere_step(const HemisphereProblem& problem, const Vec3& p_W, std::span<const Vec3> neighbours_W,
                                  HemisphereWorkspace& ws) {
  const Vec3 u = direction_from_centre(p_W, problem.centre_W);
  ws.directions.clear();
  for (const Vec3& q : neighbours_W) ws.directions.push_back(direction_from_centre(q, problem.centre_W));
  geometry::sphere::voronoi_cell(u, ws.directions, &upper_hemisphere(), ws.cell, ws.scratch);

  HemisphereCommand out;
  Vec3 c;
  out.has_cell = part_centroid(problem, u, ws, c, out.mass);
  if (!out.has_cell) c = nearest_on_rim(u, problem.min_elevation_rad);
  out.target_W = problem.centre_W + problem.radius_m * c;

  // Along the great circle from û to Ĉ by the geodesic R θ, and along û onto the sphere.
  const Vec3 towards = c - u.dot(c) * u;
  const double theta = geometry::sphere::geodesic_distance(u, c);
  Vec3 v = (problem.radius_m - (p_W - problem.centre_W).norm()) * u;
  if (towards.norm() > 0.0) v += problem.radius_m * theta * towards.normalized();
  v *= problem.gain_per_s;
  const double speed = v.norm();
  if (speed > problem.max_speed_m_s) v *= problem.max_speed_m_s / speed;
  out.velocity_W = v;
  return out;
}

}  // namespace voroswarm::coverage::sphere
