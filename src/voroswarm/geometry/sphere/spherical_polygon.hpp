#pragma once
// Convex polygons on the unit sphere with great-circle edges (thesis 5.2): the cells of drones
// on a sphere around an object, in units of its radius. Vertices are unit vectors, counter-
// clockwise seen from outside the sphere, each edge the shorter great-circle arc between two
// consecutive vertices; a polygon lies within a closed hemisphere.
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::geometry::sphere {

/// Great-circle distance between unit vectors [rad], atan2(|a × b|, a · b): full precision for
/// points close together and nearly antipodal alike (acos(a · b) loses half the digits near 0).
double geodesic_distance(const Vec3& a, const Vec3& b);

/// Signed area of the spherical triangle abc on the unit sphere [sr], positive counter-clockwise
/// seen from outside: Van Oosterom & Strackee's tan(E/2) = a·(b × c) / (1 + a·b + b·c + c·a),
/// the triple product taken on the differences b − a, c − a. Backward stable: the exact area of
/// the triangle with its vertices moved by a few ulps, so a tiny triangle keeps its relative
/// digits and a needle an error of order ε L² (the acos-based L'Huilier form loses them all).
double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c);

/// ∫ x dA over the convex polygon with these vertices (SphericalPolygon::first_moment).
Vec3 polygon_first_moment(std::span<const Vec3> vertices);
/// The normalised mean of these vertices (SphericalPolygon::vertex_mean); zero if they sum to it.
Vec3 polygon_vertex_mean(std::span<const Vec3> vertices);

struct SphericalPolygon {
  std::vector<Vec3> vertices;  ///< unit vectors, counter-clockwise seen from outside

  bool empty() const { return vertices.size() < 3; }

  /// The closed hemisphere {x : x · pole >= 0}, as four points 90° apart on its rim.
  static SphericalPolygon hemisphere(const Vec3& pole);

  /// Area [sr] as the fan of triangles from a point inside (or on) the polygon, the site of a
  /// cell for one, or from fan_centre(inside) where that point would not do. Exact to rounding
  /// for any size, the hemisphere included.
  double area_around(const Vec3& inside) const;

  /// A point to fan the polygon from: `inside` itself unless a vertex lies more than 120° from it
  /// (a cell reaching to its site's antipode, where the fan's triangles degenerate), else the
  /// direction of the area centroid, which a convex polygon within a hemisphere contains.
  Vec3 fan_centre(const Vec3& inside) const;

  /// ∫ x dA over the polygon: ½ Σ θ_k n̂_k over its edges, θ_k the edge's arc and n̂_k the unit
  /// normal of its great circle (the divergence theorem on the sphere). Its direction is the
  /// exact area centroid projected to the sphere (eq. 5.6); its length ∈ [0, area].
  Vec3 first_moment() const;

  /// The normalised mean of the vertices: the thesis' approximation of the centroid (eq. 5.7).
  Vec3 vertex_mean() const;
};

/// Keeps the part {x : normal · x >= 0} of the polygon (Sutherland–Hodgman on great circles).
/// Vertices within `tolerance` of the plane count as on it; consecutive vertices closer than 100
/// times that are merged, so co-circular sites give no slivers. `scratch` is reused between calls.
void clip(SphericalPolygon& polygon, const Vec3& normal, std::vector<Vec3>& scratch, double tolerance = 1e-14);

/// Drops the vertices that lie on the great circle of their two neighbours where those are less
/// than 120° apart (the middles clip() puts on long edges, once the edge is short enough to be
/// the shorter arc without them).
void drop_straight_vertices(SphericalPolygon& polygon, double tolerance = 1e-13);

}  // namespace voroswarm::geometry::sphere
