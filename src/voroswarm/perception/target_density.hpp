#pragma once
// The density an estimate gives (thesis 4.1.3, eqs. 4.7–4.8): the estimate projected onto the
// coverage plane, q₀ = Π(x̂) (its horizontal coordinates), and a Gaussian A exp(−‖q − q₀‖²/(2σ²))
// around it whose σ grows with the estimate's uncertainty:
//   s² = λ_max(Σ_xy) · max(1, (residual_rms / noise_rms)²)          (the horizontal variance,
//        inflated when the views disagree more than the noise model allows),
//   σ  = min(σ_max, √(σ_min² + (k s)²)),
// monotone in both the covariance and the residual. Without a fresher estimate the last one fades:
// at age τ its weight is A e^(−τ/T) and its spread s² + (v τ)² (v: how fast the target may move),
// and a uniform fallback level w_f (1 − e^(−τ/T)) takes its place.
#include "voroswarm/density/density.hpp"
#include "voroswarm/perception/triangulation.hpp"

namespace voroswarm::perception {

struct EstimateDensityConfig {
  double weight = 1.0;            ///< A of eq. 4.8
  double sigma_min_m = 5.0;       ///< σ of a perfect estimate [m]
  double sigma_max_m = 50.0;      ///< the widest σ [m]
  double sigma_gain = 3.0;        ///< k: σ per standard deviation of the estimate
  double fade_time_s = 5.0;       ///< T [s]
  double target_speed_m_s = 2.0;  ///< v [m/s]
  double fallback_weight = 0.0;   ///< w_f, the uniform level an old estimate fades to

  /// Throws std::invalid_argument naming the field of the first value out of range.
  void validate() const;
};

/// An estimate the density is built from: the horizontal point, its horizontal 1σ spread [m]
/// and its time.
struct TargetEstimate {
  Vec2 q_W = Vec2::Zero();  ///< q₀ [m]
  double spread_m = 0.0;    ///< s [m]
  double t_s = 0.0;         ///< [s]
};

/// The estimate of a triangulation (it must have one), projected and with its spread s.
TargetEstimate to_estimate(const Triangulation& triangulation);

/// σ of an estimate of spread s: min(σ_max, √(σ_min² + (k s)²)).
double density_sigma_m(const EstimateDensityConfig& config, double spread_m);

/// `base` plus the estimate's Gaussian as of now_s (faded by its age) plus the fallback level.
density::Density estimate_density(const density::Density& base, const TargetEstimate& estimate, double now_s,
                                  const EstimateDensityConfig& config);

}  // namespace voroswarm::perception
