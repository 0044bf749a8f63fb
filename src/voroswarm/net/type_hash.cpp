#include "voroswarm/net/type_hash.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <set>
#include <stdexcept>

namespace voroswarm::net {
namespace {

using enum FieldTypeId;

FieldDescription f64(const char* name) { return {.name = name, .type_id = float64, .nested_type_name = {}, .capacity = 0}; }
FieldDescription of(const char* name, FieldTypeId id) { return {.name = name, .type_id = id, .nested_type_name = {}, .capacity = 0}; }
FieldDescription nest(const char* name, const char* type, FieldTypeId id = nested) {
  return {.name = name, .type_id = id, .nested_type_name = type, .capacity = 0};
}
FieldDescription f32x3(const char* name) { return {.name = name, .type_id = float32_array, .nested_type_name = {}, .capacity = 3}; }

const TypeDescription& find(std::string_view type_name, std::span<const TypeDescription> known) {
  const auto it = std::find_if(known.begin(), known.end(), [&](const TypeDescription& t) { return t.type_name == type_name; });
  if (it == known.end()) throw std::invalid_argument("no description of message type '" + std::string(type_name) + "'");
  return *it;
}

// One type as rosidl serializes it for hashing (its fields without default values).
void append_json(std::string& out, const TypeDescription& type) {
  out += "{\"type_name\": \"" + type.type_name + "\", \"fields\": [";
  for (std::size_t k = 0; k < type.fields.size(); ++k) {
    const FieldDescription& f = type.fields[k];
    if (k > 0) out += ", ";
    out += "{\"name\": \"" + f.name + "\", \"type\": {\"type_id\": " + std::to_string(static_cast<int>(f.type_id)) +
           ", \"capacity\": " + std::to_string(f.capacity) +
           ", \"string_capacity\": 0, \"nested_type_name\": \"" + f.nested_type_name + "\"}}";
  }
  out += "]}";
}

}  // namespace

std::span<const TypeDescription> message_descriptions() {
  static const std::vector<TypeDescription> types = {
      {"builtin_interfaces/msg/Time", {of("sec", int32), of("nanosec", uint32)}},
      {"std_msgs/msg/Header", {nest("stamp", "builtin_interfaces/msg/Time"), of("frame_id", string)}},
      {"geometry_msgs/msg/Point", {f64("x"), f64("y"), f64("z")}},
      {"geometry_msgs/msg/Vector3", {f64("x"), f64("y"), f64("z")}},
      {"geometry_msgs/msg/Quaternion", {f64("x"), f64("y"), f64("z"), f64("w")}},
      {"geometry_msgs/msg/Pose", {nest("position", "geometry_msgs/msg/Point"), nest("orientation", "geometry_msgs/msg/Quaternion")}},
      {"geometry_msgs/msg/PoseStamped", {nest("header", "std_msgs/msg/Header"), nest("pose", "geometry_msgs/msg/Pose")}},
      {"voroswarm_msgs/msg/Beacon",
       {nest("header", "std_msgs/msg/Header"), of("step", uint64), of("sender_id", int32),
        nest("position", "geometry_msgs/msg/Point"), nest("velocity", "geometry_msgs/msg/Vector3"),
        nest("virtual_agent", "geometry_msgs/msg/Point"), f64("virtual_agent_stamp"), nest("seen_from", "geometry_msgs/msg/Point"),
        f64("seen_azimuth"), f64("seen_elevation"), f64("seen_stamp")}},
      {"voroswarm_msgs/msg/Obstacle", {nest("center", "geometry_msgs/msg/Point"), f64("radius")}},
      {"voroswarm_msgs/msg/Gaussian",
       {nest("mean", "geometry_msgs/msg/Point"), f64("covariance_xx"), f64("covariance_xy"), f64("covariance_yx"), f64("covariance_yy"),
        f64("weight")}},
      {"voroswarm_msgs/msg/DensityUpdate",
       {f64("stamp"), f64("uniform_weight"), nest("gaussians", "voroswarm_msgs/msg/Gaussian", nested_unbounded_sequence)}},
      {"voroswarm_msgs/msg/Detection",
       {f64("center_u"), f64("center_v"), f64("width"), f64("height"), f64("score"), f64("stamp")}},
      {"voroswarm_msgs/msg/AgentInput",
       {nest("header", "std_msgs/msg/Header"), of("step", uint64),
        nest("beacons", "voroswarm_msgs/msg/Beacon", nested_unbounded_sequence), of("has_measurement", boolean),
        nest("measurement", "geometry_msgs/msg/Pose"), nest("obstacles", "voroswarm_msgs/msg/Obstacle", nested_unbounded_sequence),
        nest("density_updates", "voroswarm_msgs/msg/DensityUpdate", nested_unbounded_sequence),
        nest("detections", "voroswarm_msgs/msg/Detection", nested_unbounded_sequence), of("request", uint8)}},
      {"px4_msgs/msg/TrajectorySetpoint",
       {of("timestamp", uint64), f32x3("position"), f32x3("velocity"), f32x3("acceleration"), f32x3("jerk"), of("yaw", float32),
        of("yawspeed", float32)}},
      {"px4_msgs/msg/OffboardControlMode",
       {of("timestamp", uint64), of("position", boolean), of("velocity", boolean), of("acceleration", boolean), of("attitude", boolean),
        of("body_rate", boolean), of("thrust_and_torque", boolean), of("direct_actuator", boolean)}},
      {"voroswarm_msgs/msg/SetPoint",
       {nest("header", "std_msgs/msg/Header"), of("step", uint64), of("phase", uint8), nest("velocity", "geometry_msgs/msg/Vector3"),
        f64("altitude"), of("hold_heading", boolean), f64("yaw")}},
  };
  return types;
}

std::string hashable_type_description(std::string_view type_name, std::span<const TypeDescription> known) {
  const TypeDescription& top = find(type_name, known);
  // Every type reachable through nested fields, in name order (rosidl sorts them).
  std::set<std::string> referenced;
  std::vector<const TypeDescription*> pending{&top};
  while (!pending.empty()) {
    const TypeDescription* t = pending.back();
    pending.pop_back();
    for (const FieldDescription& f : t->fields)
      if (!f.nested_type_name.empty() && referenced.insert(f.nested_type_name).second)
        pending.push_back(&find(f.nested_type_name, known));
  }
  std::string out = "{\"type_description\": ";
  append_json(out, top);
  out += ", \"referenced_type_descriptions\": [";
  bool first = true;
  for (const std::string& name : referenced) {
    if (!first) out += ", ";
    first = false;
    append_json(out, find(name, known));
  }
  out += "]}";
  return out;
}

std::string type_hash(std::string_view type_name, std::span<const TypeDescription> known) {
  const std::string text = hashable_type_description(type_name, known);
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(text.data(), text.size(), digest, &size, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 of the type description of " + std::string(type_name) + " failed");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hash = "RIHS01_";
  for (unsigned int k = 0; k < size; ++k) hash += {kHex[digest[k] >> 4], kHex[digest[k] & 15]};
  return hash;
}

std::string ros_type_name(std::string_view dds_type_name) {
  // package::msg::dds_::Name_
  const std::size_t dds = dds_type_name.find("::msg::dds_::");
  if (dds == std::string_view::npos || dds == 0 || dds_type_name.size() < dds + 15 || dds_type_name.back() != '_')
    throw std::invalid_argument("not a ROS 2 DDS type name: '" + std::string(dds_type_name) + "'");
  const std::string_view package = dds_type_name.substr(0, dds);
  const std::string_view name = dds_type_name.substr(dds + 13, dds_type_name.size() - dds - 14);
  return std::string(package) + "/msg/" + std::string(name);
}

std::string endpoint_user_data(std::string_view dds_type_name) { return "typehash=" + type_hash(ros_type_name(dds_type_name)) + ";"; }

}  // namespace voroswarm::net
