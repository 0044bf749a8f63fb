#include "voroswarm/geometry/limited_cell.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "voroswarm/geometry/test/cell_membership.hpp"

namespace voroswarm::geometry {
namespace {

std::vector<NeighbourPosition> everyone_but(std::span<const Vec2> team, std::size_t self) {
  std::vector<NeighbourPosition> out;
  for (std::size_t j = 0; j < team.size(); ++j)
    if (j != self) out.push_back({static_cast<std::int32_t>(j), team[j]});
  return out;
}

Cell cell_of(const ConvexPolygon& q, std::span<const Vec2> team, std::size_t i, double r) {
  CellWorkspace ws;
  Cell cell;
  const auto others = everyone_but(team, i);
  build_cell(q, static_cast<std::int32_t>(i), team[i], others, r, ws, cell);
  return cell;
}

void expect_finite(const Cell& cell) {
  for (const Vec2& v : cell.vertices_W) ASSERT_TRUE(v.allFinite());
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    if (cell.is_arc(k)) {
      ASSERT_TRUE(std::isfinite(arc_sweep(cell, k)));
    }
  }
}

// Arc ends are the vertices the straight pieces end at; they must lie on the circle to rounding,
// or a boundary integral around the cell would not close (a near-tangent crossing from the
// quadratic alone is off by up to √ε·r).
void expect_arcs_end_on_the_circle(const Cell& cell) {
  const double tolerance = 4e-16 * (cell.center_W.norm() + cell.radius_m);
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    if (!cell.is_arc(k)) continue;
    EXPECT_NEAR((cell.piece_start(k) - cell.center_W).norm(), cell.radius_m, tolerance);
    EXPECT_NEAR((cell.piece_end(k) - cell.center_W).norm(), cell.radius_m, tolerance);
  }
}

TEST(LimitedCell, NearTangentCrossingsLandOnTheCircle) {
  // An edge grazing the circle from outside, at depths down to 1e-14 r.
  const auto q = ConvexPolygon::rectangle(-10, -10, 10, 10);
  for (double depth = 1e-2; depth > 1e-14; depth *= 0.1) {
    const std::vector<Vec2> team = {{0.3, 0.1}, {0.3, 0.1 + 2.0 * (1.0 - depth)}};  // bisector at y = 0.1 + r − depth r
    const Cell cell = cell_of(q, team, 0, 1.0);
    expect_arcs_end_on_the_circle(cell);
  }
}

TEST(LimitedCell, SingleAgentWithoutRangeIsTheDomain) {
  const auto q = ConvexPolygon::rectangle(0, 0, 50, 50);
  const std::vector<Vec2> team = {{10, 10}};
  const Cell cell = cell_of(q, team, 0, kUnlimitedRange);
  ASSERT_EQ(cell.piece_count(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(cell.vertices_W[k], q.vertex(k));
    EXPECT_EQ(cell.labels[k], kDomainEdge);
  }
}

TEST(LimitedCell, RangeBelowEveryNeighbourDistanceGivesTheFullDisk) {
  const auto q = ConvexPolygon::rectangle(0, 0, 50, 50);
  const std::vector<Vec2> team = {{25, 25}, {40, 25}, {25, 5}};
  const Cell cell = cell_of(q, team, 0, 5.0);
  EXPECT_TRUE(cell.full_disk);
  EXPECT_EQ(cell.piece_count(), 0u);
}

TEST(LimitedCell, RangeContainingTheDomainGivesThePolygon) {
  const auto q = ConvexPolygon::rectangle(0, 0, 10, 10);
  const std::vector<Vec2> team = {{2, 5}, {8, 5}};
  const Cell cell = cell_of(q, team, 0, 1e6);
  ASSERT_EQ(cell.piece_count(), 4u);
  int bisector_pieces = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_FALSE(cell.is_arc(k));
    if (cell.labels[k] == 1) {
      ++bisector_pieces;
      EXPECT_DOUBLE_EQ(cell.piece_start(k).x(), 5.0);
      EXPECT_DOUBLE_EQ(cell.piece_end(k).x(), 5.0);
    }
  }
  EXPECT_EQ(bisector_pieces, 1);
}

TEST(LimitedCell, VertexExactlyOnTheCircleGivesAQuarterDisk) {
  const auto q = ConvexPolygon::rectangle(0, 0, 1, 1);
  const std::vector<Vec2> team = {{0, 0}};
  const Cell cell = cell_of(q, team, 0, 1.0);
  ASSERT_EQ(cell.piece_count(), 3u);
  int arcs = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    if (!cell.is_arc(k)) continue;
    ++arcs;
    EXPECT_NEAR(arc_sweep(cell, k), std::numbers::pi / 2, 1e-12);
  }
  EXPECT_EQ(arcs, 1);
}

