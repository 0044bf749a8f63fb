#pragma once
// The simulated world (thesis 3.2): it owns the truth (vehicle states, who is alive), feeds each
// agent exactly what its sensors and radio deliver, and advances the vehicles. One step, at time
// t = k·dt:
//   1. on control ticks each live agent gets a new position estimate, truth + N(0, σ²) per axis;
//   2. on beacon ticks each live agent broadcasts its estimate and velocity;
//   3. the radio hands over every beacon due by t;
//   4. on control ticks each live agent computes its command from what it knows;
//   5. every vehicle integrates dt under its held command (and the wind).
// With equal control and beacon rates, no latency and no loss, an agent's neighbours are then the
// other agents' estimates of this same tick.
// With take-off on (vehicle.takeoff), the mission has three phases known to every drone in
// advance: climb to the common altitude, coverage, and landing for the last stretch
// (thesis 3.2.1). Coverage runs only in the middle one. The vertical channel, altitude hold, is
// flown by the autopilot on its own altimeter (modelled as exact).
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "voroswarm/sim/coverage_agent.hpp"
#include "voroswarm/sim/radio.hpp"
#include "voroswarm/sim/random.hpp"
#include "voroswarm/scenario/scenario.hpp"
#include "voroswarm/vehicle/vehicle.hpp"

namespace voroswarm {

enum class MissionPhase { takeoff, coverage, landing };

class Simulation {
 public:
  /// Validates what the parser cannot (start positions) and builds the team; throws ScenarioError.
  explicit Simulation(const Scenario& scenario);

  const Scenario& scenario() const { return scenario_; }
  std::int64_t step_index() const { return step_; }
  double time_s() const { return static_cast<double>(step_) * scenario_.time_step_s; }
  bool finished() const { return step_ >= total_steps_; }
  void step();

  std::size_t size() const { return agents_.size(); }
  std::span<const Vec2> true_positions_W() const { return p_true_W_; }
  std::span<const std::uint8_t> alive() const { return alive_; }
  const VehicleState& vehicle_state(std::size_t i) const { return vehicles_[i]->state(); }
  const CoverageAgent& agent(std::size_t i) const { return agents_[i]; }
  const Radio& radio() const { return radio_; }
  MissionPhase phase_at(double t_s) const;
  double coverage_start_s() const { return coverage_start_s_; }
  double landing_start_s() const { return landing_start_s_; }

  /// True when step k falls on a tick of the given period in steps.
  static bool on_tick(std::int64_t k, std::int64_t period) { return k % period == 0; }
  std::int64_t log_period() const { return log_period_; }
  std::int64_t metrics_period() const { return metrics_period_; }

 private:
  void sense();
  void broadcast(double now_s);
  void control(double now_s);
  void blow_wind();
  Vec3 vertical_command(std::size_t i, MissionPhase phase) const;
  double heading_target(std::size_t i, const CoverageCommand& c) const;

  Scenario scenario_;
  CoverageProblem problem_;
  std::int64_t step_ = 0, total_steps_ = 0;
  std::int64_t control_period_ = 1, beacon_period_ = 1, log_period_ = 1, metrics_period_ = 1;
  std::vector<std::unique_ptr<Vehicle>> vehicles_;
  std::vector<CoverageAgent> agents_;
  std::vector<Inbox> inboxes_;
  std::vector<RandomStream> noise_, wind_noise_;
  std::vector<Vec3> gust_W_;
  double coverage_start_s_ = 0.0, landing_start_s_ = 0.0;
  std::vector<Vec2> p_true_W_, p_estimate_W_;
  std::vector<std::uint8_t> alive_;
  std::vector<Beacon> outbox_;
  Radio radio_;
};

}  // namespace voroswarm
