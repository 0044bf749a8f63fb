#include "voroswarm/vehicle/geometric_controller.hpp"

#include <stdexcept>

namespace voroswarm::vehicle {

void GeometricControllerGains::validate() const {
  if (!(k_x > 0.0 && k_v > 0.0 && k_R > 0.0 && k_Omega > 0.0))
    throw std::invalid_argument("vehicle.gains: k_x, k_v, k_R and k_Omega must be > 0");
  if (!(k_I >= 0.0 && integral_limit_N >= 0.0)) throw std::invalid_argument("vehicle.gains: k_I and integral_limit must be >= 0");
  if (!(disturbance_time_constant_s >= 0.0))
    throw std::invalid_argument("vehicle.gains: disturbance_time_constant must be >= 0");
}

GeometricController::GeometricController(const RigidBodyParams& body, const GeometricControllerGains& gains)
    : body_(body), gains_(gains) {}

namespace {

// A unit vector n = x / ‖x‖ and its first two rates, from x and its rates (quotient rule):
//   ṅ = (ẋ − n (n·ẋ)) / ‖x‖,   n̈ = (ẍ − 2 ṅ (n·ẋ) − n (ṅ·ẋ + n·ẍ)) / ‖x‖.
struct UnitRates {
  Eigen::Vector3d n, n_dot, n_ddot;
};
UnitRates unit_rates(const Eigen::Vector3d& x, const Eigen::Vector3d& x_dot, const Eigen::Vector3d& x_ddot) {
  const double norm = x.norm();
  UnitRates u;
  u.n = x / norm;
  u.n_dot = (x_dot - u.n * u.n.dot(x_dot)) / norm;
  u.n_ddot = (x_ddot - 2.0 * u.n_dot * u.n.dot(x_dot) - u.n * (u.n_dot.dot(x_dot) + u.n.dot(x_ddot))) / norm;
  return u;
}

}  // namespace

Wrench GeometricController::update(const RigidBodyState& s, const TrackingReference& ref, double dt_s) {
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d& J = body_.inertia_kg_m2;
  const double m = body_.mass_kg, g = body_.gravity_m_s2;
  const Eigen::Vector3d Re3 = s.R_IB * e3;
  e_x_ = s.x_I - ref.x_I;
  const Eigen::Vector3d e_v = s.v_I - ref.v_I;
  if (gains_.k_I > 0.0 && calls_ > 0) {
    e_I_ += e_x_ * dt_s;
    const double force = gains_.k_I * e_I_.norm();
    if (force > gains_.integral_limit_N) e_I_ *= gains_.integral_limit_N / force;
  }
  // d̂: measured Δv/T less the model's trapezoidal prediction under the last thrust, low-passed.
  if (calls_ > 0 && dt_s > 0.0) {
    const Eigen::Vector3d predicted = g * e3 - (thrust_prev_N_ / m) * 0.5 * (Re3_prev_ + Re3);
    const Eigen::Vector3d residual = (s.v_I - v_prev_) / dt_s - predicted;
    disturbance_ += dt_s / (gains_.disturbance_time_constant_s + dt_s) * (residual - disturbance_);
  }
  const Eigen::Vector3d A = -gains_.k_x * e_x_ - gains_.k_v * e_v - gains_.k_I * e_I_ - m * g * e3 + m * ref.a_I;
  const double thrust = -A.dot(Re3);  // (2.20)
  const Eigen::Vector3d Omega_e3 = s.R_IB * hat(s.Omega_B) * e3;  // (d/dt R) e₃
  const Eigen::Vector3d v_dot = g * e3 - (thrust / m) * Re3 + disturbance_;
  const Eigen::Vector3d A_dot = -gains_.k_x * e_v - gains_.k_v * (v_dot - ref.a_I) - gains_.k_I * e_x_ + m * ref.j_I;
  const double thrust_dot = -A_dot.dot(Re3) - A.dot(Omega_e3);
  const Eigen::Vector3d v_ddot = -(thrust_dot / m) * Re3 - (thrust / m) * Omega_e3;
  const Eigen::Vector3d A_ddot =
      -gains_.k_x * (v_dot - ref.a_I) - gains_.k_v * (v_ddot - ref.j_I) - gains_.k_I * e_v + m * ref.s_I;
  v_prev_ = s.v_I, Re3_prev_ = Re3, thrust_prev_N_ = thrust;

  // A = 0 asks for free fall and a b₁d along b₃d has no heading: keep the last good axes.
  UnitRates b3{b3d_prev_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  if (A.norm() > 1e-9) {
    b3 = unit_rates(-A, -A_dot, -A_ddot);
    b3d_prev_ = b3.n;
  }
  Eigen::Vector3d C = b3.n.cross(ref.b1_I), C_dot = b3.n_dot.cross(ref.b1_I) + b3.n.cross(ref.b1_dot_I);
  Eigen::Vector3d C_ddot = b3.n_ddot.cross(ref.b1_I) + 2.0 * b3.n_dot.cross(ref.b1_dot_I) + b3.n.cross(ref.b1_ddot_I);
  if (C.norm() < 1e-6) C = b3.n.cross(s.R_IB.col(0)), C_dot.setZero(), C_ddot.setZero();
  if (C.norm() < 1e-6) C = R_d_.col(1), C_dot.setZero(), C_ddot.setZero();
  const UnitRates b2 = unit_rates(C, C_dot, C_ddot);
  R_d_.col(0) = b2.n.cross(b3.n);
  R_d_.col(1) = b2.n;
  R_d_.col(2) = b3.n;
  Mat3 R_d_dot, R_d_ddot;
  R_d_dot.col(0) = b2.n_dot.cross(b3.n) + b2.n.cross(b3.n_dot);
  R_d_dot.col(1) = b2.n_dot;
  R_d_dot.col(2) = b3.n_dot;
  R_d_ddot.col(0) = b2.n_ddot.cross(b3.n) + 2.0 * b2.n_dot.cross(b3.n_dot) + b2.n.cross(b3.n_ddot);
  R_d_ddot.col(1) = b2.n_ddot;
  R_d_ddot.col(2) = b3.n_ddot;
  const Eigen::Vector3d Omega_d = vee(R_d_.transpose() * R_d_dot);
  Eigen::Vector3d Omega_d_dot = Eigen::Vector3d::Zero();
  if (gains_.angular_acceleration_feedforward) {
    const Mat3 W = R_d_.transpose() * R_d_ddot;  // = Ω̇̂_d − Ṙ_dᵀṘ_d, the latter symmetric
    Omega_d_dot = vee(0.5 * (W - W.transpose()));
  }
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
