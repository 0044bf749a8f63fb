#include "voroswarm/geometry/team_cells.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <span>
#include <utility>

#include "voroswarm/geometry/internal/team_traversal.hpp"
#include "voroswarm/geometry/limited_cell.hpp"
#include "voroswarm/geometry/proximity_graph.hpp"
#include "voroswarm/geometry/spatial_grid.hpp"
#include "voroswarm/geometry/test/cell_membership.hpp"

namespace voroswarm::geometry {
namespace {

std::vector<Vec2> random_team(std::mt19937_64& rng, int n, double side) {
  std::uniform_real_distribution<double> u(0.0, side);
  std::vector<Vec2> team;
  for (int k = 0; k < n; ++k) team.emplace_back(u(rng), u(rng));
  return team;
}

// The grid-accelerated team build gives what each agent computes from the whole team. The two
// clip in different orders (ring by ring, and near-ties of distance in grid order), so vertices
// agree to rounding: each one is matched up to rotation.
// With a workspace, the team build runs in the storage its previous calls left behind.
void expect_cells_each_agent_builds(const ConvexPolygon& q, const std::vector<Vec2>& team, double r,
                                    TeamCellsWorkspace* workspace = nullptr) {
  const int n = static_cast<int>(team.size());
  std::vector<Cell> cells;
  TeamCellsWorkspace fresh;
  build_team_cells(q, team, r, workspace ? *workspace : fresh, cells);
  std::vector<NeighbourPosition> everyone;
  for (int j = 0; j < n; ++j) everyone.push_back({j, team[j]});
  CellWorkspace ws;
  Cell expected;
  for (int i = 0; i < n; ++i) {
    build_cell(q, i, team[i], everyone, r, ws, expected);
    const Cell& got = cells[i];
    ASSERT_EQ(got.full_disk, expected.full_disk);
    ASSERT_EQ(got.piece_count(), expected.piece_count()) << "r " << r << " n " << n << " agent " << i;
    for (std::size_t k = 0; k < got.piece_count(); ++k) {
      std::size_t match = got.piece_count();
      for (std::size_t m = 0; m < expected.piece_count(); ++m)
        if ((expected.vertices_W[m] - got.vertices_W[k]).norm() < 1e-9) match = m;
      ASSERT_LT(match, got.piece_count()) << "vertex " << got.vertices_W[k].transpose() << " not expected";
      EXPECT_EQ(got.labels[k], expected.labels[match]);
    }
  }
}

TEST(TeamCells, EqualTheCellsEachAgentBuildsFromEveryone) {
  std::mt19937_64 rng(99);
  const auto q = ConvexPolygon::rectangle(0, 0, 100, 100);
  for (const double r : {kUnlimitedRange, 2.0, 6.0, 15.0, 300.0})
    for (const int n : {1, 2, 7, 60, 400}) expect_cells_each_agent_builds(q, random_team(rng, n, 100.0), r);
}

// The limited cells cut from the unlimited ones are those the team build gives at that range.
TEST(TeamCells, LimitingUnlimitedCellsGivesTheCellsBuiltAtThatRange) {
  std::mt19937_64 rng(5);
  const auto q = ConvexPolygon::rectangle(0, 0, 100, 100);
  TeamCellsWorkspace workspace;
  for (const int n : {1, 2, 7, 60, 400}) {
    std::vector<Vec2> team = random_team(rng, n, 100.0);
    if (n >= 7) team[3] = team[2], team[4] = Vec2(-20, 50);  // coincident agents, an agent outside Q
    std::vector<Cell> unlimited, limited, built;
    build_team_cells(q, team, kUnlimitedRange, workspace, unlimited);
    for (const double r : {2.0, 6.0, 15.0, 300.0}) {
      limit_to_range(q, unlimited, r, workspace, limited);
      build_team_cells(q, team, r, workspace, built);
      ASSERT_EQ(limited.size(), built.size());
      for (std::size_t i = 0; i < built.size(); ++i) {
        ASSERT_EQ(limited[i].full_disk, built[i].full_disk) << "n " << n << " r " << r << " agent " << i;
        ASSERT_EQ(limited[i].piece_count(), built[i].piece_count()) << "n " << n << " r " << r << " agent " << i;
        for (std::size_t k = 0; k < built[i].piece_count(); ++k) {
          std::size_t match = built[i].piece_count();
          for (std::size_t m = 0; m < built[i].piece_count(); ++m)
            if ((built[i].vertices_W[m] - limited[i].vertices_W[k]).norm() < 1e-9) match = m;
          ASSERT_LT(match, built[i].piece_count()) << "n " << n << " r " << r << " agent " << i;
          EXPECT_EQ(limited[i].labels[k], built[i].labels[match]);
        }
      }
    }
  }
}

// A workspace reused from a large team to a small one and back, in another domain and at other
// ranges, keeps nothing of the previous team.
TEST(TeamCells, OneWorkspaceServesTeamsOfEverySizeInTurn) {
  std::mt19937_64 rng(41);
  TeamCellsWorkspace workspace;
  const auto big = ConvexPolygon::rectangle(0, 0, 100, 100);
  const auto small = ConvexPolygon::rectangle(-5, 2, 15, 12);
  expect_cells_each_agent_builds(big, random_team(rng, 500, 100.0), 6.0, &workspace);
  std::vector<Vec2> few = random_team(rng, 9, 10.0);
  for (Vec2& p : few) p += Vec2(-5, 2);
  expect_cells_each_agent_builds(small, few, kUnlimitedRange, &workspace);
  expect_cells_each_agent_builds(small, {few[0]}, 3.0, &workspace);
  expect_cells_each_agent_builds(big, random_team(rng, 300, 100.0), 15.0, &workspace);
}

// Q with a 1e-6 m chamfer on one corner. An agent inside Q works at a tolerance of about 1e-11 m
// and keeps all five vertices (Q copied as it is); one 10⁷ m away works at about 1e-5 m, so the
// chamfer's two vertices are one point to it and its cell (all of Q, no neighbours) has four.
TEST(TeamCells, TheStartingPolygonIsQMergedAtTheAgentsTolerance) {
  const std::vector<Vec2> corners = {{0, 0}, {1, 0}, {1, 1 - 1e-6}, {1 - 1e-6, 1}, {0, 1}};
  const ConvexPolygon q = ConvexPolygon::from_vertices(corners);
  std::vector<Cell> cells;
  build_team_cells(q, std::vector<Vec2>{{0.5, 0.5}}, kUnlimitedRange, cells);
  EXPECT_EQ(cells[0].vertices_W, corners);
  build_team_cells(q, std::vector<Vec2>{{-1e7, 0.5}}, kUnlimitedRange, cells);
  ASSERT_EQ(cells[0].piece_count(), 4u);
  EXPECT_EQ(cells[0].vertices_W[0], corners[0]);
  EXPECT_EQ(cells[0].vertices_W[1], corners[1]);
  EXPECT_EQ(cells[0].vertices_W[2], corners[3]);  // the later of two merged vertices stays
  EXPECT_EQ(cells[0].vertices_W[3], corners[4]);
}

// A square lattice: every agent has four neighbours at exactly one distance, four more at
// another, and Voronoi vertices shared by four cells. Then the lattice moved by 1e-7 m, far above
// the clip tolerance but below the resolution of the team build's distance keys (2⁻²⁰ of d²), so
// the near-ties are taken in grid order there and in distance order by each agent.
TEST(TeamCells, EqualTheAgentsCellsOnALatticeAndWithNearTies) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> jitter(-1e-7, 1e-7);
  const auto q = ConvexPolygon::rectangle(0, 0, 60, 60);
  for (const bool jittered : {false, true}) {
    std::vector<Vec2> lattice;
    for (int row = 0; row < 12; ++row)
      for (int column = 0; column < 12; ++column)
        lattice.push_back(Vec2(2.5 + 5.0 * column, 2.5 + 5.0 * row) +
                          (jittered ? Vec2(jitter(rng), jitter(rng)) : Vec2::Zero()));
    for (const double r : {kUnlimitedRange, 3.0, 4.0}) expect_cells_each_agent_builds(q, lattice, r);
  }
}

// The exact lattice in closed form: every cell is the 5 m square around its agent (the domain's
// sides are lattice lines too). With r = 4 > 2.5·√2 the disk holds the square; with r = 3 the
// circle crosses each side at ±√(3² − 2.5²) from its midpoint, and the cell alternates four
// straight pieces (on the sides) with four arcs (across the corners).
TEST(TeamCells, LatticeCellsAreTheSquaresAndTheirDiskCaps) {
  const auto q = ConvexPolygon::rectangle(0, 0, 60, 60);
  std::vector<Vec2> lattice;
  for (int row = 0; row < 12; ++row)
    for (int column = 0; column < 12; ++column) lattice.emplace_back(2.5 + 5.0 * column, 2.5 + 5.0 * row);
  const double half_chord = std::sqrt(3.0 * 3.0 - 2.5 * 2.5);
  for (const double r : {kUnlimitedRange, 4.0, 3.0}) {
    std::vector<Cell> cells;
    build_team_cells(q, lattice, r, cells);
    for (std::size_t i = 0; i < lattice.size(); ++i) {
      std::vector<Vec2> expected;  // the cell's vertices relative to the agent, counter-clockwise
      if (r == 3.0) {
        for (const Vec2& side : {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)}) {
          const Vec2 along(-side.y(), side.x());
          expected.push_back(2.5 * side - half_chord * along);
          expected.push_back(2.5 * side + half_chord * along);
        }
      } else {
        expected = {{2.5, -2.5}, {2.5, 2.5}, {-2.5, 2.5}, {-2.5, -2.5}};
      }
      const Cell& cell = cells[i];
      ASSERT_EQ(cell.piece_count(), expected.size()) << "r " << r << " agent " << i;
      // The cell may start at any of them: align on the first, then walk both counter-clockwise.
      std::size_t shift = expected.size();
      for (std::size_t m = 0; m < expected.size(); ++m)
        if ((cell.vertices_W[0] - lattice[i] - expected[m]).norm() < 1e-9) shift = m;
      ASSERT_LT(shift, expected.size()) << "r " << r << " agent " << i;
      for (std::size_t k = 0; k < expected.size(); ++k) {
        const std::size_t m = (k + shift) % expected.size();
        EXPECT_NEAR((cell.vertices_W[k] - lattice[i] - expected[m]).norm(), 0.0, 1e-12) << "r " << r << " agent " << i;
        // With r = 3 the pieces leaving the even ones run along a side, the others are arcs.
        EXPECT_EQ(cell.is_arc(k), r == 3.0 && m % 2 == 1) << "r " << r << " agent " << i << " piece " << k;
      }
    }
  }
}

