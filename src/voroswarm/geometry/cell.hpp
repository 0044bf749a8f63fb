#pragma once
// A coverage cell V_i ∩ Q ∩ B(p_i, r) (thesis eq. 4.23 with Q): a convex region whose boundary is
// straight edges and arcs of the single circle ∂B(p_i, r). Stored as flat arrays, delaunator style:
// the boundary runs counter-clockwise through vertices_W, and piece k goes from vertex k to vertex
// k + 1 (cyclically). Its label says what it lies on: a neighbour's bisector (the neighbour id),
// the domain boundary, or the sensing circle (then it is the counter-clockwise arc).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::geometry {

inline constexpr std::int32_t kDomainEdge = -1;  ///< piece lies on ∂Q
inline constexpr std::int32_t kArcPiece = -2;    ///< piece is a CCW arc of ∂B(center, radius)
inline constexpr double kUnlimitedRange = std::numeric_limits<double>::infinity();

struct Cell {
  Vec2 center_W = Vec2::Zero();        ///< agent position p_i, centre of the sensing disk [m]
  double radius_m = kUnlimitedRange;   ///< sensing range r; infinite for a plain Voronoi cell [m]
  bool full_disk = false;              ///< boundary is the whole circle (no vertices)
  std::vector<Vec2> vertices_W;        ///< CCW boundary vertices [m]
  std::vector<std::int32_t> labels;    ///< per piece: neighbour id >= 0, kDomainEdge or kArcPiece

  bool empty() const { return !full_disk && vertices_W.size() < 2; }
  std::size_t piece_count() const { return vertices_W.size(); }
  bool is_arc(std::size_t k) const { return labels[k] == kArcPiece; }
  /// Some of the boundary lies on the sensing circle (the cell is not just a polygon).
  bool has_arcs() const {
    return full_disk || std::find(labels.begin(), labels.end(), kArcPiece) != labels.end();
  }
  const Vec2& piece_start(std::size_t k) const { return vertices_W[k]; }
  const Vec2& piece_end(std::size_t k) const { return vertices_W[k + 1 == vertices_W.size() ? 0 : k + 1]; }

  void clear() {
    full_disk = false;
    vertices_W.clear();
    labels.clear();
  }
};

/// Counter-clockwise angle swept by arc piece k, in [0, 2π) [rad].
double arc_sweep(const Cell& cell, std::size_t k);

/// The boundary as a polyline for drawing and export: straight pieces by their start vertices,
/// arcs by points at most max_step_rad apart (the library integrates arcs exactly, never this).
std::vector<Vec2> outline(const Cell& cell, double max_step_rad);

/// q lies in the closed cell: left of every straight piece and, if the cell has arcs, in the disk.
/// (The cell is convex, so the half-planes of the pieces it kept and the disk define it.)
bool cell_contains(const Cell& cell, const Vec2& q_W);

}  // namespace voroswarm::geometry
