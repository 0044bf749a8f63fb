#pragma once
// The kinematic vehicle of thesis eq. (2.2), ṗ = u, with a speed cap: it flies the reference
// exactly (after saturation), so the state after dt is p + u·dt in closed form.
#include <limits>

#include "voroswarm/vehicle/vehicle.hpp"

namespace voroswarm::vehicle {

class SingleIntegrator final : public Vehicle {
 public:
  /// Throws std::invalid_argument unless max_speed_m_s > 0 and p_W is finite.
  explicit SingleIntegrator(const Vec3& p_W, double max_speed_m_s = std::numeric_limits<double>::infinity());

  void set_velocity_reference(const Vec3& v_W) override;
  void step(double dt_s) override { state_.p_W += state_.v_W * dt_s; }
  const VehicleState& state() const override { return state_; }

 private:
  VehicleState state_;
  double max_speed_m_s_;
};

}  // namespace voroswarm::vehicle
