// The one rule (docs/architecture.md): an agent knows only what it measured or heard. The
// transport is instrumented to see everything that reaches an agent; a twin of each agent, driven
// by hand with exactly that, must give the same set-points bit for bit.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <sstream>
#include <type_traits>
#include <vector>

#include "voroswarm/sim/test/run_text.hpp"
#include "voroswarm/sim/radio.hpp"
#include "voroswarm/sim/run.hpp"
#include "voroswarm/sim/simulation.hpp"

namespace voroswarm::sim {
namespace {

struct Delivery {
  agent::AgentId receiver;
  agent::Beacon beacon;
};

/// The scenario's radio, with a log of every beacon sent and every delivery, by step.
class RecordingTransport final : public SimulatedTransport {
 public:
  explicit RecordingTransport(const scenario::Scenario& s) : radio_(s.radio, s.seed) {}

  void place_antennas(std::span<const agent::AgentId> ids, std::span<const Vec2> p, std::span<const std::uint8_t> alive) override {
    radio_.place_antennas(ids, p, alive);
  }
  void send(const agent::Beacon& beacon) override {
    sent.push_back(beacon);
    radio_.send(beacon);
  }
  void deliver(double now_s, const Receiver& receive) override {
    radio_.deliver(now_s, [&](agent::AgentId receiver, std::span<const agent::Beacon* const> beacons) {
      for (const agent::Beacon* beacon : beacons) delivered.push_back(Delivery{receiver, *beacon});
      receive(receiver, beacons);
    });
  }
  agent::TransportStats stats() const override { return radio_.stats(); }

  std::vector<agent::Beacon> sent;          // cleared by the test each step
  std::vector<Delivery> delivered;   // cleared by the test each step

