#pragma once
// Geometric tracking controller on SE(3) (thesis eqs. 2.16–2.21, after Lee, Leok & McClamroch,
// CDC 2010) with the integral term of thesis 2.3.4, in the z-down frame of rigid_body.hpp:
//   A   = −k_x e_x − k_v e_v − k_I e_I − m g e₃ + m ẍ_d
//   b₃d = −A / ‖A‖   (Lee's eq. 12; the thesis' (2.16) drops this minus sign: at hover A = −mg e₃
//                     and b₃ must point down, +e₃, for the thrust along −b₃ to hold the weight)
//   b₂d = b₃d × b₁d / ‖b₃d × b₁d‖,   R_d = [b₂d × b₃d, b₂d, b₃d]                      (2.17)
//   e_R = ½ (R_dᵀR − RᵀR_d)^∨,   e_Ω = Ω − RᵀR_d Ω_d                               (2.18–2.19)
//   f = −A · R e₃,   M = −k_R e_R − k_Ω e_Ω + Ω × JΩ − J (Ω̂ RᵀR_d Ω_d − RᵀR_d Ω̇_d)   (2.20–2.21)
// Ω_d and Ω̇_d come in closed form from the derivatives of R_d, as Lee et al. derive them: Ȧ and
// Ä from the reference's jerk and snap and from ė_v, ë_v through the model
//   v̇ = g e₃ − (f/m) R e₃ + d̂,   v̈ = −(ḟ/m) R e₃ − (f/m) R Ω̂ e₃,
// then b₃d, b₂d, b₁d and their rates by the quotient rule, Ω̂_d = R_dᵀ Ṙ_d and Ω̇_d the skew part
// of R_dᵀ R̈_d. d̂ is what the model misses (drag in a steady wind, thrust the rotors could not
// give): the measured change of velocity over the last period less the model's trapezoidal
// prediction, low-passed. Without it a steady unmodelled force, fed forward as Ω_d, would hold
// the vehicle at a tilt error; with a difference of velocities alone Ω_d lags by half a period
// and the tracking error stalls instead of decaying. Ω̇_d is left out unless asked for.
// The integral e_I = ∫ e_x dt is clamped so that ‖k_I e_I‖ never exceeds integral_limit (anti-windup).
#include <Eigen/Core>

#include "voroswarm/vehicle/rigid_body.hpp"

namespace voroswarm::vehicle {

struct GeometricControllerGains {
  double k_x = 16.0 * 1.5;  ///< [N/m] (Lee et al.: 16 m)
  double k_v = 5.6 * 1.5;   ///< [N·s/m] (5.6 m)
  double k_R = 1.28;        ///< [N·m] (8.81 scaled by J: the same attitude bandwidth, ~10 rad/s)
  double k_Omega = 0.37;    ///< [N·m·s] (2.54 scaled likewise)
  double k_I = 0.0;         ///< [N/(m·s)]; 0 disables the integral term
  double integral_limit_N = 2.0;  ///< largest force the integral term may contribute [N]
  bool angular_acceleration_feedforward = false;  ///< include Ω̇_d (needs the reference's snap)
  double disturbance_time_constant_s = 0.05;     ///< low-pass of the model's residual d̂ [s]

  void validate() const;
};

/// What the controller tracks, in the z-down frame.
struct TrackingReference {
  Eigen::Vector3d x_I = Eigen::Vector3d::Zero();   ///< x_d [m]
  Eigen::Vector3d v_I = Eigen::Vector3d::Zero();   ///< ẋ_d [m/s]
  Eigen::Vector3d a_I = Eigen::Vector3d::Zero();   ///< ẍ_d [m/s²]
  Eigen::Vector3d j_I = Eigen::Vector3d::Zero();   ///< x⃛_d [m/s³]
  Eigen::Vector3d s_I = Eigen::Vector3d::Zero();   ///< x⁗_d [m/s⁴]; used for Ω̇_d only
  Eigen::Vector3d b1_I = Eigen::Vector3d::UnitX(); ///< desired heading b₁d (need not be unit or ⊥ b₃d)
  Eigen::Vector3d b1_dot_I = Eigen::Vector3d::Zero();  ///< its rate [1/s]
  Eigen::Vector3d b1_ddot_I = Eigen::Vector3d::Zero(); ///< its second rate [1/s²]; used for Ω̇_d only
};

class GeometricController {
 public:
  GeometricController(const RigidBodyParams& body, const GeometricControllerGains& gains);

  /// The wrench for the state now; dt_s is the time since the previous call (for Ω_d, e_I).
  Wrench update(const RigidBodyState& s, const TrackingReference& ref, double dt_s);

  const Eigen::Vector3d& position_error() const { return e_x_; }
  double attitude_error_function() const { return psi_; }  ///< Ψ(R, R_d)

 private:
  RigidBodyParams body_;
  GeometricControllerGains gains_;
  Mat3 R_d_ = Mat3::Identity();
  Eigen::Vector3d b3d_prev_ = Eigen::Vector3d::UnitZ();
  // For d̂: the last call's velocity, thrust axis and thrust, and the estimate.
  Eigen::Vector3d v_prev_ = Eigen::Vector3d::Zero(), Re3_prev_ = Eigen::Vector3d::UnitZ();
  double thrust_prev_N_ = 0.0;
  Eigen::Vector3d disturbance_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d e_x_ = Eigen::Vector3d::Zero(), e_I_ = Eigen::Vector3d::Zero();
  double psi_ = 0.0;
  int calls_ = 0;
};

}  // namespace voroswarm::vehicle
