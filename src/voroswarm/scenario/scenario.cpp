// The resolved-scenario writer, validate() and the configurations derived from a scenario.
#include "voroswarm/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "voroswarm/scenario/internal/key_table.hpp"
#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/perception/camera.hpp"

namespace voroswarm::scenario {
namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  for (std::size_t begin = 0;;) {
    const auto dot = path.find('.', begin);
    parts.push_back(path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin));
    if (dot == std::string::npos) return parts;
    begin = dot + 1;
  }
}

}  // namespace

std::string blame(const Scenario& s, const std::string& key, std::initializer_list<const char*> given_as) {
  for (const char* k : given_as)
    if (const auto at = s.origins.find(k); at != s.origins.end()) return at->second + ": " + key + ": ";
  return key + ": ";
}

std::string to_yaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  std::vector<std::string> open;  // the sections whose mappings are open, outermost first
  for (const internal::Key& key : internal::scenario_keys()) {
    if ((key.applies && !key.applies(s)) || (key.omitted && key.omitted(s))) continue;
    const std::vector<std::string> parts = split_path(key.path);
    std::size_t shared = 0;
    while (shared < open.size() && shared + 1 < parts.size() && open[shared] == parts[shared]) ++shared;
    for (; open.size() > shared; open.pop_back()) out << YAML::EndMap;
    for (; open.size() + 1 < parts.size(); open.push_back(parts[open.size()]))
      out << YAML::Key << parts[open.size()] << YAML::Value << YAML::BeginMap;
    out << YAML::Key << parts.back() << YAML::Value;
    key.write(out, s);
  }
  for (; !open.empty(); open.pop_back()) out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

namespace {

// A section's own checks: its keys of the table, on a scenario that holds the section.
template <class Section>
void validate_section(const std::string& prefix, Section Scenario::*member, const Section& section) {
  Scenario s(CoverageScenario{geometry::ConvexPolygon::rectangle(0.0, 0.0, 1.0, 1.0), density::Density::uniform(),
                              geometry::kUnlimitedRange, {}});
  s.*member = section;
  for (const internal::Key& key : internal::scenario_keys()) {
    if (key.path.compare(0, prefix.size() + 1, prefix + ".") != 0 || (key.applies && !key.applies(s))) continue;
    if (key.check)
      if (const auto problem = key.check(s)) throw ScenarioError(key.path + ": " + *problem);
  }
}

}  // namespace

void CoverageScenario::validate() const {
  validate_section("sensing", &Scenario::coverage, *this);
  validate_section("density", &Scenario::coverage, *this);
  const bool some_mass = density.uniform_weight > 0.0 ||
                         std::any_of(density.gaussians.begin(), density.gaussians.end(), [](const density::Gaussian& g) { return g.weight() > 0.0; }) ||
                         std::any_of(targets.begin(), targets.end(), [](const density::MovingTarget& t) {
                           return t.weight > 0.0 || std::any_of(t.weight_schedule.knots.begin(), t.weight_schedule.knots.end(),
                                                                [](const auto& knot) { return knot.second > 0.0; });
                         });
  if (!some_mass) throw ScenarioError("density: is zero everywhere");
}
void TeamConfig::validate() const { validate_section("team", &Scenario::team, *this); }
void ControllerConfig::validate() const { validate_section("controller", &Scenario::controller, *this); }
void RadioConfig::validate() const { validate_section("radio", &Scenario::radio, *this); }
void NoiseConfig::validate() const { validate_section("noise", &Scenario::noise, *this); }
void VehicleConfig::validate() const { validate_section("vehicle", &Scenario::vehicle, *this); }
void WindConfig::validate() const { validate_section("wind", &Scenario::wind, *this); }
void UplinkConfig::validate() const { validate_section("uplink", &Scenario::uplink, *this); }
void Scenario::validate() const { scenario::validate(*this); }

void validate(const Scenario& s) {
  for (const internal::Key& key : internal::scenario_keys()) {
    if (key.applies && !key.applies(s)) continue;
    if (key.check)
      if (const auto problem = key.check(s)) throw ScenarioError(key.path + ": " + *problem);
  }
  for (const internal::Rule& rule : internal::scenario_rules())
    if (const auto problem = rule.problem(s)) throw ScenarioError(rule.key + ": " + *problem);
}

std::int64_t steps_per_period(double rate_hz, double step_s, const std::string& key) {
  if (const auto steps = internal::whole_steps(rate_hz, step_s)) return *steps;
  throw ScenarioError(key + ": " + *internal::period_problem(rate_hz, step_s));
}

