#include "voroswarm/coverage/sphere/sphere_coverage.hpp"

#include <cmath>
#include <numbers>

#include "voroswarm/geometry/sphere/sphere_team_cells.hpp"

namespace voroswarm::coverage::sphere {

void evaluate(std::span<const Vec3> sites, const SphereCoverageProblem& problem, SphereCoverage& out) {
  const std::size_t n = sites.size();
  out.moments.assign(n, {});
  out.centroids.resize(n);
  out.H = 0.0, out.cvt_error = 0.0;
  geometry::sphere::build_sphere_cells(sites, problem.domain, out.cells);
  for (std::size_t i = 0; i < n; ++i) {
    const geometry::sphere::SphericalCell& cell = out.cells[i];
    const density::sphere::SphericalMoments m =
        cell.whole_sphere ? density::sphere::SphericalMoments{4.0 * std::numbers::pi * problem.density->uniform_weight, Vec3::Zero()}
                          : density::sphere::cell_moments(cell.polygon, sites[i], *problem.density, problem.subdivisions);
    out.moments[i] = m;
    Vec3 c = sites[i];
    if (problem.method == CentroidMethod::vertex_mean && !cell.polygon.empty()) c = cell.polygon.vertex_mean();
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
