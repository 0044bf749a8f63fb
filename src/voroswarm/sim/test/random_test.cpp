#include "voroswarm/sim/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace voroswarm::sim {
namespace {

TEST(RandomStream, NormalDrawsHaveUnitMomentsAndIndependentAxes) {
  RandomStream r(7, RandomPurpose::position_noise, 3);
  const int n = 200000;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0, s4 = 0;
  for (int k = 0; k < n; ++k) {
    const Vec2 z = r.normal2();
    sx += z.x(), sy += z.y(), sxx += z.x() * z.x(), syy += z.y() * z.y(), sxy += z.x() * z.y();
    s4 += std::pow(z.x(), 4);
  }
  // Closed-form moments of N(0, 1): mean 0, variance 1, E[z⁴] = 3; bounds at ~5 standard errors.
  const double se = 1.0 / std::sqrt(n);
  EXPECT_NEAR(sx / n, 0.0, 5 * se);
  EXPECT_NEAR(sy / n, 0.0, 5 * se);
  EXPECT_NEAR(sxx / n, 1.0, 5 * std::sqrt(2.0) * se);
  EXPECT_NEAR(syy / n, 1.0, 5 * std::sqrt(2.0) * se);
  EXPECT_NEAR(sxy / n, 0.0, 5 * se);
  EXPECT_NEAR(s4 / n, 3.0, 5 * std::sqrt(96.0) * se);
}

TEST(RandomStream, UniformIsInTheUnitIntervalWithTheRightMeanAndVariance) {
  RandomStream r(1, RandomPurpose::spawn);
  const int n = 200000;
  double s = 0, ss = 0;
  for (int k = 0; k < n; ++k) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    s += u, ss += u * u;
  }
  EXPECT_NEAR(s / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(ss / n - std::pow(s / n, 2), 1.0 / 12, 0.002);
}

TEST(RandomStream, StreamsAreReproducibleAndDistinct) {
  RandomStream a(5, RandomPurpose::spawn), b(5, RandomPurpose::spawn), c(5, RandomPurpose::spawn, 1),
      d(6, RandomPurpose::spawn), e(5, RandomPurpose::radio_loss);
  const std::uint64_t first = a.next();
  EXPECT_EQ(first, b.next());
  EXPECT_NE(first, c.next());
  EXPECT_NE(first, d.next());
  EXPECT_NE(first, e.next());
}

TEST(UniformFromKeys, IsAPureFunctionAndUniform) {
  EXPECT_EQ(uniform_from_keys(1, RandomPurpose::radio_loss, 2, 3, 4), uniform_from_keys(1, RandomPurpose::radio_loss, 2, 3, 4));
  EXPECT_NE(uniform_from_keys(1, RandomPurpose::radio_loss, 2, 3, 4), uniform_from_keys(1, RandomPurpose::radio_loss, 3, 2, 4));
  double s = 0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) s += uniform_from_keys(9, RandomPurpose::radio_loss, k % 17, k / 17, 1);
  EXPECT_NEAR(s / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
}

}  // namespace
}  // namespace voroswarm::sim
