#include "voroswarm/geometry/proximity_graph.hpp"

#include <algorithm>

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

}  // namespace voroswarm::geometry
