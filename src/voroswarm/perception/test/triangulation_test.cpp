#include "voroswarm/perception/triangulation.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace voroswarm::perception {
namespace {

constexpr double kPi = std::numbers::pi;

// Angles computed here from their definition (eq. 4.4), not by the code under test.
Observation exact_view(const Vec3& sensor_W, const Vec3& target_W, double t_s = 0.0) {
  const Vec3 d = target_W - sensor_W;
  return Observation{sensor_W, Bearing{std::atan2(d.y(), d.x()), std::atan2(d.z(), std::hypot(d.x(), d.y()))}, t_s};
}

// Six drones at 15 m on a ring of radius 40 m around a target on the ground.
std::vector<Vec3> ring_of_sensors(int n, const Vec3& centre_W, double radius_m, double altitude_m) {
  std::vector<Vec3> sensors;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n + 0.3;
    sensors.emplace_back(centre_W.x() + radius_m * std::cos(a), centre_W.y() + radius_m * std::sin(a), altitude_m);
  }
  return sensors;
}

TEST(Triangulation, ExactViewsGiveTheExactTarget) {
  const Vec3 target(12.5, -7.25, 0.4);
  Triangulator triangulator;
  for (int n : {2, 3, 6, 9}) {
    std::vector<Observation> views;
    for (const Vec3& p : ring_of_sensors(n, target + Vec3(3.0, 1.0, 0.0), 35.0, 14.0)) views.push_back(exact_view(p, target));
    const std::optional<Vec3> linear = linear_triangulation(views);
    ASSERT_TRUE(linear);
    EXPECT_LT((*linear - target).norm(), 1e-9) << n;
    const Triangulation t = triangulator.solve(views, 0.0, {});
    EXPECT_EQ(t.status, TriangulationStatus::ok) << n;
    EXPECT_LT((t.x_W - target).norm(), 1e-9) << n;
    EXPECT_EQ(t.views, n);
    EXPECT_EQ(t.inliers, n);
    EXPECT_LT(t.residual_rms_rad, 1e-10);
  }
}

TEST(Triangulation, AzimuthResidualIsWrappedAcrossPi) {
  // Sensors west of the target look east (α near 0); sensors east of it look west, α near ±π,
  // where a tiny error flips the sign of the measured azimuth.
  const Vec3 target(0.0, 0.0, 0.0);
  std::vector<Observation> views = {exact_view(Vec3(30.0, 1e-9, 10.0), target), exact_view(Vec3(30.0, -1e-9, 12.0), target),
                                    exact_view(Vec3(0.0, 30.0, 11.0), target)};
  EXPECT_LT(views[0].bearing.azimuth_rad * views[1].bearing.azimuth_rad, 0.0);  // +π and −π
  EXPECT_NEAR(std::abs(views[0].bearing.azimuth_rad), kPi, 1e-9);
  const Triangulation t = Triangulator{}.solve(views, 0.0, {});
  ASSERT_EQ(t.status, TriangulationStatus::ok);
  EXPECT_LT(t.x_W.norm(), 1e-7);
}

TEST(Triangulation, JacobianMatchesFiniteDifferences) {
  const Vec3 x(3.0, -2.0, 0.5), p(-20.0, 14.0, 12.0);
  Eigen::Matrix<double, 2, 3> J;
  predicted_bearing(x, p, &J);
  for (int k = 0; k < 3; ++k) {
    const Vec3 h = 1e-6 * Vec3::Unit(k);
    const Bearing plus = predicted_bearing(x + h, p), minus = predicted_bearing(x - h, p);
    EXPECT_NEAR(J(0, k), (plus.azimuth_rad - minus.azimuth_rad) / 2e-6, 1e-8);
    EXPECT_NEAR(J(1, k), (plus.elevation_rad - minus.elevation_rad) / 2e-6, 1e-8);
  }
}

// Fisher information of the angles of eq. 4.6 under independent N(0, σ²) noise, its Jacobian by
// central differences of the angles' definitions.
Eigen::Matrix3d cramer_rao_bound(const std::vector<Vec3>& sensors, const Vec3& target, double sigma) {
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  for (const Vec3& p : sensors) {
    Eigen::Matrix<double, 2, 3> J;
    for (int k = 0; k < 3; ++k) {
      const Vec3 h = 1e-5 * Vec3::Unit(k);
      const Observation plus = exact_view(p, target + h), minus = exact_view(p, target - h);
      J(0, k) = (plus.bearing.azimuth_rad - minus.bearing.azimuth_rad) / 2e-5;
      J(1, k) = (plus.bearing.elevation_rad - minus.bearing.elevation_rad) / 2e-5;
    }
    information += J.transpose() * J / (sigma * sigma);
  }
  return information.inverse();
}

