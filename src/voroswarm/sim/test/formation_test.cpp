// Clustered formations in whole runs (thesis 4.2.6): every example of examples/formations, over
// seeds and flown by quadrotors, with position noise and radio latency on, checked at every
// physics step against the truth: no two drones closer than D_s, no drone closer than D_s to an
// obstacle's edge, no mates farther apart than R_c.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "voroswarm/scenario/yaml_reader.hpp"
#include "voroswarm/sim/run.hpp"
#include "voroswarm/sim/simulation.hpp"

namespace voroswarm::sim {
namespace {

scenario::Scenario example(const std::string& name, std::vector<std::string> sets = {}) {
  const std::string path = VOROSWARM_SOURCE_DIR "/examples/formations/" + name;
  return scenario::parse_scenario(scenario::slurp(path), path, sets);
}

struct Extremes {
  double closest_m = std::numeric_limits<double>::infinity();    // between any two drones
  double clearance_m = std::numeric_limits<double>::infinity();  // to an obstacle's edge
  double longest_link_m = 0.0;                                   // between mates
};

Extremes extremes_over_every_step(const scenario::Scenario& s) {
  Simulation sim(s);
  Extremes e;
  const agent::FormationConfig& f = s.clusters;
  while (!sim.finished()) {
    sim.step();
    const auto p = sim.true_positions_W();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!sim.in_mission()[i]) continue;
      for (const agent::Obstacle& o : s.obstacles) e.clearance_m = std::min(e.clearance_m, (p[i] - o.center_W).norm() - o.radius_m);
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        if (!sim.in_mission()[j]) continue;
        const double d = (p[i] - p[j]).norm();
        e.closest_m = std::min(e.closest_m, d);
        if (f.cluster_of(sim.agent(i).id()) == f.cluster_of(sim.agent(j).id())) e.longest_link_m = std::max(e.longest_link_m, d);
      }
    }
  }
  return e;
}

TEST(Formation, NoExampleEverBreaksTheSafetyDistanceOrALink) {
  for (const char* name : {"single_cluster.yaml", "four_gaussians.yaml", "single_gaussian.yaml", "crossing.yaml"})
    for (const char* seed : {"seed=1", "seed=2", "seed=3", "vehicle.model=quadrotor"}) {
      const scenario::Scenario s = example(name, {seed});
      ASSERT_GT(s.noise.position_m, 0.0) << name;
      ASSERT_GT(s.radio.latency_s, 0.0) << name;
      const Extremes e = extremes_over_every_step(s);
      EXPECT_GE(e.closest_m, s.safety.min_separation_m) << name << " " << seed;
      EXPECT_GE(e.clearance_m, s.safety.min_separation_m) << name << " " << seed;
      EXPECT_LE(e.longest_link_m, s.clusters.link_range_m) << name << " " << seed;
      EXPECT_GT(e.longest_link_m, 0.8 * s.clusters.link_range_m) << name << " " << seed;  // the link range was tested
      // summary.json's figures, sampled at the metrics rate, lie within the per-step extremes.
      const RunResult r = run_scenario(s);
      EXPECT_GE(r.closest_approach_m, e.closest_m) << name;
      EXPECT_LE(r.longest_link_m, e.longest_link_m) << name;
    }
}

// Each cluster ends on a Gaussian of its own: the virtual agents' final positions are the four
// means, one each, and the formations are back in shape (RMS error of the mates' distances
// against D_des = 5√3 m under 0.3 m).
TEST(Formation, FourClustersShareFourGaussians) {
  const scenario::Scenario s = example("four_gaussians.yaml");
  const RunResult r = run_scenario(s);
  ASSERT_EQ(r.virtual_tracks_W.size(), 4u);
  std::vector<bool> taken(4, false);
  for (const std::vector<Vec2>& track : r.virtual_tracks_W) {
    double nearest = std::numeric_limits<double>::infinity();
    std::size_t which = 0;
    for (std::size_t g = 0; g < 4; ++g) {
      const double d = (track.back() - s.coverage.density.gaussians[g].mean_W()).norm();
      if (d < nearest) nearest = d, which = g;
    }
    EXPECT_LT(nearest, 1.0);
    EXPECT_FALSE(taken[which]);
    taken[which] = true;
  }
  EXPECT_LT(r.formation_error_m, 0.3);
}