// upcoming(j) announces every agent once, before its cell (for prefetching): as the internal
// header says, 16 to 31 visits before it, or before any visit for the first 16.
TEST(TeamCells, EveryAgentIsAnnouncedOnceBeforeItsVisit) {
  std::mt19937_64 rng(21);
  const auto q = ConvexPolygon::rectangle(0, 0, 50, 50);
  for (const int n : {1, 5, 16, 33, 300}) {  // around and across the batches of announcements
    const auto team = random_team(rng, n, 50.0);
    std::vector<int> announced(n, 0);
    std::vector<std::size_t> announced_at(n, 0);  // visits completed when j was announced
    std::size_t visits = 0;
    TeamCellsWorkspace workspace;
    internal::for_each_team_cell_announcing(
        q, team, 4.0, workspace,
        [&](std::size_t i, const Cell&) {
          EXPECT_EQ(announced[i], 1) << "agent " << i << " visited before it was announced";
          const std::size_t ahead = visits - announced_at[i];
          if (visits >= 16) {
            EXPECT_GE(ahead, 16u) << "agent " << i;
          }
          EXPECT_LE(ahead, 31u) << "agent " << i;
          ++visits;
        },
        [&](std::size_t j) {
          ++announced[j];
          announced_at[j] = visits;
        });
    EXPECT_EQ(visits, static_cast<std::size_t>(n));
    EXPECT_EQ(std::count(announced.begin(), announced.end(), 1), n);
  }
}

