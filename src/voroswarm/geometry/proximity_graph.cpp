#include "voroswarm/geometry/proximity_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "voroswarm/geometry/team_cells.hpp"

namespace voroswarm::geometry {

std::vector<GraphEdge> shared_edge_graph(std::span<const Cell> cells) {
  std::vector<GraphEdge> edges;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Cell& cell = cells[i];
    for (std::size_t k = 0; k < cell.piece_count(); ++k) {
      const std::int32_t j = cell.labels[k];
      if (j < 0 || cell.piece_start(k) == cell.piece_end(k)) continue;
      const auto self = static_cast<std::int32_t>(i);
      edges.emplace_back(std::min(self, j), std::max(self, j));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

std::vector<GraphEdge> delaunay_graph(const ConvexPolygon& domain, std::span<const Vec2> positions_W) {
  std::vector<Cell> cells;
  build_team_cells(domain, positions_W, kUnlimitedRange, cells);
  return shared_edge_graph(cells);
}

std::vector<GraphEdge> limited_delaunay_graph(const ConvexPolygon& domain, std::span<const Vec2> positions_W,
                                              double R_m) {
  std::vector<Cell> cells;
  build_team_cells(domain, positions_W, 0.5 * R_m, cells);
  return shared_edge_graph(cells);
}

double closest_pair_distance(std::span<const Vec2> points_W, SpatialGrid& grid) {
  double best_sq = std::numeric_limits<double>::infinity();
  if (points_W.size() < 2) return std::sqrt(best_sq);
  grid.rebuild(points_W, SpatialGrid::default_bucket_size(points_W));
  grid.for_each_in_bucket_order([&](std::uint32_t i, const Vec2& p, std::int64_t column, std::int64_t row) {
    grid.for_each_row_of_block(column, row, 1, [&](std::span<const std::uint32_t> ids, std::span<const Vec2> points) {
      for (std::size_t k = 0; k < ids.size(); ++k)
        if (ids[k] != i) best_sq = std::min(best_sq, (points[k] - p).squaredNorm());
    });
  });
  const double bucket = grid.bucket_size();
  if (best_sq <= bucket * bucket) return std::sqrt(best_sq);
  for (std::size_t i = 0; i < points_W.size(); ++i)  // sparse: every pair
    for (std::size_t j = i + 1; j < points_W.size(); ++j) best_sq = std::min(best_sq, (points_W[i] - points_W[j]).squaredNorm());
  return std::sqrt(best_sq);
}

}  // namespace voroswarm::geometry