TEST(LimitedCell, SingleChordCutsTheDiskOnce) {
  const auto q = ConvexPolygon::rectangle(0, 0, 10, 10);
  const std::vector<Vec2> team = {{5, 1}};
  const Cell cell = cell_of(q, team, 0, 2.0);  // only the bottom edge y = 0 cuts the disk
  ASSERT_EQ(cell.piece_count(), 2u);
  const std::size_t arc = cell.is_arc(0) ? 0 : 1;
  EXPECT_NEAR(arc_sweep(cell, arc), 2 * std::numbers::pi - 2 * std::acos(0.5), 1e-12);
}

TEST(LimitedCell, CoincidentAgentsSplitTheirCellIntoComplementaryHalves) {
  const auto q = ConvexPolygon::rectangle(0, 0, 10, 10);
  const std::vector<Vec2> team = {{4, 4}, {4, 4}};
  const Cell a = cell_of(q, team, 0, kUnlimitedRange);
  const Cell b = cell_of(q, team, 1, kUnlimitedRange);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 10);
  int in_a = 0, in_b = 0;
  for (int s = 0; s < 2000; ++s) {
    const Vec2 x(u(rng), u(rng));
    const bool ia = cell_contains(a, x), ib = cell_contains(b, x);
    EXPECT_NE(ia, ib) << "point " << x.transpose() << " in both or neither";
    in_a += ia;
    in_b += ib;
  }
  EXPECT_GT(in_a, 100);
  EXPECT_GT(in_b, 100);
}

TEST(LimitedCell, AgentFarOutsideTheDomainWithANeighbourInsideHasAnEmptyCell) {
  const auto q = ConvexPolygon::rectangle(0, 0, 10, 10);
  const std::vector<Vec2> team = {{100, 5}, {9, 5}};
  EXPECT_TRUE(cell_of(q, team, 0, kUnlimitedRange).empty());
  EXPECT_TRUE(cell_of(q, team, 0, 20.0).empty());
}

TEST(LimitedCell, NearlyCoincidentAgentsStillPartitionTheirCell) {
  const auto q = ConvexPolygon::rectangle(0, 0, 10, 10);
  const std::vector<Vec2> team = {{5, 5}, {5 + 1e-9, 5 + 1e-9}, {8, 2}};
  for (const double r : {kUnlimitedRange, 3.0}) {
    const Cell a = cell_of(q, team, 0, r), b = cell_of(q, team, 1, r);
    expect_finite(a);
    expect_finite(b);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0, 10);
    for (int s = 0; s < 500; ++s) {
      const Vec2 x(u(rng), u(rng));
      if (std::abs((x - team[0]).norm() - (x - team[1]).norm()) < 1e-7) continue;
      EXPECT_FALSE(cell_contains(a, x) && cell_contains(b, x)) << x.transpose();
    }
  }
}

TEST(LimitedCell, AgentsOnTheBoundaryAndAtCornersHaveValidCells) {
  const auto q = ConvexPolygon::rectangle(0, 0, 10, 10);
  const std::vector<Vec2> team = {{0, 0}, {5, 0}, {10, 5}, {10, 10}, {0, 7}};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 10);
  for (const double r : {kUnlimitedRange, 2.0, 6.0}) {
    for (std::size_t i = 0; i < team.size(); ++i) {
      const Cell cell = cell_of(q, team, i, r);
      ASSERT_FALSE(cell.empty());
      expect_finite(cell);
      for (int s = 0; s < 300; ++s) {
        const Vec2 x(u(rng), u(rng));
        const auto truth = testing::inside_by_definition(q, team, i, r, x, 1e-7);
        if (!truth) continue;
        ASSERT_EQ(cell_contains(cell, x), *truth) << "agent " << i << " r " << r;
      }
    }
  }
}

// Area of a limited cell: the polygon through its vertices plus a circular segment
// (r²/2)(θ − sin θ) for each arc of sweep θ.
double cell_area(const Cell& cell) {
  if (cell.full_disk) return std::numbers::pi * cell.radius_m * cell.radius_m;
  double twice = 0, segments = 0;
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    twice += cross(cell.piece_start(k) - cell.center_W, cell.piece_end(k) - cell.center_W);
    if (cell.is_arc(k)) {
      const double theta = arc_sweep(cell, k);
      segments += 0.5 * cell.radius_m * cell.radius_m * (theta - std::sin(theta));
    }
  }
  return 0.5 * twice + segments;
}

