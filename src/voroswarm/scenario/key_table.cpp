// The scenario keys, in the order the resolved scenario lists them (thesis 3.2 for the world,
// 2.3 for the quadrotor). Each entry says where its value lives; the builders below say how a
// value of its kind is read, checked and written. The domain's key is in domain_key.cpp, the keys
// of the time-varying mission (targets, events, obstacles, the ground station) in mission_keys.cpp,
// the checks across keys in rules.cpp.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <algorithm>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "voroswarm/scenario/internal/key_builders.hpp"
#include "voroswarm/scenario/internal/key_table.hpp"
#include "voroswarm/scenario/internal/value_keys.hpp"
#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::scenario::internal {
namespace {

Key quadrotor_only(Key k) {
  k.applies = [](const Scenario& s) { return s.vehicle.model == VehicleModel::quadrotor; };
  k.applies_doc = "applies to model quadrotor only";
  return k;
}

Key with_targets_only(Key k) {
  k.applies = [](const Scenario& s) { return !s.coverage.targets.empty(); };
  k.applies_doc = "applies to a scenario with density.targets only";
  return k;
}

Key clustered_only(Key k) {
  k.applies = [](const Scenario& s) { return s.clusters.enabled(); };
  k.applies_doc = "applies with clusters.size > 0 only";
  return k;
}

Key perceiving_only(Key k) {
  k.applies = [](const Scenario& s) { return s.perception.enabled; };
  k.applies_doc = "applies with perception.enabled only";
  return k;
}

Key spawned_only(Key k) {
  k.applies = [](const Scenario& s) { return s.team.positions_W.empty(); };
  k.applies_doc = "applies to a spawned team only, not with team.positions";
  return k;
}

// The perception keys (thesis 4.1.3–4.1.4): the camera, the simulated detector, triangulation and
// the density an estimate gives.
std::vector<Key> perception_keys() {
  std::vector<Key> keys = {
      boolean("perception.enabled", "false",
              "every drone detects the detectable targets with its camera, shares its sightings in its beacons, triangulates "
              "them and covers the density its estimate gives; its heading faces the estimate, or turns to search",
              [](Scenario& s) -> auto& { return s.perception.enabled; }),
  };
  auto add = [&](Key k) { keys.push_back(perceiving_only(std::move(k))); };
  add(number("perception.from", kNonNegative, "s", "0", "the estimate shapes the density from this time on; before, the operator's alone",
             [](Scenario& s) -> auto& { return s.perception.from_s; }));
  add(number("perception.camera.fov", kFieldOfView, "rad", "1.5708", "horizontal field of view of the pinhole camera",
             [](Scenario& s) -> auto& { return s.perception.fov_rad; }));
  add(number("perception.camera.width", kFinitePositive, "px", "1280", "image width", [](Scenario& s) -> auto& { return s.perception.width_px; }));
  add(number("perception.camera.height", kFinitePositive, "px", "720", "image height", [](Scenario& s) -> auto& { return s.perception.height_px; }));
  add(number("perception.camera.tilt", kTilt, "rad", "0.35", "the optical axis below the body's forward axis (π/2: straight down)",
             [](Scenario& s) -> auto& { return s.perception.tilt_rad; }));
  add(number("perception.detector.pixel_sigma", kNonNegative, "px", "2", "std of each axis of a box centre",
             [](Scenario& s) -> auto& { return s.perception.detector.pixel_sigma_px; }));
  add(number("perception.detector.probability", kProbability, "", "0.95", "the chance of a detection close by on the optical axis",
             [](Scenario& s) -> auto& { return s.perception.detector.probability; }));
  add(number("perception.detector.half_range", kPositive, "m", "150", "range at which the chance of a detection halves",
             [](Scenario& s) -> auto& { return s.perception.detector.half_range_m; }));
  add(number("perception.detector.max_range", kPositive, "m", "400", "no detection beyond",
             [](Scenario& s) -> auto& { return s.perception.detector.max_range_m; }));
  add(number("perception.detector.edge_factor", kProbability, "", "0.5", "the chance's factor for a target imaged at a corner of the image",
             [](Scenario& s) -> auto& { return s.perception.detector.edge_factor; }));
  add(number("perception.detector.false_rate", kProbability, "", "0.02", "chance of a false box, at a uniform pixel, per image",
             [](Scenario& s) -> auto& { return s.perception.detector.false_rate; }));
  add(number("perception.detector.target_size", kFinitePositive, "m", "4", "the target's size, for its boxes",
             [](Scenario& s) -> auto& { return s.perception.detector.target_size_m; }));
  add(number("perception.detector.target_height", kNonNegative, "m", "0.75", "height of the point detected above the target's position",
             [](Scenario& s) -> auto& { return s.perception.detector.target_height_m; }));
  add(number("perception.min_score", kProbability, "", "0.5", "boxes scoring less are ignored",
             [](Scenario& s) -> auto& { return s.perception.min_score; }));
  add(derived(number("perception.triangulation.sigma", kFinitePositive, "rad", "pixel_sigma / focal length (at least 1e-4)",
                     "1σ of each angle, for the estimate's covariance",
                     [](Scenario& s) -> auto& { return s.perception.triangulation.bearing_sigma_rad; }),
              [](Scenario& s) {
                const double f = 0.5 * s.perception.width_px / std::tan(0.5 * s.perception.fov_rad);
                s.perception.triangulation.bearing_sigma_rad = std::max(1e-4, s.perception.detector.pixel_sigma_px / f);
              }));
  add(derived(number("perception.triangulation.sensor_sigma", kNonNegative, "m", "noise.position",
                     "1σ of each sensor position per axis, for the estimate's covariance",
                     [](Scenario& s) -> auto& { return s.perception.triangulation.sensor_sigma_m; }),
              [](Scenario& s) { s.perception.triangulation.sensor_sigma_m = s.noise.position_m; }));
  add(number("perception.triangulation.robust_scale", kFinitePositive, "rad", "0.05",
             "scale of the Cauchy loss: a view disagreeing by more counts less and less, beyond 3× it is an outlier",
             [](Scenario& s) -> auto& { return s.perception.triangulation.robust_scale_rad; }));
  add(number("perception.triangulation.min_ray_angle", kAcuteAngle, "rad", "0.035",
             "the widest angle between two views' rays must exceed this, or depth is unobservable",
             [](Scenario& s) -> auto& { return s.perception.triangulation.min_ray_angle_rad; }));
  add(number("perception.triangulation.window", kNonNegative, "s", "1", "sightings older than this are dropped",
             [](Scenario& s) -> auto& { return s.perception.triangulation.max_age_s; }));
  add(number("perception.density.weight", kNonNegative, "", "1", "A of eq. 4.8",
             [](Scenario& s) -> auto& { return s.perception.density.weight; }));
  add(number("perception.density.sigma_min", kFinitePositive, "m", "5", "σ of a perfect estimate",
             [](Scenario& s) -> auto& { return s.perception.density.sigma_min_m; }));
  add(number("perception.density.sigma_max", kFinitePositive, "m", "50", "the widest σ",
             [](Scenario& s) -> auto& { return s.perception.density.sigma_max_m; }));
  add(number("perception.density.gain", kNonNegative, "", "3",
             "k of σ = min(σ_max, √(σ_min² + (k s)²)), s the estimate's horizontal std inflated by the views' disagreement",
             [](Scenario& s) -> auto& { return s.perception.density.sigma_gain; }));
  add(number("perception.density.fade_time", kFinitePositive, "s", "5", "an estimate's weight falls by e in this time without a fresher one",
             [](Scenario& s) -> auto& { return s.perception.density.fade_time_s; }));
  add(number("perception.density.target_speed", kNonNegative, "m/s", "2", "how fast the target may move: an old estimate widens at this rate",
             [](Scenario& s) -> auto& { return s.perception.density.target_speed_m_s; }));
  add(number("perception.density.fallback", kNonNegative, "", "0", "the uniform level an old estimate fades to",
             [](Scenario& s) -> auto& { return s.perception.density.fallback_weight; }));
  return keys;
}

// ---- the kinds that need more than one value ----

density::Gaussian read_gaussian(const YamlReader& in, const YAML::Node& n, const std::string& key) {
  in.only_keys(n, key, {"mean", "sigma", "covariance", "weight"});
  if (!n["mean"]) in.fail(n, key + ".mean", "missing");
  const Vec2 mean = in.point(n["mean"], key + ".mean");
  const double weight = n["weight"] ? in.non_negative(n["weight"], key + ".weight") : 1.0;
  if (!std::isfinite(weight)) in.fail(n["weight"], key + ".weight", "expected a finite number >= 0, got " + YamlReader::shown(n["weight"]));
  const bool has_sigma = bool(n["sigma"]), has_cov = bool(n["covariance"]);
  if (has_sigma == has_cov) in.fail(n, key, "expected exactly one of 'sigma' and 'covariance'");
  if (has_sigma) return density::Gaussian::isotropic(mean, in.finite_positive(n["sigma"], key + ".sigma"), weight);
  const YAML::Node c = n["covariance"];
  if (!c.IsSequence() || c.size() != 2) in.fail(c, key + ".covariance", "expected [[a, b], [b, c]]");
  Eigen::Matrix2d cov;
  for (int r = 0; r < 2; ++r) cov.row(r) = in.point(c[r], key + ".covariance[" + std::to_string(r) + "]").transpose();
  try {
    return density::Gaussian::with_covariance(mean, cov, weight);
  } catch (const std::invalid_argument& e) {
    in.fail(c, key + ".covariance", e.what());
  }
}

void emit_gaussian(YAML::Emitter& out, const density::Gaussian& g) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "mean" << YAML::Value;
  emit_point(out, g.mean_W());
  const Eigen::Matrix2d& c = g.covariance();
  if (c(0, 1) == 0.0 && c(1, 0) == 0.0 && c(0, 0) == c(1, 1)) {
    out << YAML::Key << "sigma" << YAML::Value;  // sqrt(fl(σ²)) == σ, so this reads back exactly
    emit_number(out, std::sqrt(c(0, 0)));
  } else {
    out << YAML::Key << "covariance" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    emit_point(out, c.row(0).transpose());
    emit_point(out, c.row(1).transpose());
    out << YAML::EndSeq;
  }
  out << YAML::Key << "weight" << YAML::Value;
  emit_number(out, g.weight());
  out << YAML::EndMap;
}

