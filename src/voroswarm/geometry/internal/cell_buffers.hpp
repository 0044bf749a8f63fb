#pragma once
// What a CellWorkspace holds, for the cell builders (limited_cell.cpp, team_cells.cpp).
#include <cstdint>
#include <utility>
#include <vector>

#include "voroswarm/geometry/internal/clip_polygon.hpp"
#include "voroswarm/geometry/limited_cell.hpp"

namespace voroswarm::geometry {

// A line of its own: the buffers of different threads never share a cache line.
struct alignas(64) CellWorkspace::Buffers {
  internal::ClipPolygon polygon;
  std::vector<std::pair<double, std::uint32_t>> by_distance;  ///< build_cell's neighbours, nearest first
  std::vector<std::uint64_t> candidate_keys;                  ///< the team builder's candidates
  Cell cell;                                                   ///< the team builder's one-at-a-time cell

  /// Every buffer with at least the room of other's: threads that share out a team, each given the
  /// room the largest of theirs needed, then meet any cell of it again without allocating.
  void make_room_like(const Buffers& other) {
    polygon.make_room_like(other.polygon);
    by_distance.reserve(other.by_distance.capacity());
    candidate_keys.reserve(other.candidate_keys.capacity());
    cell.vertices_W.reserve(other.cell.vertices_W.capacity());
    cell.labels.reserve(other.cell.labels.capacity());
  }
};

}  // namespace voroswarm::geometry
