#pragma once
// Scenario files (YAML). The coverage problem every command needs:
//   domain:  {polygon: [[x, y], ...]}  or  {square: a}   (the a × a square with a corner at 0)
//   density: {uniform: w0, gaussians: [{mean: [x, y], sigma: s | covariance: [[a, b], [b, c]], weight: w}]}
//   sensing: {range: r}                 # omitted or .inf: unlimited
// and what the simulator adds around it (thesis 3.2):
//   seed, duration, time_step, log_rate, metrics_rate, name, description,
//   team: {count, positions, spawn: {center, radius, min_separation}},
//   controller: {law, gain, smoothness, max_speed, rate}, radio: {range, rate, latency, loss, timeout},
//   noise: {position}, vehicle: {model, altitude, takeoff, ..., quadrotor parameters}, wind,
//   safety, obstacles, clusters: {size, radius, link_range, kappa, slack_weight, paths}, events,
//   hemisphere: {start, end, center, radius, radius_changes, min_elevation, density, centroid, subdivisions}
// Errors name the file, line, key and what was expected (ScenarioError); a value set with
// `--set key=value` is blamed on that override instead.
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "voroswarm/agent/agent.hpp"
#include "voroswarm/geo/local_frame.hpp"
#include "voroswarm/coverage/control_law.hpp"
#include "voroswarm/density/density.hpp"
#include "voroswarm/density/targets.hpp"
#include "voroswarm/geometry/cell.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"
#include "voroswarm/vehicle/quadrotor.hpp"

namespace voroswarm::scenario {

/// A bad scenario or input file; what() reads "file:line: key: what was expected, got what".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CoverageScenario {
  geometry::ConvexPolygon domain;  ///< Q, world frame [m]
  density::Density density;        ///< the true φ (eq. 2.9), its part that does not move
  double range_m = geometry::kUnlimitedRange;  ///< sensing range r [m]
  std::vector<density::MovingTarget> targets;  ///< what moves, jumps, appears (thesis 4.1.2)

  /// The true φ(q, t): the density and the targets.
  density::TimeVaryingDensity field() const { return {density, targets}; }

  /// Throws ScenarioError naming the key of the first value out of its range (docs/scenario.md).
  void validate() const;
};

/// Where the team starts: explicit positions, or spawned near a centre (thesis 3.2.1).
struct TeamConfig {
  std::int32_t count = 7;                    ///< number of drones
  std::vector<Vec2> positions_W;             ///< explicit start positions, world frame [m]; empty: spawn
  std::optional<Vec2> spawn_center_W;        ///< [m]; default: the domain's centroid
  double spawn_radius_m = 5.0;               ///< random displacement up to this distance [m]
  double spawn_min_separation_m = 0.5;       ///< every spawned agent at least this far from the others [m]

  /// Throws ScenarioError naming the key of the first value out of its range (docs/scenario.md).
  void validate() const;
};

struct ControllerConfig {
  coverage::ControlLawParams law;  ///< the coverage law (eqs. 2.8, 4.1–4.2) and its speed cap
  double rate_hz = 10.0;  ///< control ticks per second [Hz]

  /// Throws ScenarioError naming the key of the first value out of its range (docs/scenario.md).
  void validate() const;
};

/// Single-hop broadcast radio (thesis 3.2.2: XBee mesh limited to one hop).
struct RadioConfig {
  double range_m = geometry::kUnlimitedRange;  ///< a beacon reaches agents strictly closer than this [m]
  double rate_hz = 10.0;             ///< beacons per second per agent [Hz]
  double latency_s = 0.0;            ///< delay from send to delivery [s]
  double loss = 0.0;                 ///< probability that one beacon misses one receiver
  double timeout_s = 1.0;            ///< a neighbour not heard for this long is forgotten [s]

  /// Throws ScenarioError naming the key of the first value out of its range (docs/scenario.md).
  void validate() const;
};

