#pragma once
// Coverage on a sphere around an object (thesis 5.2.3, Algorithm 2), in units of its radius:
// positions are unit directions, cells are spherical Voronoi cells within the domain (the upper
// hemisphere, say), H is eq. 5.4 with the chord distance, so that over a cell
//   ∫ φ ‖q − p‖² dS = 2 M − 2 p · F     (M = ∫ φ dS, F = ∫ φ q dS, ‖q‖ = ‖p‖ = 1),
// and the p on the sphere that minimises it is F / ‖F‖: Lloyd's step to the projected centroid
// (eqs. 5.5–5.6) never increases the cost. A radius R scales H by R⁴ and distances by R.
#include <optional>
#include <span>
#include <vector>

#include "voroswarm/density/sphere/spherical_density.hpp"
#include "voroswarm/geometry/sphere/spherical_cap.hpp"
#include "voroswarm/geometry/sphere/spherical_cell.hpp"

namespace voroswarm::coverage::sphere {

enum class CentroidMethod {
  exact,        ///< F / ‖F‖ under φ (eqs. 5.5–5.6; Gaussians by subdivision, eqs. 5.9–5.11)
  vertex_mean,  ///< the normalised mean of the cell's vertices (eq. 5.7), φ ignored
};

struct SphereCoverageProblem {
  const geometry::sphere::SphericalPolygon* domain = nullptr;  ///< nullptr: the whole sphere
  const density::sphere::SphericalDensity* density = nullptr;
  int subdivisions = 4;  ///< 4^s small triangles per fan triangle for a Gaussian
  CentroidMethod method = CentroidMethod::exact;
  /// When set, only the part of each cell within this cap counts (geometry/sphere/spherical_cap):
  /// the hemisphere above the elevation e is the cap about its pole of height sin e.
  std::optional<geometry::sphere::SphericalCap> cap = std::nullopt;
};

/// The team's cells, moments and projected centroids, and the observer's H (5.4) and E_CVT
/// (5.13–5.14) on the unit sphere.
struct SphereCoverage {
  std::vector<geometry::sphere::SphericalCell> cells;  ///< within the domain (not yet the cap)
  std::vector<density::sphere::SphericalMoments> moments;
  std::vector<Vec3> centroids;  ///< unit directions; the site itself for a cell without mass
  double H = 0.0;               ///< −Σ ∫ φ ‖q − p_i‖² dS [φ·R⁴ at R = 1]
  double cvt_error = 0.0;       ///< Σ ‖p_i − Ĉ_i‖ [R at R = 1]
};

/// Every site's cell (geometry::sphere::sweep_sphere_cells on the whole sphere, else
/// build_sphere_cells within the domain), its moments, centroid and the metrics.
void evaluate(std::span<const Vec3> sites, const SphereCoverageProblem& problem, SphereCoverage& out);

/// One Lloyd step: each site moved along its great circle towards its centroid by the fraction
/// `step` of the way (1: onto it).
std::vector<Vec3> lloyd_step(std::span<const Vec3> sites, const SphereCoverage& coverage, double step = 1.0);

}  // namespace voroswarm::coverage::sphere
