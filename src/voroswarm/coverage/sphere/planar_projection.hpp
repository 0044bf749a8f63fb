#pragma once
// The planar-projection baseline of thesis 5.3.3.3: the hemisphere mapped to the plane by the
// equirectangular map around a reference (φ₀, λ₀), ȳ = (φ − φ₀), x̄ = (λ − λ₀) cos φ₀ (eq. 5.15,
// unit radius), planar Voronoi cells there, their area centroids mapped back (eq. 5.16). Neither
// conformal nor equal-area: a map area element is the sphere's times cos φ₀ / cos φ, so cells far
// from the reference parallel are weighted wrongly, and the map is cut at the meridian opposite λ₀.
#include <span>
#include <vector>

#include "voroswarm/density/sphere/spherical_density.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"
#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::coverage::sphere {

struct EquirectangularMap {
  double lat0_rad = 0.0;  ///< φ₀, the reference parallel [rad]
  double lon0_rad = 0.0;  ///< λ₀, the reference meridian [rad]

  Vec2 to_plane(const Vec3& q) const;    ///< eq. 5.15 for a unit vector
  Vec3 to_sphere(const Vec2& x) const;   ///< eq. 5.16
  /// The upper hemisphere's image, φ ∈ [0, π/2], λ ∈ [λ₀ − π, λ₀ + π]: a rectangle.
  geometry::ConvexPolygon upper_hemisphere() const;
  /// Area of a map element over the area of the sphere's element it maps from, at latitude φ.
  double area_distortion(double lat_rad) const;
};

/// One Lloyd step in the map: the sites' planar Voronoi cells within the hemisphere's image,
/// each moved onto its cell's area centroid, mapped back to the sphere.
std::vector<Vec3> projected_lloyd_step(std::span<const Vec3> sites, const EquirectangularMap& map);

/// The same under a density: each cell's centroid of φ carried to the map, φ(map⁻¹(x)), weighted
/// as a planner that takes the map for the plane weights it (no area element): by a fan of
/// triangles from the cell's first vertex, 4^subdivisions sub-triangles each and the edge-midpoint
/// rule on each (exact for quadratics). A density without Gaussians gives the area centroids of
/// the step above, bit for bit.
std::vector<Vec3> projected_lloyd_step(std::span<const Vec3> sites, const EquirectangularMap& map,
                                       const density::sphere::SphericalDensity& density, int subdivisions);

}  // namespace voroswarm::coverage::sphere
