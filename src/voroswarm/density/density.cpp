#include "voroswarm/density/density.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::density {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("Gaussian: " + what);
}

}  // namespace

Gaussian Gaussian::isotropic(const Vec2& mean_W, double sigma_m, double weight) {
  require(std::isfinite(sigma_m) && sigma_m > 0.0, "sigma must be a positive finite number, got " + format_number(sigma_m));
  return Gaussian(mean_W, sigma_m * sigma_m * Eigen::Matrix2d::Identity(), weight);
}

Gaussian Gaussian::with_covariance(const Vec2& mean_W, const Eigen::Matrix2d& covariance_m2, double weight) {
  require(covariance_m2.allFinite(), "covariance has a non-finite entry");
  require(std::abs(covariance_m2(0, 1) - covariance_m2(1, 0)) <= 1e-12 * covariance_m2.cwiseAbs().maxCoeff(),
          "covariance must be symmetric");
  const double det = covariance_m2.determinant();
  std::ostringstream values;
  values << "[[" << covariance_m2(0, 0) << ", " << covariance_m2(0, 1) << "], [" << covariance_m2(1, 0) << ", "
         << covariance_m2(1, 1) << "]]";
  require(covariance_m2(0, 0) > 0.0 && det > 1e-14 * covariance_m2.squaredNorm(),
          "covariance must be positive definite, got " + values.str());
  return Gaussian(mean_W, covariance_m2, weight);
}

Gaussian::Gaussian(const Vec2& mean_W, const Eigen::Matrix2d& covariance_m2, double weight)
    : mean_W_(mean_W), covariance_m2_(covariance_m2), weight_(weight) {
  require(mean_W.allFinite(), "mean must be finite");
  require(std::isfinite(weight) && weight >= 0.0, "weight must be a finite number >= 0, got " + format_number(weight));
  const double a = covariance_m2(0, 0), b = 0.5 * (covariance_m2(0, 1) + covariance_m2(1, 0)), c = covariance_m2(1, 1);
  const double l00 = std::sqrt(a), l10 = b / l00, l11 = std::sqrt(c - l10 * l10);
  L_ << l00, 0.0, l10, l11;
  L_inv_ << 1.0 / l00, 0.0, -l10 / (l00 * l11), 1.0 / l11;
  det_L_ = l00 * l11;
  precision_ = L_inv_.transpose() * L_inv_;
  log_weight_ = std::log(weight);  // −∞ for a zero weight
  const Eigen::Vector2d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance_m2_).eigenvalues();
  sigma_min_m_ = std::sqrt(eig(0));
  sigma_max_m_ = std::sqrt(eig(1));
}

double Gaussian::operator()(const Vec2& q_W) const {
  const Vec2 u = L_inv_ * (q_W - mean_W_);
  return weight_ * std::exp(-0.5 * u.squaredNorm());
}

double Density::operator()(const Vec2& q_W) const {
  double value = uniform_weight;
  for (const Gaussian& g : gaussians) value += g(q_W);
  return value;
}

}  // namespace voroswarm::density
