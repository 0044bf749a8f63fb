#include "voroswarm/vehicle/quadrotor.hpp"

#include <cmath>
#include <stdexcept>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::vehicle {
namespace {

const Mat3 kT = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();  // ENU/FLU ↔ z-down, both ways

}  // namespace

void QuadrotorConfig::validate() const {
  body.validate();
  rotors.validate();
  gains.validate();
  limits.validate();
  heading.validate();
  ground.validate();
  if (controller_period_steps < 1) throw std::invalid_argument("vehicle.controller_rate: must give at least one step per update");
  const double weight = body.mass_kg * body.gravity_m_s2;
  if (!(4.0 * rotors.max_thrust_N > weight))
    throw std::invalid_argument("vehicle.max_rotor_thrust: four rotors give " + format_number(4.0 * rotors.max_thrust_N) +
                                " N, less than the weight " + format_number(weight) + " N");
}

double yaw_of(const Mat3& R_WB) { return std::atan2(R_WB(1, 0), R_WB(0, 0)); }

Quadrotor::Quadrotor(const QuadrotorConfig& config, const Vec3& p_W, double yaw_W_rad)
    : config_(config),
      allocation_(allocation_matrix(config.rotors)),
      controller_(config.body, config.gains),
      governor_(config.limits, config.gains.k_x / config.gains.k_v),
      heading_pid_(config.heading) {
  config_.validate();
  if (!p_W.allFinite()) throw std::invalid_argument("quadrotor: start position is not finite");
  if (p_W.z() < 0.0) throw std::invalid_argument("quadrotor: start height " + format_number(p_W.z()) + " m is below the ground");
  body_.x_I = kT * p_W;
  const Mat3 R_WB = Eigen::AngleAxisd(yaw_W_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  body_.R_IB = kT * R_WB * kT;
  yaw_target_W_ = yaw_reference_W_ = yaw_W_rad;
  governor_.reset(p_W);
  const double hover_N = config_.body.mass_kg * config_.body.gravity_m_s2;
  wrench_.thrust_N = hover_N;
  rotor_thrust_N_ = Eigen::Vector4d::Constant(hover_N / 4.0);
  on_ground_ = p_W.z() == 0.0;
  if (on_ground_) disarm();
  publish();
}

// Armed from rest: the reference starts where the vehicle stands, and nothing is remembered
// from before (no integral wound up on the ground, no stale heading error).
void Quadrotor::arm() {
  armed_ = true;
  governor_.reset(state_.p_W);
  controller_ = GeometricController(config_.body, config_.gains);
  heading_pid_ = HeadingPid(config_.heading);
  yaw_reference_W_ = yaw_of(kT * body_.R_IB * kT);
}

void Quadrotor::disarm() {
  armed_ = false;
  rotor_thrust_N_ = Eigen::Vector4d::Constant(config_.rotors.min_thrust_N);
  const Eigen::Vector4d w = allocation_ * rotor_thrust_N_;
  wrench_.thrust_N = w(0);
  wrench_.moment_B = w.tail<3>();
}

void Quadrotor::control(double dt_s) {
  // The land detector: on the ground and not asked to climb means landed.
  const bool climb_asked = velocity_command_W_.z() > 0.0;
  if (armed_ && on_ground_ && !climb_asked) disarm();
  if (!armed_ && climb_asked) arm();
  if (!armed_) return;
  const TrajectoryPoint& ref_W = governor_.step(velocity_command_W_, state_.p_W, dt_s);
  // Heading: the PID's yaw rate moves the heading reference, starting from where it is.
  const Mat3 R_WB = kT * body_.R_IB * kT;
  const double yaw_rate = heading_pid_.update(yaw_target_W_, yaw_of(R_WB), dt_s);
  yaw_reference_W_ = wrap_angle(yaw_reference_W_ + dt_s * yaw_rate);
  const Vec3 b1_W(std::cos(yaw_reference_W_), std::sin(yaw_reference_W_), 0.0);
  TrackingReference ref_I;
  ref_I.x_I = kT * ref_W.p;
  ref_I.v_I = kT * ref_W.v;
  ref_I.a_I = kT * ref_W.a;
  ref_I.j_I = kT * ref_W.j;
  ref_I.b1_I = kT * b1_W;
  ref_I.b1_dot_I = kT * (yaw_rate * Vec3(-b1_W.y(), b1_W.x(), 0.0));
  const Wrench wanted = controller_.update(body_, ref_I, dt_s);
  rotor_thrust_N_ = saturated_rotor_thrusts(config_.rotors, wanted.thrust_N, wanted.moment_B);
  // What the rotors actually deliver, back through (2.11).
  const Eigen::Vector4d w = allocation_ * rotor_thrust_N_;
  wrench_.thrust_N = w(0);
  wrench_.moment_B = w.tail<3>();
}

void Quadrotor::step(double dt_s) {
  if (steps_ % config_.controller_period_steps == 0) control(dt_s * static_cast<double>(config_.controller_period_steps));
  ++steps_;
  const Eigen::Vector3d wind_I = kT * wind_W_;
  if (on_ground_ && lift_N(config_.body, body_, wrench_, wind_I) > 0.0) on_ground_ = false;
  if (on_ground_) {
    body_ = ground_step(config_.body, config_.ground, body_, wrench_, wind_I, dt_s);
  } else {
    body_ = rk4_step(config_.body, body_, wrench_, wind_I, dt_s);
    if (body_.x_I.z() >= 0.0) {  // z_I points down: at or through the ground
      body_ = touch_down(body_);
      on_ground_ = true;
    }
  }
  publish();
}

void Quadrotor::publish() {
  state_.p_W = kT * body_.x_I;
  state_.v_W = kT * body_.v_I;
  state_.q_WB = Eigen::Quaterniond(Mat3(kT * body_.R_IB * kT));
  state_.rotor_thrust_N = rotor_thrust_N_;
  state_.landed = on_ground_ && !armed_;
}

}  // namespace voroswarm::vehicle