TEST(TeamCells, VisitorSeesTheSameCellsAsTheStoredBuild) {
  std::mt19937_64 rng(8);
  const auto q = ConvexPolygon::rectangle(0, 0, 60, 60);
  const auto team = random_team(rng, 150, 60.0);
  std::vector<Cell> stored;
  build_team_cells(q, team, 4.0, stored);
  std::size_t visited = 0;
  for_each_team_cell(q, team, 4.0, [&](std::size_t i, const Cell& cell) {
    ++visited;
    EXPECT_EQ(cell.vertices_W, stored[i].vertices_W);
    EXPECT_EQ(cell.labels, stored[i].labels);
    EXPECT_EQ(cell.full_disk, stored[i].full_disk);
  });
  EXPECT_EQ(visited, team.size());
}

TEST(TeamCells, FilledResultsAreThoseOfTheStoredBuild) {
  std::mt19937_64 rng(9);
  const auto q = ConvexPolygon::rectangle(0, 0, 60, 60);
  const auto team = random_team(rng, 400, 60.0);
  std::vector<Cell> stored;
  build_team_cells(q, team, 4.0, stored);
  struct Result {
    std::size_t pieces = 0;
    Vec2 first = Vec2::Zero();
  };
  std::vector<Result> results(team.size());
  TeamCellsWorkspace workspace;
  fill_from_team_cells(q, team, 4.0, workspace, std::span<Result>(results), [](const Cell& cell, Result& r) {
    r.pieces = cell.piece_count() + 1;
    r.first = cell.vertices_W.empty() ? Vec2::Zero() : cell.vertices_W[0];
  });
  for (std::size_t i = 0; i < team.size(); ++i) {
    EXPECT_EQ(results[i].pieces, stored[i].piece_count() + 1) << i;
    const Vec2 first = stored[i].vertices_W.empty() ? Vec2::Zero() : stored[i].vertices_W[0];
    EXPECT_EQ(results[i].first, first) << i;
  }
}

