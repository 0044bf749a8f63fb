#pragma once
// One drone's whole onboard software (thesis 3.2, 4.1.4; docs/architecture.md, "the agent"). It
// knows nothing of the world or of any transport: beacons come in through receive(), its own state
// estimate through measure(), and at each control tick it gives a set-point for the flight stack;
// at each beacon tick, the beacon it wants sent. One tick runs the pipeline
//   estimate → LocalView → coverage law → safety filter → set-point,
// where the LocalView is the agent's own position estimate, the neighbours its inbox holds (with
// their stamps and velocities) and the density it believes. The safety filter (when enabled)
// changes the coverage command as little as keeps every known neighbour at a safe distance.
// In a cluster (config.formation) the coverage law moves the cluster's virtual agent instead, and
// the drone holds its place in the formation around it (agent/cluster.hpp). In the mission's
// hemisphere phase the drone covers the hemisphere instead, in 3-D, facing the object at its
// centre (agent/hemisphere.hpp); the planar safety filter is not applied there.
#include <memory>
#include <limits>
#include <optional>

#include "voroswarm/agent/beacon.hpp"
#include "voroswarm/agent/cluster.hpp"
#include "voroswarm/agent/heading.hpp"
#include "voroswarm/agent/hemisphere.hpp"
#include "voroswarm/agent/inbox.hpp"
#include "voroswarm/agent/mission.hpp"
#include "voroswarm/agent/safety_filter.hpp"
#include "voroswarm/agent/target_tracker.hpp"
#include "voroswarm/coverage/agent_step.hpp"
#include "voroswarm/density/density.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"

namespace voroswarm::agent {

/// The mission as the drone is given it before take-off.
struct AgentConfig {
  geometry::ConvexPolygon domain = geometry::ConvexPolygon::rectangle(0.0, 0.0, 1.0, 1.0);  ///< Q, world frame [m]
  double sensing_range_m = geometry::kUnlimitedRange;  ///< r of the limited cell (eq. 4.23) [m]
  coverage::ControlLawParams law;                      ///< the coverage law (eqs. 2.8, 4.1–4.2)
  double neighbour_timeout_s = 1.0;          ///< a neighbour not heard for this long is forgotten [s]
  /// The drone's own limits as its specification gives them, for what it may ignore: its speed
  /// cap [m/s] and the 1σ error per axis of its position fix [m].
  double max_speed_m_s = std::numeric_limits<double>::infinity();
  double position_sigma_m = 0.0;
  MissionPlan mission;                       ///< phases and altitude (thesis 3.2.1)
  HemisphereConfig hemisphere;               ///< the hemisphere phase's object and density (thesis 5.3)
  HeadingConfig heading;                     ///< camera pointing (thesis 4.1.4)
  SafetyConfig safety;                       ///< the safety filter (thesis 4.2.4.1)
  FormationConfig formation;                 ///< clusters and their virtual agents (thesis 4.2.4–4.2.5)
  PerceptionConfig perception;               ///< camera, triangulation, density from estimates (thesis 4.1.3)
  double control_period_s = 0.1;             ///< how long a set-point holds [s]

  /// Throws std::invalid_argument naming the field of the first value out of range.
  void validate() const;
};

/// The density φ the agent believes, as of stamp_s: given at start, later replaced by updates
/// from an operator's uplink or from the agent's own perception. A belief is an immutable
/// snapshot: agents given the same one (the mission's, one uplink message) share its storage, and
/// a new belief replaces the snapshot rather than changing it. Never the world's density object.
struct DensityBelief {
  DensityBelief(density::Density phi, double as_of_s)
      : snapshot(std::make_shared<const density::Density>(std::move(phi))), stamp_s(as_of_s) {}
  DensityBelief(std::shared_ptr<const density::Density> shared, double as_of_s) : snapshot(std::move(shared)), stamp_s(as_of_s) {}

  const density::Density& density() const { return *snapshot; }

  std::shared_ptr<const density::Density> snapshot;  ///< φ(q) over the world frame (eq. 2.9); never null
  double stamp_s = 0.0;                              ///< time the belief describes [s]
};

/// The agent's own state estimate.
struct Measurement {
  double t_s = 0.0;            ///< time of the measurement [s]
  Vec2 p_W = Vec2::Zero();     ///< horizontal position estimate (GNSS), world frame [m]
  double altitude_m = 0.0;     ///< altitude over the plane (altimeter), ENU z [m]
  /// Attitude, body (FLU) to world, from the autopilot's attitude estimator.
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
};

/// What the flight stack is asked to do until the next tick.
struct SetPoint {
  MissionPhase phase = MissionPhase::takeoff;  ///< the phase this set-point belongs to
  /// Velocity reference, world frame: horizontal from the coverage law in the coverage phase,
  /// vertical from the altitude hold (a unit-gain approach to the mission altitude at most the
  /// climb rate) or, when landing, the climb rate downwards [m/s].
  Vec3 velocity_W = Vec3::Zero();
  double altitude_m = 0.0;        ///< the mission altitude being held [m]
  /// Yaw to turn to, about z from the world x axis [rad]; empty: hold the current heading.
  std::optional<double> yaw_W_rad;
};

/// How far a neighbour may be and still bound the agent's limited cell before its beacon times
/// out: 2r (eq. 4.23: a bisector farther than r from p misses the disk), plus the way the agent
/// itself can fly in a neighbour timeout (its cap, +10 % for a flight stack's overshoot), plus
/// 8√2 σ for the difference of two position fixes. Infinite for an unlimited range, an uncapped
/// speed, a drone in a cluster (its news of virtual agents comes from anywhere) or one with
/// perception (a sighting is worth as much from afar) or a mission with a hemisphere phase (its
/// cells are spherical): then every beacon is kept.
double relevance_range_m(const AgentConfig& config);

class Agent {
 public:
  /// Validates the configuration; throws std::invalid_argument naming the field.
  Agent(AgentId id, AgentConfig config, DensityBelief belief);
  /// The same with a configuration shared by many agents (a team briefed alike): one copy in
  /// memory, and in cache, for all of them.
  Agent(AgentId id, std::shared_ptr<const AgentConfig> config, DensityBelief belief);

