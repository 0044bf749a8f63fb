// Cross-check of every range-unlimited cell against a second, independent Voronoi algorithm:
// Boost.Polygon's sweep line (Fortune), on integer sites. Each Boost edge clipped to Q must be a
// bisector piece of both its cells, and each of our bisector pieces must be a Boost edge.
#include <boost/polygon/voronoi.hpp>
#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <random>

#include "voroswarm/geometry/team_cells.hpp"

namespace voroswarm::geometry {
namespace {

using Segment = std::pair<Vec2, Vec2>;

// Cyrus–Beck: the part of a + t·d, t ∈ [t0, t1], inside the convex polygon.
std::optional<Segment> clip_to(const ConvexPolygon& q, const Vec2& a, const Vec2& d, double t0, double t1) {
  for (std::size_t k = 0; k < q.size(); ++k) {
    const Vec2 edge = q.next_vertex(k) - q.vertex(k);
    const double at_a = cross(edge, a - q.vertex(k));  // >= 0 inside
    const double rate = cross(edge, d);
    if (rate == 0.0) {
      if (at_a < 0.0) return std::nullopt;
      continue;
    }
    const double t = -at_a / rate;
    if (rate > 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  if (t1 - t0 <= 0.0) return std::nullopt;
  return Segment{a + t0 * d, a + t1 * d};
}

std::size_t nearest_site(const std::vector<Vec2>& sites, const Vec2& x) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < sites.size(); ++k)
    if ((sites[k] - x).squaredNorm() < (sites[best] - x).squaredNorm()) best = k;
  return best;
}

// Boost's edges as (i, j) -> segment inside Q, for i < j.
std::map<std::pair<int, int>, Segment> boost_edges_in(const ConvexPolygon& q, const std::vector<Vec2>& sites) {
  std::vector<boost::polygon::point_data<int>> points;
  for (const Vec2& s : sites) points.emplace_back(static_cast<int>(s.x()), static_cast<int>(s.y()));
  boost::polygon::voronoi_diagram<double> vd;
  boost::polygon::construct_voronoi(points.begin(), points.end(), &vd);
  std::map<std::pair<int, int>, Segment> out;
  const double far = 10.0 * q.extent();
  for (const auto& edge : vd.edges()) {
    if (!edge.is_primary()) continue;
    const int i = static_cast<int>(edge.cell()->source_index());
    const int j = static_cast<int>(edge.twin()->cell()->source_index());
    if (i > j) continue;  // each edge once
    const Vec2 along = perp(sites[j] - sites[i]).normalized();
    std::optional<Segment> part;
    if (edge.is_finite()) {
      const Vec2 v0(edge.vertex0()->x(), edge.vertex0()->y()), v1(edge.vertex1()->x(), edge.vertex1()->y());
      part = clip_to(q, v0, v1 - v0, 0.0, 1.0);
    } else {
      const auto* v = edge.vertex0() ? edge.vertex0() : edge.vertex1();
      if (!v) {  // all sites collinear: the whole bisector line
        part = clip_to(q, 0.5 * (sites[i] + sites[j]), along, -far, far);
      } else {
        // The ray leaves v along ±along; keep the side where i and j stay nearest (brute force).
        const Vec2 start(v->x(), v->y());
        const Vec2 probe = start + 1e-3 * q.extent() * along;
        const std::size_t owner = nearest_site(sites, probe);
        const bool forward = owner == static_cast<std::size_t>(i) || owner == static_cast<std::size_t>(j);
        part = clip_to(q, start, forward ? along : Vec2(-along), 0.0, far);
      }
    }
    if (part && (part->second - part->first).norm() > 1e-6) out[{i, j}] = *part;
  }
  return out;
}

bool same_segment(const Segment& a, const Segment& b, double tol) {
  return ((a.first - b.first).norm() < tol && (a.second - b.second).norm() < tol) ||
         ((a.first - b.second).norm() < tol && (a.second - b.first).norm() < tol);
}

void cross_check(const ConvexPolygon& q, const std::vector<Vec2>& sites) {
  std::vector<Cell> cells;
  build_team_cells(q, sites, kUnlimitedRange, cells);
  const auto reference = boost_edges_in(q, sites);
  const double tol = 1e-6 * q.extent();
  std::size_t ours = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    for (std::size_t k = 0; k < cells[i].piece_count(); ++k) {
      const int j = cells[i].labels[k];
      if (j < 0) continue;
      const Segment piece{cells[i].piece_start(k), cells[i].piece_end(k)};
      if ((piece.second - piece.first).norm() < 1e3 * tol) continue;
      ++ours;
      const std::pair<int, int> key{std::min(static_cast<int>(i), j), std::max(static_cast<int>(i), j)};
      const auto it = reference.find(key);
      ASSERT_NE(it, reference.end()) << "our edge " << i << "-" << j << " is not in Boost's diagram";
      EXPECT_TRUE(same_segment(piece, it->second, tol)) << "edge " << i << "-" << j;
    }
  }
  for (const auto& [key, segment] : reference) {
    if ((segment.second - segment.first).norm() < tol) continue;
    for (const int side : {key.first, key.second}) {
      const int other = side == key.first ? key.second : key.first;
      bool found = false;
      const Cell& cell = cells[side];
      for (std::size_t k = 0; k < cell.piece_count() && !found; ++k)
        found = cell.labels[k] == other && same_segment({cell.piece_start(k), cell.piece_end(k)}, segment, tol);
      EXPECT_TRUE(found) << "Boost edge " << key.first << "-" << key.second << " missing from cell " << side;
    }
  }
  EXPECT_GT(ours + (sites.size() < 2 ? 1 : 0), 0u);
}

TEST(VoronoiCrossCheck, RandomSitesMatchBoostPolygon) {
  std::mt19937_64 rng(2024);
  std::uniform_int_distribution<int> coordinate(0, 1'000'000);
  const auto q = ConvexPolygon::rectangle(0, 0, 1e6, 1e6);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial * 10;
    std::vector<Vec2> sites;
    for (int k = 0; k < n; ++k) sites.emplace_back(coordinate(rng), coordinate(rng));
    cross_check(q, sites);
  }
}

TEST(VoronoiCrossCheck, DegenerateSitesMatchBoostPolygon) {
  const std::vector<Vec2> hexagon = {{0, 0}, {9e5, -1e5}, {1.1e6, 4e5}, {8e5, 1e6}, {1e5, 9e5}, {-1e5, 4e5}};
  const auto q = ConvexPolygon::from_vertices(hexagon);
  std::vector<Vec2> lattice, line;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b) lattice.emplace_back(1e5 + a * 1e5, 1e5 + b * 1e5);  // cocircular 4-tuples
  for (int a = 0; a < 12; ++a) line.emplace_back(5e4 + a * 7e4, 2e5 + a * 5e4);     // collinear
  cross_check(q, lattice);
  cross_check(q, line);
}

}  // namespace
}  // namespace voroswarm::geometry
