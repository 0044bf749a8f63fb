#pragma once
// The part of a convex spherical polygon within a cap {x : x · pole >= h} of angular radius
// ρ = acos h <= 90° (thesis 5.2: the hemisphere above a minimum elevation e, h = sin e): its
// boundary runs along the polygon's great circles and, between where it leaves and re-enters
// the cap, along the cap's circle. Its area and first moment are exact: the polygon of its
// corners (each arc of the circle replaced by the great-circle chord, inside the cap since a cap
// of ρ <= 90° is geodesically convex) plus, per arc, the circular segment between chord and arc.
#include <cstdint>
#include <vector>

#include "voroswarm/geometry/sphere/spherical_polygon.hpp"

namespace voroswarm::geometry::sphere {

struct SphericalCap {
  Vec3 pole = Vec3::UnitZ();  ///< its centre, a unit vector
  double height = 0.0;        ///< h = cos ρ, in [0, 1): the plane x · pole = h bounds it
};

struct CappedPolygon {
  SphericalCap cap;
  /// The corners, counter-clockwise seen from outside; the side from corner k to corner k + 1
  /// runs along the cap's circle (counter-clockwise about its pole) where along_cap[k] is set,
  /// along a great circle otherwise.
  std::vector<Vec3> corners;
  std::vector<std::uint8_t> along_cap;
  bool whole_cap = false;  ///< the cap lies within the polygon: the part is the cap itself

  /// No area: not the whole cap, and fewer than three corners, or two joined by great circles
  /// only (two corners and an arc of the circle bound the segment a side cuts off the cap).
  bool empty() const {
    return !whole_cap && (corners.size() < 2 || (corners.size() == 2 && !along_cap[0] && !along_cap[1]));
  }
  /// Area [sr], exact to rounding.
  double area() const;
  /// ∫ x dA = ½ ∮ x × dx over the boundary: ½ θ n̂ along a great circle, and along the cap's
  /// circle, from x(0) to x(φ) with x(φ) = h c + sin ρ (cos φ e₁ + sin φ e₂),
  /// ½ sin ρ (sin ρ φ c − h (sin φ e₁ + (1 − cos φ) e₂)).
  Vec3 first_moment() const;
  /// The normalised mean of the corners (eq. 5.7), the pole for the whole cap.
  Vec3 vertex_mean() const;
  /// The boundary as a polygon, each arc of the circle by points at most max_step_rad apart in
  /// angle about the pole (for integrating a density by the fan of triangles, eqs. 5.9–5.11).
  void sampled(double max_step_rad, SphericalPolygon& out) const;
};

/// The part of `polygon` within `cap`. Throws std::invalid_argument unless 0 <= h < 1.
void clip_to_cap(const SphericalPolygon& polygon, const SphericalCap& cap, CappedPolygon& out);

}  // namespace voroswarm::geometry::sphere
