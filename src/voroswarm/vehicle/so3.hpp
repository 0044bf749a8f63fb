#pragma once
// Small SO(3) toolkit for the quadrotor (thesis 2.3): hat and vee maps, the attitude error
// function Ψ, and the projection that keeps an integrated R a rotation.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace voroswarm::vehicle {

using Mat3 = Eigen::Matrix3d;

/// x̂: the skew matrix with x̂ y = x × y.
inline Mat3 hat(const Eigen::Vector3d& x) {
  Mat3 m;
  m << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return m;
}

/// The inverse of hat on skew matrices (reads the skew part of any matrix).
inline Eigen::Vector3d vee(const Mat3& m) {
  return 0.5 * Eigen::Vector3d(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1));
}

/// Ψ(R, R_d) = ½ tr(I − R_dᵀ R) ∈ [0, 2]: 0 when aligned, 2 at 180° (Lee et al. eq. 6).
inline double attitude_error_function(const Mat3& R, const Mat3& R_d) { return 0.5 * (3.0 - (R_d.transpose() * R).trace()); }

/// The rotation nearest to R, for R within rounding drift of SO(3): two Newton steps of the
/// polar decomposition, R ← R (3I − RᵀR) / 2, which converge quadratically from there.
Mat3 project_to_so3(const Mat3& R);

}  // namespace voroswarm::vehicle
