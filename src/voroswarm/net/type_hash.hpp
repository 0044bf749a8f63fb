#pragma once
// ROS 2's type hashes (REP-2011, "RIHS01"): what a ROS 2 endpoint announces in its USER_DATA as
// "typehash=RIHS01_<sha256>;" so that peers can tell a mismatched message definition. The hash is
// SHA-256 over the type's description (its fields' names and types, and the same for every type
// it refers to, sorted by name; no default values, no constants) written as Python's
// json.dumps(..., separators=(", ", ": ")) writes it.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace voroswarm::net {

/// rosidl's field type ids (type_description_interfaces/msg/FieldType) for the kinds used here.
enum class FieldTypeId : std::uint8_t {
  nested = 1,
  uint8 = 3,
  int32 = 6,
  uint32 = 7,
  uint64 = 9,
  float32 = 10,
  float64 = 11,
  boolean = 15,
  string = 17,
  float32_array = 58,               ///< float32[3]
  nested_unbounded_sequence = 145,  ///< Beacon[]
};

struct FieldDescription {
  std::string name;
  FieldTypeId type_id = FieldTypeId::float64;
  std::string nested_type_name;  ///< "geometry_msgs/msg/Point" for a nested kind, else empty
  std::uint64_t capacity = 0;    ///< a fixed array's size
};

struct TypeDescription {
  std::string type_name;  ///< "geometry_msgs/msg/PoseStamped"
  std::vector<FieldDescription> fields;
};

/// Every message the runtime sends and those they are made of, as their .msg files define them.
std::span<const TypeDescription> message_descriptions();

/// The text RIHS01 hashes for `type_name`, its referenced types drawn from `known`; throws
/// std::invalid_argument for a type not in `known`.
std::string hashable_type_description(std::string_view type_name, std::span<const TypeDescription> known);

/// "RIHS01_" and the SHA-256 of hashable_type_description, in lower-case hex.
std::string type_hash(std::string_view type_name, std::span<const TypeDescription> known = message_descriptions());

/// The ROS 2 name of a DDS type name: "geometry_msgs::msg::dds_::PoseStamped_" gives
/// "geometry_msgs/msg/PoseStamped"; throws std::invalid_argument for a name not of that form.
std::string ros_type_name(std::string_view dds_type_name);

/// The endpoint USER_DATA ROS 2 writes for a DDS type: "typehash=RIHS01_…;".
std::string endpoint_user_data(std::string_view dds_type_name);

}  // namespace voroswarm::net