/// The operator's ground station (thesis 4.1.2): it sees the targets and sends each drone in
/// range the density of the moment, at a rate, with latency and loss. A drone's belief is the
/// last update it received (before any, the density it was briefed with at take-off or join).
struct UplinkConfig {
  double rate_hz = 1.0;                        ///< updates per second [Hz]
  double latency_s = 0.0;                      ///< delay from send to delivery [s]
  double loss = 0.0;                           ///< probability that one update misses one drone
  double range_m = geometry::kUnlimitedRange;  ///< drones strictly closer than this to the station hear it [m]
  std::optional<Vec2> position_W;              ///< the station [m]; default: the domain's centroid

  /// Throws ScenarioError naming the key of the first value out of its range (docs/scenario.md).
  void validate() const;
};

/// A change to the team at a given time (thesis 4.1.6).
struct TeamEvent {
  enum class Kind { fail, join };
  /// What a failed drone's vehicle does once its software stops: descend at the climb rate and
  /// leave the world on the ground, hold where it is, or leave the world at once.
  enum class Then { land, hover, drop };
  double t_s = 0.0;          ///< [s]
  Kind kind = Kind::fail;
  std::int32_t id = 0;       ///< fail: the drone
  Then then = Then::land;    ///< fail
  Vec2 at_W = Vec2::Zero();  ///< join: where the new drone appears [m]
};

/// The simulated object detector standing in for the onboard network (thesis 4.1.4): for each
/// detectable target in the camera's view it gives one box, its centre the true image point plus
/// N(0, σ²) pixels per axis, with the probability
///   p = probability · 1/(1 + (d/half_range)²) · (1 − (1 − edge_factor) · o),
/// d the range to the target, o ∈ [0, 1] how far from the image centre towards a corner it images;
/// nothing beyond max_range, behind the camera or outside the image. Each image also holds a false
/// box at a uniform pixel with probability false_rate. Boxes are target_size across at range d.
struct DetectorConfig {
  double pixel_sigma_px = 2.0;     ///< [px]
  double probability = 0.95;       ///< on the axis, close by
  double half_range_m = 150.0;     ///< [m]
  double max_range_m = 400.0;      ///< [m]
  double edge_factor = 0.5;        ///< the probability's factor at an image corner
  double false_rate = 0.02;        ///< false boxes per image
  double target_size_m = 4.0;      ///< [m]
  double target_height_m = 0.75;   ///< the point detected, above the target's ground position [m]
};

/// Perception in the loop (thesis 4.1.3): a forward camera on every drone, the detector above,
/// triangulation of the shared sightings and the density from the estimate. The drones'
/// operator then knows only the targets that are not detectable; the detectable ones reach the
/// drones' densities only through their cameras.
struct PerceptionSetup {
  bool enabled = false;
  double from_s = 0.0;                 ///< the estimates shape the density from this time on [s]
  double fov_rad = 1.5708;             ///< the camera's horizontal field of view [rad]
  double width_px = 1280.0, height_px = 720.0;  ///< image size [px]
  double tilt_rad = 0.35;              ///< the optical axis below the body's x axis [rad]
  double min_score = 0.5;              ///< boxes scoring less are ignored
  DetectorConfig detector;
  perception::TriangulationConfig triangulation;
  perception::EstimateDensityConfig density;

  /// The camera of these settings.
  perception::PinholeCamera camera() const { return perception::PinholeCamera::from_field_of_view(fov_rad, width_px, height_px); }
};

struct NoiseConfig {
  double position_m = 0.0;  ///< std of each axis of an agent's own position estimate [m] (thesis: 1)

  /// Throws ScenarioError naming the key of the first value out of its range (docs/scenario.md).
  void validate() const;
};

enum class VehicleModel { single_integrator, quadrotor };

struct VehicleConfig {
  VehicleModel model = VehicleModel::single_integrator;  ///< kinematic point or rigid body (eqs. 2.12–2.15)
  double altitude_m = 10.0;  ///< flight altitude over the plane [m] (ENU, z up)
  /// Start on the ground, climb to the altitude before coverage starts and land at the end
  /// (thesis 3.2.1). Default: on for the quadrotor, off for the single integrator.
  bool takeoff = false;
  double climb_rate_m_s = 1.0;  ///< vertical speed limit in climb, hold and descent [m/s]
  double max_speed_m_s = std::numeric_limits<double>::infinity();  ///< the vehicle's own cap [m/s]
  double controller_rate_hz = 100.0;  ///< flight controller (quadrotor) [Hz]
  agent::HeadingConfig heading;  ///< where the drone points its nose (the agent's choice)
  /// Body, rotors, gains, reference limits and heading PID as the file gives them; the speed cap
  /// and the controller period follow from the rest of the scenario (quadrotor_config()).
  vehicle::QuadrotorConfig quadrotor;

