#pragma once
// The simulated world (thesis 3.2): it owns the truth (vehicle states, who is alive), gives each
// agent exactly what its sensors and its transport deliver, and flies the vehicles on the agents'
// set-points. One step, at time t = k·dt:
//   1. on control ticks each live agent measures its own state: horizontal position truth +
//      N(0, σ²) per axis, altitude exact (the autopilot's altimeter);
//   2. on beacon ticks the transport learns where the antennas are and each live agent's beacon
//      is sent;
//   3. the transport hands over every beacon due by t;
//   4. on control ticks each live agent ticks (docs/architecture.md, "one tick") and its
//      set-point goes to its flight stack;
//   5. every vehicle integrates dt under its held set-point (and the wind), and a vehicle whose
//      state is no longer finite or that has run far from the domain is declared crashed: it
//      leaves the mission at that step, before any NaN or runaway value reaches a sensor, the
//      radio, the observer or a file.
// With equal control and beacon rates, no latency and no loss, an agent's neighbours are then the
// other agents' estimates of this same tick.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <span>
#include <vector>

#include "voroswarm/agent/agent.hpp"
#include "voroswarm/parallel/thread_pool.hpp"
#include "voroswarm/scenario/scenario.hpp"
#include "voroswarm/sim/detector.hpp"
#include "voroswarm/sim/radio.hpp"
#include "voroswarm/sim/random.hpp"
#include "voroswarm/sim/remote_crew.hpp"
#include "voroswarm/sim/uplink.hpp"
#include "voroswarm/vehicle/vehicle.hpp"

namespace voroswarm::sim {

/// A vehicle that left the mission because its simulated state diverged.
struct Crash {
  agent::AgentId id = 0;
  double t_s = 0.0;     ///< the time of the step at which it was found [s]
  std::string reason;   ///< what diverged, and which keys to look at
};

/// Why a vehicle state cannot go on, or nothing: a non-finite quantity, or a position more than
/// `margin_m` outside the box [lo, hi] (z: above `ceiling_m` or below −margin_m).
std::optional<std::string> divergence(const vehicle::VehicleState& s, const Vec2& lo, const Vec2& hi, double margin_m,
                                      double ceiling_m);

/// About how many bytes the agents' views of each other take at the start, when the team is most
/// crowded: each agent holds every neighbour within reach (the lesser of radio.range and what can
/// bound its cell, Agent::relevance_range_m), at about 400 bytes a link (inbox and view, with
/// growth), plus 20 kB an agent.
double estimated_view_bytes(const scenario::Scenario& scenario);

class Simulation {
 public:
  /// Validates the scenario and builds the team; throws ScenarioError, also when the agents' views
  /// would not fit in this machine's memory (estimated_view_bytes). The transport carries the
  /// beacons; by default the scenario's radio.
  explicit Simulation(const scenario::Scenario& scenario, std::unique_ptr<SimulatedTransport> transport = nullptr);

  // A simulation owns its vehicles and its transport: it moves, it does not copy.
  Simulation(Simulation&&) noexcept = default;
  Simulation& operator=(Simulation&&) noexcept = default;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;
  ~Simulation() = default;

  const scenario::Scenario& scenario() const { return scenario_; }
  std::int64_t step_index() const { return step_; }
  double time_s() const { return static_cast<double>(step_) * scenario_.time_step_s; }
  bool finished() const { return step_ >= total_steps_; }
  /// One step: think(), then fly().
  void step();
  /// The step in two halves, for a controller outside the agents: think() runs the step's events,
  /// sensing, radio and (on a control tick) the agents' ticks, which set the vehicles' set-points;
  /// fly() integrates the vehicles over the step and ends it. Between the two, override_velocity()
  /// replaces a set-point before it is flown. Each calls the other half when it is due.
  void think();
  void fly();
  /// think() has run for the current step and fly() has not.
  bool between_halves() const { return thought_; }

  /// Replaces the velocity set-point of slot's vehicle until its agent's next control tick: a
  /// controller outside the agent (a script) flies the drone instead. The agent still sends its
  /// own command in its beacons. Ignored for a slot out of the mission.
  void override_velocity(std::size_t slot, const Vec3& v_W) {
    if (slot < size() && in_mission_[slot]) vehicles_[slot]->set_velocity_reference(v_W);
  }

  /// The drones' software runs elsewhere from now on (before the first step): the crew gets
  /// their inputs and gives their beacons and set-points, and the agents here stay as briefed.
  /// A drone whose answer does not come flies on hold (zero velocity) and sends no beacon. The
  /// crew must outlive the simulation's steps; nullptr: the agents here again.
  void set_remote_crew(RemoteCrew* crew) { crew_ = crew; }
  /// The drones' software runs elsewhere: what is inside it (a filter's barriers, a cluster's
  /// view) is not here to record.
  bool minds_elsewhere() const { return crew_ != nullptr; }
  /// The set-point slot's vehicle flies on, from its agent's last tick (here or elsewhere).
  const agent::SetPoint& set_point(std::size_t slot) const { return set_points_[slot]; }

  /// Threads to share each step's per-agent work over (sensing, the agents' ticks, the radio's
  /// delivery, the flight), or none: this thread alone. The pool must outlive its use here. Any
  /// pool gives the same states, bit for bit: each agent's work touches only its own state and
  /// random streams, and what is collected across agents (crashes) is collected in agent order.
  void set_thread_pool(parallel::ThreadPool* pool);

