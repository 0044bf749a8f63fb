#include "voroswarm/net/px4_bridge.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "voroswarm/net/internal/steady_clock.hpp"
#include "voroswarm/net/messages.hpp"

namespace voroswarm::net {
namespace {

using internal::Clock;
using internal::seconds_since;

// Unix time [µs], as ROS 2 nodes stamp PX4's messages: PX4's uXRCE-DDS client takes off the offset
// it measured against the agent's clock, which is the agent's epoch time, and clamps the result
// to its own present.
std::uint64_t unix_time_us() {
  using namespace std::chrono;
  return static_cast<std::uint64_t>(duration_cast<microseconds>(system_clock::now().time_since_epoch()).count());
}

}  // namespace

void Px4BridgeOptions::validate() const {
  network.validate();
  if (!(rate_hz >= 2.0 && std::isfinite(rate_hz)))
    throw std::invalid_argument("rate: expected 2 Hz or more (PX4 leaves offboard mode below 2 Hz), got " + std::to_string(rate_hz));
  for (const auto& [name, v] : {std::pair{"set_point_timeout", set_point_timeout_s}, {"idle_timeout", idle_timeout_s}})
    if (!(v > 0.0 && std::isfinite(v))) throw std::invalid_argument(std::string(name) + ": expected a finite time > 0 s, got " + std::to_string(v));
  for (const char c : px4_namespace)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      throw std::invalid_argument("px4_namespace: expected letters, digits and '_', got '" + px4_namespace + "'");
}

Vec3 ned_of_enu(const Vec3& v) { return Vec3(v.y(), v.x(), -v.z()); }

double ned_yaw_of_enu(double yaw_enu_rad) {
  const double yaw = std::remainder(0.5 * std::numbers::pi - yaw_enu_rad, 2.0 * std::numbers::pi);
  return yaw == -std::numbers::pi ? std::numbers::pi : yaw;
}

px4_msgs_msg_dds__TrajectorySetpoint_ px4_trajectory_setpoint(const agent::SetPoint& sp, std::uint64_t timestamp_us) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  px4_msgs_msg_dds__TrajectorySetpoint_ out{};
  out.timestamp = timestamp_us;
  const Vec3 v = ned_of_enu(sp.velocity_W);
  for (int k = 0; k < 3; ++k) {
    out.position[k] = out.acceleration[k] = out.jerk[k] = nan;
    out.velocity[k] = static_cast<float>(v[k]);
  }
  out.yaw = sp.yaw_W_rad ? static_cast<float>(ned_yaw_of_enu(*sp.yaw_W_rad)) : nan;
  out.yawspeed = nan;
  return out;
}

px4_msgs_msg_dds__OffboardControlMode_ px4_velocity_control(std::uint64_t timestamp_us) {
  px4_msgs_msg_dds__OffboardControlMode_ out{};
  out.timestamp = timestamp_us;
  out.velocity = true;
  return out;
}

std::string px4_input_topic(const std::string& px4_namespace, const char* name) {
  return "rt/" + (px4_namespace.empty() ? std::string() : px4_namespace + "/") + "fmu/in/" + name;
}

Px4BridgeResult run_px4_bridge(const Px4BridgeOptions& o) {
  o.validate();
  const Participant participant(o.network);
  const Reader set_points(participant, voroswarm_msgs_msg_dds__SetPoint__desc, topic(o.id, "set_point"));
  const Writer mode(participant, px4_msgs_msg_dds__OffboardControlMode__desc, px4_input_topic(o.px4_namespace, "offboard_control_mode"));
  const Writer trajectory(participant, px4_msgs_msg_dds__TrajectorySetpoint__desc, px4_input_topic(o.px4_namespace, "trajectory_setpoint"));
  WaitSet wake(participant);
  wake.attach(set_points);

  Px4BridgeResult result;
  std::optional<agent::SetPoint> latest;
  auto taken = Clock::now(), sent = Clock::now();
  auto send = [&] {
    const std::uint64_t t = unix_time_us();
    const px4_msgs_msg_dds__OffboardControlMode_ m = px4_velocity_control(t);
    const px4_msgs_msg_dds__TrajectorySetpoint_ s = px4_trajectory_setpoint(*latest, t);
    mode.write(&m);
    trajectory.write(&s);
    sent = Clock::now();
    ++result.sent;
  };
  while (!(o.stop && o.stop->load())) {
    const double period_s = 1.0 / o.rate_hz;
    if (wake.wait(period_s) &&
        set_points.take([&](const void* sample, std::int64_t) {
          latest = from_message(*static_cast<const voroswarm_msgs_msg_dds__SetPoint_*>(sample));
          ++result.set_points;
        }) > 0) {
      taken = Clock::now();
      send();  // a new set-point goes at once
    } else if (latest && seconds_since(taken) <= o.set_point_timeout_s && seconds_since(sent) >= period_s) {
      send();  // the same again, to keep PX4 in offboard mode
    }
    if (seconds_since(taken) > o.idle_timeout_s) break;
  }
  return result;
}

}  // namespace voroswarm::net
