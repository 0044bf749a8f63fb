#include "voroswarm/vehicle/reference_governor.hpp"

#include <algorithm>
#include <stdexcept>

namespace voroswarm::vehicle {
namespace {

Eigen::Vector3d capped(const Eigen::Vector3d& x, double cap) {
  const double n = x.norm();
  return n > cap ? Eigen::Vector3d(x * (cap / n)) : x;
}

}  // namespace

void ReferenceLimits::validate() const {
  if (!(max_speed_m_s > 0.0)) throw std::invalid_argument("vehicle.max_speed: expected > 0");
  if (!(max_acceleration_m_s2 > 0.0)) throw std::invalid_argument("vehicle.max_acceleration: expected > 0");
  if (!(time_constant_s > 0.0)) throw std::invalid_argument("vehicle.reference_time_constant: expected > 0");
  if (!(acceleration_time_constant_s > 0.0)) throw std::invalid_argument("vehicle.acceleration_time_constant: expected > 0");
  if (!(leash_m > 0.0)) throw std::invalid_argument("vehicle.leash: expected > 0");
}

void ReferenceGovernor::reset(const Eigen::Vector3d& p) {
  ref_ = TrajectoryPoint{p, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
}

const TrajectoryPoint& ReferenceGovernor::step(const Eigen::Vector3d& velocity_command, const Eigen::Vector3d& p_vehicle,
                                               double dt_s) {
  const Eigen::Vector3d target = capped(velocity_command.allFinite() ? velocity_command : Eigen::Vector3d::Zero(),
                                        limits_.max_speed_m_s);
  const double tau_a = std::max(limits_.acceleration_time_constant_s, dt_s);
  const Eigen::Vector3d wanted = capped((target - ref_.v - tau_a * ref_.a) / std::max(limits_.time_constant_s, dt_s),
                                        limits_.max_acceleration_m_s2);
  ref_.j = (wanted - ref_.a) / tau_a;
  ref_.a += ref_.j * dt_s;
  ref_.v += ref_.a * dt_s;
  const double speed = ref_.v.norm();
  if (speed > limits_.max_speed_m_s) {
    ref_.v *= limits_.max_speed_m_s / speed;
    const Eigen::Vector3d radial = ref_.v / limits_.max_speed_m_s;
    ref_.a -= std::max(0.0, ref_.a.dot(radial)) * radial;
  }
  ref_.p += ref_.v * dt_s;
  const Eigen::Vector3d offset = ref_.p - p_vehicle;
  if (offset.norm() > limits_.leash_m) ref_.p = p_vehicle + capped(offset, limits_.leash_m);
  // The catch-up velocity v_d + λ (x_d − x), projected onto the speed cap, gives back x_d.
  const Eigen::Vector3d catch_up = ref_.v + lambda_1_s_ * (ref_.p - p_vehicle);
  if (catch_up.norm() > limits_.max_speed_m_s)
    ref_.p = p_vehicle + (capped(catch_up, limits_.max_speed_m_s) - ref_.v) / lambda_1_s_;
  return ref_;
}

}  // namespace voroswarm::vehicle
