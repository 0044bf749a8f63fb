#pragma once
// The observer's view and the simulator's fast path: every agent's cell from the true positions
// of the whole team, in near-linear time. Each cell is exactly what build_cell() gives an agent
// that knows every other agent; the grid only decides which of them can matter.
#include <functional>
#include <span>
#include <vector>

#include "voroswarm/geometry/cell.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"
#include "voroswarm/geometry/spatial_grid.hpp"

namespace voroswarm {

/// Buffers a team computation reuses from call to call: the spatial grid, about 26 bytes per agent.
/// A loop that passes the same workspace every step maps no new memory after the first; built
/// afresh, the grid's 25 MB at 10⁶ agents were mapped and zeroed again by the kernel every step in
/// which malloc had handed them back (up to 50 ms of a 950 ms step on this VM).
struct TeamCellsWorkspace {
  SpatialGrid grid;
};

/// cells[i] = V_i ∩ Q ∩ B(p_i, r) with agent ids equal to indices; range_m may be kUnlimitedRange.
void build_team_cells(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                      std::vector<Cell>& cells);
void build_team_cells(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                      TeamCellsWorkspace& workspace, std::vector<Cell>& cells);

/// The same cells one at a time, visit(i, cell), reusing one buffer: no per-agent storage. Agents
/// come in spatial (grid bucket) order, not index order, so what the caller writes per agent lands
/// at scattered addresses; upcoming(j), if given, is called 16 to 31 visits before agent j's (in
/// batches of 16, so that the page walks of the prefetches overlap; the first 16 before any visit),
/// for the caller to prefetch that address (at 10⁶ agents the write misses were 10 % of a step).
void for_each_team_cell(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                        const std::function<void(std::size_t, const Cell&)>& visit,
                        const std::function<void(std::size_t)>& upcoming = {});
void for_each_team_cell(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                        TeamCellsWorkspace& workspace, const std::function<void(std::size_t, const Cell&)>& visit,
                        const std::function<void(std::size_t)>& upcoming = {});

}  // namespace voroswarm
