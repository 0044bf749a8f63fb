#include "voroswarm/sim/spawn.hpp"

#include <gtest/gtest.h>

namespace voroswarm::sim {
namespace {

scenario::Scenario square_scenario(const std::string& team_yaml, std::uint64_t seed = 1) {
  scenario::Scenario s = scenario::parse_scenario("domain: {square: 50}\nteam: " + team_yaml + "\n", "s.yaml");
  s.seed = seed;
  return s;
}

std::string error_of(const scenario::Scenario& s) {
  try {
    initial_positions(s);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Spawn, PlacesTheTeamInTheDiskAndInsideQAtTheMinimumSeparation) {
  // The disk around (2, 2) pokes out of Q: every agent must still land inside.
  const scenario::Scenario s = square_scenario("{count: 64, spawn: {center: [2, 2], radius: 6, min_separation: 0.8}}");
  const std::vector<Vec2> p = initial_positions(s);
  ASSERT_EQ(p.size(), 64u);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_TRUE(s.coverage.domain.contains(p[i])) << i;
    EXPECT_LE((p[i] - Vec2(2, 2)).norm(), 6.0) << i;
    for (std::size_t j = 0; j < i; ++j) EXPECT_GE((p[i] - p[j]).norm(), 0.8) << i << " " << j;
  }
}

TEST(Spawn, IsAFunctionOfTheSeed) {
  const auto a = initial_positions(square_scenario("{count: 8}", 3));
  EXPECT_EQ(a, initial_positions(square_scenario("{count: 8}", 3)));
  EXPECT_NE(a, initial_positions(square_scenario("{count: 8}", 4)));
  // Default centre: the centroid of Q.
  for (const Vec2& p : a) EXPECT_LE((p - Vec2(25, 25)).norm(), 5.0);
}

TEST(Spawn, RefusesWhatCannotBeDone) {
  // 60 agents 1 m apart need about 52 m² at the densest packing; a disk of radius 2 has 12.6.
  EXPECT_NE(error_of(square_scenario("{count: 60, spawn: {radius: 2, min_separation: 1}}"))
                .find("team.spawn: could place only"), std::string::npos);
  EXPECT_EQ(error_of(square_scenario("{count: 3, spawn: {center: [60, 5]}}")),
            "team.spawn.center: (60, 5) lies outside the domain");
  EXPECT_EQ(error_of(square_scenario("{positions: [[1, 1], [51, 2]]}")), "team.positions[1]: (51, 2) lies outside the domain");
  EXPECT_EQ(error_of(square_scenario("{positions: [[1, 1], [3, 2], [1, 1]]}")),
            "team.positions[2]: (1, 1) coincides with team.positions[0]");
}

}  // namespace
}  // namespace voroswarm::sim