// Two clusters meet head-on twice a lap (at t = π R / 2v ≈ 31 s and three times that): the
// formations yield (ν rises above 2 m²) and close up again: ν back under 1 m², every mate within
// 1 m of D_des, until the next meeting and at the end.
TEST(Formation, CrossingClustersRecoverTheirFormation) {
  const RunResult r = run_scenario(example("crossing.yaml"));
  auto worst_nu = [&](std::size_t k) {
    double worst = 0.0;
    for (const SafetySample& d : r.safety[k])
      if (std::isfinite(d.nu_m2)) worst = std::max(worst, static_cast<double>(d.nu_m2));
    return worst;
  };
  double during = 0.0, between = 0.0, at_end = 0.0;
  for (std::size_t k = 0; k < r.safety_t_s.size(); ++k) {
    const double t = r.safety_t_s[k];
    if (t > 25 && t < 45) during = std::max(during, worst_nu(k));
    if (t > 50 && t < 90) between = std::max(between, worst_nu(k));
    if (t > 130) at_end = std::max(at_end, worst_nu(k));
  }
  EXPECT_GT(during, 2.0);
  EXPECT_LT(between, 1.0);
  EXPECT_LT(at_end, 1.0);
}

// Two drones sent straight at each other, in perfect symmetry (no noise): a barrier alone stops
// them nose to nose for good; held up, each turns its command the same way and they pass on
// their right, never within D_s.
TEST(Formation, TwoDronesHeadOnPassOnTheirRight) {
  const char* head_on = R"(
duration: 60
domain: {square: 50}
density: {uniform: 1}
sensing: {range: 10}
team: {positions: [[10, 25], [40, 25]]}
controller: {gain: 1, max_speed: 1}
radio: {range: 20}
safety: {enabled: true}
clusters:
  size: 1
  paths: [{waypoints: [[10, 25], [40, 25]], speed: 0.8}, {waypoints: [[40, 25], [10, 25]], speed: 0.8}]
)";
  Simulation sim(scenario::parse_scenario(head_on, "head_on.yaml"));
  double closest = std::numeric_limits<double>::infinity(), lowest_y = 25.0;
  while (!sim.finished()) {
    sim.step();
    const auto p = sim.true_positions_W();
    closest = std::min(closest, (p[0] - p[1]).norm());
    lowest_y = std::min(lowest_y, p[0].y());
  }
  EXPECT_GE(closest, 2.0);
  EXPECT_GT(sim.true_positions_W()[0].x(), 38.0);
  EXPECT_LT(sim.true_positions_W()[1].x(), 12.0);
  EXPECT_LT(lowest_y, 24.0);  // drone 0 flies +x: its right is −y
}

// The leader fails: the next id leads from the virtual agent it last heard, and the cluster
// still reaches the Gaussian. No jump in ψ at the hand-over (at most what one tick of Lloyd at
// the speed cap moves it, between two log samples), and it ends within 1 m of the mean.
TEST(Formation, WhenTheLeaderFailsAMateTakesOverTheVirtualAgent) {
  const scenario::Scenario s = example("single_cluster.yaml", {"events=[{t: 20, fail: 0}]"});
  const RunResult r = run_scenario(s);
  ASSERT_EQ(r.virtual_tracks_W.size(), 1u);
  const std::vector<Vec2>& psi = r.virtual_tracks_W[0];
  const double per_sample_m = s.controller.law.max_speed / s.log_rate_hz;
  std::size_t first = 0;  // no news before the first control tick
  while (first < psi.size() && !psi[first].allFinite()) ++first;
  ASSERT_LE(first, 1u);
  for (std::size_t k = first + 1; k < psi.size(); ++k) EXPECT_LE((psi[k] - psi[k - 1]).norm(), per_sample_m + 1e-9) << k;
  EXPECT_LT((psi.back() - s.coverage.density.gaussians[0].mean_W()).norm(), 1.0);
  Simulation sim(s);
  while (!sim.finished()) sim.step();
  EXPECT_FALSE(sim.in_mission()[0]);
  EXPECT_TRUE(sim.agent(1).cluster().leads);
  EXPECT_FALSE(sim.agent(2).cluster().leads);
}

}  // namespace
}  // namespace voroswarm::sim