TEST(TeamCells, PartitionTheDomainWhenUnlimited) {
  std::mt19937_64 rng(5);
  const auto q = ConvexPolygon::rectangle(0, 0, 10, 10);
  const auto team = random_team(rng, 40, 10.0);
  std::vector<Cell> cells;
  build_team_cells(q, team, kUnlimitedRange, cells);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int s = 0; s < 3000; ++s) {
    const Vec2 x(u(rng), u(rng));
    int owners = 0;
    for (const Cell& c : cells) owners += cell_contains(c, x);
    EXPECT_GE(owners, 1);
    EXPECT_LE(owners, 2);  // 2 only on a shared edge
  }
}

// k agents on one point, for k up to 8, among others: the unlimited cells still tile Q (the
// areas, by the shoelace formula, sum to |Q|), and each of the coincident agents keeps a wedge.
TEST(TeamCells, CoincidentAgentsTileTheirCellInWedges) {
  const auto q = ConvexPolygon::rectangle(0, 0, 50, 50);
  for (int k = 2; k <= 8; ++k) {
    std::vector<Vec2> team(static_cast<std::size_t>(k), Vec2(10, 10));
    team.push_back(Vec2(30, 30));
    team.push_back(Vec2(40, 12));
    std::vector<Cell> cells;
    build_team_cells(q, team, kUnlimitedRange, cells);
    double total = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::vector<Vec2>& v = cells[i].vertices_W;
      double twice = 0;
      for (std::size_t a = 0; a < v.size(); ++a) twice += cross(v[a], v[(a + 1) % v.size()]);
      if (i < static_cast<std::size_t>(k)) {
        EXPECT_GT(0.5 * twice, 0.0) << "k = " << k << ", agent " << i;
      }
      total += 0.5 * twice;
    }
    EXPECT_NEAR(total, 2500.0, 2500.0 * 1e-12) << "k = " << k;
  }
}

// G_LD ⊆ G_D, and G_LD(R) grows to G_D as R grows (thesis 2.1.1).
TEST(SpatialGrid, RefusesNonFinitePointsAndClampsFarQueries) {
  const std::vector<Vec2> good = {Vec2(0, 0), Vec2(1, 2), Vec2(3, 1)};
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    std::vector<Vec2> points = good;
    points[1].y() = bad;
    EXPECT_THROW(SpatialGrid(points, 1.0), std::invalid_argument);
  }
  const SpatialGrid grid(good, 1.0);
  // Far and NaN queries land on the edge buckets instead of overflowing an integer cast.
  EXPECT_EQ(grid.column_of(Vec2(-1e300, 0)), 0);
  EXPECT_EQ(grid.column_of(Vec2(1e300, 0)), grid.column_of(Vec2(3, 0)));
  EXPECT_EQ(grid.row_of(Vec2(0, std::nan(""))), 0);
}

