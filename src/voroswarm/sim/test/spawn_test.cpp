#include "voroswarm/sim/spawn.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "voroswarm/geometry/hilbert_curve.hpp"

namespace voroswarm::sim {
namespace {

scenario::Scenario square_scenario(const std::string& team_yaml, std::uint64_t seed = 1) {
  scenario::Scenario s = scenario::parse_scenario("domain: {square: 50}\nteam: " + team_yaml + "\n", "s.yaml");
  s.seed = seed;
  return s;
}

// The error of reading the team and placing it, whichever finds it.
std::string error_of(const std::string& team_yaml) {
  try {
    initial_positions(square_scenario(team_yaml));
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

// Thousands of agents packed near the limit of random placement: no pair closer than the
// separation, checked pair by pair.
TEST(Spawn, ADenseTeamKeepsEveryPairApart) {
  const scenario::Scenario s = square_scenario("{count: 1500, spawn: {radius: 30, min_separation: 1}}");
  const std::vector<Vec2> p = initial_positions(s);
  ASSERT_EQ(p.size(), 1500u);
  double closest_sq = 1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) closest_sq = std::min(closest_sq, (p[i] - p[j]).squaredNorm());
  EXPECT_GE(closest_sq, 1.0);
  EXPECT_LT(closest_sq, 1.01);  // the disk is crowded: some pair sits near the separation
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
  EXPECT_EQ(error_of("{count: 60, spawn: {radius: 2, min_separation: 1}}").substr(0, 40), "s.yaml:2: team.spawn: could place only 1");
  // What the file alone shows to be impossible is found when it is read, at its line.
  EXPECT_EQ(error_of("{count: 3, spawn: {center: [60, 5]}}"), "s.yaml:2: team.spawn.center: (60, 5) lies outside the domain");
  EXPECT_EQ(error_of("{positions: [[1, 1], [51, 2]]}"), "s.yaml:2: team.positions: [1] = (51, 2) lies outside the domain");
  EXPECT_EQ(error_of("{positions: [[1, 1], [3, 2], [1, 1]]}"), "s.yaml:2: team.positions: [2] = (1, 1) coincides with [0]");
  EXPECT_EQ(error_of("{count: 3, spawn: {radius: 0, min_separation: 0}}"),
            "s.yaml:2: team.spawn.radius: 0 puts every drone on one point; give a radius > 0");
}

// The same draws, numbered along the curve once the team is large: neighbours in number are then
// neighbours in space. The smaller team keeps its draw order, whose consecutive drones lie as far
// apart as any two.
TEST(Spawn, ALargeTeamIsNumberedAlongAHilbertCurve) {
  const std::string team = "{count: " + std::to_string(kHilbertNumberedTeam) + ", spawn: {radius: 20, min_separation: 0.5}}";
  const std::string smaller = "{count: " + std::to_string(kHilbertNumberedTeam - 1) + ", spawn: {radius: 20, min_separation: 0.5}}";
  const std::vector<Vec2> large = initial_positions(square_scenario(team)), drawn = initial_positions(square_scenario(smaller));
  for (const Vec2& q : drawn) EXPECT_NE(std::find(large.begin(), large.end(), q), large.end());
  const std::vector<std::uint32_t> order = geometry::hilbert_order(large);
  for (std::uint32_t k = 0; k < order.size(); ++k) ASSERT_EQ(order[k], k);
  auto mean_step = [](const std::vector<Vec2>& p) {
    double sum = 0.0;
    for (std::size_t k = 1; k < p.size(); ++k) sum += (p[k] - p[k - 1]).norm();
    return sum / static_cast<double>(p.size() - 1);
  };
  EXPECT_GT(mean_step(drawn), 15.0);  // 0.905 R for two uniform points in a disk of radius R
  EXPECT_LT(mean_step(large), 2.0);   // about the spacing, 0.56 m, and a few longer jumps
}

// A disk far larger than Q still places the team quickly, uniformly over Q.
TEST(Spawn, AHugeDiskPlacesTheTeamAllOverTheDomain) {
  const std::vector<Vec2> p = initial_positions(square_scenario("{count: 200, spawn: {radius: 1e12, min_separation: 0.5}}"));
  ASSERT_EQ(p.size(), 200u);
  int left = 0;
  for (const Vec2& q : p) left += q.x() < 25.0;
  EXPECT_NEAR(left, 100, 30);  // binomial(200, 1/2): within 4 standard deviations
}

}  // namespace
}  // namespace voroswarm::sim
