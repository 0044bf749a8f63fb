// The simulator's half of a scenario file: timing, team, controller, radio, noise, vehicle.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <optional>

#include "voroswarm/scenario/internal/scenario_parts.hpp"
#include "voroswarm/scenario/number_text.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm {
namespace internal {
namespace {

constexpr std::int64_t kMaxAgents = 10'000'000;

TeamConfig read_team(const YamlReader& in, const YAML::Node& root) {
  TeamConfig team;
  const YAML::Node node = root["team"];
  if (!node || node.IsNull()) return team;
  in.only_keys(node, "team", {"count", "positions", "spawn"});
  optional(node, "positions", [&](const YAML::Node& n) { team.positions_W = in.points(n, "team.positions"); });
  if (!team.positions_W.empty()) team.count = static_cast<std::int32_t>(team.positions_W.size());
  optional(node, "count", [&](const YAML::Node& n) {
    team.count = static_cast<std::int32_t>(in.integer(n, "team.count", 1, kMaxAgents));
    if (!team.positions_W.empty() && team.count != static_cast<std::int32_t>(team.positions_W.size()))
      in.fail(n, "team.count", std::to_string(team.count) + " disagrees with the " +
                                   std::to_string(team.positions_W.size()) + " team.positions given");
  });
  const YAML::Node spawn = node["spawn"];
  if (spawn && !spawn.IsNull()) {
    in.only_keys(spawn, "team.spawn", {"center", "radius", "min_separation"});
    optional(spawn, "center", [&](const YAML::Node& n) { team.spawn_center_W = in.point(n, "team.spawn.center"); });
    optional(spawn, "radius", [&](const YAML::Node& n) { team.spawn_radius_m = in.non_negative(n, "team.spawn.radius"); });
    optional(spawn, "min_separation",
             [&](const YAML::Node& n) { team.spawn_min_separation_m = in.non_negative(n, "team.spawn.min_separation"); });
  }
  return team;
}

ControllerConfig read_controller(const YamlReader& in, const YAML::Node& root) {
  ControllerConfig c;
  const YAML::Node node = root["controller"];
  if (!node || node.IsNull()) return c;
  in.only_keys(node, "controller", {"law", "gain", "smoothness", "max_speed", "rate"});
  optional(node, "law", [&](const YAML::Node& n) {
    try {
      c.law.law = parse_control_law(in.text(n, "controller.law"));
    } catch (const std::invalid_argument& e) {
      in.fail(n, "controller.law", e.what());
    }
  });
  optional(node, "gain", [&](const YAML::Node& n) { c.law.gain = in.finite_positive(n, "controller.gain"); });
  optional(node, "smoothness", [&](const YAML::Node& n) { c.law.smoothness = in.positive(n, "controller.smoothness"); });
  optional(node, "max_speed", [&](const YAML::Node& n) { c.law.max_speed = in.positive(n, "controller.max_speed"); });
  optional(node, "rate", [&](const YAML::Node& n) { c.rate_hz = in.positive(n, "controller.rate"); });
  return c;
}

RadioConfig read_radio(const YamlReader& in, const YAML::Node& root) {
  RadioConfig r;
  const YAML::Node node = root["radio"];
  if (!node || node.IsNull()) return r;
  in.only_keys(node, "radio", {"range", "rate", "latency", "loss", "timeout"});
  optional(node, "range", [&](const YAML::Node& n) { r.range_m = in.positive(n, "radio.range"); });
  optional(node, "rate", [&](const YAML::Node& n) { r.rate_hz = in.positive(n, "radio.rate"); });
  optional(node, "latency", [&](const YAML::Node& n) { r.latency_s = in.non_negative(n, "radio.latency"); });
  optional(node, "loss", [&](const YAML::Node& n) { r.loss = in.probability(n, "radio.loss"); });
  optional(node, "timeout", [&](const YAML::Node& n) { r.timeout_s = in.positive(n, "radio.timeout"); });
  return r;
}

void read_timing(const YamlReader& in, const YAML::Node& root, Scenario& s) {
  optional(root, "seed", [&](const YAML::Node& n) {
    s.seed = static_cast<std::uint64_t>(in.integer(n, "seed", 0, std::numeric_limits<std::int64_t>::max()));
  });
  auto finite_positive = [&](const char* key, double& value) {
    optional(root, key, [&](const YAML::Node& n) { value = in.finite_positive(n, key); });
  };
  finite_positive("duration", s.duration_s);
  finite_positive("time_step", s.time_step_s);
  finite_positive("log_rate", s.log_rate_hz);
  s.metrics_rate_hz = s.log_rate_hz;
  finite_positive("metrics_rate", s.metrics_rate_hz);
  optional(root, "name", [&](const YAML::Node& n) { s.name = in.text(n, "name"); });
  optional(root, "description", [&](const YAML::Node& n) { s.description = in.text(n, "description"); });
}

std::string period_problem(double rate_hz, double step_s) {
  return "a period of 1/" + format_number(rate_hz) + " s is not a whole number of time steps of " + format_number(step_s) + " s";
}

std::optional<std::int64_t> whole_steps(double rate_hz, double step_s) {
  const double steps = 1.0 / (rate_hz * step_s), whole = std::round(steps);
  if (!(whole >= 1.0) || std::abs(steps - whole) > 1e-9 * whole) return std::nullopt;
  return static_cast<std::int64_t>(whole);
}

// Rates must put their ticks on integration steps; checked here so a run never starts half-valid.
// When a rate was left at its default, the time step is what the user set wrong.
void check_rates(const YamlReader& in, const YAML::Node& root, const Scenario& s) {
  auto check = [&](double rate_hz, const char* key, const YAML::Node& at) {
    if (!whole_steps(rate_hz, s.time_step_s))
      in.fail(at.IsDefined() ? at : root["time_step"], key, period_problem(rate_hz, s.time_step_s));
  };
  check(s.controller.rate_hz, "controller.rate", in.child(root["controller"], "rate"));
  check(s.radio.rate_hz, "radio.rate", in.child(root["radio"], "rate"));
  check(s.log_rate_hz, "log_rate", root["log_rate"]);
  check(s.metrics_rate_hz, "metrics_rate", root["metrics_rate"]);
  if (s.duration_s < s.time_step_s) in.fail(root["duration"], "duration", "is shorter than one time_step");
}

void emit_gaussian(YAML::Emitter& out, const Gaussian& g) {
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

}  // namespace

void emit_number(YAML::Emitter& out, double v) {
  out << (std::isinf(v) ? (v > 0 ? ".inf" : "-.inf") : format_number(v));  // YAML spells infinity .inf
}

void emit_point(YAML::Emitter& out, const Vec2& p) {
  out << YAML::Flow << YAML::BeginSeq;
  emit_number(out, p.x());
  emit_number(out, p.y());
  out << YAML::EndSeq;
}

}  // namespace internal

std::int64_t steps_per_period(double rate_hz, double step_s, const std::string& key) {
  if (const auto steps = internal::whole_steps(rate_hz, step_s)) return *steps;
  throw ScenarioError(key + ": " + internal::period_problem(rate_hz, step_s));
}

AgentConfig agent_config(const Scenario& s) {
  AgentConfig a;
  a.domain = s.coverage.domain;
  a.sensing_range_m = s.coverage.range_m;
  a.law = s.controller.law;
  a.neighbour_timeout_s = s.radio.timeout_s;
  a.mission = MissionPlan::for_duration(s.duration_s, s.vehicle.altitude_m, s.vehicle.climb_rate_m_s, s.vehicle.takeoff);
  a.heading = s.vehicle.heading;
  return a;
}

void validate(const Scenario& s) {
  steps_per_period(s.controller.rate_hz, s.time_step_s, "controller.rate");
  steps_per_period(s.radio.rate_hz, s.time_step_s, "radio.rate");
  steps_per_period(s.log_rate_hz, s.time_step_s, "log_rate");
  steps_per_period(s.metrics_rate_hz, s.time_step_s, "metrics_rate");
  const MissionPlan mission = agent_config(s).mission;
  if (mission.landing_start_s <= mission.coverage_start_s)
    throw ScenarioError("duration: " + format_number(s.duration_s) + " s leaves no time for coverage between take-off and landing (" +
                        format_number(mission.coverage_start_s) + " s each at vehicle.climb_rate)");
  try {
    agent_config(s).validate();
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(std::string("agent: ") + e.what());
  }
}

Scenario parse_scenario(std::string_view yaml_text, const std::string& source_name, std::span<const std::string> overrides) {
  std::vector<Override> parsed;
  for (const std::string& text : overrides) parsed.push_back(parse_override(text));
  YAML::Node root = load_yaml(yaml_text, source_name);
  apply_overrides(root, parsed);
  const YamlReader in(source_name, parsed);
  in.only_keys(root, "", internal::kTopLevelKeys);
  try {
    Scenario s(internal::read_coverage(in, root));
    internal::read_timing(in, root, s);
    s.team = internal::read_team(in, root);
    s.controller = internal::read_controller(in, root);
    s.radio = internal::read_radio(in, root);
    internal::read_vehicle(in, root, s);
    const YAML::Node noise = root["noise"];
    if (noise && !noise.IsNull()) {
      in.only_keys(noise, "noise", {"position"});
      internal::optional(noise, "position", [&](const YAML::Node& n) { s.noise.position_m = in.non_negative(n, "noise.position"); });
    }
    internal::check_rates(in, root, s);
    return s;
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Scenario load_scenario(const std::string& path, std::span<const std::string> overrides) {
  return parse_scenario(slurp(path), path, overrides);
}

std::string to_yaml(const Scenario& s) {
  using internal::emit_number;
  using internal::emit_point;
  YAML::Emitter out;
  auto key = [&](const char* k) -> YAML::Emitter& { return out << YAML::Key << k << YAML::Value; };
  out << YAML::BeginMap;
  if (!s.name.empty()) key("name") << s.name;
  if (!s.description.empty()) key("description") << s.description;
  key("seed") << s.seed;
  key("duration"), emit_number(out, s.duration_s);
  key("time_step"), emit_number(out, s.time_step_s);
  key("log_rate"), emit_number(out, s.log_rate_hz);
  key("metrics_rate"), emit_number(out, s.metrics_rate_hz);
  key("domain") << YAML::BeginMap;
  key("polygon") << YAML::Flow << YAML::BeginSeq;
  for (const Vec2& v : s.coverage.domain.vertices()) emit_point(out, v);
  out << YAML::EndSeq << YAML::EndMap;
  key("density") << YAML::BeginMap;
  key("uniform"), emit_number(out, s.coverage.density.uniform_weight);
  key("gaussians") << YAML::BeginSeq;
  for (const Gaussian& g : s.coverage.density.gaussians) internal::emit_gaussian(out, g);
  out << YAML::EndSeq << YAML::EndMap;
  key("sensing") << YAML::BeginMap;
  key("range"), emit_number(out, s.coverage.range_m);
  out << YAML::EndMap;
  key("team") << YAML::BeginMap;
  key("count") << s.team.count;
  if (!s.team.positions_W.empty()) {
    key("positions") << YAML::Flow << YAML::BeginSeq;
    for (const Vec2& p : s.team.positions_W) emit_point(out, p);
    out << YAML::EndSeq;
  }
  key("spawn") << YAML::BeginMap;
  if (s.team.spawn_center_W) key("center"), emit_point(out, *s.team.spawn_center_W);
  key("radius"), emit_number(out, s.team.spawn_radius_m);
  key("min_separation"), emit_number(out, s.team.spawn_min_separation_m);
  out << YAML::EndMap << YAML::EndMap;
  key("controller") << YAML::BeginMap;
  key("law") << std::string(to_string(s.controller.law.law));
  key("gain"), emit_number(out, s.controller.law.gain);
  key("smoothness"), emit_number(out, s.controller.law.smoothness);
  key("max_speed"), emit_number(out, s.controller.law.max_speed);
  key("rate"), emit_number(out, s.controller.rate_hz);
  out << YAML::EndMap;
  key("radio") << YAML::BeginMap;
  key("range"), emit_number(out, s.radio.range_m);
  key("rate"), emit_number(out, s.radio.rate_hz);
  key("latency"), emit_number(out, s.radio.latency_s);
  key("loss"), emit_number(out, s.radio.loss);
  key("timeout"), emit_number(out, s.radio.timeout_s);
  out << YAML::EndMap;
  key("noise") << YAML::BeginMap;
  key("position"), emit_number(out, s.noise.position_m);
  out << YAML::EndMap;
  internal::emit_vehicle(out, s);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace voroswarm
