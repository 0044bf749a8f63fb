#include "voroswarm/coverage/metrics.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace voroswarm::coverage {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Metrics, SingleAgentAtTheCentreOfASquare) {
  const auto q = geometry::ConvexPolygon::rectangle(0, 0, 4, 4);
  const density::Density d = density::Density::uniform();
  CoverageObserver observer(q, d, geometry::kUnlimitedRange);
  const std::vector<Vec2> team = {{2, 2}};
  const CoverageMetrics& m = observer.evaluate(team);
  EXPECT_NEAR(m.H, -std::pow(4.0, 4) / 6.0, 1e-11);
  EXPECT_NEAR(m.A, 1.0, 1e-15);
  EXPECT_FALSE(m.E.has_value());
  EXPECT_NEAR(m.cvt_error_m, 0.0, 1e-12);
  EXPECT_NEAR(m.agents[0].area_m2, 16.0, 1e-12);
}

TEST(Metrics, LimitedRangeCoverageAndEfficiency) {
  const auto q = geometry::ConvexPolygon::rectangle(0, 0, 50, 50);
  const density::Density d = density::Density::uniform();
  CoverageObserver observer(q, d, 5.0);
  const std::vector<Vec2> team = {{10, 10}, {30, 30}, {40, 12}};
  const CoverageMetrics& m = observer.evaluate(team);
  EXPECT_NEAR(m.A, 3 * kPi * 25 / 2500.0, 1e-14);  // three whole disks
  EXPECT_NEAR(*m.E, 1.0, 1e-14);
  // A corner agent: a quarter disk, centroid 4r/3π from the corner on each axis.
  const std::vector<Vec2> corner = {{0, 0}};
  const CoverageMetrics& c = observer.evaluate(corner);
  EXPECT_NEAR(*c.E, 0.25, 1e-14);
  EXPECT_NEAR(c.cvt_error_m, std::sqrt(2.0) * 4 * 5 / (3 * kPi), 1e-12);
}

TEST(Metrics, GaussianCoverageOfTheWholeDomainIsOne) {
  const auto q = geometry::ConvexPolygon::rectangle(0, 0, 50, 50);
  density::Density d;
  d.uniform_weight = 0.0;
  d.gaussians = {density::Gaussian::isotropic({35, 35}, 5.0, 1.0)};
  CoverageObserver observer(q, d, 1e4);
  const std::vector<Vec2> team = {{10, 10}, {20, 40}, {45, 5}};
  EXPECT_NEAR(observer.evaluate(team).A, 1.0, 1e-12);
  // ∫_Q φ: the Gaussian is ≥ 3σ inside every side but two at 15 m = 3σ: 2πσ² Φ-products.
  const double inside = 0.5 * (std::erf(15 / (5 * std::sqrt(2.0))) + std::erf(35 / (5 * std::sqrt(2.0))));
  EXPECT_NEAR(observer.domain_mass(), 2 * kPi * 25 * inside * inside, 1e-10);
}

TEST(Metrics, HIsMinusTheSumOfPolarMoments) {
  // Two agents splitting [0,2]x[0,1] at x = 1, each at (0.5, 0.5) / (1.5, 0.5): H = −2/6.
  const auto q = geometry::ConvexPolygon::rectangle(0, 0, 2, 1);
  CoverageObserver observer(q, density::Density::uniform(), geometry::kUnlimitedRange);
  const std::vector<Vec2> team = {{0.5, 0.5}, {1.5, 0.5}};
  EXPECT_NEAR(observer.evaluate(team).H, -1.0 / 3.0, 1e-14);
}

}  // namespace
}  // namespace voroswarm::coverage
