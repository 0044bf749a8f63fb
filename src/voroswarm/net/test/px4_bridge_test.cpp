// The PX4 bridge: ENU to NED by the axes' definitions, the set-point's fields as PX4 reads them,
// and a drone's set-points reaching PX4's topics over DDS, sent again while they come and no more
// once they stop.
#include "voroswarm/net/px4_bridge.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <numbers>
#include <thread>

#include "voroswarm/net/messages.hpp"

namespace voroswarm::net {
namespace {

constexpr double kPi = std::numbers::pi;

// East, north, up is north, east, down: (1, 2, 3) ENU is (2, 1, −3) NED. Facing east (ENU yaw 0)
// is NED yaw π/2; north (π/2) is 0; west is −π/2; south is π, whichever side it comes from.
TEST(Px4Bridge, EnuToNedByTheAxes) {
  EXPECT_EQ(ned_of_enu(Vec3(1, 2, 3)), Vec3(2, 1, -3));
  EXPECT_NEAR(ned_yaw_of_enu(0.0), kPi / 2, 1e-15);
  EXPECT_NEAR(ned_yaw_of_enu(kPi / 2), 0.0, 1e-15);
  EXPECT_NEAR(ned_yaw_of_enu(kPi), -kPi / 2, 1e-15);
  EXPECT_NEAR(ned_yaw_of_enu(-kPi / 2), kPi, 1e-15);
  EXPECT_NEAR(ned_yaw_of_enu(3 * kPi / 2), kPi, 1e-15);
  EXPECT_NEAR(ned_yaw_of_enu(kPi / 4 + 2 * kPi), kPi / 4, 1e-14);
}

TEST(Px4Bridge, ASetPointAsPx4ReadsIt) {
  agent::SetPoint sp{.phase = agent::MissionPhase::coverage, .velocity_W = Vec3(0.5, -1.5, 0.25), .altitude_m = 10, .yaw_W_rad = std::nullopt};
  const px4_msgs_msg_dds__TrajectorySetpoint_ t = px4_trajectory_setpoint(sp, 1234);
  EXPECT_EQ(t.timestamp, 1234u);
  EXPECT_EQ(t.velocity[0], -1.5f);
  EXPECT_EQ(t.velocity[1], 0.5f);
  EXPECT_EQ(t.velocity[2], -0.25f);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isnan(t.position[k]) && std::isnan(t.acceleration[k]) && std::isnan(t.jerk[k]));
  EXPECT_TRUE(std::isnan(t.yaw));  // the heading held
  EXPECT_TRUE(std::isnan(t.yawspeed));
  sp.yaw_W_rad = kPi / 2;
  EXPECT_NEAR(px4_trajectory_setpoint(sp, 0).yaw, 0.0f, 1e-7f);
  const px4_msgs_msg_dds__OffboardControlMode_ m = px4_velocity_control(99);
  EXPECT_TRUE(m.velocity);
  EXPECT_FALSE(m.position || m.acceleration || m.attitude || m.body_rate || m.thrust_and_torque || m.direct_actuator);
  EXPECT_EQ(px4_input_topic("px4_3", "trajectory_setpoint"), "rt/px4_3/fmu/in/trajectory_setpoint");
  EXPECT_EQ(px4_input_topic("", "offboard_control_mode"), "rt/fmu/in/offboard_control_mode");
}

TEST(Px4Bridge, ADronesSetPointsReachPx4WhileTheyCome) {
  NetworkConfig network;
  network.loopback = true;
  network.tag = "px4-bridge-test-" + std::to_string(::getpid());
  Px4BridgeOptions o;
  o.id = 3, o.network = network, o.px4_namespace = "px4_3", o.rate_hz = 20.0, o.set_point_timeout_s = 0.3;
  std::atomic<bool> stop{false};
  o.stop = &stop;
  Px4BridgeResult result;
  std::thread bridge([&] { result = run_px4_bridge(o); });

  const Participant p(network);
  const Writer drone(p, voroswarm_msgs_msg_dds__SetPoint__desc, topic(3, "set_point"));
  const Reader trajectory(p, px4_msgs_msg_dds__TrajectorySetpoint__desc, "rt/px4_3/fmu/in/trajectory_setpoint");
  const Reader mode(p, px4_msgs_msg_dds__OffboardControlMode__desc, "rt/px4_3/fmu/in/offboard_control_mode");
  for (int k = 0; k < 500 && (drone.matched() == 0 || trajectory.matched() == 0 || mode.matched() == 0); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  int trajectories = 0, modes = 0;
  px4_msgs_msg_dds__TrajectorySetpoint_ last{};
  auto drain = [&] {
    trajectory.take([&](const void* s, std::int64_t) { last = *static_cast<const px4_msgs_msg_dds__TrajectorySetpoint_*>(s), ++trajectories; });
    mode.take([&](const void* s, std::int64_t) { modes += static_cast<const px4_msgs_msg_dds__OffboardControlMode_*>(s)->velocity ? 1 : 0; });
  };
  auto unix_time_us = [] {
    using namespace std::chrono;
    return static_cast<std::uint64_t>(duration_cast<microseconds>(system_clock::now().time_since_epoch()).count());
  };
  const std::uint64_t before_us = unix_time_us();
  voroswarm_msgs_msg_dds__SetPoint_ m{};
  to_message(agent::SetPoint{.phase = agent::MissionPhase::coverage, .velocity_W = Vec3(1, 2, 0), .altitude_m = 10, .yaw_W_rad = kPi},
             7, 0.7, m);
  drone.write(&m);
  std::this_thread::sleep_for(std::chrono::milliseconds(250));  // within the set-point's timeout: sent again at 20 Hz
  drain();
  EXPECT_GE(last.timestamp, before_us);  // Unix time, as PX4's uXRCE-DDS client expects
  EXPECT_LE(last.timestamp, unix_time_us());
  EXPECT_EQ(last.velocity[0], 2.0f);
  EXPECT_EQ(last.velocity[1], 1.0f);
  EXPECT_NEAR(last.yaw, -kPi / 2, 1e-6);
  EXPECT_GE(trajectories, 2);  // at once, and again
  EXPECT_EQ(modes, trajectories);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // past it: the bridge falls silent
  drain();
  const int after = trajectories;
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  drain();
  EXPECT_EQ(trajectories, after);
  stop = true;
  bridge.join();
  EXPECT_EQ(result.set_points, 1u);
  EXPECT_EQ(result.sent, static_cast<std::uint64_t>(after));
}

}  // namespace
}  // namespace voroswarm::net
