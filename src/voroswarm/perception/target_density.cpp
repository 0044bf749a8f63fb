#include "voroswarm/perception/target_density.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/perception/internal/require.hpp"

namespace voroswarm::perception {

using internal::require;
void EstimateDensityConfig::validate() const {
  require(std::isfinite(weight) && weight >= 0.0, "weight", "a finite number >= 0", weight);
  require(std::isfinite(sigma_min_m) && sigma_min_m > 0.0, "sigma_min", "a finite number > 0", sigma_min_m);
  require(std::isfinite(sigma_max_m) && sigma_max_m >= sigma_min_m, "sigma_max", "a finite number >= sigma_min", sigma_max_m);
  require(std::isfinite(sigma_gain) && sigma_gain >= 0.0, "sigma_gain", "a finite number >= 0", sigma_gain);
  require(fade_time_s > 0.0, "fade_time", "a number > 0", fade_time_s);
  require(std::isfinite(target_speed_m_s) && target_speed_m_s >= 0.0, "target_speed", "a finite number >= 0", target_speed_m_s);
  require(std::isfinite(fallback_weight) && fallback_weight >= 0.0, "fallback_weight", "a finite number >= 0", fallback_weight);
}

TargetEstimate to_estimate(const Triangulation& t) {
  const Eigen::Matrix2d horizontal = t.covariance_m2.topLeftCorner<2, 2>();
  double variance = std::numeric_limits<double>::infinity();
  if (horizontal.allFinite()) variance = std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(horizontal).eigenvalues().maxCoeff());
  const double disagreement = t.noise_rms_rad > 0.0 ? t.residual_rms_rad / t.noise_rms_rad : 1.0;
  variance *= std::max(1.0, disagreement * disagreement);
  return TargetEstimate{t.x_W.head<2>(), std::sqrt(variance), t.t_s};
}

double density_sigma_m(const EstimateDensityConfig& c, double spread_m) {
  if (!(spread_m < std::numeric_limits<double>::infinity())) return c.sigma_max_m;
  return std::min(c.sigma_max_m, std::hypot(c.sigma_min_m, c.sigma_gain * spread_m));
}

density::Density estimate_density(const density::Density& base, const TargetEstimate& estimate, double now_s,
                                  const EstimateDensityConfig& c) {
  const double age_s = std::max(0.0, now_s - estimate.t_s);
  const double kept = std::exp(-age_s / c.fade_time_s);
  density::Density phi = base;
  phi.uniform_weight += c.fallback_weight * (1.0 - kept);
  const double weight = c.weight * kept;
  if (weight > 0.0) {
    const double spread = std::hypot(estimate.spread_m, c.target_speed_m_s * age_s);
    phi.gaussians.push_back(density::Gaussian::isotropic(estimate.q_W, density_sigma_m(c, spread), weight));
  }
  return phi;
}

}  // namespace voroswarm::perception