// An agent on an edge of a 50 m square keeps half its disk and one on a corner a quarter, down
// to ranges far below the domain's size (the chord's discriminant must not cancel away).
TEST(LimitedCell, TinyRangesOnAnEdgeOrACornerKeepTheirHalfOrQuarterDisk) {
  const auto q = ConvexPolygon::rectangle(0, 0, 50, 50);
  const std::vector<Vec2> team = {{0, 25}, {0, 0}, {25, 25}};
  for (const double r : {1e-3, 1e-6, 1e-7, 1e-9}) {
    const double disk = std::numbers::pi * r * r;
    EXPECT_NEAR(cell_area(cell_of(q, team, 0, r)) / disk, 0.5, 1e-9) << "edge, r = " << r;
    EXPECT_NEAR(cell_area(cell_of(q, team, 1, r)) / disk, 0.25, 1e-9) << "corner, r = " << r;
    EXPECT_NEAR(cell_area(cell_of(q, team, 2, r)) / disk, 1.0, 1e-9) << "inside, r = " << r;
  }
}

// A domain of 200 vertices (beyond the 64 of the clipper's one-run path, so its edge-by-edge path
// runs): the unlimited cells partition it, and each agrees with the definition.
TEST(LimitedCell, CellsOfAManySidedDomainPartitionIt) {
  std::vector<Vec2> circle;
  for (int k = 0; k < 200; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / 200.0;
    circle.emplace_back(30.0 + 20.0 * std::cos(angle), -7.0 + 20.0 * std::sin(angle));
  }
  const auto q = ConvexPolygon::from_vertices(circle);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec2> team;
  for (int k = 0; k < 12; ++k) {
    const double radius = 20.0 * std::sqrt(unit(rng)), angle = 2.0 * std::numbers::pi * unit(rng);
    team.emplace_back(30.0 + radius * std::cos(angle), -7.0 + radius * std::sin(angle));
  }
  double shoelace_total = 0.0;
  for (std::size_t i = 0; i < team.size(); ++i) {
    const Cell cell = cell_of(q, team, i, kUnlimitedRange);
    expect_finite(cell);
    for (std::size_t k = 0; k < cell.piece_count(); ++k) shoelace_total += 0.5 * cross(cell.piece_start(k), cell.piece_end(k));
    for (int s = 0; s < 200; ++s) {
      const Vec2 x(10.0 + 40.0 * unit(rng), -27.0 + 40.0 * unit(rng));
      const auto truth = testing::inside_by_definition(q, team, i, kUnlimitedRange, x, 1e-7);
      if (!truth) continue;
      ASSERT_EQ(cell_contains(cell, x), *truth) << "agent " << i << " at " << x.transpose();
    }
  }
  const double regular_polygon_area = 0.5 * 200 * 20.0 * 20.0 * std::sin(2.0 * std::numbers::pi / 200.0);
  EXPECT_NEAR(shoelace_total, regular_polygon_area, 1e-9 * regular_polygon_area);
}

// Property test: for random teams (some agents outside Q, clustered, collinear, coincident), the
// stored cell and the definition agree at random sample points away from boundaries.
class RandomTeams : public ::testing::TestWithParam<int> {};

TEST_P(RandomTeams, StoredCellMatchesTheDefinition) {
  const int family = GetParam();
  std::mt19937_64 rng(1234 + family);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::vector<Vec2> hexagon = {{0, 0}, {40, -5}, {60, 15}, {50, 45}, {15, 50}, {-5, 25}};
  const auto q = ConvexPolygon::from_vertices(hexagon);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + static_cast<int>(unit(rng) * 25);
    std::vector<Vec2> team;
    for (int k = 0; k < n; ++k) {
      switch (family) {
        case 0: team.emplace_back(-10 + 80 * unit(rng), -15 + 75 * unit(rng)); break;     // some outside
        case 1: team.emplace_back(25 + 3 * unit(rng), 20 + 3 * unit(rng)); break;          // clustered
        case 2: team.emplace_back(5 + 2.0 * k, 5 + 1.5 * k); break;                         // collinear
        default: team.emplace_back(std::round(10 + 30 * unit(rng)), std::round(10 + 30 * unit(rng)));  // ties
      }
    }
    const double ranges[] = {kUnlimitedRange, 0.5, 3.0, 12.0, 35.0, 1e4};
    const double r = ranges[trial % 6];
    for (std::size_t i = 0; i < team.size(); ++i) {
      const Cell cell = cell_of(q, team, i, r);
      expect_finite(cell);
      expect_arcs_end_on_the_circle(cell);
      for (int s = 0; s < 150; ++s) {
        const Vec2 x(-10 + 80 * unit(rng), -15 + 75 * unit(rng));
        const auto truth = testing::inside_by_definition(q, team, i, r, x, 1e-7);
        if (!truth) continue;
        ASSERT_EQ(cell_contains(cell, x), *truth)
            << "family " << family << " trial " << trial << " agent " << i << " r " << r << " at " << x.transpose();
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Families, RandomTeams, ::testing::Values(0, 1, 2, 3));

}  // namespace
}  // namespace voroswarm::geometry
