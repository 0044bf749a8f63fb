#include "voroswarm/coverage/sphere/hemisphere_step.hpp"

#include <cmath>

namespace voroswarm::coverage::sphere {
namespace {

using geometry::sphere::SphericalPolygon;

const SphericalPolygon& upper_hemisphere() {
  static const SphericalPolygon up = SphericalPolygon::hemisphere(Vec3::UnitZ());
  return up;
}

// Ĉ of a cell: under φ (eq. 5.6) while the cell holds mass, else its area centroid, so that
// drones where φ vanishes still spread out; the vertex mean (eq. 5.7) when asked for.
Vec3 cell_centroid(const HemisphereProblem& problem, const SphericalPolygon& cell, const Vec3& site, double& mass) {
  static const density::sphere::SphericalDensity uniform;
  const density::sphere::SphericalDensity& phi = problem.density ? *problem.density : uniform;
  const density::sphere::SphericalMoments m = density::sphere::cell_moments(cell, site, phi, problem.subdivisions);
  mass = m.mass;
  if (problem.method == CentroidMethod::vertex_mean) return cell.vertex_mean();
  if (std::isnormal(m.mass) && m.first.norm() > 0.0) return m.first.normalized();
  const Vec3 area_first = cell.first_moment();
  return area_first.norm() > 0.0 ? area_first.normalized() : site;
}

// The point of the rim nearest a direction below it (straight down: any, east).
Vec3 nearest_on_rim(const Vec3& u) {
  const Vec3 flat(u.x(), u.y(), 0.0);
  return flat.norm() > 0.0 ? flat.normalized() : Vec3::UnitX();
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
  out.has_cell = !ws.cell.polygon.empty();
  const Vec3 c = out.has_cell ? cell_centroid(problem, ws.cell.polygon, u, out.mass) : nearest_on_rim(u);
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
