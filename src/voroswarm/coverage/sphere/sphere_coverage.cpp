#include "voroswarm/coverage/sphere/sphere_coverage.hpp"

#include <cmath>

#include "voroswarm/geometry/sphere/sphere_sweep.hpp"
#include "voroswarm/geometry/sphere/sphere_team_cells.hpp"

namespace voroswarm::coverage::sphere {
namespace {

// A lone site's cell, the whole sphere: its two hemispheres, about the site and its antipode.
density::sphere::SphericalMoments whole_sphere_moments(const Vec3& site, const SphereCoverageProblem& problem) {
  using geometry::sphere::SphericalPolygon;
  density::sphere::SphericalMoments m =
      density::sphere::cell_moments(SphericalPolygon::hemisphere(site), site, *problem.density, problem.subdivisions);
  const density::sphere::SphericalMoments other =
      density::sphere::cell_moments(SphericalPolygon::hemisphere(-site), -site, *problem.density, problem.subdivisions);
  m.mass += other.mass;
  m.first += other.first;
  return m;
}

// The moments of the part of a site's cell that counts (within the cap, if any), and for the
// vertex-mean method the normalised mean of that part's vertices (eq. 5.7; the site where it has
// none).
density::sphere::SphericalMoments cell_part_moments(const Vec3& site, const geometry::sphere::SphericalCell& cell,
                                                    const SphereCoverageProblem& problem, geometry::sphere::CappedPolygon& part,
                                                    Vec3& mean_vertex) {
  if (!problem.cap) {
    if (problem.method == CentroidMethod::vertex_mean && !cell.polygon.empty()) mean_vertex = cell.polygon.vertex_mean();
    return cell.whole_sphere ? whole_sphere_moments(site, problem)
                             : density::sphere::cell_moments(cell.polygon, site, *problem.density, problem.subdivisions);
  }
  if (cell.whole_sphere) {  // a lone site: the part of the sphere within the cap is the cap
    part = geometry::sphere::CappedPolygon{*problem.cap, {}, {}, true};
  } else {
    geometry::sphere::clip_to_cap(cell.polygon, *problem.cap, part);
  }
  if (problem.method == CentroidMethod::vertex_mean && !part.empty()) mean_vertex = part.vertex_mean();
  return density::sphere::capped_moments(part, *problem.density, problem.subdivisions);
}

}  // namespace

void evaluate(std::span<const Vec3> sites, const SphereCoverageProblem& problem, SphereCoverage& out) {
  const std::size_t n = sites.size();
  out.moments.assign(n, {});
  out.centroids.resize(n);
  out.H = 0.0, out.cvt_error = 0.0;
  // The whole sphere's diagram by the sweep; within a domain, each cell clipped from it.
  if (problem.domain == nullptr) geometry::sphere::sweep_sphere_cells(sites, out.cells);
  else geometry::sphere::build_sphere_cells(sites, problem.domain, out.cells);
  geometry::sphere::CappedPolygon part;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 mean_vertex = sites[i];
    const density::sphere::SphericalMoments m = cell_part_moments(sites[i], out.cells[i], problem, part, mean_vertex);
    out.moments[i] = m;
    Vec3 c = sites[i];
    if (problem.method == CentroidMethod::vertex_mean) c = mean_vertex;
    if (problem.method == CentroidMethod::exact && m.first.norm() > 0.0) c = m.first.normalized();
    out.centroids[i] = c;
    out.H -= 2.0 * m.mass - 2.0 * sites[i].dot(m.first);
    out.cvt_error += (sites[i] - c).norm();
  }
}

std::vector<Vec3> lloyd_step(std::span<const Vec3> sites, const SphereCoverage& coverage, double step) {
  std::vector<Vec3> out(sites.begin(), sites.end());
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const Vec3& p = sites[i];
    const Vec3& c = coverage.centroids[i];
    const double angle = geometry::sphere::geodesic_distance(p, c);
    const Vec3 towards = c - p.dot(c) * p;  // tangent at p, towards c
    if (!(angle > 0.0) || !(towards.norm() > 0.0)) continue;
    const double turn = step * angle;
    out[i] = (std::cos(turn) * p + std::sin(turn) * towards.normalized()).normalized();
  }
  return out;
}

}  // namespace voroswarm::coverage::sphere
