#pragma once
// Rotor allocation of thesis eq. (2.11): total thrust f and body moments M from the four rotor
// thrusts, its inverse, and the saturated inverse used when the rotors cannot deliver the wrench.
#include <Eigen/Core>

namespace voroswarm::vehicle {

using Vec4 = Eigen::Vector4d;

struct RotorGeometry {
  double arm_length_m = 0.225;     ///< d, centre of mass to each rotor [m]
  double thrust_to_torque_m = 0.0135;  ///< c_τf, reaction torque per unit thrust [m]
  double min_thrust_N = 0.0;       ///< per rotor [N]
  double max_thrust_N = 8.0;       ///< per rotor [N]

  /// Throws std::invalid_argument naming the field unless d > 0, c_τf > 0, 0 <= min < max.
  void validate() const;
};

/// [f, M₁, M₂, M₃] = A [f₁, f₂, f₃, f₄] with A of eq. (2.11).
Eigen::Matrix4d allocation_matrix(const RotorGeometry& g);

/// The exact inverse, A⁻¹ [f, M] (no limits).
Vec4 rotor_thrusts(const RotorGeometry& g, double thrust_N, const Eigen::Vector3d& moment_B);

/// Rotor thrusts within [min, max] that keep, in this order of priority, the roll and pitch
/// moments (attitude is what keeps the vehicle flying), then the total thrust, then the yaw
/// moment: roll/pitch are scaled down only if they alone do not fit, the collective thrust is
/// the nearest to f/4 that the band they leave allows, and yaw gets what then remains. Equals
/// rotor_thrusts() whenever that is feasible.
Vec4 saturated_rotor_thrusts(const RotorGeometry& g, double thrust_N, const Eigen::Vector3d& moment_B);

}  // namespace voroswarm::vehicle