Key gaussians_key() {
  Key k = described("density.gaussians", "list of {mean: [x, y], sigma: s | covariance: [[a, b], [b, c]], weight: w}", "m", "[]",
        "unnormalised Gaussians w·exp(−½ (q − μ)ᵀ Σ⁻¹ (q − μ)) added to the uniform level (eq. 2.9); weight defaults to 1");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    if (!n.IsSequence()) in.fail(n, "density.gaussians", "expected a list, got " + YamlReader::shown(n));
    s.coverage.density.gaussians.clear();
    for (std::size_t i = 0; i < n.size(); ++i)
      s.coverage.density.gaussians.push_back(read_gaussian(in, n[i], "density.gaussians[" + std::to_string(i) + "]"));
  };
  k.write = [](YAML::Emitter& out, const Scenario& s) {
    out << YAML::BeginSeq;
    for (const density::Gaussian& g : s.coverage.density.gaussians) emit_gaussian(out, g);
    out << YAML::EndSeq;
  };
  return k;
}

Key positions_key() {
  Key k = described("team.positions", "list of [x, y]", "m", "(spawned)",
                    "explicit start positions, in agent id order; they set team.count");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) { s.team.positions_W = in.points(n, "team.positions"); };
  k.write = [](YAML::Emitter& out, const Scenario& s) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const Vec2& p : s.team.positions_W) emit_point(out, p);
    out << YAML::EndSeq;
  };
  k.check = [](const Scenario& s) -> std::optional<std::string> {
    for (const Vec2& p : s.team.positions_W)
      if (!p.allFinite()) return "expected finite coordinates";
    return std::nullopt;
  };
  k.omitted = [](const Scenario& s) { return s.team.positions_W.empty(); };
  return k;
}