// A ring visits exactly the points whose bucket is at that Chebyshev distance (bucket indices
// from the points' coordinates, computed here), each once; restricted to a block, exactly those
// of them whose bucket lies in the block; a ring said to enclose the block meets none of it.
TEST(SpatialGrid, RingsVisitEachPointOfTheirBucketsOnceWithinABlock) {
  std::mt19937_64 rng(23);
  const std::vector<Vec2> team = random_team(rng, 400, 40.0);
  const SpatialGrid grid(team, 3.0);
  const auto bucket_of = [&](const Vec2& q) { return std::pair{grid.column_of(q), grid.row_of(q)}; };
  const SpatialGrid::Block block = grid.block_of(Vec2(5, 12), Vec2(22, 30));
  for (const Vec2& centre : {team[0], team[7], Vec2(0, 0), Vec2(40, 40)}) {
    const auto [column, row] = bucket_of(centre);
    for (std::int64_t ring = 0; ring < 16; ++ring) {
      std::vector<int> seen(team.size(), 0), seen_within(team.size(), 0);
      auto count_into = [&](std::vector<int>& counts) {
        return [&](std::span<const std::uint32_t> ids, std::span<const Vec2>) {
          for (const std::uint32_t id : ids) ++counts[id];
        };
      };
      grid.for_each_bucket_in_ring(column, row, ring, count_into(seen));
      grid.for_each_bucket_in_ring_within(column, row, ring, block, count_into(seen_within));
      bool meets_block = false;
      for (std::size_t i = 0; i < team.size(); ++i) {
        const auto [c, r] = bucket_of(team[i]);
        const bool on_ring = std::max(std::abs(c - column), std::abs(r - row)) == ring;
        const bool in_block = c >= block.column_lo && c <= block.column_hi && r >= block.row_lo && r <= block.row_hi;
        ASSERT_EQ(seen[i], on_ring ? 1 : 0) << "point " << i << " ring " << ring;
        ASSERT_EQ(seen_within[i], on_ring && in_block ? 1 : 0) << "point " << i << " ring " << ring;
        meets_block |= on_ring && in_block;
      }
      if (SpatialGrid::ring_encloses(column, row, ring, block)) {
        EXPECT_FALSE(meets_block) << "ring " << ring;
      }
    }
  }
}

TEST(ProximityGraph, LimitedDelaunayIsTheDelaunayGraphCutByRange) {
  std::mt19937_64 rng(17);
  const auto q = ConvexPolygon::rectangle(0, 0, 50, 50);
  const auto team = random_team(rng, 80, 50.0);
  const auto full = delaunay_graph(q, team);
  ASSERT_FALSE(full.empty());
  std::vector<Cell> unlimited;
  build_team_cells(q, team, kUnlimitedRange, unlimited);
  std::size_t previous = 0;
  for (const double R : {1.0, 4.0, 8.0, 16.0, 200.0}) {
    const auto limited = limited_delaunay_graph(q, team, R);
    EXPECT_TRUE(std::includes(full.begin(), full.end(), limited.begin(), limited.end()));
    EXPECT_GE(limited.size(), previous);
    previous = limited.size();
    // Definition on each Delaunay edge: in G_LD iff the shared Voronoi edge (read off the
    // unlimited cells, which the Boost cross-check validates) comes within R/2 of p_i.
    for (const auto& [i, j] : full) {
      const Cell& cell = unlimited[i];
      double closest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < cell.piece_count(); ++k) {
        if (cell.labels[k] != j) continue;
        const Vec2 a = cell.piece_start(k), d = cell.piece_end(k) - a;
        const double t = std::clamp((team[i] - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        closest = std::min(closest, (a + t * d - team[i]).norm());
      }
      if (std::abs(closest - R / 2) < 1e-9) continue;  // tangent: either answer is right
      const bool in_limited = std::binary_search(limited.begin(), limited.end(), GraphEdge{i, j});
      EXPECT_EQ(in_limited, closest < R / 2) << "edge " << i << "-" << j << " R " << R;
    }
  }
  EXPECT_EQ(previous, full.size());
}

TEST(ProximityGraph, SquareOfFourHasItsSidesAsDelaunayEdges) {
  const auto q = ConvexPolygon::rectangle(0, 0, 10, 10);
  const std::vector<Vec2> team = {{2.5, 2.5}, {7.5, 2.5}, {7.5, 7.5}, {2.5, 7.2}};
  const auto edges = delaunay_graph(q, team);
  const std::vector<GraphEdge> expected = {{0, 1}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  EXPECT_EQ(edges, expected);
}

}  // namespace
}  // namespace voroswarm::geometry