agent::AgentConfig agent_config(const Scenario& s) {
  agent::AgentConfig a;
  a.domain = s.coverage.domain;
  a.sensing_range_m = s.coverage.range_m;
  a.law = s.controller.law;
  a.neighbour_timeout_s = s.radio.timeout_s;
  a.max_speed_m_s = vehicle_speed_cap(s);
  a.position_sigma_m = s.noise.position_m;
  a.mission = agent::MissionPlan::for_duration(s.duration_s, s.vehicle.altitude_m, s.vehicle.climb_rate_m_s, s.vehicle.takeoff);
  a.heading = s.vehicle.heading;
  if (s.hemisphere.enabled()) {
    const HemisphereSetup& h = s.hemisphere;
    a.mission.hemisphere_start_s = h.start_s;
    a.mission.hemisphere_end_s = h.end_s;
    const Vec2 c = s.coverage.domain.centroid();
    a.hemisphere.centre_W = h.centre_W.value_or(Vec3(c.x(), c.y(), 0.0));
    a.hemisphere.radius_m = h.radius_m;
    a.hemisphere.radius_changes = h.radius_changes;
    a.hemisphere.min_elevation_rad = h.min_elevation_rad;
    a.hemisphere.sensing_range_m = h.sensing_range_m;
    a.hemisphere.density.uniform_weight = h.uniform_weight;
    for (const HemisphereGaussian& g : h.gaussians)
      a.hemisphere.density.gaussians.push_back({perception::direction_of({g.azimuth_rad, g.elevation_rad}), g.sigma_rad, g.weight});
    a.hemisphere.centroid = h.centroid;
    a.hemisphere.subdivisions = h.subdivisions;
  }
  a.safety = s.safety;
  a.formation = s.clusters;
  a.perception.enabled = s.perception.enabled;
  if (s.perception.enabled) {
    a.perception.camera = s.perception.camera();
    a.perception.mount.tilt_down_rad = s.perception.tilt_rad;
    a.perception.triangulation = s.perception.triangulation;
    a.perception.density = s.perception.density;
    a.perception.min_score = s.perception.min_score;
    a.perception.from_s = s.perception.from_s;
  }
  a.control_period_s = 1.0 / s.controller.rate_hz;
  return a;
}

std::vector<std::string> scenario_warnings(const Scenario& s) {
  std::vector<std::string> out;
  // The held command moves p by k T (C − p) per tick: e ← (1 − k T) e, stable for k T < 2.
  const double step = s.controller.law.gain / s.controller.rate_hz;
  if (s.vehicle.model == VehicleModel::single_integrator && step >= 2.0) {
    const bool capped = std::isfinite(vehicle_speed_cap(s));
    out.push_back("controller.gain = " + format_number(s.controller.law.gain) + " at controller.rate = " +
                  format_number(s.controller.rate_hz) + " Hz gives a Lloyd step k T = " + format_number(step) +
                  " >= 2: each tick overshoots the centroid by at least as much as it closes, so the agents " +
                  (capped ? "swing around their centroids at the speed cap" : "diverge") + "; keep k T below 1 for a monotone approach");
  }
  if (s.safety.enabled && s.team.positions_W.empty() && s.team.count > 1 &&
      s.team.spawn_min_separation_m < s.safety.min_separation_m)
    out.push_back("safety.enabled with team.spawn.min_separation = " + format_number(s.team.spawn_min_separation_m) +
                  " m below safety.min_separation = " + format_number(s.safety.min_separation_m) +
                  " m: drones may start closer than the filter keeps them, and it can only push them apart from there");
  const agent::FormationConfig& c = s.clusters;
  if (c.enabled() && s.team.positions_W.empty() && 2.0 * s.team.spawn_radius_m >= c.link_range_m)
    out.push_back("clusters.size = " + std::to_string(c.cluster_size) + " with team.spawn.radius = " + format_number(s.team.spawn_radius_m) +
                  " m: mates may start farther apart than clusters.link_range = " + format_number(c.link_range_m) +
                  " m, outside the set their filter keeps them in; spawn within a radius below half of it, or give team.positions");
  if (c.enabled() && c.cluster_size > 1 && std::isfinite(c.link_range_m)) {
    // The filter's link margin for a beacon of typical age (one radio period and the latency).
    const double cap = std::isfinite(vehicle_speed_cap(s)) ? vehicle_speed_cap(s) : 0.0;
    const double age = 1.0 / s.radio.rate_hz + s.radio.latency_s;
    const double reach = c.link_range_m - 6.0 * s.noise.position_m -
                         cap * (age + 1.0 / s.controller.rate_hz + 2.0 * s.safety.response_time_s);
    double widest = 0.0;
    for (std::int32_t slot = 1; slot < c.cluster_size; ++slot) widest = std::max(widest, c.desired_distance_m(0, slot));
    if (reach < widest)
      out.push_back("clusters.link_range = " + format_number(c.link_range_m) + " m less the filter's margins (fix noise, beacon age, " +
                    "control period and response time at the speed cap) leaves " + format_number(std::round(reach * 100.0) / 100.0) +
                    " m, below the formation's widest distance " + format_number(std::round(widest * 100.0) / 100.0) +
                    " m: the formation cannot close up; widen the link range, slow the team or shrink clusters.radius");
  }
  if (const std::int32_t rest = c.enabled() ? s.team.count % c.cluster_size : 0; rest != 0)
    out.push_back("team.count = " + std::to_string(s.team.count) + " is no multiple of clusters.size = " + std::to_string(c.cluster_size) +
                  ": the last cluster has " + std::to_string(rest) + (rest == 1 ? " drone, holding its slot" : " drones, holding their slots") +
                  " of the " + std::to_string(c.cluster_size) + "-gon");
  return out;
}

double vehicle_speed_cap(const Scenario& s) { return std::min(s.vehicle.max_speed_m_s, s.controller.law.max_speed); }

vehicle::QuadrotorConfig quadrotor_config(const Scenario& s) {
  vehicle::QuadrotorConfig q = s.vehicle.quadrotor;
  q.limits.max_speed_m_s = vehicle_speed_cap(s);
  q.controller_period_steps = steps_per_period(s.vehicle.controller_rate_hz, s.time_step_s, "vehicle.controller_rate");
  return q;
}

}  // namespace voroswarm::scenario
