#pragma once
// The agent's values as the messages that carry them between processes (net/msg/, ROS 2
// layout), and back. Times travel as the simulation step (exact) beside a ROS header stamp (for
// ROS tools); every other number as the double it is, so that a drone in its own process
// computes bit for bit what it computes in the simulator.
#include <cstdint>
#include <string>
#include <vector>

#include "voroswarm/agent/agent.hpp"
#include "voroswarm/net/msg/idl_types.hpp"

namespace voroswarm::net {

/// What a drone's host asks with an AgentInput.
enum class Request : std::uint8_t {
  none = 0,       ///< take the beacons and the measurement, answer nothing
  beacon = 1,     ///< then answer with a Beacon
  set_point = 2,  ///< then tick and answer with a SetPoint
  end = 3,        ///< the run is over: stop
};

/// A header stamped t [s] in frame "world".
void stamp(std_msgs_msg_dds__Header_& header, double t_s);

/// `beacon` sent at `step` into `out` (whose frame id must outlive it: a literal).
void to_message(const agent::Beacon& beacon, std::uint64_t step, voroswarm_msgs_msg_dds__Beacon_& out);
agent::Beacon from_message(const voroswarm_msgs_msg_dds__Beacon_& in, double sent_s);

void to_message(const agent::Measurement& m, geometry_msgs_msg_dds__Pose_& out);
agent::Measurement from_message(const geometry_msgs_msg_dds__Pose_& in, double t_s);

void to_message(const agent::SetPoint& sp, std::uint64_t step, double t_s, voroswarm_msgs_msg_dds__SetPoint_& out);
agent::SetPoint from_message(const voroswarm_msgs_msg_dds__SetPoint_& in);

/// An obstacle the drone's sensors report (a disk on the ground plane: the message's z is 0).
void to_message(const agent::Obstacle& obstacle, voroswarm_msgs_msg_dds__Obstacle_& out);
agent::Obstacle from_message(const voroswarm_msgs_msg_dds__Obstacle_& in);

/// A box the camera's detector found.
void to_message(const perception::Detection& detection, voroswarm_msgs_msg_dds__Detection_& out);
perception::Detection from_message(const voroswarm_msgs_msg_dds__Detection_& in);

/// A density as of stamp_s into `out`, its components into `components`, which `out.gaussians`
/// does not point to yet (the caller sets it once the storage is final).
void to_message(const density::Density& phi, double stamp_s, voroswarm_msgs_msg_dds__DensityUpdate_& out,
                std::vector<voroswarm_msgs_msg_dds__Gaussian_>& components);
/// The density of an update, each component built from the same mean, covariance and weight as
/// the one sent: the same values bit for bit. Throws std::invalid_argument for a component that is
/// not a Gaussian.
density::Density from_message(const voroswarm_msgs_msg_dds__DensityUpdate_& in);

/// ROS 2 topic names of drone `id`'s endpoints: "rt/uav<id>/<name>".
std::string topic(agent::AgentId id, const char* name);

}  // namespace voroswarm::net