namespace voroswarm::geometry {
namespace {

// The signed shoelace sum of a cell's vertices: one number that any change of a vertex moves.
double shoelace(const Cell& cell) {
  double sum = 0.0;
  for (std::size_t k = 0; k < cell.piece_count(); ++k) sum += cross(cell.piece_start(k), cell.piece_end(k));
  return sum;
}

bool same_bytes(const Cell& a, const Cell& b) {
  return a.center_W == b.center_W && a.radius_m == b.radius_m && a.full_disk == b.full_disk &&
         a.vertices_W == b.vertices_W && a.labels == b.labels;
}

// Shared out over one, two or three threads (chunks of the bucket order, scratch per thread), the
// team's cells, the limited cells cut from unlimited ones and the per-agent results of a visit are
// the very bytes of the single-threaded build: 3000 agents, more than a chunk each.
TEST(TeamCells, AnyThreadCountGivesTheSameBytes) {
  std::mt19937_64 rng(5);
  const auto q = ConvexPolygon::rectangle(0, 0, 400, 400);
  const std::vector<Vec2> team = random_team(rng, 3000, 400.0);
  std::vector<Cell> serial, serial_unlimited, serial_limited;
  TeamCellsWorkspace workspace;
  build_team_cells(q, team, 6.0, workspace, serial);
  build_team_cells(q, team, kUnlimitedRange, workspace, serial_unlimited);
  limit_to_range(q, serial_unlimited, 6.0, workspace, serial_limited);
  for (const std::size_t threads : {1u, 2u, 3u}) {
    parallel::ThreadPool pool(threads);
    TeamCellsWorkspace shared;
    std::vector<Cell> cells, unlimited, limited;
    for (int repeat = 0; repeat < 2; ++repeat) {  // the second time in the storage of the first
      build_team_cells(q, team, 6.0, shared, cells, &pool);
      build_team_cells(q, team, kUnlimitedRange, shared, unlimited, &pool);
      limit_to_range(q, unlimited, 6.0, shared, limited, &pool);
      ASSERT_EQ(cells.size(), team.size());
      for (std::size_t i = 0; i < team.size(); ++i) {
        ASSERT_TRUE(same_bytes(cells[i], serial[i])) << "agent " << i << ", " << threads << " threads";
        ASSERT_TRUE(same_bytes(unlimited[i], serial_unlimited[i])) << "agent " << i;
        ASSERT_TRUE(same_bytes(limited[i], serial_limited[i])) << "agent " << i;
      }
    }
    struct Result {
      double area = -1.0;
      int visits = 0;
    };
    std::vector<Result> results(team.size());
    fill_from_team_cells(
        q, team, 6.0, shared, std::span<Result>(results),
        [](const Cell& cell, Result& r) {
          r.area = shoelace(cell);
          ++r.visits;
        },
        &pool);
    for (std::size_t i = 0; i < team.size(); ++i) {
      EXPECT_EQ(results[i].visits, 1);
      EXPECT_EQ(results[i].area, shoelace(serial[i]));
    }
  }
}

}  // namespace
}  // namespace voroswarm::geometry

namespace voroswarm::geometry {
namespace {

// The closest pair on the grid against every pair compared: dense teams, sparse ones (no two in
// neighbouring buckets), a coincident pair and fewer than two points.
TEST(ClosestPair, AgreesWithEveryPairCompared) {
  std::mt19937_64 rng(3);
  SpatialGrid grid;
  for (const int n : {2, 3, 10, 200, 3000}) {
    for (const double side : {10.0, 1000.0}) {
      const std::vector<Vec2> team = random_team(rng, n, side);
      double brute = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) brute = std::min(brute, (team[i] - team[j]).norm());
      EXPECT_EQ(closest_pair_distance(team, grid), brute) << n << " in " << side;
    }
  }
  const std::vector<Vec2> corners = {{0, 0}, {100, 0}, {0, 100}, {100, 100}, {100, 100.5}};
  EXPECT_EQ(closest_pair_distance(corners, grid), 0.5);
  EXPECT_EQ(closest_pair_distance(std::vector<Vec2>{{1, 1}, {1, 1}}, grid), 0.0);
  EXPECT_TRUE(std::isinf(closest_pair_distance(std::vector<Vec2>{{1, 1}}, grid)));
}

}  // namespace
}  // namespace voroswarm::geometry
