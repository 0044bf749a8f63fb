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
};

}  // namespace voroswarm::geometry
