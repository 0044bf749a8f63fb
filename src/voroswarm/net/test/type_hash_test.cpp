// ROS 2 type hashes: against the hashes ROS 2's own generator publishes for the standard
// messages, the shipped .msg and .idl files as a second source of every description, and what a
// second participant discovers in the endpoints' USER_DATA.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "voroswarm/net/dds.hpp"
#include "voroswarm/net/messages.hpp"
#include "voroswarm/net/type_hash.hpp"

namespace voroswarm::net {
namespace {

// rosidl_generator_type_description's hashes (ROS 2 Jazzy), as the C code it generates lists them.
TEST(TypeHash, EqualsTheHashesRos2GeneratesForTheStandardMessages) {
  const std::pair<const char*, const char*> published[] = {
      {"builtin_interfaces/msg/Time", "RIHS01_b106235e25a4c5ed35098aa0a61a3ee9c9b18d197f398b0e4206cea9acf9c197"},
      {"std_msgs/msg/Header", "RIHS01_f49fb3ae2cf070f793645ff749683ac6b06203e41c891e17701b1cb597ce6a01"},
      {"geometry_msgs/msg/Point", "RIHS01_6963084842a9b04494d6b2941d11444708d892da2f4b09843b9c43f42a7f6881"},
      {"geometry_msgs/msg/Vector3", "RIHS01_cc12fe83e4c02719f1ce8070bfd14aecd40f75a96696a67a2a1f37f7dbb0765d"},
      {"geometry_msgs/msg/Quaternion", "RIHS01_8a765f66778c8ff7c8ab94afcc590a2ed5325a1d9a076ffff38fbce36f458684"},
      {"geometry_msgs/msg/Pose", "RIHS01_d501954e9476cea2996984e812054b68026ae0bfae789d9a10b23daf35cc90fa"},
      {"geometry_msgs/msg/PoseStamped", "RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8"},
      // px4_msgs as PX4 v1.15 and later define them, fixed-size arrays included
      {"px4_msgs/msg/TrajectorySetpoint", "RIHS01_9a7deb0cb7db5e52b441169a284b90188c4efdf06b302d55cb1db33ca0358c1a"},
      {"px4_msgs/msg/OffboardControlMode", "RIHS01_e87463f252f320d2f197d1feadd643b8645e5ef53a2b158dccfdf11372e00f9f"},
  };
  for (const auto& [type, hash] : published) EXPECT_EQ(type_hash(type), hash) << type;
}

TEST(TypeHash, NamesFromDdsTypeNamesAndBadNamesRefused) {
  EXPECT_EQ(ros_type_name("geometry_msgs::msg::dds_::PoseStamped_"), "geometry_msgs/msg/PoseStamped");
  EXPECT_EQ(ros_type_name(voroswarm_msgs_msg_dds__Beacon__desc.m_typename), "voroswarm_msgs/msg/Beacon");
  for (const char* bad : {"PoseStamped", "::msg::dds_::X_", "a::msg::dds_::_", "a::msg::dds_::X"})
    EXPECT_THROW(ros_type_name(bad), std::invalid_argument) << bad;
  EXPECT_THROW(type_hash("voroswarm_msgs/msg/Nothing"), std::invalid_argument);
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A .msg file's fields (constants and comments left out), in rosidl's terms.
std::vector<FieldDescription> fields_of_msg(const std::string& package, const std::string& text) {
  const std::map<std::string, FieldTypeId> basic = {{"float64", FieldTypeId::float64}, {"uint64", FieldTypeId::uint64},
                                                    {"int32", FieldTypeId::int32},     {"uint32", FieldTypeId::uint32},
                                                    {"uint8", FieldTypeId::uint8},     {"bool", FieldTypeId::boolean},
                                                    {"string", FieldTypeId::string}};
  std::vector<FieldDescription> fields;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string type, name;
    if (!(words >> type >> name) || name.find('=') != std::string::npos || type.find('=') != std::string::npos) continue;
    const bool sequence = type.ends_with("[]");
    if (sequence) type.resize(type.size() - 2);
    if (const auto b = basic.find(type); b != basic.end()) {
      fields.push_back({.name = name, .type_id = b->second, .nested_type_name = {}, .capacity = 0});
      continue;
    }
    const std::size_t slash = type.find('/');
    const std::string nested = slash == std::string::npos ? package + "/msg/" + type : type.substr(0, slash) + "/msg/" + type.substr(slash + 1);
    fields.push_back({.name = name,
                      .type_id = sequence ? FieldTypeId::nested_unbounded_sequence : FieldTypeId::nested,
                      .nested_type_name = nested,
                      .capacity = 0});
  }
  return fields;
}

// An IDL struct's members, in the same terms: lines "  type name;", "  sequence<type> name;" and
// "  float name[3];" (no std::regex: GCC 12 warns inside it at -O2 with the sanitizers).
std::vector<FieldDescription> fields_of_idl(const std::string& text) {
  const std::map<std::string, FieldTypeId> basic = {{"double", FieldTypeId::float64}, {"float", FieldTypeId::float32},
                                                    {"uint64", FieldTypeId::uint64},  {"int32", FieldTypeId::int32},
                                                    {"uint32", FieldTypeId::uint32},  {"uint8", FieldTypeId::uint8},
                                                    {"boolean", FieldTypeId::boolean}, {"string", FieldTypeId::string}};
  std::vector<FieldDescription> fields;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.size() < 3 || line[0] != ' ' || line.back() != ';') continue;  // members are indented, and end with ';'
    std::istringstream words(line.substr(0, line.size() - 1));
    std::string type, name;
    if (!(words >> type >> name)) continue;
    const bool sequence = type.starts_with("sequence<");
    if (sequence) type = type.substr(9, type.size() - 10);
    std::uint64_t capacity = 0;
    if (const std::size_t bracket = name.find('['); bracket != std::string::npos) {
      capacity = std::stoull(name.substr(bracket + 1));
      name.resize(bracket);
    }
    if (capacity > 0) {  // float v[3]: the only fixed array used
      EXPECT_EQ(type, "float") << line;
      fields.push_back({.name = name, .type_id = FieldTypeId::float32_array, .nested_type_name = {}, .capacity = capacity});
    } else if (const auto b = basic.find(type); b != basic.end()) {
      fields.push_back({.name = name, .type_id = b->second, .nested_type_name = {}, .capacity = 0});
    } else {
      fields.push_back({.name = name,
                        .type_id = sequence ? FieldTypeId::nested_unbounded_sequence : FieldTypeId::nested,
                        .nested_type_name = ros_type_name(type),  // itself tested on literal names above
                        .capacity = 0});
    }
  }
  return fields;
}