Key spawn_center_key() {
  Key k = described("team.spawn.center", "[x, y]", "m", "centroid of Q", "centre of the disk the team is spawned in");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    s.team.spawn_center_W = in.point(n, "team.spawn.center");
  };
  k.write = [](YAML::Emitter& out, const Scenario& s) { emit_point(out, *s.team.spawn_center_W); };
  k.omitted = [](const Scenario& s) { return !s.team.spawn_center_W.has_value(); };
  return k;
}

Key heading_point_key() {
  Key k = point("vehicle.heading.point", "(none)", "the point faced by face_point",
                [](Scenario& s) -> auto& { return s.vehicle.heading.point_W; });
  auto facing_point = [](const Scenario& s) { return s.vehicle.heading.mode == agent::HeadingMode::face_point; };
  k.omitted = [facing_point](const Scenario& s) { return !facing_point(s); };
  k.required = facing_point;
  k.required_doc = "needed by face_point";
  return k;
}

Key cluster_radius_key() {
  Key k = derived(number("clusters.radius", kFinitePositive, "m", "sensing.range / 2",
                         "ρ: the formation's circle around the virtual agent, and the radius of its cell (thesis R_s/2, eq. 4.23)",
                         [](Scenario& s) -> auto& { return s.clusters.radius_m; }),
                  [](Scenario& s) {
                    if (std::isfinite(s.coverage.range_m)) s.clusters.radius_m = s.coverage.range_m / 2.0;
                  });
  k.required = [](const Scenario& s) { return s.clusters.enabled() && !std::isfinite(s.coverage.range_m); };
  k.required_doc = "needed with an unlimited sensing.range";
  return k;
}

