#include "voroswarm/density/density.hpp"

#include <Eigen/LU>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace voroswarm::density {
namespace {

TEST(Gaussian, EvaluatesEquation2_9) {
  const Gaussian g = Gaussian::isotropic({1, 2}, 2.0, 3.0);
  EXPECT_DOUBLE_EQ(g({1, 2}), 3.0);
  EXPECT_NEAR(g({3, 2}), 3.0 * std::exp(-0.5), 1e-15);
}

TEST(Gaussian, FullCovarianceMatchesTheQuadraticForm) {
  Eigen::Matrix2d cov;
  cov << 4, 1, 1, 9;
  const Gaussian g = Gaussian::with_covariance({10, 20}, cov, 0.5);
  const Vec2 q(12, 17);
  const Vec2 d = q - Vec2(10, 20);
  EXPECT_NEAR(g(q), 0.5 * std::exp(-0.5 * d.dot(cov.inverse() * d)), 1e-15);
  EXPECT_NEAR((g.cholesky() * g.cholesky().transpose() - cov).norm(), 0.0, 1e-14);
  EXPECT_NEAR(g.sigma_max() * g.sigma_max(), 0.5 * (13 + std::sqrt(25 + 4)), 1e-12);
}

TEST(Gaussian, RejectsInvalidParameters) {
  EXPECT_THROW(Gaussian::isotropic({0, 0}, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(Gaussian::isotropic({0, 0}, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(Gaussian::isotropic({NAN, 0}, 1.0, 1.0), std::invalid_argument);
  Eigen::Matrix2d indefinite;
  indefinite << 1, 2, 2, 1;
  EXPECT_THROW(Gaussian::with_covariance({0, 0}, indefinite, 1.0), std::invalid_argument);
  Eigen::Matrix2d asymmetric;
  asymmetric << 1, 0.5, 0, 1;
  EXPECT_THROW(Gaussian::with_covariance({0, 0}, asymmetric, 1.0), std::invalid_argument);
}

TEST(Density, SumsUniformAndGaussians) {
  Density d;
  d.uniform_weight = 0.25;
  d.gaussians = {Gaussian::isotropic({0, 0}, 1.0, 1.0), Gaussian::isotropic({5, 0}, 1.0, 2.0)};
  EXPECT_NEAR(d({0, 0}), 0.25 + 1.0 + 2.0 * std::exp(-12.5), 1e-15);
}

}  // namespace
}  // namespace voroswarm::density