void expect_same(const std::vector<FieldDescription>& a, const std::vector<FieldDescription>& b, const std::string& where) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].name, b[k].name) << where;
    EXPECT_EQ(a[k].type_id, b[k].type_id) << where << ": " << a[k].name;
    EXPECT_EQ(a[k].nested_type_name, b[k].nested_type_name) << where << ": " << a[k].name;
    EXPECT_EQ(a[k].capacity, b[k].capacity) << where << ": " << a[k].name;
  }
}

TEST(TypeHash, DescriptionsAreTheShippedMsgAndIdlFiles) {
  const std::string source = VOROSWARM_SOURCE_DIR;
  for (const TypeDescription& type : message_descriptions()) {
    const std::string idl = source + "/src/voroswarm/net/msg/" + type.type_name + ".idl";
    expect_same(type.fields, fields_of_idl(text_of(idl)), idl);
    if (type.type_name.starts_with("voroswarm_msgs/")) {
      const std::string msg = source + "/ros/" + type.type_name + ".msg";
      expect_same(type.fields, fields_of_msg("voroswarm_msgs", text_of(msg)), msg);
    }
  }
}

// What `ros2 topic info -v` reads: the USER_DATA of an endpoint as another participant discovers it.
TEST(TypeHash, EndpointsAnnounceItAsRos2Does) {
  NetworkConfig c;
  c.loopback = true;
  c.tag = "type-hash-test-" + std::to_string(::getpid());
  const Participant a(c), b(c);
  const Writer w(a, voroswarm_msgs_msg_dds__Beacon__desc, "rt/uav7/beacon");
  const Reader r(a, geometry_msgs_msg_dds__PoseStamped__desc, "rt/uav7/pose", Reliability::best_effort);
  const dds_entity_t publications = dds_create_reader(b.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  const dds_entity_t subscriptions = dds_create_reader(b.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr);
  ASSERT_GT(publications, 0);
  ASSERT_GT(subscriptions, 0);
  std::map<std::string, std::string> user_data;  // topic -> USER_DATA
  for (int k = 0; k < 500 && user_data.size() < 2; ++k) {
    for (const dds_entity_t reader : {publications, subscriptions}) {
      void* samples[8] = {};
      dds_sample_info_t infos[8];
      const dds_return_t n = dds_take(reader, samples, infos, 8, 8);
      for (dds_return_t i = 0; i < n; ++i) {
        if (!infos[i].valid_data) continue;
        const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
        void* value = nullptr;
        size_t size = 0;
        if (std::string(e->topic_name).starts_with("rt/uav7/") && dds_qget_userdata(e->qos, &value, &size))
          user_data[e->topic_name] = std::string(static_cast<const char*>(value), size);
        dds_free(value);
      }
      if (n > 0) dds_return_loan(reader, samples, n);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(user_data["rt/uav7/beacon"], "typehash=" + type_hash("voroswarm_msgs/msg/Beacon") + ";");
  EXPECT_EQ(user_data["rt/uav7/pose"], "typehash=RIHS01_10f3786d7d40fd2b54367835614bff85d4ad3b5dab62bf8bca0cc232d73b4cd8;");
}

}  // namespace
}  // namespace voroswarm::net