 private:
  Radio radio_;
};

// Quadrotors (so that flown and commanded velocities differ), 1 m of GPS noise, a lossy radio with
// latency, take-off and landing, heading towards the centroid.
scenario::Scenario noisy_quadrotors() {
  return scenario::parse_scenario(R"(
seed: 3
duration: 14
domain: {square: 40}
sensing: {range: 12}
team: {count: 6, spawn: {radius: 6, min_separation: 1.5}}
controller: {max_speed: 3}
radio: {range: 25, loss: 0.2, latency: 0.03, timeout: 0.6}
noise: {position: 1.0}
vehicle: {model: quadrotor, altitude: 4, climb_rate: 2, heading: {mode: face_centroid}}
)",
                        "noisy.yaml");
}

bool same_bits(const agent::SetPoint& a, const agent::SetPoint& b) {
  return a.phase == b.phase && a.velocity_W == b.velocity_W && a.altitude_m == b.altitude_m && a.yaw_W_rad == b.yaw_W_rad;
}

TEST(OneRule, NoAgentReceivesATruePositionOrVelocityAndATwinFedWhatItHeardFliesTheSame) {
  const scenario::Scenario s = noisy_quadrotors();
  auto owned = std::make_unique<RecordingTransport>(s);
  RecordingTransport& tap = *owned;
  Simulation sim(s, std::move(owned));
  std::vector<agent::Agent> twins;
  for (std::size_t i = 0; i < sim.size(); ++i)
    twins.emplace_back(sim.agent(i).id(), scenario::agent_config(s), agent::DensityBelief{s.coverage.density, 0.0});

  std::size_t deliveries = 0, ticks = 0, moving = 0;
  while (!sim.finished()) {
    const double now_s = sim.time_s();
    std::map<agent::AgentId, Vec3> true_p, true_v;  // the truth at send time, before the vehicles move
    for (std::size_t i = 0; i < sim.size(); ++i) {
      true_p[sim.agent(i).id()] = sim.vehicle_state(i).p_W;
      true_v[sim.agent(i).id()] = sim.vehicle_state(i).v_W;
    }
    tap.sent.clear();
    tap.delivered.clear();
    sim.step();
    for (const Delivery& d : tap.delivered) {
      const agent::Beacon& b = d.beacon;
      ASSERT_NE(b.sender_id, d.receiver);
      // A beacon sent at now_s was composed from this step's truth; older ones cannot match it either.
      EXPECT_NE(b.p_W, true_p[b.sender_id].head<2>()) << "a true position reached agent " << d.receiver;
      if (!b.v_W.isZero()) {
        ++moving;
        EXPECT_NE(b.v_W, true_v[b.sender_id].head<2>()) << "a true velocity reached agent " << d.receiver;
      }
      ++deliveries;
    }
    for (std::size_t i = 0; i < sim.size(); ++i) {
      agent::Agent& twin = twins[i];
      const agent::Agent& agent = sim.agent(i);
      const bool control_tick = agent.measurement().t_s == now_s;
      if (control_tick) twin.measure(agent.measurement());
      for (const agent::Beacon& b : tap.sent)
        if (b.sender_id == agent.id()) {
          const agent::Beacon mine = twin.beacon(now_s);
          EXPECT_EQ(b.p_W, mine.p_W);
          EXPECT_EQ(b.v_W, mine.v_W);
        }
      for (const Delivery& d : tap.delivered)
        if (d.receiver == agent.id()) twin.receive(d.beacon);
      if (!control_tick) continue;
      twin.tick(now_s);
      ASSERT_TRUE(same_bits(twin.set_point(), agent.set_point())) << "agent " << i << " at t = " << now_s;
      ++ticks;
    }
  }
  EXPECT_GT(deliveries, 2000u);  // 6 drones, about 5 neighbours each, 10 Hz, 20 % lost
  EXPECT_GT(moving, 1000u);      // beacons with a non-zero velocity, tested against the flown one
  EXPECT_EQ(ticks, sim.size() * 140u);  // 10 Hz for 14 s
}

TEST(OneRule, WithoutNoiseTheBeaconsCarryTheEstimateWhichIsThenTheTruth) {
  // The control: the instrumentation does see the truth when there is no noise.
  scenario::Scenario s = noisy_quadrotors();
  s.noise.position_m = 0.0;
  auto owned = std::make_unique<RecordingTransport>(s);
  RecordingTransport& tap = *owned;
  Simulation sim(s, std::move(owned));
  const Vec2 start = sim.true_positions_W()[0];
  sim.step();
  ASSERT_FALSE(tap.sent.empty());
  EXPECT_EQ(tap.sent[0].p_W, start);
}

std::string run_bytes(Simulation& sim) {
  std::ostringstream traj, metrics;
  const RunResult r = run_simulation(sim, RunOptions{.trajectories_csv = &traj});
  metrics << testing::metrics_text(r.metrics);
  return traj.str() + metrics.str();
}

TEST(Simulation, MovesButDoesNotCopyAndAMovedOneRunsTheSame) {
  static_assert(!std::is_copy_constructible_v<Simulation> && !std::is_copy_assignable_v<Simulation>);
  static_assert(std::is_nothrow_move_constructible_v<Simulation>);
  scenario::Scenario s = noisy_quadrotors();
  s.duration_s = 10.0;
  Simulation reference(s);
  const std::string expected = run_bytes(reference);

  auto source = std::make_unique<Simulation>(s);
  for (int k = 0; k < 1000; ++k) source->step();  // mid-take-off, beacons in flight
  Simulation moved(std::move(*source));
  source.reset();  // the source's storage is gone; the moved one must not point into it
  Simulation assigned(scenario::parse_scenario("domain: {square: 5}\n", "tiny.yaml"));
  assigned = std::move(moved);
  Simulation replay(s);
  for (int k = 0; k < 1000; ++k) replay.step();
  EXPECT_EQ(run_bytes(assigned), run_bytes(replay));
  EXPECT_FALSE(expected.empty());
}

}  // namespace
}  // namespace voroswarm::sim
