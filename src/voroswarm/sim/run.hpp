#pragma once
// A whole run: the simulation, the observer sampling the metrics on the truth, and the recorder
// streaming trajectories. Everything but the wall-clock figures is a function of the scenario.
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <ostream>
#include <vector>

#include "voroswarm/scenario/scenario.hpp"
#include "voroswarm/sim/simulation.hpp"

namespace voroswarm::sim {

/// The observer's metrics at one instant (thesis 3.3, 5.14), over the live agents.
struct MetricsSample {
  double t_s = 0.0;           ///< simulated time [s]
  double H = 0.0;             ///< eq. (3.1) [φ·m⁴]
  double A = 0.0;             ///< eq. (3.2), in [0, 1]
  std::optional<double> E;    ///< eq. (3.3), in [0, 1]; empty for unlimited range
  double cvt_error_m = 0.0;   ///< eq. (5.14) [m]
  std::int32_t alive = 0;     ///< drones in the mission, the metrics are over
  /// With targets: the distance from the team's density-weighted mean (Σ M_i p_i / Σ M_i) to
  /// the weighted mean of the targets present [m]; empty with none present or no mass.
  std::optional<double> lag_m;
  /// In the hemisphere phase: H on the hemisphere (eq. 5.4) [φ·m⁴] and E_CVT there (eq. 5.14) [m]
  /// (sim/hemisphere_observer.hpp); empty outside it.
  std::optional<double> sphere_H, sphere_cvt_error_m;
};

/// How the commands moved over a run, in the coverage phase: the total variation of each drone's
/// commanded horizontal speed, and its reversals (control ticks at which the commanded direction
/// turns by more than 90°: the drone went past its target), per drone and time.
struct CommandStats {
  double speed_variation_m_s2 = 0.0;  ///< Σ |Δ‖u‖| per drone per second [m/s per s]
  double reversals_per_min = 0.0;     ///< per drone per minute
};

/// One quadrotor's flight at one instant, for the flight figure; NaN for a vehicle that is gone.
struct FlightState {
  float altitude_m = 0.0f;      ///< z [m]
  float tilt_deg = 0.0f;        ///< angle between the body's z axis and the world's [°]
  float mean_thrust_N = 0.0f;   ///< f / 4, the mean of the four rotors [N]
  float min_thrust_N = 0.0f, max_thrust_N = 0.0f;  ///< the least and the most loaded rotor [N]
};

/// One drone's safety filter at one instant, for the safety figure (thesis fig. 4.15); NaN for a
/// drone out of the mission or not covering.
struct SafetySample {
  float barrier = 0.0f;  ///< the least h / D² over its barrier constraints (< 0: inside a margin)
  float nu_m2 = 0.0f;    ///< the largest formation CLF ν over its mates [m²]
  float slack = 0.0f;    ///< ε, how far the formation condition was relaxed
};

/// One drone's estimate of the target at one instant, for the perception figure; NaN without one.
struct PerceptionSample {
  float x_m = 0.0f, y_m = 0.0f;  ///< the estimate's horizontal point q₀ [m]
  float spread_m = 0.0f;         ///< its horizontal 1σ s, inflated by the views' disagreement [m]
};

/// How well the drones knew where the target was, over the log samples from perception.from on at
/// which a detectable target was present: each drone in the mission a sample.
struct PerceptionStats {
  std::size_t samples = 0;              ///< drone samples counted
  double estimated_fraction = 0.0;      ///< of them, with an estimate
  double median_error_m = 0.0;          ///< horizontal distance estimate–truth, median over those with one [m]
  double p95_error_m = 0.0;             ///< its 95th percentile [m]
  double median_spread_m = 0.0;         ///< the estimates' median s [m]
  std::uint64_t sightings = 0;          ///< control ticks at which a drone had a fresh sighting of its own
};

struct RunOptions {
  /// t,id,x,y,z,vx,vy,vz rows at the log rate, if set; a quadrotor adds its attitude
  /// quaternion qw,qx,qy,qz (body FLU to world ENU) and rotor thrusts f1..f4 [N].
  std::ostream* trajectories_csv = nullptr;
  /// t,id,phase,vx,vy,vz,yaw,target_x,target_y,mass,neighbours rows at the log rate, if set: each
  /// agent's set-point from its latest control tick at or before t (docs/architecture.md).
  std::ostream* commands_csv = nullptr;
  /// t,id,cx,cy,r,piece,x,y,label rows at the log rate, if set: each boundary piece of the cell
  /// each agent built at its latest control tick at or before t, in the coverage phase.
  std::ostream* cells_csv = nullptr;
  /// With perception, t,id,status,views,inliers,x,y,z,spread,residual,target_x,target_y,error rows
  /// at the log rate, if set: each agent's last triangulation and the estimate it covers
  /// (docs/perception.md).
  std::ostream* perception_csv = nullptr;
  std::size_t track_limit = 256;             ///< keep tracks for the plot only for teams up to this size
  /// Threads for the run's per-agent work (the step and the observer), the caller's included; 0:
  /// every core. The outputs are the same bytes for any count.
  std::size_t threads = 1;
  /// When set and true, the run stops at the next step (e.g. set from a signal handler); the
  /// result is marked interrupted.
  const std::atomic<bool>* stop = nullptr;
  /// Called now and then with (simulated time, total time) [s], e.g. for a progress bar.
  std::function<void(double, double)> progress = nullptr;
};

struct RunResult {
  std::vector<MetricsSample> metrics;             ///< at the metrics rate, and at the end
  /// True positions at start (a drone that joined: where it joined) and at the end [m].
  std::vector<Vec2> initial_W, final_W;
  std::vector<std::vector<Vec2>> tracks_W;        ///< per agent at the log rate while in the world; empty for large teams
  /// Per agent: the log sample (an index of command_t_s) of its track's first point; a track is
  /// the samples from there on while the agent is in the world.
  std::vector<std::size_t> track_first_sample;
  /// At the log rate, for teams small enough to keep tracks: the sample times [s] and each drone's
  /// commanded horizontal velocity [m/s], NaN out of the mission or before coverage.
  std::vector<double> command_t_s;
  std::vector<std::vector<Vec2>> commands_W;
  /// Quadrotors, at the log rate: the sample times [s] and each agent's FlightState; empty for
  /// other vehicles and for large teams.
  std::vector<double> flight_t_s;
  std::vector<std::vector<FlightState>> flight;
  double simulated_s = 0.0;                       ///< [s]
  bool interrupted = false;                       ///< stopped before the scenario's duration
  std::vector<Crash> crashes;                     ///< vehicles whose state diverged, in the order found
  /// Every vehicle crashed, and the run stopped there.
  bool failed() const { return !initial_W.empty() && crashes.size() == initial_W.size(); }
  double wall_s = 0.0;                            ///< wall-clock time of the run [s]
  std::uint64_t beacons_sent = 0, beacons_delivered = 0;  ///< the transport's counts
  std::uint64_t updates_sent = 0, updates_delivered = 0;  ///< the ground station's density updates
  /// The least true distance between two drones in the mission over the metrics samples, and
  /// when [m, s]; infinite for fewer than two.
  double closest_approach_m = std::numeric_limits<double>::infinity();
  double closest_approach_t_s = 0.0;
  /// The least true clearance from a drone in the mission to an obstacle's edge over the samples,
  /// and when [m, s]; infinite without obstacles.
  double obstacle_clearance_m = std::numeric_limits<double>::infinity();
  double obstacle_clearance_t_s = 0.0;
  CommandStats commands;
  /// With clusters: the longest true distance between two mates in the mission over the samples,
  /// and when [m, s] (0 with no pair); the formation error at the last sample, the RMS over mate
  /// pairs of |p_a − p_b| − D_ab [m].
  double longest_link_m = 0.0, longest_link_t_s = 0.0;
  double formation_error_m = 0.0;
  /// For teams small enough to keep tracks, with the safety filter or clusters, at the log rate:
  /// the sample times [s] and each drone's SafetySample.
  std::vector<double> safety_t_s;
  std::vector<std::vector<SafetySample>> safety;
  /// With clusters, for small teams, at the log rate: each cluster's virtual agent as the freshest
  /// news among its members in the mission has it (NaN: none) [m].
  std::vector<std::vector<Vec2>> virtual_tracks_W;
  /// With perception: the statistics above; for small teams, at the log rate, the true target
  /// (NaN when none is present) and each drone's PerceptionSample.
  PerceptionStats perception;
  std::vector<double> perception_t_s;
  std::vector<Vec2> target_W;
  std::vector<std::vector<PerceptionSample>> estimates;
  double real_time_factor() const { return wall_s > 0.0 ? simulated_s / wall_s : 0.0; }
};

/// How long H took after a jump at t_jump_s to come back within `band` (a fraction) of its value
/// at the last sample before the jump [s], looking at samples before until_s (the next jump):
/// 0 when it never left the band, nothing when it did not come back or no sample precedes the jump.
std::optional<double> recovery_time_s(const std::vector<MetricsSample>& metrics, double t_jump_s, double band = 0.05,
                                      double until_s = std::numeric_limits<double>::infinity());

/// Runs the scenario to its end. Throws ScenarioError when the team cannot be placed.
RunResult run_scenario(const scenario::Scenario& scenario, const RunOptions& options = {});

/// Runs a simulation already built (and so already validated) from its current step to its end.
RunResult run_simulation(Simulation& sim, const RunOptions& options = {});

/// Whether run_simulation() writes RunOptions::perception_csv rows: with perception, and where
/// the drones' trackers run in this process (not with their minds elsewhere).
inline bool records_perception(const Simulation& sim) { return sim.scenario().perception.enabled && !sim.minds_elsewhere(); }

}  // namespace voroswarm::sim
