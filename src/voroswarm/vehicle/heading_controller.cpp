#include "voroswarm/vehicle/heading_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace voroswarm::vehicle {

void HeadingPidGains::validate() const {
  if (!(k_p >= 0.0 && k_i >= 0.0 && k_d >= 0.0)) throw std::invalid_argument("vehicle.heading: PID gains must be >= 0");
  if (!(max_rate_rad_s > 0.0)) throw std::invalid_argument("vehicle.heading.max_rate: expected > 0");
}

double HeadingPid::update(double yaw_target, double yaw_measured, double dt_s) {
  const double e = wrap_angle(yaw_target - yaw_measured);
  // The derivative of the wrapped error, itself wrapped: crossing ±π is not a jump.
  const double de = first_ || dt_s <= 0.0 ? 0.0 : wrap_angle(e - previous_error_) / dt_s;
  first_ = false;
  previous_error_ = e;
  if (gains_.k_i > 0.0) {
    const double limit = gains_.integral_limit_rad_s / gains_.k_i;
    integral_ = std::clamp(integral_ + e * dt_s, -limit, limit);
  }
  return std::clamp(gains_.k_p * e + gains_.k_i * integral_ + gains_.k_d * de, -gains_.max_rate_rad_s, gains_.max_rate_rad_s);
}

}  // namespace voroswarm::vehicle
