#include "voroswarm/vehicle/ground_contact.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::vehicle {

void GroundContactParams::validate() const {
  if (!(friction_coefficient >= 0.0))
    throw std::invalid_argument("vehicle.ground_friction: expected >= 0, got " + format_number(friction_coefficient));
}

RigidBodyState touch_down(const RigidBodyState& s) {
  // Heading of the body's x axis in the ground plane; a body on its side has none, and then
  // its y axis turned back by 90° gives one.
  const Eigen::Vector3d x = s.R_IB.col(0), y = s.R_IB.col(1);
  const double yaw = std::hypot(x.x(), x.y()) > 1e-6 ? std::atan2(x.y(), x.x()) : std::atan2(y.y(), y.x()) - 0.5 * std::numbers::pi;
  RigidBodyState out = s;
  out.x_I.z() = 0.0;
  out.v_I.z() = 0.0;
  out.R_IB = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  out.Omega_B.setZero();
  return out;
}

double lift_N(const RigidBodyParams& p, const RigidBodyState& s, const Wrench& u, const Eigen::Vector3d& wind_I) {
  // z points down: the force along −e₃ of eq. (2.13) without the ground.
  const double down_N = p.mass_kg * p.gravity_m_s2 - u.thrust_N * s.R_IB(2, 2) - p.drag_N_s_m * (s.v_I.z() - wind_I.z());
  return -down_N;
}

RigidBodyState ground_step(const RigidBodyParams& p, const GroundContactParams& ground, const RigidBodyState& s,
                           const Wrench& u, const Eigen::Vector3d& wind_I, double dt_s) {
  const double normal_N = std::max(0.0, -lift_N(p, s, u, wind_I));
  const double friction_N = ground.friction_coefficient * normal_N;
  const Eigen::Vector2d v = s.v_I.head<2>();
  const Eigen::Vector2d applied_N =
      (-u.thrust_N * s.R_IB.col(2) - p.drag_N_s_m * (s.v_I - wind_I)).head<2>();
  RigidBodyState out = s;
  out.v_I.z() = 0.0;
  out.Omega_B.setZero();
  const double speed = v.norm();
  if (speed == 0.0) {
    // Static friction holds up to μN; beyond it the body starts to slide along the force.
    const double force = applied_N.norm();
    if (force <= friction_N) return out;
    out.v_I.head<2>() = (applied_N * (1.0 - friction_N / force)) * (dt_s / p.mass_kg);
  } else {
    const Eigen::Vector2d next = v + (applied_N - friction_N * v / speed) * (dt_s / p.mass_kg);
    // Sliding friction stops the body; it does not push it back.
    out.v_I.head<2>() = next.dot(v) > 0.0 ? next : Eigen::Vector2d::Zero();
  }
  out.x_I.head<2>() += 0.5 * (v + out.v_I.head<2>()) * dt_s;
  return out;
}

}  // namespace voroswarm::vehicle
