#include "voroswarm/net/messages.hpp"

#include <cmath>

namespace voroswarm::net {
namespace {

void to_point(const Vec3& p, geometry_msgs_msg_dds__Point_& out) { out.x = p.x(), out.y = p.y(), out.z = p.z(); }
Vec3 from_point(const geometry_msgs_msg_dds__Point_& p) { return Vec3(p.x, p.y, p.z); }

}  // namespace

void stamp(std_msgs_msg_dds__Header_& header, double t_s) {
  const double sec = std::floor(t_s);
  auto nanosec = static_cast<std::int64_t>(std::llround((t_s - sec) * 1e9));
  auto whole = static_cast<std::int64_t>(sec);
  if (nanosec >= 1'000'000'000) nanosec -= 1'000'000'000, ++whole;
  header.stamp.sec = static_cast<std::int32_t>(whole);
  header.stamp.nanosec = static_cast<std::uint32_t>(nanosec);
  header.frame_id = const_cast<char*>("world");
}

void to_message(const agent::Beacon& b, std::uint64_t step, voroswarm_msgs_msg_dds__Beacon_& out) {
  stamp(out.header, b.sent_s);
  out.step = step;
  out.sender_id = b.sender_id;
  to_point(Vec3(b.p_W.x(), b.p_W.y(), b.altitude_m), out.position);
  out.velocity.x = b.v_W.x(), out.velocity.y = b.v_W.y(), out.velocity.z = 0.0;
  to_point(Vec3(b.psi_W.x(), b.psi_W.y(), 0.0), out.virtual_agent);
  out.virtual_agent_stamp = b.psi_stamp_s;
  to_point(b.seen_from_W, out.seen_from);
  out.seen_azimuth = b.seen_azimuth_rad, out.seen_elevation = b.seen_elevation_rad, out.seen_stamp = b.seen_s;
}

agent::Beacon from_message(const voroswarm_msgs_msg_dds__Beacon_& in, double sent_s) {
  agent::Beacon b;
  b.sender_id = in.sender_id;
  b.p_W = Vec2(in.position.x, in.position.y);
  b.altitude_m = in.position.z;
  b.v_W = Vec2(in.velocity.x, in.velocity.y);
  b.sent_s = sent_s;
  b.psi_W = Vec2(in.virtual_agent.x, in.virtual_agent.y);
  b.psi_stamp_s = in.virtual_agent_stamp;
  b.seen_from_W = from_point(in.seen_from);
  b.seen_azimuth_rad = in.seen_azimuth, b.seen_elevation_rad = in.seen_elevation, b.seen_s = in.seen_stamp;
  return b;
}

void to_message(const agent::Measurement& m, geometry_msgs_msg_dds__Pose_& out) {
  to_point(Vec3(m.p_W.x(), m.p_W.y(), m.altitude_m), out.position);
  out.orientation.x = m.q_WB.x(), out.orientation.y = m.q_WB.y(), out.orientation.z = m.q_WB.z(), out.orientation.w = m.q_WB.w();
}

agent::Measurement from_message(const geometry_msgs_msg_dds__Pose_& in, double t_s) {
  agent::Measurement m;
  m.t_s = t_s;
  m.p_W = Vec2(in.position.x, in.position.y);
  m.altitude_m = in.position.z;
  m.q_WB = Eigen::Quaterniond(in.orientation.w, in.orientation.x, in.orientation.y, in.orientation.z);
  return m;
}

void to_message(const agent::SetPoint& sp, std::uint64_t step, double t_s, voroswarm_msgs_msg_dds__SetPoint_& out) {
  stamp(out.header, t_s);
  out.step = step;
  out.phase = static_cast<std::uint8_t>(sp.phase);
  out.velocity.x = sp.velocity_W.x(), out.velocity.y = sp.velocity_W.y(), out.velocity.z = sp.velocity_W.z();
  out.altitude = sp.altitude_m;
  out.hold_heading = !sp.yaw_W_rad.has_value();
  out.yaw = sp.yaw_W_rad.value_or(0.0);
}

agent::SetPoint from_message(const voroswarm_msgs_msg_dds__SetPoint_& in) {
  agent::SetPoint sp;
  sp.phase = static_cast<agent::MissionPhase>(in.phase);
  sp.velocity_W = Vec3(in.velocity.x, in.velocity.y, in.velocity.z);
  sp.altitude_m = in.altitude;
  if (!in.hold_heading) sp.yaw_W_rad = in.yaw;
  return sp;
}

void to_message(const agent::Obstacle& obstacle, voroswarm_msgs_msg_dds__Obstacle_& out) {
  out.center = {obstacle.center_W.x(), obstacle.center_W.y(), 0.0};
  out.radius = obstacle.radius_m;
}

agent::Obstacle from_message(const voroswarm_msgs_msg_dds__Obstacle_& in) {
  return {.center_W = Vec2(in.center.x, in.center.y), .radius_m = in.radius};
}

void to_message(const perception::Detection& d, voroswarm_msgs_msg_dds__Detection_& out) {
  out.center_u = d.centre_px.x(), out.center_v = d.centre_px.y();
  out.width = d.size_px.x(), out.height = d.size_px.y();
  out.score = d.score, out.stamp = d.t_s;
}

perception::Detection from_message(const voroswarm_msgs_msg_dds__Detection_& in) {
  return {.centre_px = Vec2(in.center_u, in.center_v), .size_px = Vec2(in.width, in.height), .score = in.score, .t_s = in.stamp};
}

void to_message(const density::Density& phi, double stamp_s, voroswarm_msgs_msg_dds__DensityUpdate_& out,
                std::vector<voroswarm_msgs_msg_dds__Gaussian_>& components) {
  out.stamp = stamp_s;
  out.uniform_weight = phi.uniform_weight;
  components.clear();
  for (const density::Gaussian& g : phi.gaussians) {
    const Eigen::Matrix2d& c = g.covariance();
    components.push_back({.mean = {g.mean_W().x(), g.mean_W().y(), 0.0},
                          .covariance_xx = c(0, 0),
                          .covariance_xy = c(0, 1),
                          .covariance_yx = c(1, 0),
                          .covariance_yy = c(1, 1),
                          .weight = g.weight()});
  }
}

density::Density from_message(const voroswarm_msgs_msg_dds__DensityUpdate_& in) {
  density::Density phi;
  phi.uniform_weight = in.uniform_weight;
  for (std::uint32_t k = 0; k < in.gaussians._length; ++k) {
    const voroswarm_msgs_msg_dds__Gaussian_& g = in.gaussians._buffer[k];
    Eigen::Matrix2d c;
    c << g.covariance_xx, g.covariance_xy, g.covariance_yx, g.covariance_yy;
    phi.gaussians.push_back(density::Gaussian::with_covariance(Vec2(g.mean.x, g.mean.y), c, g.weight));
  }
  return phi;
}

std::string topic(agent::AgentId id, const char* name) { return "rt/uav" + std::to_string(id) + "/" + name; }

}  // namespace voroswarm::net
