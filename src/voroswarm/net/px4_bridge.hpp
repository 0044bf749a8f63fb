#pragma once
// A drone's set-points to PX4: each SetPoint its software writes on rt/uav<id>/set_point goes to
// PX4's offboard interface over the uXRCE-DDS agent, as px4_msgs (v1.15 and later) on
// rt/<namespace>/fmu/in/: an OffboardControlMode asking for velocity control and a
// TrajectorySetpoint with the velocity in PX4's NED frame, the heading when the drone turns. The
// pair is sent again at a steady rate while the drone's set-points keep coming, as PX4 needs at
// 2 Hz or more to stay in offboard mode; when they stop, so does the bridge, and PX4's own
// offboard-loss failsafe takes over. Arming and the switch to offboard mode stay with the pilot.
// Messages are stamped with the Unix time in µs, as ROS 2 nodes stamp them (PX4 maps the agent's
// epoch clock to its own), so the bridge's machine and the uXRCE-DDS agent's share a clock.
#include <atomic>
#include <cstdint>
#include <string>

#include "voroswarm/agent/agent.hpp"
#include "voroswarm/net/dds.hpp"
#include "voroswarm/net/msg/idl_types.hpp"

namespace voroswarm::net {

struct Px4BridgeOptions {
  agent::AgentId id = 0;
  NetworkConfig network;
  /// PX4's uXRCE-DDS namespace (its uxrce_dds_ns): "px4_1" gives rt/px4_1/fmu/in/...; empty: rt/fmu/in/...
  std::string px4_namespace;
  double rate_hz = 10.0;            ///< how often the pair goes again while set-points come [Hz], 2 or more
  double set_point_timeout_s = 0.5; ///< a set-point older than this is not sent again [s]
  double idle_timeout_s = 60.0;     ///< without any set-point for this long the bridge stops [s]
  const std::atomic<bool>* stop = nullptr;  ///< set from a signal handler to stop at the next wake-up
  /// Throws std::invalid_argument naming the field out of range.
  void validate() const;
};

struct Px4BridgeResult {
  std::uint64_t set_points = 0;  ///< set-points taken from the drone
  std::uint64_t sent = 0;        ///< TrajectorySetpoint messages written (each with its OffboardControlMode)
};

/// ENU world (x east, y north, z up) to PX4's NED local frame (x north, y east, z down).
Vec3 ned_of_enu(const Vec3& v_enu);
/// A yaw about ENU z from east, counter-clockwise, as PX4's about NED z from north, clockwise,
/// in (−π, π].
double ned_yaw_of_enu(double yaw_enu_rad);

/// The TrajectorySetpoint of a set-point: its velocity (NED), its heading or NaN to hold it,
/// position, acceleration, jerk and yaw speed NaN (uncontrolled); stamped timestamp_us.
px4_msgs_msg_dds__TrajectorySetpoint_ px4_trajectory_setpoint(const agent::SetPoint& set_point, std::uint64_t timestamp_us);
/// The OffboardControlMode that asks PX4 for velocity control.
px4_msgs_msg_dds__OffboardControlMode_ px4_velocity_control(std::uint64_t timestamp_us);
/// The topic of PX4 input `name` under `px4_namespace`: "rt/px4_1/fmu/in/trajectory_setpoint".
std::string px4_input_topic(const std::string& px4_namespace, const char* name);

/// Runs the bridge for drone options.id until `stop`, or idle_timeout_s without a set-point.
/// Throws DdsError when the middleware fails.
Px4BridgeResult run_px4_bridge(const Px4BridgeOptions& options);

}  // namespace voroswarm::net