  /// Slots: the team, then the drones that joined, in order. A slot's vehicle is in the world
  /// while alive(); its software runs while in_mission() (not after it failed or crashed).
  std::size_t size() const { return agents_.size(); }
  std::span<const Vec2> true_positions_W() const { return p_true_W_; }
  std::span<const std::uint8_t> alive() const { return alive_; }
  std::span<const std::uint8_t> in_mission() const { return in_mission_; }
  /// Where each slot's drone started: its spawn position, or where it joined [m].
  std::span<const Vec2> start_positions_W() const { return start_W_; }
  /// The true density now: what the observer measures on. The ground station sends it, less the
  /// detectable targets when the drones perceive them.
  const density::TimeVaryingDensity& field() const { return field_; }
  /// With perception: where the detectable targets present at t are (their detected points) [m].
  std::vector<Vec3> detectable_targets_W(double t_s) const;
  density::Density true_density() const { return field_.at(time_s()); }
  /// Updates the ground station sent and delivered (zero without targets).
  std::uint64_t uplink_sent() const { return uplink_ ? uplink_->sent() : 0; }
  std::uint64_t uplink_delivered() const { return uplink_ ? uplink_->delivered() : 0; }
  /// Called with (drone, the update's stamp) for every density update handed to a drone.
  void on_uplink_delivery(std::function<void(agent::AgentId, double)> listener) { uplink_listener_ = std::move(listener); }
  std::int64_t control_period() const { return control_period_; }
  const vehicle::VehicleState& vehicle_state(std::size_t i) const { return vehicles_[i]->state(); }
  const agent::Agent& agent(std::size_t i) const { return agents_[i]; }
  const SimulatedTransport& transport() const { return *transport_; }
  const agent::MissionPlan& mission() const { return mission_; }
  /// What every drone was briefed with before take-off (joined ones too).
  const agent::AgentConfig& agent_config() const { return *config_; }
  /// The vehicles that crashed so far, in the order found.
  std::span<const Crash> crashes() const { return crashes_; }

  /// True when step k falls on a tick of the given period in steps.
  static bool on_tick(std::int64_t k, std::int64_t period) { return k % period == 0; }
  std::int64_t log_period() const { return log_period_; }
  std::int64_t metrics_period() const { return metrics_period_; }

 private:
  void sense(double now_s);
  void broadcast(double now_s);
  void control(double now_s);
  void blow_wind();
  void fly_vehicles();
  void apply_events(double now_s);
  void see_obstacles(std::size_t slot);
  void fail(const scenario::TeamEvent& event);
  void join(const Vec2& at_W, double now_s);
  void uplink(double now_s);

  scenario::Scenario scenario_;
  agent::MissionPlan mission_;
  std::int64_t step_ = 0, total_steps_ = 0;
  bool thought_ = false;  // think() ran for step_, fly() has not
  std::int64_t control_period_ = 1, beacon_period_ = 1, log_period_ = 1, metrics_period_ = 1;
  std::vector<std::unique_ptr<vehicle::Vehicle>> vehicles_;
  std::vector<agent::Agent> agents_;
  std::vector<agent::AgentId> ids_;
  std::vector<std::int32_t> slot_of_id_;
  std::vector<RandomStream> noise_, wind_noise_;
  std::vector<Vec3> gust_W_;
  std::vector<Vec2> p_true_W_, start_W_;
  std::vector<std::uint8_t> alive_, in_mission_;
  std::vector<std::uint8_t> landing_;  // failed, descending to leave the world on the ground
  std::vector<Crash> crashes_;
  double runaway_margin_m_ = 0.0, ceiling_m_ = 0.0;
  std::unique_ptr<SimulatedTransport> transport_;
  RemoteCrew* crew_ = nullptr;
  std::vector<agent::SetPoint> set_points_;            // control(): each slot's latest
  std::vector<std::optional<agent::Beacon>> beacons_;  // broadcast() with a crew
  std::vector<std::optional<agent::SetPoint>> answers_;  // control() with a crew
  parallel::ThreadPool* pool_ = nullptr;
  std::shared_ptr<const agent::AgentConfig> config_;  // every drone's briefing, joined ones' too, shared
  std::shared_ptr<const density::Density> briefing_;  // the density a drone is briefed with, when static
  std::optional<vehicle::QuadrotorConfig> flight_;
  density::TimeVaryingDensity field_;
  density::TimeVaryingDensity operator_field_;  // what the ground station knows and sends
  std::optional<Detector> detector_;
  std::vector<RandomStream> detection_noise_;
  std::vector<std::vector<perception::Detection>> boxes_;  // sense(): each drone's image
  std::vector<Vec3> targets_now_W_;
  std::optional<Uplink> uplink_;
  std::int64_t uplink_period_ = 1;
  std::function<void(agent::AgentId, double)> uplink_listener_;
  std::size_t next_event_ = 0;
  agent::AgentId next_join_id_ = 0;
  std::vector<std::uint8_t> diverged_;  // fly_vehicles(): this step's crashes, by agent
  std::vector<std::vector<agent::Obstacle>> seen_;  // sense(): each drone's obstacles in range
};

}  // namespace voroswarm::sim