TEST(Triangulation, SpreadUnderNoiseMatchesTheCramerRaoBound) {
  const Vec3 target(5.0, 8.0, 0.0);
  const std::vector<Vec3> sensors = ring_of_sensors(6, target + Vec3(10.0, -5.0, 0.0), 45.0, 15.0);
  const double sigma = 0.005;
  const Eigen::Matrix3d bound = cramer_rao_bound(sensors, target, sigma);
  TriangulationConfig config;
  config.bearing_sigma_rad = sigma;
  std::mt19937_64 rng(20261220);
  std::normal_distribution<double> noise(0.0, sigma);
  Triangulator triangulator;
  const int trials = 3000;
  std::vector<Vec3> estimates;
  Eigen::Matrix3d reported = Eigen::Matrix3d::Zero();
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<Observation> views;
    for (const Vec3& p : sensors) {
      Observation z = exact_view(p, target);
      z.bearing.azimuth_rad += noise(rng);
      z.bearing.elevation_rad += noise(rng);
      views.push_back(z);
    }
    const Triangulation t = triangulator.solve(views, 0.0, config);
    ASSERT_EQ(t.status, TriangulationStatus::ok);
    estimates.push_back(t.x_W);
    reported += t.covariance_m2 / trials;
  }
  Vec3 mean = Vec3::Zero();
  for (const Vec3& x : estimates) mean += x / trials;
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const Vec3& x : estimates) spread += (x - mean) * (x - mean).transpose() / (trials - 1);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(spread(k, k) / bound(k, k), 1.0, 0.15) << "axis " << k;
    EXPECT_NEAR(reported(k, k) / bound(k, k), 1.0, 0.02) << "axis " << k;
  }
  EXPECT_NEAR(spread.trace() / bound.trace(), 1.0, 0.1);
  EXPECT_LT((mean - target).norm(), 3.0 * std::sqrt(bound.trace() / trials) + 1e-3);
}

TEST(Triangulation, DegenerateInputsHaveTheirStatus) {
  const Vec3 target(0.0, 0.0, 0.0);
  Triangulator triangulator;
  const TriangulationConfig config;
  // One view, or two with one too old.
  std::vector<Observation> views = {exact_view(Vec3(30.0, 0.0, 10.0), target, 5.0)};
  EXPECT_EQ(triangulator.solve(views, 5.0, config).status, TriangulationStatus::too_few_views);
  views.push_back(exact_view(Vec3(0.0, 30.0, 10.0), target, 3.5));
  EXPECT_EQ(triangulator.solve(views, 5.0, config).status, TriangulationStatus::too_few_views);
  EXPECT_EQ(triangulator.solve(views, 4.5, config).status, TriangulationStatus::ok);
  EXPECT_EQ(triangulator.solve({}, 0.0, config).status, TriangulationStatus::too_few_views);
  // Two sensors 0.5 m apart, 100 m away: rays 0.3° apart.
  const std::vector<Observation> parallel = {exact_view(Vec3(100.0, 0.0, 10.0), target), exact_view(Vec3(100.0, 0.5, 10.0), target)};
  EXPECT_EQ(triangulator.solve(parallel, 0.0, config).status, TriangulationStatus::near_parallel);
  // Straight down on the target from two drones: no azimuth.
  const std::vector<Observation> zenith = {exact_view(Vec3(0.0, 0.0, 10.0), target), exact_view(Vec3(0.0, 0.0, 20.0), target),
                                           exact_view(Vec3(30.0, 0.0, 20.0), target)};
  EXPECT_EQ(triangulator.solve(zenith, 0.0, config).status, TriangulationStatus::zenith);
  // Two rays that diverge: their nearest point lies behind both sensors.
  const std::vector<Observation> behind = {Observation{Vec3(0.0, 0.0, 10.0), Bearing{0.0, -0.3}, 0.0},
                                           Observation{Vec3(0.0, 10.0, 10.0), Bearing{0.5, -0.3}, 0.0}};
  EXPECT_EQ(triangulator.solve(behind, 0.0, config).status, TriangulationStatus::behind);
  const std::vector<Observation> same_ray = {parallel[0], parallel[0]};
  EXPECT_FALSE(linear_triangulation(same_ray));
}

TEST(Triangulation, RobustLossKeepsAFalseDetectionFromDraggingTheEstimate) {
  const Vec3 target(20.0, 10.0, 0.0);
  std::vector<Observation> views;
  for (const Vec3& p : ring_of_sensors(5, target, 40.0, 15.0)) views.push_back(exact_view(p, target));
  views.push_back(exact_view(Vec3(60.0, 10.0, 15.0), Vec3(60.0, 45.0, 0.0)));  // a false positive 35 m off
  const Triangulation robust = Triangulator{}.solve(views, 0.0, {});
  ASSERT_EQ(robust.status, TriangulationStatus::ok);
  EXPECT_LT((robust.x_W - target).norm(), 0.05);
  EXPECT_EQ(robust.inliers, 5);
  EXPECT_EQ(robust.views, 6);
  TriangulationConfig plain;  // a scale far beyond any residual: plain least squares
  plain.robust_scale_rad = 100.0;
  const Triangulation dragged = Triangulator{}.solve(views, 0.0, plain);
  EXPECT_GT((dragged.x_W - target).norm(), 2.0);
}

TEST(TriangulationConfig, ValidateNamesTheField) {
  TriangulationConfig config;
  config.min_ray_angle_rad = 2.0;
  EXPECT_THROW(config.validate(), std::invalid_argument);
  config = {};
  config.max_iterations = 0;
  try {
    config.validate();
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "max_iterations: expected a whole number >= 1, got 0");
  }
}

}  // namespace
}  // namespace voroswarm::perception
