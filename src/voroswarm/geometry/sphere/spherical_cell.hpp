#pragma once
// One site's Voronoi cell on the unit sphere from the sites it knows (thesis 5.2.2, the
// decentralized path): the points closer to the site than to any neighbour, by geodesic distance,
// are those with x · (p − q) >= 0 for every neighbour q, so the cell is the domain (or the whole
// sphere) clipped by the great circles that bisect p and each q.
#include <span>
#include <vector>

#include "voroswarm/geometry/sphere/spherical_polygon.hpp"

namespace voroswarm::geometry::sphere {

struct SphericalCell {
  Vec3 site = Vec3::UnitZ();  ///< the cell's own site, a unit vector inside the cell
  SphericalPolygon polygon;   ///< the cell; empty when the site lies outside the domain
  /// No domain and no neighbour apart from the site: the cell is the whole sphere (polygon empty).
  bool whole_sphere = false;

  /// Area [sr] (4π for the whole sphere).
  double area() const;
};

/// A neighbour closer to the site than this (chord) has no bisector: it bounds nothing.
inline constexpr double kCoincidentChord = 1e-15;

/// The cell of `site` among `neighbours` (unit vectors), within `domain` when given (a convex
/// spherical polygon: the hemisphere above a minimum elevation of 0, for instance). A neighbour
/// at the site itself (kCoincidentChord) is passed over.
void voronoi_cell(const Vec3& site, std::span<const Vec3> neighbours, const SphericalPolygon* domain, SphericalCell& cell,
                  std::vector<Vec3>& scratch);

}  // namespace voroswarm::geometry::sphere
