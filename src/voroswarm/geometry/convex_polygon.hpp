#pragma once
// The coverage domain Q (thesis 2.1.1): a convex polygon, stored counter-clockwise.
#include <limits>
#include <span>
#include <vector>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::geometry {

class ConvexPolygon {
 public:
  /// Validates and normalises: drops repeated and collinear vertices, reorders clockwise input to
  /// counter-clockwise. Throws std::invalid_argument naming the offending vertex when fewer than
  /// three distinct vertices remain, a coordinate is not finite, or the polygon is not simple and
  /// convex.
  static ConvexPolygon from_vertices(std::span<const Vec2> vertices_W);

  /// Axis-aligned rectangle [x0, x1] x [y0, y1].
  static ConvexPolygon rectangle(double x0, double y0, double x1, double y1);

  const std::vector<Vec2>& vertices() const { return vertices_W_; }
  std::size_t size() const { return vertices_W_.size(); }
  const Vec2& vertex(std::size_t k) const { return vertices_W_[k]; }
  const Vec2& next_vertex(std::size_t k) const { return vertices_W_[(k + 1) % size()]; }

  double area() const { return area_m2_; }
  /// The centroid of the area [m].
  Vec2 centroid() const;
  /// Largest distance between a vertex and the centroid of the vertices [m]; sets tolerances.
  double extent() const { return extent_m_; }
  /// Corners of the axis-aligned bounding box [m].
  const Vec2& box_lo() const { return box_lo_W_; }
  const Vec2& box_hi() const { return box_hi_W_; }
  /// Squared length of the shortest edge [m²].
  double shortest_edge_sq() const { return shortest_edge_sq_m2_; }

  /// Inside: distance from q to the boundary [m]. Outside: negative, minus the largest distance to
  /// the line of an edge that q lies beyond (a lower bound on the Euclidean distance).
  double signed_distance(const Vec2& q_W) const;
  bool contains(const Vec2& q_W) const { return signed_distance(q_W) >= 0.0; }

 private:
  explicit ConvexPolygon(std::vector<Vec2> ccw_vertices_W);

  std::vector<Vec2> vertices_W_;
  double area_m2_ = 0.0;
  double extent_m_ = 0.0;
  Vec2 box_lo_W_ = Vec2::Zero(), box_hi_W_ = Vec2::Zero();
  double shortest_edge_sq_m2_ = std::numeric_limits<double>::infinity();
};

}  // namespace voroswarm::geometry
