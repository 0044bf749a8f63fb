#pragma once
// The working polygon of cell construction: Q clipped by bisector half-planes, one at a time
// (Sutherland–Hodgman on a convex polygon), then intersected with the sensing disk.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "voroswarm/geometry/cell.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"

namespace voroswarm::internal {

class ClipPolygon {
 public:
  void reset(const ConvexPolygon& domain, double length_tolerance_m);

  /// Keeps the side of the bisector of (p_self, p_other) that contains p_self; the new edge is
  /// labelled other_id. Coincident agents (no bisector) split the polygon along a line through
  /// p_self in a direction fixed by the two ids, each keeping the opposite half. Returns false once
  /// the polygon is empty.
  bool clip_bisector(std::int32_t self_id, const Vec2& p_self, std::int32_t other_id, const Vec2& p_other);

  /// Keeps {q : normal · q <= offset}.
  bool clip_half_plane(const Vec2& normal, double offset, std::int32_t label);

  /// Largest squared distance from c to a vertex [m²] (cached until the polygon changes).
  double max_distance_sq(const Vec2& c) const;

  /// Squared distance beyond which no neighbour of an agent at c can cut the polygon: twice the
  /// farthest vertex, capped by cap_sq (4r² for range r) [m²].
  double cut_radius_sq(const Vec2& c, double cap_sq) const { return std::min(cap_sq, 4.0 * max_distance_sq(c)); }

  /// Writes the agent's cell: centre c, range r, and polygon ∩ B(c, r) (the polygon itself when r
  /// is infinite; empty when the polygon is).
  void write_cell(const Vec2& c, double r, Cell& cell) const;

  bool empty() const { return vertices_.size() < 3; }

 private:
  // The two halves of write_cell. Writes the polygon into cell (no disk).
  void emit(Cell& cell) const;

  // Writes polygon ∩ B(c, r) into cell: straight pieces keep their labels, arcs get kArcPiece.
  void emit_intersection_with_disk(const Vec2& c, double r, Cell& cell) const;

  void drop_repeated_vertices(std::vector<Vec2>& v, std::vector<std::int32_t>& labels) const;
  // Drops trailing vertices that repeat the first.
  void close_loop(std::vector<Vec2>& v, std::vector<std::int32_t>& labels) const;

  std::vector<Vec2> vertices_, next_vertices_;
  std::vector<std::int32_t> labels_, next_labels_;
  std::vector<double> values_;         // signed offsets of the vertices from the clipping line
  std::vector<std::uint8_t> outside_;  // 1 where that offset is beyond the tolerance
  double tolerance_m_ = 0.0;
  mutable bool farthest_valid_ = false;
  mutable Vec2 farthest_from_ = Vec2::Zero();
  mutable double farthest_sq_ = 0.0;
};

}  // namespace voroswarm::internal
