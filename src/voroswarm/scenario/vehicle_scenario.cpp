// The `vehicle` and `wind` parts of a scenario file.
//   vehicle: {model: single_integrator | quadrotor, altitude, takeoff, climb_rate, max_speed,
//             heading: {mode: keep | face_centroid | face_point, point, k_p, k_i, k_d, max_rate},
//             quadrotor only: max_acceleration, reference_time_constant,
//             acceleration_time_constant, leash, mass, inertia,
//             arm_length, thrust_to_torque, min_rotor_thrust, max_rotor_thrust, drag,
//             controller_rate, gains: {k_x, k_v, k_R, k_Omega, k_I, integral_limit}}
//   wind:    {velocity: [x, y, z], gust_std, gust_time_constant}
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "voroswarm/scenario/internal/scenario_parts.hpp"

namespace voroswarm::internal {
namespace {

constexpr std::initializer_list<const char*> kQuadrotorKeys = {
    "max_acceleration", "reference_time_constant", "acceleration_time_constant", "leash", "mass", "inertia", "arm_length", "thrust_to_torque",
    "min_rotor_thrust", "max_rotor_thrust", "drag", "controller_rate", "gains"};

void read_heading(const YamlReader& in, const YAML::Node& node, VehicleConfig& v) {
  in.only_keys(node, "vehicle.heading", {"mode", "point", "k_p", "k_i", "k_d", "max_rate"});
  HeadingPidGains& pid = v.quadrotor.heading;
  optional(node, "mode", [&](const YAML::Node& n) {
    const std::string mode = in.text(n, "vehicle.heading.mode");
    if (mode == "keep") v.heading.mode = HeadingMode::keep;
    else if (mode == "face_centroid") v.heading.mode = HeadingMode::face_centroid;
    else if (mode == "face_point") v.heading.mode = HeadingMode::face_point;
    else in.fail(n, "vehicle.heading.mode", "expected keep, face_centroid or face_point, got '" + mode + "'");
  });
  optional(node, "point", [&](const YAML::Node& n) { v.heading.point_W = in.point(n, "vehicle.heading.point"); });
  if (v.heading.mode == HeadingMode::face_point && !node["point"]) in.fail(node, "vehicle.heading.point", "missing (needed by face_point)");
  optional(node, "k_p", [&](const YAML::Node& n) { pid.k_p = in.non_negative(n, "vehicle.heading.k_p"); });
  optional(node, "k_i", [&](const YAML::Node& n) { pid.k_i = in.non_negative(n, "vehicle.heading.k_i"); });
  optional(node, "k_d", [&](const YAML::Node& n) { pid.k_d = in.non_negative(n, "vehicle.heading.k_d"); });
  optional(node, "max_rate", [&](const YAML::Node& n) { pid.max_rate_rad_s = in.positive(n, "vehicle.heading.max_rate"); });
}

void read_quadrotor(const YamlReader& in, const YAML::Node& node, VehicleConfig& v) {
  QuadrotorConfig& q = v.quadrotor;
  auto positive = [&](const char* key, double& value) {
    optional(node, key, [&](const YAML::Node& n) { value = in.positive(n, std::string("vehicle.") + key); });
  };
  positive("max_acceleration", q.limits.max_acceleration_m_s2);
  positive("reference_time_constant", q.limits.time_constant_s);
  positive("acceleration_time_constant", q.limits.acceleration_time_constant_s);
  positive("leash", q.limits.leash_m);
  positive("mass", q.body.mass_kg);
  positive("arm_length", q.rotors.arm_length_m);
  positive("thrust_to_torque", q.rotors.thrust_to_torque_m);
  positive("max_rotor_thrust", q.rotors.max_thrust_N);
  positive("controller_rate", v.controller_rate_hz);
  optional(node, "min_rotor_thrust", [&](const YAML::Node& n) { q.rotors.min_thrust_N = in.non_negative(n, "vehicle.min_rotor_thrust"); });
  optional(node, "drag", [&](const YAML::Node& n) { q.body.drag_N_s_m = in.non_negative(n, "vehicle.drag"); });
  optional(node, "inertia", [&](const YAML::Node& n) { q.body.inertia_kg_m2 = in.vec3(n, "vehicle.inertia"); });
  if (const YAML::Node g = node["gains"]; g && !g.IsNull()) {
    in.only_keys(g, "vehicle.gains", {"k_x", "k_v", "k_R", "k_Omega", "k_I", "integral_limit"});
    auto gain = [&](const char* key, double& value) {
      optional(g, key, [&](const YAML::Node& n) { value = in.non_negative(n, std::string("vehicle.gains.") + key); });
    };
    gain("k_x", q.gains.k_x), gain("k_v", q.gains.k_v), gain("k_R", q.gains.k_R), gain("k_Omega", q.gains.k_Omega);
    gain("k_I", q.gains.k_I), gain("integral_limit", q.gains.integral_limit_N);
  }
}

void read_wind(const YamlReader& in, const YAML::Node& root, WindConfig& w) {
  const YAML::Node node = root["wind"];
  if (!node || node.IsNull()) return;
  in.only_keys(node, "wind", {"velocity", "gust_std", "gust_time_constant"});
  optional(node, "velocity", [&](const YAML::Node& n) { w.velocity_W = in.vec3(n, "wind.velocity"); });
  optional(node, "gust_std", [&](const YAML::Node& n) { w.gust_std_m_s = in.non_negative(n, "wind.gust_std"); });
  optional(node, "gust_time_constant", [&](const YAML::Node& n) { w.gust_time_constant_s = in.positive(n, "wind.gust_time_constant"); });
}

}  // namespace

void read_vehicle(const YamlReader& in, const YAML::Node& root, Scenario& s) {
  read_wind(in, root, s.wind);
  const YAML::Node node = root["vehicle"];
  VehicleConfig& v = s.vehicle;
  if (!node || node.IsNull()) return;
  in.only_keys(node, "vehicle", {"model", "altitude", "takeoff", "climb_rate", "max_speed", "heading", "max_acceleration",
                                 "reference_time_constant", "acceleration_time_constant", "leash", "mass", "inertia", "arm_length", "thrust_to_torque",
                                 "min_rotor_thrust", "max_rotor_thrust", "drag", "controller_rate", "gains"});
  optional(node, "model", [&](const YAML::Node& n) {
    const std::string model = in.text(n, "vehicle.model");
    if (model == "quadrotor") v.model = VehicleModel::quadrotor;
    else if (model != "single_integrator") in.fail(n, "vehicle.model", "expected single_integrator or quadrotor, got '" + model + "'");
  });
  const bool quad = v.model == VehicleModel::quadrotor;
  v.takeoff = quad;
  optional(node, "takeoff", [&](const YAML::Node& n) {
    if (!YAML::convert<bool>::decode(n, v.takeoff)) in.fail(n, "vehicle.takeoff", "expected true or false, got " + YamlReader::shown(n));
  });
  optional(node, "altitude", [&](const YAML::Node& n) { v.altitude_m = in.finite_positive(n, "vehicle.altitude"); });
  optional(node, "climb_rate", [&](const YAML::Node& n) { v.climb_rate_m_s = in.positive(n, "vehicle.climb_rate"); });
  optional(node, "max_speed", [&](const YAML::Node& n) { v.max_speed_m_s = in.positive(n, "vehicle.max_speed"); });
  if (const YAML::Node h = node["heading"]; h && !h.IsNull()) read_heading(in, h, v);
  for (const char* key : kQuadrotorKeys)
    if (!quad && node[key]) in.fail(node[key], std::string("vehicle.") + key, "applies to model quadrotor only");
  if (!quad) return;
  read_quadrotor(in, node, v);
  // The flight controller runs on physics steps: 500 Hz unless the file sets its own step.
  if (!root["time_step"]) s.time_step_s = 0.002;
  try {
    quadrotor_config(s).validate();
  } catch (const std::exception& e) {
    in.fail(node, "vehicle", e.what());
  }
}

void emit_vehicle(YAML::Emitter& out, const Scenario& s) {
  const VehicleConfig& v = s.vehicle;
  const bool quad = v.model == VehicleModel::quadrotor;
  auto key = [&](const char* k) -> YAML::Emitter& { return out << YAML::Key << k << YAML::Value; };
  auto vec3 = [&](const Vec3& x) {
    out << YAML::Flow << YAML::BeginSeq;
    for (int k = 0; k < 3; ++k) emit_number(out, x[k]);
    out << YAML::EndSeq;
  };
  key("vehicle") << YAML::BeginMap;
  key("model") << (quad ? "quadrotor" : "single_integrator");
  key("altitude"), emit_number(out, v.altitude_m);
  key("takeoff") << v.takeoff;
  key("climb_rate"), emit_number(out, v.climb_rate_m_s);
  key("max_speed"), emit_number(out, v.max_speed_m_s);
  const HeadingPidGains& pid = v.quadrotor.heading;
  key("heading") << YAML::BeginMap;
  key("mode") << (v.heading.mode == HeadingMode::keep ? "keep" : v.heading.mode == HeadingMode::face_centroid ? "face_centroid" : "face_point");
  if (v.heading.mode == HeadingMode::face_point) key("point"), emit_point(out, v.heading.point_W);
  key("k_p"), emit_number(out, pid.k_p);
  key("k_i"), emit_number(out, pid.k_i);
  key("k_d"), emit_number(out, pid.k_d);
  key("max_rate"), emit_number(out, pid.max_rate_rad_s);
  out << YAML::EndMap;
  if (quad) {
    const QuadrotorConfig& q = v.quadrotor;
    key("max_acceleration"), emit_number(out, q.limits.max_acceleration_m_s2);
    key("reference_time_constant"), emit_number(out, q.limits.time_constant_s);
    key("acceleration_time_constant"), emit_number(out, q.limits.acceleration_time_constant_s);
    key("leash"), emit_number(out, q.limits.leash_m);
    key("mass"), emit_number(out, q.body.mass_kg);
    key("inertia"), vec3(q.body.inertia_kg_m2);
    key("arm_length"), emit_number(out, q.rotors.arm_length_m);
    key("thrust_to_torque"), emit_number(out, q.rotors.thrust_to_torque_m);
    key("min_rotor_thrust"), emit_number(out, q.rotors.min_thrust_N);
    key("max_rotor_thrust"), emit_number(out, q.rotors.max_thrust_N);
    key("drag"), emit_number(out, q.body.drag_N_s_m);
    key("controller_rate"), emit_number(out, v.controller_rate_hz);
    key("gains") << YAML::BeginMap;
    key("k_x"), emit_number(out, q.gains.k_x);
    key("k_v"), emit_number(out, q.gains.k_v);
    key("k_R"), emit_number(out, q.gains.k_R);
    key("k_Omega"), emit_number(out, q.gains.k_Omega);
    key("k_I"), emit_number(out, q.gains.k_I);
    key("integral_limit"), emit_number(out, q.gains.integral_limit_N);
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  key("wind") << YAML::BeginMap;
  key("velocity"), vec3(s.wind.velocity_W);
  key("gust_std"), emit_number(out, s.wind.gust_std_m_s);
  key("gust_time_constant"), emit_number(out, s.wind.gust_time_constant_s);
  out << YAML::EndMap;
}

}  // namespace voroswarm::internal

namespace voroswarm {

double vehicle_speed_cap(const Scenario& s) { return std::min(s.vehicle.max_speed_m_s, s.controller.law.max_speed); }

QuadrotorConfig quadrotor_config(const Scenario& s) {
  QuadrotorConfig q = s.vehicle.quadrotor;
  q.limits.max_speed_m_s = vehicle_speed_cap(s);
  q.controller_period_steps = steps_per_period(s.vehicle.controller_rate_hz, s.time_step_s, "vehicle.controller_rate");
  return q;
}

}  // namespace voroswarm