std::vector<Key> make_keys() {
  constexpr std::int64_t kMaxAgents = 10'000'000;
  constexpr std::int64_t kMaxSeed = std::numeric_limits<std::int64_t>::max();
  std::vector<Key> keys = {
      text("name", "a label for the run, shown in plots and summary.json", [](Scenario& s) -> auto& { return s.name; }),
      text("description", "free text", [](Scenario& s) -> auto& { return s.description; }),
      integer<std::uint64_t>("seed", 0, kMaxSeed, "1", "every random draw derives from it: same scenario and seed, same bytes",
                             [](Scenario& s) -> auto& { return s.seed; }),
      number("duration", kFinitePositive, "s", "120", "simulated time", [](Scenario& s) -> auto& { return s.duration_s; }),
      derived(number("time_step", kFinitePositive, "s", "0.01 (quadrotor: 0.002)",
                     "vehicle integration step; every rate must divide into whole steps",
                     [](Scenario& s) -> auto& { return s.time_step_s; }),
              [](Scenario& s) { s.time_step_s = s.vehicle.model == VehicleModel::quadrotor ? 0.002 : 0.01; }),
      number("log_rate", kFinitePositive, "Hz", "10", "trajectory samples per second",
             [](Scenario& s) -> auto& { return s.log_rate_hz; }),
      derived(number("metrics_rate", kFinitePositive, "Hz", "log_rate", "observer samples per second",
                     [](Scenario& s) -> auto& { return s.metrics_rate_hz; }),
              [](Scenario& s) { s.metrics_rate_hz = s.log_rate_hz; }),
      domain_key(),
      events_key(),
      obstacles_key(),
      derived(number("density.uniform", kNonNegative, "", "1 (with gaussians: 0)", "w₀, the constant part of φ (eq. 2.9)",
                     [](Scenario& s) -> auto& { return s.coverage.density.uniform_weight; }),
              [](Scenario& s) { s.coverage.density.uniform_weight = s.coverage.density.gaussians.empty() ? 1.0 : 0.0; }),
      gaussians_key(),
      targets_key(),
      number("sensing.range", kPositive, "m", ".inf",
             "r: each agent's cell is V_i ∩ B(p_i, r) (eq. 4.23); .inf for plain Voronoi cells",
             [](Scenario& s) -> auto& { return s.coverage.range_m; }),
      derived(integer<std::int32_t>("team.count", 1, kMaxAgents, "7 (with positions: their number)",
                                    "number of drones; a spawned team of 1000 or more is numbered along a Hilbert curve through its start points, so that nearby drones have nearby ids",
                                    [](Scenario& s) -> auto& { return s.team.count; }),
              [](Scenario& s) {
                if (!s.team.positions_W.empty()) s.team.count = static_cast<std::int32_t>(s.team.positions_W.size());
              }),
      positions_key(),
      spawned_only(spawn_center_key()),
      spawned_only(number("team.spawn.radius", kNonNegative, "m", "5", "spawned drones start uniformly in this disk ∩ Q",
                          [](Scenario& s) -> auto& { return s.team.spawn_radius_m; })),
      spawned_only(number("team.spawn.min_separation", kNonNegative, "m", "0.5",
                          "each spawned drone at least this far from those placed before",
                          [](Scenario& s) -> auto& { return s.team.spawn_min_separation_m; })),
      choice<coverage::ControlLaw>("controller.law", {"lloyd", "smooth"},
                         "Lloyd's u = k (C − p) (eq. 2.8) or the smooth law u = k k_s(‖C − p‖) (C − p) (eqs. 4.1–4.2)",
                         [](Scenario& s) -> auto& { return s.controller.law.law; }),
      number("controller.gain", kFinitePositive, "1/s", "1", "k of either law; eq. (4.2) is the smooth law at k = 1",
             [](Scenario& s) -> auto& { return s.controller.law.gain; }),
      number("controller.smoothness", kPositive, "√m", "1", "s of eq. (4.1): the gain rises near ‖C − p‖ = s²",
             [](Scenario& s) -> auto& { return s.controller.law.smoothness; }),
      number("controller.max_speed", kPositive, "m/s", ".inf", "the command is saturated to this speed",
             [](Scenario& s) -> auto& { return s.controller.law.max_speed; }),
      number("controller.rate", kPositive, "Hz", "10", "control ticks per second",
             [](Scenario& s) -> auto& { return s.controller.rate_hz; }),
      number("radio.range", kPositive, "m", ".inf", "a beacon reaches drones strictly closer than this (single hop)",
             [](Scenario& s) -> auto& { return s.radio.range_m; }),
      number("radio.rate", kPositive, "Hz", "10", "beacons per second per drone",
             [](Scenario& s) -> auto& { return s.radio.rate_hz; }),
      number("radio.latency", kNonNegative, "s", "0", "delay from send to delivery",
             [](Scenario& s) -> auto& { return s.radio.latency_s; }),
      number("radio.loss", kProbability, "", "0", "probability that one beacon misses one receiver",
             [](Scenario& s) -> auto& { return s.radio.loss; }),
      number("radio.timeout", kPositive, "s", "1", "a neighbour not heard for this long is forgotten",
             [](Scenario& s) -> auto& { return s.radio.timeout_s; }),
      with_targets_only(number("uplink.rate", kPositive, "Hz", "1", "density updates per second from the ground station (with density.targets)",
             [](Scenario& s) -> auto& { return s.uplink.rate_hz; })),
      with_targets_only(number("uplink.latency", kNonNegative, "s", "0", "delay from an update's send to its delivery",
             [](Scenario& s) -> auto& { return s.uplink.latency_s; })),
      with_targets_only(number("uplink.loss", kProbability, "", "0", "probability that one update misses one drone",
             [](Scenario& s) -> auto& { return s.uplink.loss; })),
      with_targets_only(number("uplink.range", kPositive, "m", ".inf", "drones strictly closer than this to the station hear its updates",
             [](Scenario& s) -> auto& { return s.uplink.range_m; })),
      with_targets_only(uplink_position_key()),
      boolean("safety.enabled", "false",
              "the \"never collide\" switch: every drone filters its command so that no known neighbour comes within "
              "safety.min_separation plus a margin for fix noise, beacon age and its speed (docs/architecture.md)",
              [](Scenario& s) -> auto& { return s.safety.enabled; }),
      number("safety.min_separation", kFinitePositive, "m", "2", "D_s: the true distance no two drones may come within",
             [](Scenario& s) -> auto& { return s.safety.min_separation_m; }),
      number("safety.gamma", kFinitePositive, "1/s", "5", "γ of the barrier condition ḣ >= −γ h (eq. 4.13)",
             [](Scenario& s) -> auto& { return s.safety.gamma_per_s; }),
      derived(number("safety.response_time", kNonNegative, "s",
                     "0 (quadrotor: vehicle.reference_time_constant + vehicle.acceleration_time_constant)",
                     "t_r: how long a drone's flight stack takes to follow a new command; the filter's margins grow by "
                     "v_max t_r for each drone involved (docs/architecture.md)",
                     [](Scenario& s) -> auto& { return s.safety.response_time_s; }),
              [](Scenario& s) {
                const vehicle::ReferenceLimits& l = s.vehicle.quadrotor.limits;
                s.safety.response_time_s = s.vehicle.model == VehicleModel::quadrotor ? l.time_constant_s + l.acceleration_time_constant_s : 0.0;
              }),
      integer<std::int32_t>("clusters.size", 0, kMaxAgents, "0",
                            "n drones per cluster (drone i in cluster ⌊i/n⌋); each cluster's virtual agent covers and its "
                            "drones hold a regular n-gon around it (thesis 4.2.4); 0: no clusters",
                            [](Scenario& s) -> auto& { return s.clusters.cluster_size; }),
      clustered_only(cluster_radius_key()),
      clustered_only(derived(number("clusters.link_range", kPositive, "m", "radio.range",
                                    "R_c: cluster mates never farther apart than this, less a margin for fix noise, beacon age and speed (h₂)",
                                    [](Scenario& s) -> auto& { return s.clusters.link_range_m; }),
                             [](Scenario& s) { s.clusters.link_range_m = s.radio.range_m; })),
      clustered_only(number("clusters.kappa", kFinitePositive, "1/s", "0.1", "κ of the formation's condition ν̇ <= −κ ν + ε (eq. 4.20)",
                            [](Scenario& s) -> auto& { return s.clusters.kappa_per_s; })),
      clustered_only(number("clusters.slack_weight", kFinitePositive, "", "1",
                            "w of ½ w ε² in the filter's cost: how dearly the formation yields to safety (eq. 4.21)",
                            [](Scenario& s) -> auto& { return s.clusters.slack_weight; })),
      clustered_only(cluster_paths_key()),
      number("noise.position", kNonNegative, "m", "0",
             "std of each horizontal axis of a drone's own position estimate (thesis: 1)",
             [](Scenario& s) -> auto& { return s.noise.position_m; }),
      choice<VehicleModel>("vehicle.model", {"single_integrator", "quadrotor"},
                           "kinematic point, or rigid body on SE(3) (eqs. 2.12–2.15)",
                           [](Scenario& s) -> auto& { return s.vehicle.model; }),
      number("vehicle.altitude", kFinitePositive, "m", "10", "flight altitude over the plane (ENU z)",
             [](Scenario& s) -> auto& { return s.vehicle.altitude_m; }),
      derived(boolean("vehicle.takeoff", "false (quadrotor: true)", "start on the ground, climb before coverage, land at the end",
                      [](Scenario& s) -> auto& { return s.vehicle.takeoff; }),
              [](Scenario& s) { s.vehicle.takeoff = s.vehicle.model == VehicleModel::quadrotor; }),
      number("vehicle.climb_rate", kPositive, "m/s", "1", "vertical speed in climb, altitude hold and landing",
             [](Scenario& s) -> auto& { return s.vehicle.climb_rate_m_s; }),
      number("vehicle.max_speed", kPositive, "m/s", ".inf", "the vehicle's own speed cap (thesis 3.2.2: 2, 4.1.4: 8)",
             [](Scenario& s) -> auto& { return s.vehicle.max_speed_m_s; }),
      choice<agent::HeadingMode>("vehicle.heading.mode", {"keep", "face_centroid", "face_point"},
                          "where the nose points (thesis 4.1.4)",
                          [](Scenario& s) -> auto& { return s.vehicle.heading.mode; }),
      heading_point_key(),
      number("vehicle.heading.min_distance", kNonNegative, "m", "2",
             "closer than this to the point faced the heading is held: the bearing would be mostly position noise",
             [](Scenario& s) -> auto& { return s.vehicle.heading.min_distance_m; }),
      number("vehicle.heading.k_p", kNonNegative, "1/s", "2", "heading PID, proportional",
             [](Scenario& s) -> auto& { return s.vehicle.quadrotor.heading.k_p; }),
      number("vehicle.heading.k_i", kNonNegative, "1/s²", "0", "heading PID, integral",
             [](Scenario& s) -> auto& { return s.vehicle.quadrotor.heading.k_i; }),
      number("vehicle.heading.k_d", kNonNegative, "", "0", "heading PID, derivative",
             [](Scenario& s) -> auto& { return s.vehicle.quadrotor.heading.k_d; }),
      number("vehicle.heading.max_rate", kPositive, "rad/s", "1.5", "largest yaw rate the heading PID commands",
             [](Scenario& s) -> auto& { return s.vehicle.quadrotor.heading.max_rate_rad_s; }),
      quadrotor_only(number("vehicle.max_acceleration", kPositive, "m/s²", "4", "of the reference trajectory",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.limits.max_acceleration_m_s2; })),
      quadrotor_only(number("vehicle.reference_time_constant", kPositive, "s", "0.3", "lag of the reference velocity",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.limits.time_constant_s; })),
      quadrotor_only(number("vehicle.acceleration_time_constant", kPositive, "s", "0.15",
                            "smoothing of the reference acceleration (bounds jerk)",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.limits.acceleration_time_constant_s; })),
      quadrotor_only(number("vehicle.leash", kPositive, "m", "2", "largest distance the reference leads the vehicle",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.limits.leash_m; })),
      quadrotor_only(number("vehicle.mass", kPositive, "kg", "1.5", "m of eq. (2.13)",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.body.mass_kg; })),
      quadrotor_only(vec3("vehicle.inertia", "kg m²", "[0.0123, 0.0123, 0.0224]",
                          "principal moments of inertia J (eq. 2.15), body FLU",
                          [](Scenario& s) -> auto& { return s.vehicle.quadrotor.body.inertia_kg_m2; })),
      quadrotor_only(number("vehicle.arm_length", kPositive, "m", "0.225", "rotor distance from the centre",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.rotors.arm_length_m; })),
      quadrotor_only(number("vehicle.thrust_to_torque", kPositive, "m", "0.0135", "c_τf: rotor drag torque per newton of thrust",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.rotors.thrust_to_torque_m; })),
      quadrotor_only(number("vehicle.min_rotor_thrust", kNonNegative, "N", "0", "",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.rotors.min_thrust_N; })),
      quadrotor_only(number("vehicle.max_rotor_thrust", kPositive, "N", "8", "",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.rotors.max_thrust_N; })),
      quadrotor_only(number("vehicle.drag", kNonNegative, "N s/m", "0", "linear drag against the air velocity",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.body.drag_N_s_m; })),
      quadrotor_only(number("vehicle.ground_friction", kNonNegative, "", "0.5",
                            "Coulomb friction coefficient μ between the landed vehicle and the ground",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.ground.friction_coefficient; })),
      quadrotor_only(number("vehicle.controller_rate", kPositive, "Hz", "100", "the geometric controller's rate",
                            [](Scenario& s) -> auto& { return s.vehicle.controller_rate_hz; })),
      quadrotor_only(number("vehicle.gains.k_x", kNonNegative, "N/m", "24", "position gain (eq. 2.16)",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.gains.k_x; })),
      quadrotor_only(number("vehicle.gains.k_v", kNonNegative, "N s/m", "8.4", "velocity gain (eq. 2.16)",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.gains.k_v; })),
      quadrotor_only(number("vehicle.gains.k_R", kNonNegative, "N m", "1.28", "attitude gain (eq. 2.20)",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.gains.k_R; })),
      quadrotor_only(number("vehicle.gains.k_Omega", kNonNegative, "N m s", "0.37", "angular-rate gain (eq. 2.20)",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.gains.k_Omega; })),
      quadrotor_only(number("vehicle.gains.k_I", kNonNegative, "N/(m s)", "0",
                            "integral gain of the position loop (thesis 2.3.4)",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.gains.k_I; })),
      quadrotor_only(number("vehicle.gains.integral_limit", kNonNegative, "N", "2", "bound on the integral term's force",
                            [](Scenario& s) -> auto& { return s.vehicle.quadrotor.gains.integral_limit_N; })),
      vec3("wind.velocity", "m/s", "[0, 0, 0]", "constant air velocity, world frame",
           [](Scenario& s) -> auto& { return s.wind.velocity_W; }),
      number("wind.gust_std", kNonNegative, "m/s", "0", "std of each axis of the per-vehicle Gauss–Markov gusts",
             [](Scenario& s) -> auto& { return s.wind.gust_std_m_s; }),
      number("wind.gust_time_constant", kPositive, "s", "2", "correlation time of the gusts",
             [](Scenario& s) -> auto& { return s.wind.gust_time_constant_s; }),
  };
  // Perception after the clusters, before the noise and the vehicle.
  const auto at = std::find_if(keys.begin(), keys.end(), [](const Key& k) { return k.path == "noise.position"; });
  const std::vector<Key> perception = perception_keys();
  keys.insert(at, perception.begin(), perception.end());
  const std::vector<Key> hemisphere = hemisphere_keys();  // last, as the mission ends
  keys.insert(keys.end(), hemisphere.begin(), hemisphere.end());
  return keys;
}

}  // namespace

std::span<const Key> scenario_keys() {
  static const std::vector<Key> keys = make_keys();
  return keys;
}

}  // namespace voroswarm::scenario::internal
