// Property test of the team's cells over seeded random teams with the degenerate cases planted:
// coincident agents, collinear runs, agents on Q's edges and corners and outside Q, at scales
// from 1e-9 to 1e9 m. With an unlimited range the cells partition Q (their areas sum to |Q| to
// 1e-12 relative); with any range nothing is NaN and each cell equals its definition
// (V_i ∩ Q ∩ B(p_i, r)) at random sample points.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "voroswarm/density/moments.hpp"
#include "voroswarm/geometry/team_cells.hpp"
#include "voroswarm/geometry/test/cell_membership.hpp"

namespace voroswarm::density {
namespace {

// A team of n in the unit square [0, 1]², with about a third of its agents planted on one of
// the degenerate placements, then scaled by `scale`.
std::vector<Vec2> planted_team(std::mt19937_64& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec2> team;
  while (static_cast<int>(team.size()) < n) {
    const double kind = u(rng);
    if (kind < 0.6 || team.empty()) {
      team.emplace_back(u(rng), u(rng));
    } else if (kind < 0.7) {
      team.push_back(team[static_cast<std::size_t>(u(rng) * static_cast<double>(team.size()))]);  // coincident
    } else if (kind < 0.8) {
      const double y = u(rng);  // a collinear run of three
      for (int k = 0; k < 3; ++k) team.emplace_back(0.2 + 0.3 * k, y);
    } else if (kind < 0.88) {
      team.emplace_back(u(rng), 0.0);  // on an edge
    } else if (kind < 0.92) {
      team.emplace_back(u(rng) < 0.5 ? 0.0 : 1.0, u(rng) < 0.5 ? 0.0 : 1.0);  // on a corner
    } else {
      team.emplace_back(-1.0 + 3.0 * u(rng), 1.0 + 2.0 * u(rng));  // outside
    }
  }
  team.resize(static_cast<std::size_t>(n));
  for (Vec2& p : team) p *= scale;
  return team;
}

TEST(TeamPartition, CellsTileQAndMatchTheirDefinitionAtEveryScale) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const double scale : {1e-9, 1e-3, 1.0, 1e3, 1e9}) {
    const geometry::ConvexPolygon q = geometry::ConvexPolygon::rectangle(0, 0, scale, scale);
    for (int trial = 0; trial < 12; ++trial) {
      const int n = 2 + static_cast<int>(u(rng) * 30);
      const std::vector<Vec2> team = planted_team(rng, n, scale);
      std::vector<geometry::Cell> cells;
      geometry::build_team_cells(q, team, geometry::kUnlimitedRange, cells);
      double area = 0;
      for (const geometry::Cell& cell : cells) {
        for (const Vec2& v : cell.vertices_W) ASSERT_TRUE(v.allFinite());
        const CellMoments m = uniform_moments(cell);
        ASSERT_TRUE(std::isfinite(m.mass) && m.first.allFinite());
        area += m.mass;
      }
      EXPECT_NEAR(area, scale * scale, 1e-12 * scale * scale) << "scale " << scale << ", trial " << trial;
      for (const double r : {geometry::kUnlimitedRange, 0.15 * scale}) {
        if (std::isfinite(r)) geometry::build_team_cells(q, team, r, cells);
        for (int s = 0; s < 200; ++s) {
          const Vec2 x(scale * u(rng), scale * u(rng));
          const std::size_t i = static_cast<std::size_t>(u(rng) * n);
          const auto truth = geometry::testing::inside_by_definition(q, team, i, r, x, 1e-9 * scale);
          if (!truth) continue;
          ASSERT_EQ(geometry::cell_contains(cells[i], x), *truth)
              << "scale " << scale << ", trial " << trial << ", agent " << i << ", r " << r;
        }
      }
    }
  }
}

}  // namespace
}  // namespace voroswarm::density
