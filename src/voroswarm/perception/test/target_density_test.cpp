#include "voroswarm/perception/target_density.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace voroswarm::perception {
namespace {

Triangulation estimate_with(const Eigen::Matrix3d& covariance, double residual_rms_rad) {
  Triangulation t;
  t.status = TriangulationStatus::ok;
  t.x_W = Vec3(30.0, -12.0, 1.5);
  t.covariance_m2 = covariance;
  t.residual_rms_rad = residual_rms_rad;
  t.noise_rms_rad = 0.005;
  t.t_s = 10.0;
  return t;
}

TEST(TargetDensity, SpreadIsTheWidestHorizontalStdInflatedByDisagreement) {
  Eigen::Matrix3d covariance;
  covariance << 5.0, 2.0, 0.3, 2.0, 2.0, 0.1, 0.3, 0.1, 40.0;  // horizontal eigenvalues 6 and 1
  const TargetEstimate agreeing = to_estimate(estimate_with(covariance, 0.004));
  EXPECT_NEAR(agreeing.spread_m, std::sqrt(6.0), 1e-12);
  EXPECT_EQ(agreeing.q_W, Vec2(30.0, -12.0));  // eq. 4.7: the horizontal coordinates
  EXPECT_EQ(agreeing.t_s, 10.0);
  const TargetEstimate disagreeing = to_estimate(estimate_with(covariance, 0.02));
  EXPECT_NEAR(disagreeing.spread_m, 4.0 * std::sqrt(6.0), 1e-12);
  Eigen::Matrix3d unknown = Eigen::Matrix3d::Zero();
  unknown.diagonal().setConstant(std::numeric_limits<double>::infinity());
  EXPECT_EQ(to_estimate(estimate_with(unknown, 0.0)).spread_m, std::numeric_limits<double>::infinity());
}

TEST(TargetDensity, SigmaGrowsWithTheSpreadBetweenItsBounds) {
  const EstimateDensityConfig config;  // σ_min 5, σ_max 50, k 3
  EXPECT_DOUBLE_EQ(density_sigma_m(config, 0.0), 5.0);
  EXPECT_DOUBLE_EQ(density_sigma_m(config, 4.0), 13.0);  // √(25 + 144)
  EXPECT_DOUBLE_EQ(density_sigma_m(config, 100.0), 50.0);
  EXPECT_DOUBLE_EQ(density_sigma_m(config, std::numeric_limits<double>::infinity()), 50.0);
  double previous = 0.0;
  for (double s = 0.0; s < 30.0; s += 0.25) {
    EXPECT_GE(density_sigma_m(config, s), previous);
    previous = density_sigma_m(config, s);
  }
}

TEST(TargetDensity, AnOldEstimateFadesAndWidensTowardsTheFallback) {
  EstimateDensityConfig config;
  config.weight = 2.0;
  config.fade_time_s = 4.0;
  config.target_speed_m_s = 1.5;
  config.fallback_weight = 0.3;
  const density::Density base{0.1, {density::Gaussian::isotropic(Vec2(0.0, 0.0), 20.0, 1.0)}};
  const TargetEstimate estimate{Vec2(30.0, -12.0), 4.0, 10.0};

  const density::Density fresh = estimate_density(base, estimate, 10.0, config);
  ASSERT_EQ(fresh.gaussians.size(), 2u);
  EXPECT_DOUBLE_EQ(fresh.uniform_weight, 0.1);
  EXPECT_DOUBLE_EQ(fresh.gaussians[1].weight(), 2.0);
  EXPECT_DOUBLE_EQ(fresh.gaussians[1].sigma_max(), 13.0);
  EXPECT_EQ(fresh.gaussians[1].mean_W(), Vec2(30.0, -12.0));
  // Eq. 4.8 at a point: A exp(−d²/(2σ²)) on top of the base.
  const Vec2 q(36.0, -4.0);
  EXPECT_NEAR(fresh(q) - base(q), 2.0 * std::exp(-100.0 / (2.0 * 169.0)), 1e-15);

  const density::Density aged = estimate_density(base, estimate, 18.0, config);  // two fade times
  EXPECT_NEAR(aged.gaussians[1].weight(), 2.0 * std::exp(-2.0), 1e-15);
  EXPECT_NEAR(aged.gaussians[1].sigma_max(), std::sqrt(25.0 + 9.0 * (16.0 + 144.0)), 1e-12);  // s² + (vτ)² = 16 + 144
  EXPECT_NEAR(aged.uniform_weight, 0.1 + 0.3 * (1.0 - std::exp(-2.0)), 1e-15);

  const density::Density gone = estimate_density(base, estimate, 1e4, config);
  EXPECT_EQ(gone.gaussians.size(), 1u);
  EXPECT_NEAR(gone.uniform_weight, 0.4, 1e-15);
}

TEST(EstimateDensityConfig, ValidateNamesTheField) {
  EstimateDensityConfig config;
  config.sigma_max_m = 1.0;
  try {
    config.validate();
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "sigma_max: expected a finite number >= sigma_min, got 1");
  }
}

}  // namespace
}  // namespace voroswarm::perception