  /// Throws ScenarioError naming the key of the first value out of its range (docs/scenario.md).
  void validate() const;
};

/// Air velocity around every vehicle: a constant part plus per-vehicle gusts, a first-order
/// Gauss–Markov process per axis with this standard deviation and correlation time.
struct WindConfig {
  Vec3 velocity_W = Vec3::Zero();    ///< [m/s]
  double gust_std_m_s = 0.0;         ///< [m/s]
  double gust_time_constant_s = 2.0; ///< [s]

  /// Throws ScenarioError naming the key of the first value out of its range (docs/scenario.md).
  void validate() const;
};

/// A geodesic Gaussian on the hemisphere (eq. 5.8) about the direction of an elevation and an
/// azimuth (from east, counter-clockwise) seen from the centre.
struct HemisphereGaussian {
  double elevation_rad = 0.7854;  ///< [rad]
  double azimuth_rad = 0.0;       ///< [rad]
  double sigma_rad = 0.5;         ///< σ, as an angle [rad]
  double weight = 1.0;
};

/// Coverage of a hemisphere around an object in the middle of the mission (thesis 5.3.2): planar
/// dispersion until `start`, the hemisphere until `end`, planar coverage again until landing.
struct HemisphereSetup {
  double start_s = std::numeric_limits<double>::infinity();  ///< [s]; .inf: no hemisphere phase
  double end_s = std::numeric_limits<double>::infinity();    ///< [s]; .inf: until landing
  std::optional<Vec3> centre_W;   ///< the object's centre [m]; default: the domain's centroid, z = 0
  double radius_m = 15.0;         ///< R [m]
  std::vector<agent::RadiusChange> radius_changes;  ///< in time order (fig. 5.16)
  double min_elevation_rad = 0.0;  ///< the lowest elevation covered [rad]
  double sensing_range_m = std::numeric_limits<double>::infinity();  ///< along the sphere [m]; ∞: unlimited
  double uniform_weight = 1.0;    ///< the constant part of φ on the sphere
  std::vector<HemisphereGaussian> gaussians;
  coverage::sphere::CentroidMethod centroid = coverage::sphere::CentroidMethod::exact;
  std::int32_t subdivisions = 4;  ///< Gaussian integration: 4^s triangles per fan triangle (eqs. 5.9–5.11)

  bool enabled() const { return start_s < std::numeric_limits<double>::infinity(); }
};

/// A domain given on the globe (a field polygon in WGS84): its vertices, and the reference point
/// of the local east-north-up frame the coverage works in (geo/local_frame.hpp). The outputs are
/// mapped back through it (geo.geojson).
struct GeoDomain {
  geo::GeoPoint reference;
  std::vector<geo::GeoPoint> vertices;
};

struct Scenario {
  explicit Scenario(CoverageScenario coverage_problem) : coverage(std::move(coverage_problem)) {}

  std::string name;            ///< a label for plots and summaries
  std::string description;     ///< free text
  CoverageScenario coverage;   ///< Q, φ and r
  std::uint64_t seed = 1;      ///< every random draw of a run derives from it
  double duration_s = 120.0;   ///< simulated time [s]
  double time_step_s = 0.01;   ///< vehicle integration step [s]
  double log_rate_hz = 10.0;   ///< trajectory samples per second [Hz]
  double metrics_rate_hz = 10.0;  ///< observer samples per second [Hz]
  TeamConfig team;
  ControllerConfig controller;
  RadioConfig radio;
  NoiseConfig noise;
  VehicleConfig vehicle;
  WindConfig wind;
  UplinkConfig uplink;
  agent::SafetyConfig safety;  ///< the safety filter every drone runs (thesis 4.2.4.1)
  agent::FormationConfig clusters;  ///< clustered formations and their virtual agents (thesis 4.2.4–4.2.5)
  PerceptionSetup perception;       ///< cameras, detection, triangulation (thesis 4.1.3)
  HemisphereSetup hemisphere;       ///< the hemisphere phase (thesis 5.3.2)
  std::optional<GeoDomain> geo;     ///< set when the domain was given in WGS84
  std::vector<agent::Obstacle> obstacles;  ///< discs in the world, seen by drones within sensing range
  std::vector<TeamEvent> events;  ///< in time order; joined drones get ids team.count, team.count + 1, ...
  /// Where each key given in text was given ("file:line", or "--set key=value"), so that what is
  /// found wrong only when the run starts (a spawn that cannot be placed, a team too large for
  /// memory) names it too. Empty for a scenario built in code; not part of the scenario's YAML.
  std::map<std::string, std::string> origins;

