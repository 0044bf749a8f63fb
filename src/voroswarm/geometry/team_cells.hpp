#pragma once
// The observer's view and the simulator's fast path: every agent's cell from the true positions
// of the whole team, in near-linear time. Each cell is exactly what build_cell() gives an agent
// that knows every other agent; the grid only decides which of them can matter.
#include <functional>
#include <span>
#include <vector>

#include "voroswarm/geometry/cell.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"
#include "voroswarm/geometry/limited_cell.hpp"
#include "voroswarm/geometry/spatial_grid.hpp"
#include "voroswarm/parallel/thread_pool.hpp"

namespace voroswarm::geometry {

/// Buffers a team computation reuses from call to call: the spatial grid, about 26 bytes per agent.
/// A loop that passes the same workspace every step maps no new memory after the first.
struct TeamCellsWorkspace {
  SpatialGrid grid;
  CellWorkspace cell;                  ///< the clipper and the candidates, reused for every agent
  std::vector<CellWorkspace> workers;  ///< the same for each further thread of a pool
};

// With a pool, the functions below share the agents out over its threads (parallel/thread_pool.hpp):
// the cells are the same bytes for any thread count, and a visit runs on several threads at once
// (never twice for one agent).

/// cells[i] = V_i ∩ Q ∩ B(p_i, r) with agent ids equal to indices; range_m may be kUnlimitedRange.
void build_team_cells(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                      std::vector<Cell>& cells);
void build_team_cells(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                      TeamCellsWorkspace& workspace, std::vector<Cell>& cells, parallel::ThreadPool* pool = nullptr);

/// limited[i] = unlimited[i] ∩ B(p_i, r), unlimited[i] built with kUnlimitedRange: the cells of
/// build_team_cells at range_m without a second pass over the team (a neighbour beyond 2r cuts an
/// unlimited cell only outside the disk). Equal to those cells to rounding.
void limit_to_range(const ConvexPolygon& domain, std::span<const Cell> unlimited, double range_m,
                    TeamCellsWorkspace& workspace, std::vector<Cell>& limited, parallel::ThreadPool* pool = nullptr);

/// The same cells one at a time, visit(i, cell), reusing one buffer: no per-agent storage. Agents
/// come in spatial (grid bucket) order, not index order.
void for_each_team_cell(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                        const std::function<void(std::size_t, const Cell&)>& visit);
void for_each_team_cell(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                        TeamCellsWorkspace& workspace, const std::function<void(std::size_t, const Cell&)>& visit);

/// Where a visit stores one result per agent: agent i's at data + i · stride_bytes.
struct PerAgentResults {
  void* data = nullptr;
  std::size_t stride_bytes = 0;
};

/// for_each_team_cell for a visit that stores agent i's result in `results`. Agents come in
/// spatial order and results lie in index order, so the traversal brings each result's memory
/// into cache ahead of its visit.
void for_each_team_cell(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                        TeamCellsWorkspace& workspace, const std::function<void(std::size_t, const Cell&)>& visit,
                        PerAgentResults results, parallel::ThreadPool* pool = nullptr);

/// fill(cell_i, results[i]) for every agent i: one result per agent from its cell, no cell stored.
template <class Result, class Fill>
void fill_from_team_cells(const ConvexPolygon& domain, std::span<const Vec2> positions_W, double range_m,
                          TeamCellsWorkspace& workspace, std::span<Result> results, Fill&& fill,
                          parallel::ThreadPool* pool = nullptr) {
  for_each_team_cell(
      domain, positions_W, range_m, workspace, [&](std::size_t i, const Cell& cell) { fill(cell, results[i]); },
      PerAgentResults{results.data(), sizeof(Result)}, pool);
}

}  // namespace voroswarm::geometry
