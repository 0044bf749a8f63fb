#pragma once
// Proximity graphs of thesis 2.1.1 over a team in Q, read off the cells' edge labels.
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "voroswarm/geometry/cell.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"
#include "voroswarm/geometry/spatial_grid.hpp"

namespace voroswarm::geometry {

using GraphEdge = std::pair<std::int32_t, std::int32_t>;  ///< (i, j) with i < j

/// Pairs (i, j) whose cells share a straight piece of positive length labelled with the other.
/// Symmetric by construction: either cell listing the other is enough.
std::vector<GraphEdge> shared_edge_graph(std::span<const Cell> cells);

/// Delaunay graph G_D (item 2): agents whose Voronoi cells in Q share an edge.
std::vector<GraphEdge> delaunay_graph(const ConvexPolygon& domain, std::span<const Vec2> positions_W);

/// R-limited Delaunay graph G_LD (item 3): (V_i ∩ B(p_i, R/2)) ∩ (V_j ∩ B(p_j, R/2)) ≠ ∅. On the
/// shared bisector both balls are the same condition, so these are the shared edges of the cells
/// limited to R/2.
std::vector<GraphEdge> limited_delaunay_graph(const ConvexPolygon& domain, std::span<const Vec2> positions_W,
                                              double R_m);

/// The least distance between two of the points (infinity for fewer than two) [m]. On a bucket
/// grid: a pair closer than a bucket lies in neighbouring buckets; only when none does are all
/// pairs compared.
double closest_pair_distance(std::span<const Vec2> points_W, SpatialGrid& grid);

}  // namespace voroswarm::geometry
