#pragma once
// Quadrotor rigid-body dynamics on SE(3), thesis eqs. (2.12)–(2.15), in the frame the thesis and
// Lee et al. write them in: inertial axes with e₃ pointing down (gravity +g e₃), body b₃ down,
// rotor thrust along −b₃. (The simulator's world is ENU, z up; quadrotor.hpp converts.)
//   ẋ = v,   m v̇ = m g e₃ − f R e₃ − c_d (v − w),   Ṙ = R Ω̂,   J Ω̇ + Ω × JΩ = M
// with an optional linear drag c_d against the air velocity w (wind).
#include <Eigen/Core>

#include "voroswarm/vehicle/rotor_allocation.hpp"
#include "voroswarm/vehicle/so3.hpp"

namespace voroswarm::vehicle {

struct RigidBodyParams {
  double mass_kg = 1.5;
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d(0.0123, 0.0123, 0.0224);  ///< diagonal of J, body axes
  double gravity_m_s2 = 9.81;
  double drag_N_s_m = 0.0;  ///< linear drag coefficient c_d [N·s/m]

  /// Throws std::invalid_argument naming the field unless mass and inertia are > 0, drag >= 0.
  void validate() const;
};

/// State in the z-down frame (named _I for inertial, _B for body).
struct RigidBodyState {
  Eigen::Vector3d x_I = Eigen::Vector3d::Zero();      ///< position [m]
  Eigen::Vector3d v_I = Eigen::Vector3d::Zero();      ///< velocity [m/s]
  Mat3 R_IB = Mat3::Identity();                       ///< attitude, body to inertial
  Eigen::Vector3d Omega_B = Eigen::Vector3d::Zero();  ///< body angular velocity [rad/s]
};

struct Wrench {
  double thrust_N = 0.0;                              ///< f of eq. (2.10)
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero(); ///< M [N·m]
};

/// Time derivative of the state under a constant wrench and wind velocity wind_I [m/s].
struct RigidBodyRate {
  Eigen::Vector3d x_dot, v_dot;
  Mat3 R_dot;
  Eigen::Vector3d Omega_dot;
};
RigidBodyRate rigid_body_rate(const RigidBodyParams& p, const RigidBodyState& s, const Wrench& u,
                              const Eigen::Vector3d& wind_I);

/// One classical RK4 step of dt_s with the wrench held, then R projected back onto SO(3)
/// (the RK4 combination of R-increments drifts off the group by O(dt⁵) per step).
RigidBodyState rk4_step(const RigidBodyParams& p, const RigidBodyState& s, const Wrench& u,
                        const Eigen::Vector3d& wind_I, double dt_s);

}  // namespace voroswarm::vehicle