  /// validate(*this).
  void validate() const;
};

/// The start of an error message about `key`: "origin: key: ", the origin being that of the first
/// of `given_as` (keys that set it) the scenario has one for; "key: " when none has.
std::string blame(const Scenario& scenario, const std::string& key, std::initializer_list<const char*> given_as);

/// Parses YAML text; source_name is used in error messages.
CoverageScenario parse_coverage_scenario(std::string_view yaml_text, const std::string& source_name);
CoverageScenario load_coverage_scenario(const std::string& path);

/// The whole scenario, after applying `--set key=value` overrides (each "key=value").
Scenario parse_scenario(std::string_view yaml_text, const std::string& source_name,
                        std::span<const std::string> overrides = {});
Scenario load_scenario(const std::string& path, std::span<const std::string> overrides = {});

/// The resolved scenario as YAML, every default written out; parse_scenario reads it back equal.
std::string to_yaml(const Scenario& scenario);

/// Checks a scenario as the reader checks a file: every key's range, then the conditions across
/// keys (rates that divide into whole time steps, a duration that leaves time for coverage, a
/// flyable quadrotor, ...). Throws ScenarioError naming the key. Simulation calls it, so a scenario
/// built in code is held to the same rules as one read from a file.
void validate(const Scenario& scenario);

/// True for a key or a section of keys a scenario may hold ("radio.range", "radio").
bool is_scenario_key(std::string_view path);

/// The reference of every scenario key (docs/scenario.md) as Markdown.
std::string scenario_reference_markdown();

/// What is allowed but probably not meant, one sentence each, naming the keys: a
/// single-integrator team whose Lloyd step k·T (gain × control period) is 2 or more, where each
/// step overshoots the centroid by at least as much as it closes and the team diverges unless a
/// speed cap holds it; a safety filter over a team spawned closer than its safety distance; and
/// clusters whose mates may spawn beyond their link range, or a team that does not fill them.
std::vector<std::string> scenario_warnings(const Scenario& scenario);

/// What every drone of the scenario is given before take-off: the domain, the range, the law,
/// the neighbour timeout, the mission phases, the hemisphere and the heading logic.
agent::AgentConfig agent_config(const Scenario& scenario);

/// The speed a vehicle may fly: the lower of its own cap and the controller's [m/s].
double vehicle_speed_cap(const Scenario& scenario);

/// The flight stack of the scenario's quadrotors: vehicle.quadrotor with the speed cap above and
/// the controller period in physics steps. Throws ScenarioError when the controller rate does
/// not divide into whole time steps.
vehicle::QuadrotorConfig quadrotor_config(const Scenario& scenario);

/// Steps of `step_s` in one period of `rate_hz`; throws ScenarioError naming `key` unless the
/// period is a whole number (≥ 1) of steps, so that every tick falls on a step exactly.
std::int64_t steps_per_period(double rate_hz, double step_s, const std::string& key);

struct AgentPosition {
  std::int32_t id = 0;
  Vec2 p_W = Vec2::Zero();  ///< [m]
};

/// Reads a CSV with header `id,x,y`; ids must be unique non-negative integers.
std::vector<AgentPosition> read_positions_csv(const std::string& path);
std::vector<AgentPosition> parse_positions_csv(std::string_view text, const std::string& source_name);

}  // namespace voroswarm::scenario