  AgentId id() const { return view_.self_id; }

  /// A beacon a neighbour sent; folded in at the next tick. A beacon from farther than
  /// relevance_range_m() is dropped at once: it cannot shape this agent's cell.
  void receive(const Beacon& beacon) {
    if (!(relevance_m_ < std::numeric_limits<double>::infinity()) || !measured_ ||
        (beacon.p_W - measurement_.p_W).squaredNorm() <= relevance_m_ * relevance_m_)
      inbox_.receive(beacon);
  }
  /// agent::relevance_range_m of its configuration.
  double relevance_range_m() const { return relevance_m_; }
  /// The obstacles its sensors report now (within sensing range), kept until the next report.
  void see_obstacles(std::span<const Obstacle> obstacles) { obstacles_.assign(obstacles.begin(), obstacles.end()); }
  /// The agent's own state estimate, kept until the next one.
  void measure(const Measurement& measurement) { measurement_ = measurement, measured_ = true; }
  /// Replaces the density the agent believes (with perception: the operator's part of it).
  void update_belief(DensityBelief belief) { belief_ = std::move(belief); }
  /// With perception: the boxes the detector found in the image taken with the latest
  /// measurement's pose; at most one becomes the drone's sighting, shared in its beacons.
  void see(std::span<const perception::Detection> detections);

  /// One control tick at now_s: neighbours not heard for neighbour_timeout_s are forgotten, then
  /// the pipeline runs on what the agent holds. Never throws; allocates only while its buffers grow.
  const SetPoint& tick(double now_s);
  /// In place of a tick, whatever the mission's phase (a drone that has lost its host): straight
  /// down at the climb rate, the heading held, as the mission's own landing phase flies.
  const SetPoint& land();

  /// The beacon to send at now_s: the last position estimate and the last commanded velocity.
  Beacon beacon(double now_s) const;

  const AgentConfig& config() const { return *config_; }
  const DensityBelief& belief() const { return belief_; }
  const Measurement& measurement() const { return measurement_; }
  const coverage::LocalView& view() const { return view_; }
  const geometry::Cell& cell() const { return cell_; }
  /// The coverage law's output at the last tick (before the safety filter).
  const coverage::CoverageCommand& coverage_command() const { return command_; }
  const SetPoint& set_point() const { return set_point_; }
  /// In the hemisphere phase: the command of the last tick, and the drone's spherical cell.
  const coverage::sphere::HemisphereCommand& hemisphere_command() const { return hemisphere_command_; }
  const geometry::sphere::SphericalCell& spherical_cell() const { return hemisphere_workspace_.cell; }
  /// What the safety filter did at the last tick.
  const SafetyOutcome& safety() const { return safety_outcome_; }
  /// In a cluster: what the drone knew of it at the last tick (its virtual agent, its mates).
  const ClusterView& cluster() const { return cluster_; }
  /// With perception: its sightings and estimate of the target at the last tick.
  const TargetTracker& tracker() const { return tracker_; }
  /// The density the last tick covered: the belief, with perception plus the estimate's Gaussian.
  const density::Density& covered_density() const { return covers_estimate_ ? tracker_.covered() : belief_.density(); }

 private:
  void update_view(double now_s);
  void cover(double now_s);
  /// In a cluster: ψ_k advanced if the drone leads, the formation's command, the camera on ψ_k.
  void cover_in_cluster(double now_s);
  void advance_virtual_agent(double now_s);
  /// In the hemisphere phase: the cell among the neighbours' directions, the command in 3-D.
  void cover_hemisphere(double now_s);
  /// The safety filter (thesis 4.2.4.1): the identity unless config.safety.enabled or a formation.
  Vec2 filter(const Vec2& velocity_W, double now_s, const FormationTerms& formation = {});
  double vertical_velocity(MissionPhase phase) const;
  /// With perception: the camera on the estimate, or without one turning to search.
  std::optional<double> perception_heading() const;

  std::shared_ptr<const AgentConfig> config_;  // never null
  double relevance_m_ = std::numeric_limits<double>::infinity();
  DensityBelief belief_;
  Inbox inbox_;
  Measurement measurement_;
  bool measured_ = false;
  coverage::LocalView view_;
  geometry::Cell cell_;
  SafetyFilter safety_;
  SafetyOutcome safety_outcome_;      // the filter's answer the command took
  /// The filter is holding a drone up when it passes less than this fraction of a command of
  /// more than this fraction of the speed cap (of any size, uncapped).
  static constexpr double kHeldUp = 0.1;
  ClusterView cluster_;
  coverage::LocalView virtual_view_;  // the leader's: ψ_k among the other clusters' ψ_j
  std::vector<Obstacle> obstacles_;
  TargetTracker tracker_;
  bool covers_estimate_ = false;  // covered_density() is the tracker's, not the belief
  coverage::CoverageCommand command_;
  std::vector<Vec3> neighbours_3d_W_;  // the hemisphere phase's neighbours, with their altitudes
  coverage::sphere::HemisphereWorkspace hemisphere_workspace_;
  coverage::sphere::HemisphereCommand hemisphere_command_;
  SetPoint set_point_;
};

}  // namespace voroswarm::agent
