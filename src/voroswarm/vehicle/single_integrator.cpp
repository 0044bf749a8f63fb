#include "voroswarm/vehicle/single_integrator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::vehicle {

SingleIntegrator::SingleIntegrator(const Vec3& p_W, double max_speed_m_s, const HeadingPidGains& heading)
    : max_speed_m_s_(max_speed_m_s), heading_pid_(heading) {
  heading.validate();
  if (!(max_speed_m_s > 0.0))
    throw std::invalid_argument("single integrator: max speed must be > 0, got " + format_number(max_speed_m_s));
  if (!p_W.allFinite()) throw std::invalid_argument("single integrator: start position is not finite");
  state_.p_W = p_W;
}

void SingleIntegrator::set_velocity_reference(const Vec3& v_W) {
  const double speed = v_W.norm();
  // A non-finite reference is refused (the vehicle holds still) rather than integrated into NaN.
  if (!std::isfinite(speed)) {
    state_.v_W.setZero();
    return;
  }
  state_.v_W = speed > max_speed_m_s_ ? Vec3(v_W * (max_speed_m_s_ / speed)) : v_W;
}

void SingleIntegrator::step(double dt_s) {
  state_.p_W += state_.v_W * dt_s;
  if (state_.p_W.z() < 0.0) {  // the ground: a descent stops on it
    state_.p_W.z() = 0.0;
    state_.v_W.z() = 0.0;
  }
  if (!yaw_target_W_ || !std::isfinite(*yaw_target_W_)) return;
  yaw_W_ = wrap_angle(yaw_W_ + dt_s * heading_pid_.update(*yaw_target_W_, yaw_W_, dt_s));
  state_.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_W_, Vec3::UnitZ()));
}

}  // namespace voroswarm::vehicle
