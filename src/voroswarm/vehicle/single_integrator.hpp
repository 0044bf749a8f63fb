#pragma once
// The kinematic vehicle of thesis eq. (2.2), ṗ = u, with a speed cap: it flies the reference
// exactly (after saturation), so the state after dt is p + u·dt in closed form, but that it stops
// on the ground z = 0 (a descent ends there; it may start on it). Given a heading
// reference, it turns about z at the yaw rate of a heading PID (its attitude is yaw alone); given
// none, it keeps its attitude.
#include <limits>
#include <optional>

#include "voroswarm/vehicle/heading_controller.hpp"

#include "voroswarm/vehicle/vehicle.hpp"

namespace voroswarm::vehicle {

class SingleIntegrator final : public Vehicle {
 public:
  /// Throws std::invalid_argument unless max_speed_m_s > 0 and p_W is finite.
  explicit SingleIntegrator(const Vec3& p_W, double max_speed_m_s = std::numeric_limits<double>::infinity(),
                            const HeadingPidGains& heading = {});

  void set_velocity_reference(const Vec3& v_W) override;
  void set_heading_reference(double yaw_W_rad) override { yaw_target_W_ = yaw_W_rad; }
  void step(double dt_s) override;
  const VehicleState& state() const override { return state_; }

 private:
  VehicleState state_;
  double max_speed_m_s_;
  HeadingPid heading_pid_;
  std::optional<double> yaw_target_W_;
  double yaw_W_ = 0.0;
};

}  // namespace voroswarm::vehicle
