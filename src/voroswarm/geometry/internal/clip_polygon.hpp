#pragma once
// The working polygon of cell construction: Q clipped by bisector half-planes, one at a time,
// then intersected with the sensing disk. A clip cuts off the one run of vertices beyond the line
// (a convex polygon has one), found from a bit mask; Sutherland–Hodgman, edge by edge, otherwise.
// A clip is the inner loop of every team step, so the buffers are sized once and written
// through raw pointers (no per-clip resize), and the vertex after the last repeats the first so
// that edge loops need no wrap-around.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "voroswarm/geometry/cell.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"

namespace voroswarm::geometry::internal {

class ClipPolygon {
 public:
  /// Starts from Q for an agent at centre_W (distances below are measured from it).
  void reset(const ConvexPolygon& domain, const Vec2& centre_W, double length_tolerance_m);

  /// Starts from the square [−h, h]² about the origin (pieces labelled kDomainEdge).
  void reset_square(double half_width, double length_tolerance);

  /// Starts from the polygon of a cell built with an unlimited range (its vertices and labels).
  void load(const Cell& unlimited, double length_tolerance_m);

  /// Keeps the side of the bisector of (p_self, p_other) that contains p_self; the new edge is
  /// labelled other_id. Coincident agents (no bisector) split the polygon along a line through
  /// p_self in a direction fixed by the two ids, each keeping the opposite half. Returns false once
  /// the polygon is empty.
  bool clip_bisector(std::int32_t self_id, const Vec2& p_self, std::int32_t other_id, const Vec2& p_other);

  /// Keeps {q : normal · q <= offset}.
  bool clip_half_plane(const Vec2& normal, double offset, std::int32_t label);

  /// Largest squared distance from the centre to a vertex [m²].
  double max_distance_sq() const { return farthest_sq_; }

  /// Squared distance beyond which no neighbour of the agent at the centre can cut the polygon:
  /// twice the farthest vertex, capped by cap_sq (4r² for range r) [m²].
  double cut_radius_sq(double cap_sq) const { return std::min(cap_sq, 4.0 * farthest_sq_); }

  /// Writes the agent's cell: centre c, range r, and polygon ∩ B(c, r) (the polygon itself when r
  /// is infinite; empty when the polygon is).
  void write_cell(const Vec2& c, double r, Cell& cell) const;

  bool empty() const { return size_ < 3; }
  /// Room for as many vertices as `other` has room for, at least.
  void make_room_like(const ClipPolygon& other) {
    if (vertices_.size() < other.vertices_.size()) resize_buffers(other.vertices_.size());
  }
  /// The polygon's vertices, counter-clockwise.
  std::span<const Vec2> vertices() const { return {vertices_.data(), size_}; }

 private:
  // Every buffer holds at least `capacity` entries afterwards.
  void reserve(std::size_t capacity) {
    if (vertices_.size() < capacity) resize_buffers(2 * capacity);
  }
  void resize_buffers(std::size_t size);
  // The point where edge k → k + 1 crosses the clipping line (values_ set).
  Vec2 crossing(std::size_t k) const;
  // Write the clipped polygon into next_* and return its vertex count (before close_loop).
  // clip_one_run: when the vertices beyond the line (bit k of `outside`) form one cyclic run, as
  // they do on a convex polygon; false otherwise (rounding on a nearly degenerate polygon).
  // clip_every_edge: Sutherland–Hodgman, edge by edge, for any polygon.
  bool clip_one_run(std::uint64_t outside, std::int32_t label, std::size_t& count);
  std::size_t clip_every_edge(double slack, std::int32_t label);
  // Sets farthest_sq_ from the current vertices.
  void measure_farthest();

  // Writes polygon ∩ B(c, r) into cell: straight pieces keep their labels, arcs get kArcPiece.
  void emit_intersection_with_disk(const Vec2& c, double r, Cell& cell) const;

  std::size_t size_ = 0;  // vertex count, 0 once empty; vertices_[size_] repeats vertices_[0]
  std::vector<Vec2> vertices_, next_vertices_;
  std::vector<std::int32_t> labels_, next_labels_;
  std::vector<double> values_;  // signed offsets of the vertices from the clipping line
  Vec2 centre_W_ = Vec2::Zero();
  double tolerance_m_ = 0.0;
  double farthest_sq_ = 0.0;
};

}  // namespace voroswarm::geometry::internal
