// The safety filter in whole runs (thesis 4.2.4.1): with position noise and radio latency on, no
// two drones ever come closer than D_s, checked at every physics step against the truth.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "voroswarm/sim/run.hpp"
#include "voroswarm/sim/simulation.hpp"

namespace voroswarm::sim {
namespace {

// Twelve drones drawn to one narrow Gaussian crowd into it: Lloyd alone packs them closer than
// 2 m; with the filter on no pair ever is.
const char* kCrowding = R"(
duration: 40
domain: {square: 60}
density: {gaussians: [{mean: [30, 30], sigma: 0.7}], uniform: 1e-6}
team: {count: 12, spawn: {radius: 20, min_separation: 4}}
controller: {gain: 1, max_speed: 3}
radio: {range: 30, latency: 0.05}
noise: {position: 0.05}
)";

double closest_over_every_step(const scenario::Scenario& s) {
  Simulation sim(s);
  double closest = std::numeric_limits<double>::infinity();
  while (!sim.finished()) {
    sim.step();
    const auto p = sim.true_positions_W();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) closest = std::min(closest, (p[i] - p[j]).norm());
  }
  return closest;
}

TEST(Safety, NoPairEverComesCloserThanTheSafetyDistance) {
  for (const char* seed : {"seed=1", "seed=2", "seed=3"}) {
    const scenario::Scenario free = scenario::parse_scenario(kCrowding, "crowd.yaml", std::vector<std::string>{seed});
    const scenario::Scenario safe = scenario::parse_scenario(kCrowding, "crowd.yaml", std::vector<std::string>{seed, "safety.enabled=true"});
    EXPECT_LT(closest_over_every_step(free), 2.0) << seed;  // the filter has work to do
    const double closest = closest_over_every_step(safe);
    EXPECT_GE(closest, 2.0) << seed;
    // summary.json's figure, sampled at the metrics rate, is no lower than the per-step truth.
    const RunResult r = run_scenario(safe);
    EXPECT_GE(r.closest_approach_m, closest) << seed;
    EXPECT_LT(r.closest_approach_m, 3.5) << seed;  // and it did crowd up to the margin
  }
}

}  // namespace
}  // namespace voroswarm::sim

namespace voroswarm::sim {
namespace {

// A drone drawn to a target behind a rock flies through it without the filter, and around it,
// never within D_s of its edge, with the filter (every physics step against the truth).
TEST(Safety, ADroneKeepsClearOfAnObstacleItSees) {
  const char* rock = R"(
duration: 40
domain: {square: 60}
density: {gaussians: [{mean: [50, 30], sigma: 3}], uniform: 1e-6}
team: {positions: [[10, 30]]}
controller: {gain: 1, max_speed: 3}
noise: {position: 0.05}
obstacles: [{center: [30, 30.5], radius: 4}]
)";
  auto clearance = [&](bool safe) {
    Simulation sim(scenario::parse_scenario(rock, "rock.yaml", std::vector<std::string>{safe ? "safety.enabled=true" : "safety.enabled=false"}));
    double least = std::numeric_limits<double>::infinity();
    while (!sim.finished()) {
      sim.step();
      least = std::min(least, (sim.true_positions_W()[0] - Vec2(30, 30.5)).norm() - 4.0);
    }
    return std::pair(least, sim.true_positions_W()[0]);
  };
  const auto [through, end_free] = clearance(false);
  const auto [around, end_safe] = clearance(true);
  EXPECT_LT(through, 0.0);
  EXPECT_GE(around, 2.0);
  EXPECT_GT(end_safe.x(), 40.0);  // and it got past
  const RunResult r = run_scenario(scenario::parse_scenario(rock, "rock.yaml", std::vector<std::string>{"safety.enabled=true"}));
  EXPECT_GE(r.obstacle_clearance_m, around);
}

}  // namespace
}  // namespace voroswarm::sim
