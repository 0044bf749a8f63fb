#pragma once
// Density functions φ(q) over the plane (thesis 2.2.3): a uniform level plus a weighted sum of
// unnormalised Gaussians, φ(q) = w_0 + Σ_k w_k exp(−½ (q − μ_k)ᵀ Σ_k⁻¹ (q − μ_k))  (eq. 2.9 and the
// mixture of its footnote). Isotropic Gaussians have Σ = σ² I.
#include <Eigen/Core>
#include <vector>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::density {

class Gaussian {
 public:
  /// weight · exp(−|q − μ|² / (2σ²)). Throws std::invalid_argument unless σ > 0 and all finite,
  /// weight >= 0.
  static Gaussian isotropic(const Vec2& mean_W, double sigma_m, double weight);
  /// weight · exp(−½ (q − μ)ᵀ Σ⁻¹ (q − μ)). Throws unless Σ is symmetric positive definite.
  static Gaussian with_covariance(const Vec2& mean_W, const Eigen::Matrix2d& covariance_m2, double weight);

  double operator()(const Vec2& q_W) const;

  const Vec2& mean_W() const { return mean_W_; }
  const Eigen::Matrix2d& covariance() const { return covariance_m2_; }
  double weight() const { return weight_; }
  double log_weight() const { return log_weight_; }  ///< log w, −∞ for w = 0
  /// Σ⁻¹ [1/m²].
  const Eigen::Matrix2d& precision() const { return precision_; }
  /// Lower Cholesky factor L (Σ = L Lᵀ) and its inverse: u = L⁻¹ (q − μ) whitens the Gaussian.
  const Eigen::Matrix2d& cholesky() const { return L_; }
  const Eigen::Matrix2d& cholesky_inverse() const { return L_inv_; }
  double cholesky_determinant() const { return det_L_; }
  /// sqrt of the largest / smallest eigenvalue of Σ [m].
  double sigma_max() const { return sigma_max_m_; }
  double sigma_min() const { return sigma_min_m_; }

 private:
  Gaussian(const Vec2& mean_W, const Eigen::Matrix2d& covariance_m2, double weight);

  Vec2 mean_W_;
  Eigen::Matrix2d covariance_m2_, L_, L_inv_, precision_;
  double weight_ = 1.0, log_weight_ = 0.0, det_L_ = 1.0, sigma_max_m_ = 1.0, sigma_min_m_ = 1.0;
};

struct Density {
  double uniform_weight = 1.0;       ///< w_0, the constant part of φ
  std::vector<Gaussian> gaussians;   ///< the Gaussian components

  static Density uniform(double weight = 1.0) { return Density{weight, {}}; }
  double operator()(const Vec2& q_W) const;
};

}  // namespace voroswarm::density
