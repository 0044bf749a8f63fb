#include "voroswarm/vehicle/geometric_controller.hpp"

#include <stdexcept>

namespace voroswarm::vehicle {

void GeometricControllerGains::validate() const {
  if (!(k_x > 0.0 && k_v > 0.0 && k_R > 0.0 && k_Omega > 0.0))
    throw std::invalid_argument("vehicle.gains: k_x, k_v, k_R and k_Omega must be > 0");
  if (!(k_I >= 0.0 && integral_limit_N >= 0.0)) throw std::invalid_argument("vehicle.gains: k_I and integral_limit must be >= 0");
}

GeometricController::GeometricController(const RigidBodyParams& body, const GeometricControllerGains& gains)
    : body_(body), gains_(gains) {}

namespace {

// d/dt (x / ‖x‖) for x with rate x_dot.
Eigen::Vector3d unit_rate(const Eigen::Vector3d& x, const Eigen::Vector3d& x_dot) {
  const double n = x.norm();
  return x_dot / n - x * (x.dot(x_dot) / (n * n * n));
}

}  // namespace

Wrench GeometricController::update(const RigidBodyState& s, const TrackingReference& ref, double dt_s) {
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d& J = body_.inertia_kg_m2;
  const double m = body_.mass_kg;
  e_x_ = s.x_I - ref.x_I;
  const Eigen::Vector3d e_v = s.v_I - ref.v_I;
  if (gains_.k_I > 0.0 && calls_ > 0) {
    e_I_ += e_x_ * dt_s;
    const double force = gains_.k_I * e_I_.norm();
    if (force > gains_.integral_limit_N) e_I_ *= gains_.integral_limit_N / force;
  }
  const Eigen::Vector3d A = -gains_.k_x * e_x_ - gains_.k_v * e_v - gains_.k_I * e_I_ - m * body_.gravity_m_s2 * e3 + m * ref.a_I;
  const double thrust = -A.dot(s.R_IB * e3);  // (2.20)
  // Ȧ needs ė_v = v̇ − ẍ_d. The model's v̇ = g e₃ − (f/m) R e₃ is biased by any force it does not
  // know (drag in a steady wind), and that bias, fed forward as Ω_d, would hold the vehicle at a
  // steady tilt error; the measured change of velocity over the last period is not.
  const Eigen::Vector3d v_dot = calls_ > 0 && dt_s > 0.0 ? Eigen::Vector3d((s.v_I - v_prev_) / dt_s)
                                                         : Eigen::Vector3d(body_.gravity_m_s2 * e3 - (thrust / m) * (s.R_IB * e3));
  v_prev_ = s.v_I;
  const Eigen::Vector3d A_dot = -gains_.k_x * e_v - gains_.k_v * (v_dot - ref.a_I) - gains_.k_I * e_x_ + m * ref.j_I;

  // A = 0 asks for free fall and a b₁d along b₃d has no heading: keep the last good axes.
  const bool thrust_defined = A.norm() > 1e-9;
  const Eigen::Vector3d b3d = thrust_defined ? Eigen::Vector3d(-A.normalized()) : b3d_prev_;
  const Eigen::Vector3d b3d_dot = thrust_defined ? Eigen::Vector3d(-unit_rate(A, A_dot)) : Eigen::Vector3d::Zero();
  Eigen::Vector3d C = b3d.cross(ref.b1_I), C_dot = b3d_dot.cross(ref.b1_I) + b3d.cross(ref.b1_dot_I);
  if (C.norm() < 1e-6) C = b3d.cross(s.R_IB.col(0)), C_dot.setZero();
  if (C.norm() < 1e-6) C = R_d_.col(1), C_dot.setZero();
  const Eigen::Vector3d b2d = C.normalized(), b2d_dot = unit_rate(C, C_dot);
  R_d_.col(0) = b2d.cross(b3d);
  R_d_.col(1) = b2d;
  R_d_.col(2) = b3d;
  b3d_prev_ = b3d;
  Mat3 R_d_dot;
  R_d_dot.col(0) = b2d_dot.cross(b3d) + b2d.cross(b3d_dot);
  R_d_dot.col(1) = b2d_dot;
  R_d_dot.col(2) = b3d_dot;
  const Eigen::Vector3d Omega_d = vee(R_d_.transpose() * R_d_dot);
  Eigen::Vector3d Omega_d_dot = Eigen::Vector3d::Zero();
  if (gains_.angular_acceleration_feedforward && calls_ > 0 && dt_s > 0.0) Omega_d_dot = (Omega_d - Omega_d_prev_) / dt_s;
  Omega_d_prev_ = Omega_d;
  ++calls_;

  const Mat3 RtRd = s.R_IB.transpose() * R_d_;
  const Eigen::Vector3d e_R = 0.5 * vee(R_d_.transpose() * s.R_IB - RtRd);
  psi_ = vehicle::attitude_error_function(s.R_IB, R_d_);
  const Eigen::Vector3d e_Omega = s.Omega_B - RtRd * Omega_d;
  Wrench u;
  u.thrust_N = thrust;
  u.moment_B = -gains_.k_R * e_R - gains_.k_Omega * e_Omega + s.Omega_B.cross(J.cwiseProduct(s.Omega_B)) -
               J.cwiseProduct(hat(s.Omega_B) * RtRd * Omega_d - RtRd * Omega_d_dot);
  return u;
}

}  // namespace voroswarm::vehicle
