#include "voroswarm/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "voroswarm/geometry/limited_cell.hpp"
#include "voroswarm/geometry/team_cells.hpp"
#include "voroswarm/sim/test/run_text.hpp"
#include "voroswarm/sim/run.hpp"
#include "voroswarm/sim/test/csv_rows.hpp"
#include "voroswarm/scenario/yaml_reader.hpp"

namespace voroswarm::sim {
namespace {

scenario::Scenario make(const std::string& yaml) { return scenario::parse_scenario(yaml, "s.yaml"); }

const char* kTwenty = R"(
seed: 4
duration: 3
domain: {square: 100}
sensing: {range: 12}
team: {count: 20, spawn: {radius: 20, min_separation: 2}}
controller: {law: lloyd, gain: 1, max_speed: 3}
)";

bool same_cell(const geometry::Cell& a, const geometry::Cell& b) {
  if (a.full_disk != b.full_disk || a.vertices_W.size() != b.vertices_W.size() || a.labels != b.labels) return false;
  for (std::size_t k = 0; k < a.vertices_W.size(); ++k)
    if ((a.vertices_W[k] - b.vertices_W[k]).norm() > 1e-12) return false;
  return true;
}

TEST(Simulation, WithAPerfectRadioEveryAgentsCellIsTheObserversLimitedCell) {
  // Radio range 2r, no loss, no latency, no noise: what each agent builds from its inbox must be
  // exactly the cell the observer builds from the truth, at every control tick.
  Simulation sim(make(std::string(kTwenty) + "radio: {range: 24}\n"));
  std::vector<geometry::Cell> truth;
  int ticks = 0;
  while (!sim.finished()) {
    const bool control_tick = Simulation::on_tick(sim.step_index(), 10);
    const std::vector<Vec2> before(sim.true_positions_W().begin(), sim.true_positions_W().end());
    sim.step();
    if (!control_tick) continue;
    ++ticks;
    geometry::build_team_cells(sim.scenario().coverage.domain, before, sim.scenario().coverage.range_m, truth);
    for (std::size_t i = 0; i < sim.size(); ++i) ASSERT_TRUE(same_cell(sim.agent(i).cell(), truth[i])) << "agent " << i;
  }
  EXPECT_EQ(ticks, 30);
}

TEST(Simulation, WithTotalRadioLossEachAgentCoversItsOwnDiskAndMetricsStillCome) {
  scenario::Scenario s = make(std::string(kTwenty) + "radio: {loss: 1.0}\n");
  Simulation sim(s);
  for (int k = 0; k < 11; ++k) sim.step();
  geometry::CellWorkspace ws;
  geometry::Cell alone;
  for (std::size_t i = 0; i < sim.size(); ++i) {
    EXPECT_TRUE(sim.agent(i).view().neighbours.empty());
    geometry::build_cell(s.coverage.domain, sim.agent(i).id(), sim.agent(i).view().p_W, {}, s.coverage.range_m, ws, alone);
    EXPECT_TRUE(same_cell(sim.agent(i).cell(), alone)) << i;
  }
  const RunResult r = run_scenario(s);
  EXPECT_EQ(r.beacons_delivered, 0u);
  for (const MetricsSample& m : r.metrics) {
    EXPECT_TRUE(std::isfinite(m.H) && std::isfinite(m.A) && std::isfinite(*m.E) && std::isfinite(m.cvt_error_m));
    EXPECT_EQ(m.alive, 20);
  }
}

TEST(Simulation, TwoAgentsReachTheCentroidalConfigurationOfARectangle) {
  // The CVT of a 2 × 1 rectangle for two agents: the centres of its two unit squares.
  const RunResult r = run_scenario(make(R"(
duration: 20
domain: {polygon: [[0, 0], [2, 0], [2, 1], [0, 1]]}
team: {positions: [[0.9, 0.3], [1.0, 0.8]]}
)"));
  const bool left_first = r.final_W[0].x() < r.final_W[1].x();
  EXPECT_NEAR((r.final_W[left_first ? 0 : 1] - Vec2(0.5, 0.5)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((r.final_W[left_first ? 1 : 0] - Vec2(1.5, 0.5)).norm(), 0.0, 1e-6);
  // H of that CVT: −2 ∫ over a unit square of |q − centre|² = −2 · (1/6).
  EXPECT_NEAR(r.metrics.back().H, -1.0 / 3.0, 1e-9);
}

TEST(Simulation, SpeedNeverExceedsTheCap) {
  std::ostringstream csv;
  run_scenario(make(std::string(kTwenty) + "noise: {position: 1}\n"), RunOptions{.trajectories_csv = &csv});
  int rows = 0;
  for (const std::vector<double>& v : testing::numeric_rows(csv.str())) {
    EXPECT_LE(std::hypot(v[5], v[6]), 3.0 + 1e-4) << "t = " << v[0] << ", id " << v[1];
    ++rows;
  }
  EXPECT_EQ(rows, 20 * 31);
}

TEST(Simulation, SameScenarioAndSeedGiveTheSameBytes) {
  const scenario::Scenario s = make(std::string(kTwenty) + "noise: {position: 1}\nradio: {range: 30, loss: 0.2, latency: 0.05}\n");
  auto once = [&](const scenario::Scenario& scenario) {
    std::ostringstream traj, metrics;
    const RunResult r = run_scenario(scenario, RunOptions{.trajectories_csv = &traj});
    metrics << testing::metrics_text(r.metrics);
    return traj.str() + metrics.str();
  };
  const std::string first = once(s);
  EXPECT_EQ(first, once(s));
  scenario::Scenario other = s;
  other.seed = 5;
  EXPECT_NE(first, once(other));
}

TEST(Simulation, ForgetsANeighbourThatFallsSilent) {
  // Beacons at 1 Hz with a 0.35 s timeout: between beacons every neighbour goes stale.
  Simulation sim(make(std::string(kTwenty) + "radio: {rate: 1, timeout: 0.35}\n"));
  sim.step();  // t = 0: beacons delivered, heard at once
  std::size_t heard = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) heard += sim.agent(i).view().neighbours.size();
  EXPECT_GT(heard, 0u);
  for (int k = 0; k < 40; ++k) sim.step();  // the control tick at t = 0.4 s
  for (std::size_t i = 0; i < sim.size(); ++i) EXPECT_TRUE(sim.agent(i).view().neighbours.empty()) << i;
}


TEST(Simulation, QuadrotorsTakeOffCoverAndLand) {
  const scenario::Scenario s = make(R"(
duration: 40
domain: {square: 60}
sensing: {range: 20}
team: {count: 4, spawn: {radius: 4, min_separation: 1}}
controller: {max_speed: 2}
vehicle: {model: quadrotor, altitude: 8, climb_rate: 2}
)");
  Simulation sim(s);
  EXPECT_EQ(sim.mission().coverage_start_s, 8.0 / 2.0 + 2.0);
  EXPECT_EQ(sim.mission().landing_start_s, 40.0 - 6.0);
  const std::vector<Vec2> start(sim.true_positions_W().begin(), sim.true_positions_W().end());
  for (std::size_t i = 0; i < sim.size(); ++i) EXPECT_EQ(sim.vehicle_state(i).p_W.z(), 0.0);
  while (sim.time_s() < sim.mission().coverage_start_s - 1e-9) sim.step();
  for (std::size_t i = 0; i < sim.size(); ++i) {
    EXPECT_NEAR(sim.vehicle_state(i).p_W.z(), 8.0, 0.1) << i;                      // up at the common altitude
    EXPECT_LT((sim.true_positions_W()[i] - start[i]).norm(), 0.05) << i;            // and still where it rose
  }
  while (sim.time_s() < sim.mission().landing_start_s - 1e-9) sim.step();
  double spread = 0;
  for (std::size_t i = 0; i < sim.size(); ++i) spread += (sim.true_positions_W()[i] - start[i]).norm();
  EXPECT_GT(spread, 20.0);  // coverage moved them apart
  while (!sim.finished()) sim.step();
  for (std::size_t i = 0; i < sim.size(); ++i) EXPECT_EQ(sim.vehicle_state(i).p_W.z(), 0.0) << i;  // landed
}


double tilt_rad(const vehicle::VehicleState& v) {
  return std::acos(std::clamp((v.q_WB * Vec3::UnitZ()).z(), -1.0, 1.0));
}

// The quadrotor field test as shipped: seven vehicles in a gusty wind, 2 m/s cap, Lloyd at
// r = 50 m, take-off, coverage, landing. Flight and landing are checked at every physics step.
TEST(Simulation, TheQuadrotorFieldTestHoldsItsSpeedCapAndLandsLevel) {
  const std::string path = VOROSWARM_SOURCE_DIR "/examples/quadrotor/field_test.yaml";
  const scenario::Scenario s = scenario::parse_scenario(scenario::slurp(path), path);
  ASSERT_EQ(scenario::quadrotor_config(s).limits.max_speed_m_s, 2.0);
  Simulation sim(s);
  const double touchdown_s = sim.mission().landing_start_s + s.vehicle.altitude_m / s.vehicle.climb_rate_m_s;
  double top_speed = 0, top_tilt_in_flight = 0;
  while (!sim.finished()) {
    sim.step();
    for (std::size_t i = 0; i < sim.size(); ++i) {
      const vehicle::VehicleState& v = sim.vehicle_state(i);
      top_speed = std::max(top_speed, v.v_W.head<2>().norm());
      if (sim.time_s() < touchdown_s - 1.0) {
        ASSERT_FALSE(v.landed) << "vehicle " << i << " at " << sim.time_s() << " s";
        top_tilt_in_flight = std::max(top_tilt_in_flight, tilt_rad(v));
      }
      if (sim.time_s() > touchdown_s + 2.0) {
        ASSERT_TRUE(v.landed) << "vehicle " << i << " at " << sim.time_s() << " s";
        ASSERT_LT(tilt_rad(v), 5.0 * std::numbers::pi / 180.0) << i;
        ASSERT_EQ(v.p_W.z(), 0.0) << i;
        ASSERT_EQ(v.rotor_thrust_N.maxCoeff(), s.vehicle.quadrotor.rotors.min_thrust_N) << i;
      }
    }
  }
  EXPECT_LE(top_speed, 2.0 * 1.05);           // the cap holds for the true speed
  EXPECT_GT(top_speed, 2.0 * 0.9);            // and is reached: the vehicles did fly at it
  EXPECT_LT(top_tilt_in_flight, 30.0 * std::numbers::pi / 180.0);
}

TEST(Divergence, NamesWhatIsNotFiniteOrHowFarAVehicleRanAway) {
  vehicle::VehicleState v;
  v.p_W = Vec3(10, 10, 5);
  const Vec2 lo(0, 0), hi(50, 50);
  EXPECT_FALSE(divergence(v, lo, hi, 100, 110));
  v.p_W.x() = -99.0;  // 99 m outside: still in bounds
  EXPECT_FALSE(divergence(v, lo, hi, 100, 110));
  v.p_W.x() = -101.0;
  EXPECT_NE(divergence(v, lo, hi, 100, 110).value_or("").find("ran away"), std::string::npos);
  v.p_W = Vec3(10, 10, 111.0);
  EXPECT_TRUE(divergence(v, lo, hi, 100, 110));
  v.p_W = Vec3(10, 10, 5);
  v.v_W.y() = std::nan("");
  EXPECT_EQ(divergence(v, lo, hi, 100, 110).value_or(""), "velocity is not finite");
  v.v_W.y() = 0;
  v.rotor_thrust_N[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(divergence(v, lo, hi, 100, 110).value_or(""), "rotor thrust is not finite");
}

// A quadrotor of almost no mass under the default gains: every vehicle diverges in its first
// step. They crash there, the run stops, and no NaN or runaway value reaches the outputs.
TEST(Simulation, DivergingVehiclesCrashAndNothingNonFiniteIsRecorded) {
  const std::string path = VOROSWARM_SOURCE_DIR "/examples/quadrotor/field_test.yaml";
  const scenario::Scenario s = scenario::parse_scenario(scenario::slurp(path), path, std::vector<std::string>{"vehicle.mass=1e-9"});
  std::ostringstream trajectories;
  const RunResult r = run_scenario(s, RunOptions{.trajectories_csv = &trajectories});
  ASSERT_EQ(r.crashes.size(), 7u);
  EXPECT_TRUE(r.failed());
  EXPECT_LT(r.simulated_s, 0.1);
  EXPECT_NE(r.crashes[0].reason.find("vehicle.mass"), std::string::npos) << r.crashes[0].reason;
  for (const std::vector<double>& row : testing::numeric_rows(trajectories.str()))
    for (double v : row) ASSERT_TRUE(std::isfinite(v));
  for (const Vec2& p : r.final_W) EXPECT_LT((p - Vec2(25, 25)).norm(), 30.0);  // the last sound positions
  for (const MetricsSample& m : r.metrics) EXPECT_TRUE(std::isfinite(m.H) && std::isfinite(m.A));
}

TEST(Simulation, ATeamWhoseViewsCannotFitIsRefusedBeforeAnythingIsBuilt) {
  // Unlimited radio and sensing: each of n agents holds the other n − 1, 400 bytes a link.
  const scenario::Scenario hundred = make("domain: {square: 50}\nteam: {count: 100, spawn: {radius: 25, min_separation: 0}}\n");
  EXPECT_DOUBLE_EQ(estimated_view_bytes(hundred), 400.0 * 100 * 99 + 20e3 * 100);
  // A finite sensing range and a speed cap bound the view: r = 1 m, no noise, cap 2 m/s,
  // timeout 1 s: reach 2 + 2.2 m over a spawn disk of radius 25 m.
  const scenario::Scenario bounded = make(
      "domain: {square: 50}\nsensing: {range: 1}\ncontroller: {max_speed: 2}\n"
      "team: {count: 100, spawn: {radius: 25, min_separation: 0}}\n");
  EXPECT_NEAR(estimated_view_bytes(bounded), 400.0 * 100 * 99 * (4.2 * 4.2 / (25.0 * 25.0)) + 20e3 * 100, 1e-6);
  const scenario::Scenario crowd = make("domain: {square: 50}\nteam: {count: 100000, spawn: {radius: 25, min_separation: 0}}\n");
  try {
    Simulation sim(crowd);
    FAIL() << "a 4 PB team was built";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("team.count: 100000 agents would each hold about 99999 neighbours"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace voroswarm::sim

namespace voroswarm::sim {
namespace {

struct Recorded {
  std::string trajectories, commands, cells, metrics;
  std::vector<Crash> crashes;
};

Recorded record(const scenario::Scenario& s, std::size_t threads) {
  std::ostringstream trajectories, commands, cells;
  RunOptions options{.trajectories_csv = &trajectories, .commands_csv = &commands, .cells_csv = &cells};
  options.threads = threads;
  const RunResult r = run_scenario(s, options);
  return {trajectories.str(), commands.str(), cells.str(), testing::metrics_text(r.metrics), r.crashes};
}

// 1500 agents (more than a chunk of every shared-out loop) with position noise, radio loss and
// latency: one, two and three threads write the same bytes; and 600 quadrotors in gusty wind.
TEST(Simulation, AnyThreadCountGivesTheSameBytes) {
  const scenario::Scenario s = make(R"(
seed: 11
duration: 1
domain: {square: 400}
sensing: {range: 12}
team: {count: 1500, spawn: {radius: 190, min_separation: 2}}
controller: {law: lloyd, gain: 1, max_speed: 3}
radio: {range: 25, loss: 0.2, latency: 0.05}
noise: {position: 0.5}
density:
  gaussians: [{mean: [150, 250], sigma: 60, weight: 1}]
)");
  const Recorded one = record(s, 1);
  ASSERT_GT(one.cells.size(), 1000u);
  for (const std::size_t threads : {2u, 3u}) {
    const Recorded many = record(s, threads);
    EXPECT_EQ(many.trajectories, one.trajectories) << threads << " threads";
    EXPECT_EQ(many.commands, one.commands) << threads << " threads";
    EXPECT_EQ(many.cells, one.cells) << threads << " threads";
    EXPECT_EQ(many.metrics, one.metrics) << threads << " threads";
  }
  const std::string path = VOROSWARM_SOURCE_DIR "/examples/quadrotor/field_test.yaml";
  const scenario::Scenario quadrotors = scenario::parse_scenario(
      scenario::slurp(path), path,
      std::vector<std::string>{"team.count=600", "team.spawn.radius=24", "radio.range=6", "sensing.range=4", "duration=0.3",
                               "vehicle.takeoff=false"});
  const Recorded alone = record(quadrotors, 1), shared = record(quadrotors, 2);
  EXPECT_EQ(shared.trajectories, alone.trajectories);
  EXPECT_EQ(shared.commands, alone.commands);
}

// Vehicles that diverge on several threads at once are recorded in agent order, as on one.
TEST(Simulation, CrashesFoundOnManyThreadsComeInAgentOrder) {
  const std::string path = VOROSWARM_SOURCE_DIR "/examples/quadrotor/field_test.yaml";
  const scenario::Scenario s = scenario::parse_scenario(
      scenario::slurp(path), path, std::vector<std::string>{"vehicle.mass=1e-9", "team.count=1200", "team.spawn.radius=24", "radio.range=5"});
  const Recorded one = record(s, 1), three = record(s, 3);
  ASSERT_EQ(one.crashes.size(), 1200u);
  ASSERT_EQ(three.crashes.size(), one.crashes.size());
  for (std::size_t k = 0; k < one.crashes.size(); ++k) {
    EXPECT_EQ(three.crashes[k].id, one.crashes[k].id);
    EXPECT_EQ(three.crashes[k].reason, one.crashes[k].reason);
  }
  EXPECT_TRUE(std::is_sorted(one.crashes.begin(), one.crashes.end(), [](const Crash& a, const Crash& b) { return a.id < b.id; }));
}

}  // namespace
}  // namespace voroswarm::sim
