#pragma once
// The little of Eclipse Cyclone DDS (C API) the runtime needs, as owning C++ types: a participant
// in a configured domain, writers and readers of IDL-generated types on ROS 2 topic names with
// rclcpp's default QoS, and a wait set. Only the net module sees DDS.
#include <dds/dds.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "voroswarm/net/security.hpp"

namespace voroswarm::net {

/// Where the processes of one run meet.
struct NetworkConfig {
  std::uint32_t domain_id = 0;  ///< the DDS domain (ROS_DOMAIN_ID)
  /// This machine only: the loopback interface, no multicast, 127.0.0.1 as the one peer (and a
  /// participant announced every second), for tests and runs side by side that must not see each
  /// other or the network.
  bool loopback = false;
  /// Participants with another tag do not see these (Cyclone's Discovery/Tag); empty: no tag.
  std::string tag;
  /// With loopback: how many participants may share this machine's ports (Cyclone's
  /// MaxAutoParticipantIndex, whose default of 9 is too small for a dozen drones).
  int max_participants = 32;
  /// With DDS Security: this participant's identity and permissions (security.hpp), and its
  /// enclave's name ("uav3"), which its USER_DATA carries as ROS 2's does.
  std::optional<SecurityFiles> security;
  std::string enclave;

  /// Throws std::invalid_argument naming the field that is out of range.
  void validate() const;
  /// The Cyclone DDS configuration (XML) this asks for.
  std::string cyclone_xml() const;
};

/// A DDS error as an exception: "what: Cyclone's message".
class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& what, dds_return_t code);
};

/// One DDS entity, deleted with its children when this goes.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  Entity(Entity&& other) noexcept : handle_(other.handle_) { other.handle_ = 0; }
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  ~Entity();
  dds_entity_t handle() const { return handle_; }

 private:
  dds_entity_t handle_ = 0;
};

/// A participant, with ROS 2's participant USER_DATA ("enclave=/;", or "enclave=/voroswarm/uav3;"
/// with security).
class Participant {
 public:
  /// Creates the domain with the configuration (once per process and domain), then the
  /// participant; throws DdsError.
  explicit Participant(const NetworkConfig& config);
  dds_entity_t handle() const { return participant_.handle(); }

 private:
  Entity domain_, participant_;
};

enum class Reliability { reliable, best_effort };

/// A writer of one IDL type on one topic ("rt/uav3/beacon"): reliable, keep last 10, transient
/// local (so that a reader that discovers it late still gets what it wrote); best effort and
/// volatile for sensor data.
class Writer {
 public:
  Writer(const Participant& participant, const dds_topic_descriptor_t& type, const std::string& topic,
         Reliability reliability = Reliability::reliable);
  void write(const void* sample) const;
  /// Readers matched now.
  std::uint32_t matched() const;

 private:
  Entity topic_, writer_;
};

/// A reader of one IDL type on one topic, with the same QoS choices.
class Reader {
 public:
  Reader(const Participant& participant, const dds_topic_descriptor_t& type, const std::string& topic,
         Reliability reliability = Reliability::reliable);
  /// Takes every sample waiting and hands each valid one to `sample` (the generated C struct),
  /// with the time its writer wrote it (the writer's clock, ns since the epoch).
  std::size_t take(const std::function<void(const void* sample, std::int64_t written_ns)>& sample) const;
  /// Writers matched now.
  std::uint32_t matched() const;
  dds_entity_t handle() const { return reader_.handle(); }
  dds_entity_t data_available() const { return condition_.handle(); }

 private:
  Entity topic_, reader_, condition_;
};

/// The clock DDS stamps samples with: ns since the epoch.
std::int64_t wall_clock_ns();

/// Wakes when any of its readers has data.
class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);
  void attach(const Reader& reader);
  /// Waits at most timeout_s [s]; true when some reader has data.
  bool wait(double timeout_s) const;

 private:
  Entity waitset_;
};

}  // namespace voroswarm::net
