// Time-varying coverage (thesis 4.1): targets in the world, the ground station's updates, drones
// lost and joined, and the measures of how the team tracks.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "voroswarm/scenario/yaml_reader.hpp"
#include "voroswarm/sim/run.hpp"
#include "voroswarm/sim/simulation.hpp"
#include "voroswarm/sim/test/csv_rows.hpp"

namespace voroswarm::sim {
namespace {

scenario::Scenario example(const std::string& name, std::vector<std::string> sets = {}) {
  const std::string path = VOROSWARM_SOURCE_DIR "/examples/tracking/" + name;
  return scenario::parse_scenario(scenario::slurp(path), path, sets);
}

const MetricsSample& at_time(const RunResult& r, double t_s) {
  for (const MetricsSample& m : r.metrics)
    if (std::abs(m.t_s - t_s) < 1e-6) return m;
  throw std::runtime_error("no sample at " + std::to_string(t_s));
}

// The world's target, read from the example file, is where the closed form of a circle at
// constant speed puts it: c + R (cos(v t / R), sin(v t / R)).
TEST(Tracking, TheWorldsCircleTargetFollowsTheClosedForm) {
  Simulation sim(example("moving_target.yaml"));
  for (int k = 0; k < 1234; ++k) sim.step();
  const double t = sim.time_s(), angle = 1.5 * t / 60.0;
  const density::Density truth = sim.true_density();
  ASSERT_EQ(truth.gaussians.size(), 1u);
  EXPECT_NEAR((truth.gaussians[0].mean_W() - Vec2(100 + 60 * std::cos(angle), 100 + 60 * std::sin(angle))).norm(), 0.0, 1e-9);
}

// Each drone's belief is only ever an update the ground station handed to it (or its briefing):
// with half the updates lost and 0.3 s of latency, at every control tick.
TEST(Tracking, ADroneUsesNoDensityUpdateItWasNotHanded) {
  Simulation sim(example("moving_target.yaml", {"uplink={rate: 2, latency: 0.3, loss: 0.5}", "duration=20"}));
  std::map<agent::AgentId, std::set<double>> handed;
  sim.on_uplink_delivery([&](agent::AgentId id, double stamp_s) { handed[id].insert(stamp_s); });
  std::size_t checked = 0;
  while (!sim.finished()) {
    sim.step();
    if (!Simulation::on_tick(sim.step_index() - 1, sim.control_period())) continue;
    for (std::size_t i = 0; i < sim.size(); ++i) {
      const agent::DensityBelief& b = sim.agent(i).belief();
      if (b.stamp_s == 0.0 && handed[sim.agent(i).id()].count(0.0) == 0) continue;  // the briefing
      ASSERT_EQ(handed[sim.agent(i).id()].count(b.stamp_s), 1u) << "drone " << i << " at " << sim.time_s();
      EXPECT_LE(b.stamp_s + 0.3, sim.time_s() + 1e-9);  // no update before its latency
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_EQ(sim.uplink_sent(), 40u);  // 2 Hz for 20 s
  // About half of 40 × 12 handed over: lost ones are lost.
  EXPECT_GT(sim.uplink_delivered(), 150u);
  EXPECT_LT(sim.uplink_delivered(), 330u);
}

// Proportional control at k T = 1.5 overshoots the centroid every tick near it; the smooth gain
// halves the gain there (k_s(0) = 2 / (1 + e^s)). The approach itself is at the speed cap for
// both, so H comes back after a jump as fast; the commands vary much less (three seeds).
TEST(Tracking, TheSmoothGainOscillatesLessAtTheSameRecoveryTime) {
  for (const char* seed : {"seed=1", "seed=2", "seed=3"}) {
    auto run = [&](const char* law) {
      return run_scenario(example("jumping_target.yaml", {seed, law, "controller.gain=15", "noise.position=0.2", "duration=79"}));
    };
    const RunResult lloyd = run("controller.law=lloyd"), smooth = run("controller.law=smooth");
    const auto recovered_lloyd = recovery_time_s(lloyd.metrics, 40.0), recovered_smooth = recovery_time_s(smooth.metrics, 40.0);
    ASSERT_TRUE(recovered_lloyd && recovered_smooth) << seed;
    EXPECT_NEAR(*recovered_smooth, *recovered_lloyd, 0.15 * *recovered_lloyd) << seed;
    EXPECT_LT(smooth.commands.speed_variation_m_s2, 0.75 * lloyd.commands.speed_variation_m_s2) << seed;
    EXPECT_LT(smooth.commands.reversals_per_min, lloyd.commands.reversals_per_min) << seed;
  }
}

// A drone that drops out leaves the others a gap in the targets' mass; through their neighbour
// timeouts alone they close it, and A comes back within 5 % of its value before the loss.
TEST(Tracking, AfterADroneIsLostTheOthersRecoverTheCoveredMass) {
  const RunResult r = run_scenario(example("static_targets.yaml", {"sensing.range=30", "duration=100", "events=[{t: 50, fail: 4, then: drop}]"}));
  const MetricsSample& before = at_time(r, 49.9);
  const MetricsSample& after = at_time(r, 50.5);
  EXPECT_EQ(before.alive, 12);
  EXPECT_EQ(after.alive, 11);
  EXPECT_LT(after.A, before.A - 0.02);  // the loss mattered
  EXPECT_GE(r.metrics.back().A, 0.95 * before.A);
}

// A drone that joins gets a cell, is heard by the others, and the team spreads around it: it
// leaves the point it joined at and keeps its distance from every other drone.
TEST(Tracking, ADroneThatJoinsGetsACellAndTheTeamSpreads) {
  Simulation sim(example("static_targets.yaml", {"duration=60", "events=[{t: 20, join: [100, 100]}]"}));
  while (sim.time_s() < 20.0 - 1e-9) sim.step();
  EXPECT_EQ(sim.size(), 12u);
  while (!sim.finished()) sim.step();
  ASSERT_EQ(sim.size(), 13u);
  const agent::Agent& newcomer = sim.agent(12);
  EXPECT_EQ(newcomer.id(), 12);
  EXPECT_GT(newcomer.coverage_command().mass, 0.0);
  EXPECT_FALSE(newcomer.cell().empty());
  EXPECT_GE(newcomer.view().neighbours.size(), 3u);
  std::size_t heard_by = 0;
  for (std::size_t i = 0; i < 12; ++i)
    for (const auto& n : sim.agent(i).view().neighbours) heard_by += n.id == 12 ? 1 : 0;
  EXPECT_GE(heard_by, 3u);
  const Vec2 p = sim.true_positions_W()[12];
  EXPECT_GT((p - Vec2(100, 100)).norm(), 5.0);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_GT((sim.true_positions_W()[i] - p).norm(), 3.0) << i;
}

// A whole run with a join: the newcomer's rows start at the first log tick after it joins, and
// the run's start positions list it where it joined.
TEST(Tracking, AJoinedDroneIsRecordedFromItsJoin) {
  std::ostringstream trajectories;
  RunOptions options{.trajectories_csv = &trajectories};
  const RunResult r = run_scenario(example("static_targets.yaml", {"duration=30", "events=[{t: 20, join: [100, 100]}]"}), options);
  ASSERT_EQ(r.initial_W.size(), 13u);
  EXPECT_EQ(r.initial_W[12], Vec2(100, 100));
  EXPECT_EQ(r.tracks_W.size(), 13u);
  double first = -1.0;
  for (const std::vector<double>& row : testing::numeric_rows(trajectories.str()))
    if (row[1] == 12 && first < 0.0) first = row[0];
  EXPECT_NEAR(first, 20.1, 1e-9);  // the first log tick after the step it joined at
  EXPECT_EQ(r.metrics.back().alive, 13);
}

// A failed drone that lands stays in the world, descending, until it is on the ground; one that
// hovers holds still and keeps its altitude; neither counts in the metrics.
TEST(Tracking, AFailedDroneLandsOrHoversOutsideTheMission) {
  const RunResult r = run_scenario(example("static_targets.yaml", {"duration=40", "vehicle.climb_rate=2",
                                                                    "events=[{t: 10, fail: 0, then: land}, {t: 10, fail: 1, then: hover}]"}));
  EXPECT_EQ(at_time(r, 9.9).alive, 12);
  EXPECT_EQ(r.metrics.back().alive, 10);
  std::ostringstream trajectories;
  RunOptions options{.trajectories_csv = &trajectories};
  const RunResult again = run_scenario(example("static_targets.yaml", {"duration=40", "vehicle.climb_rate=2",
                                                                        "events=[{t: 10, fail: 0, then: land}, {t: 10, fail: 1, then: hover}]"}),
                                       options);
  double last_seen_0 = 0.0, z_1 = 0.0;
  Vec2 hover_start(0, 0), hover_end(0, 0);
  for (const std::vector<double>& row : testing::numeric_rows(trajectories.str())) {
    if (row[1] == 0) last_seen_0 = row[0];
    if (row[1] == 1 && std::abs(row[0] - 12.0) < 1e-9) hover_start = {row[2], row[3]};
    if (row[1] == 1 && std::abs(row[0] - 40.0) < 1e-9) hover_end = {row[2], row[3]}, z_1 = row[4];
  }
  EXPECT_NEAR(last_seen_0, 15.0, 0.2);  // 10 m at 2 m/s after t = 10 s, then it leaves
  EXPECT_LT((hover_end - hover_start).norm(), 1e-6);
  EXPECT_NEAR(z_1, 10.0, 1e-6);
}

// With no target present the density is the uniform level alone, here 0: cells carry no mass,
// the drones spread by area, and nothing is NaN; the lag is empty until the target appears.
TEST(Tracking, WithNoTargetPresentTheDensityIsTheUniformLevel) {
  const RunResult r = run_scenario(example("field_sequence.yaml", {"density.uniform=0", "duration=70",
                                                                    "density.targets=[{at: [50, 50], sigma: 10, appear: 30}]"}));
  for (const MetricsSample& m : r.metrics) {
    EXPECT_TRUE(std::isfinite(m.H) && std::isfinite(m.A) && std::isfinite(m.cvt_error_m)) << m.t_s;
    EXPECT_EQ(m.lag_m.has_value(), m.t_s >= 30.0) << m.t_s;
  }
  EXPECT_EQ(at_time(r, 10.0).A, 0.0);
  EXPECT_GT(r.metrics.back().A, 0.9);
}

TEST(Tracking, RecoveryTimeFromAKnownSeries) {
  std::vector<MetricsSample> m;
  auto add = [&](double t, double H) {
    MetricsSample s;
    s.t_s = t, s.H = H;
    m.push_back(s);
  };
  add(0, -100), add(1, -100), add(2, -300), add(3, -200), add(4, -104), add(5, -100), add(6, -400), add(7, -300);
  EXPECT_NEAR(*recovery_time_s(m, 2.0), 2.0, 1e-12);          // back within 5 % at t = 4
  EXPECT_NEAR(*recovery_time_s(m, 2.0, 0.01), 3.0, 1e-12);    // within 1 % only at t = 5
  EXPECT_FALSE(recovery_time_s(m, 6.0).has_value());          // never back
  EXPECT_FALSE(recovery_time_s(m, 2.0, 0.01, 4.5).has_value());  // not before the next jump
  EXPECT_EQ(recovery_time_s(m, 4.5, 0.05, 5.5).value_or(-1.0), 0.0);  // never left before the next jump
  EXPECT_FALSE(recovery_time_s(m, 0.0).has_value());          // nothing before it
}

}  // namespace
}  // namespace voroswarm::sim
