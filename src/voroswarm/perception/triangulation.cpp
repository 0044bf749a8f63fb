#include "voroswarm/perception/triangulation.hpp"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/angle.hpp"
#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/perception/internal/require.hpp"

namespace voroswarm::perception {

using internal::require;
namespace {

Eigen::Vector2d angle_residual(const Vec3& x_W, const Observation& z, Eigen::Matrix<double, 2, 3>* jacobian) {
  const Bearing b = predicted_bearing(x_W, z.sensor_W, jacobian);
  return {wrap_angle(b.azimuth_rad - z.bearing.azimuth_rad), b.elevation_rad - z.bearing.elevation_rad};
}

/// One view's two residuals of eq. 4.6 with their analytic Jacobian.
class AngleResidual final : public ceres::SizedCostFunction<2, 3> {
 public:
  explicit AngleResidual(const Observation& z) : z_(z) {}
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Vec3 x(parameters[0][0], parameters[0][1], parameters[0][2]);
    Eigen::Matrix<double, 2, 3> J;
    const Eigen::Vector2d r = angle_residual(x, z_, jacobians != nullptr && jacobians[0] != nullptr ? &J : nullptr);
    residuals[0] = r.x();
    residuals[1] = r.y();
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> out(jacobians[0]);
      out = J;
    }
    return true;
  }

 private:
  Observation z_;
};

/// Σ ρ(‖r_i‖²) with ρ(s) = c² log(1 + s/c²), Ceres' Cauchy loss.
double robust_cost(const Vec3& x_W, std::span<const Observation> views, double scale_rad) {
  const double c2 = scale_rad * scale_rad;
  double cost = 0.0;
  for (const Observation& z : views) cost += c2 * std::log1p(angle_residual(x_W, z, nullptr).squaredNorm() / c2);
  return cost;
}

double widest_ray_angle(std::span<const Observation> views) {
  double widest = 0.0;
  for (std::size_t i = 0; i < views.size(); ++i)
    for (std::size_t j = i + 1; j < views.size(); ++j) {
      const Vec3 a = direction_of(views[i].bearing), b = direction_of(views[j].bearing);
      widest = std::max(widest, std::atan2(a.cross(b).norm(), a.dot(b)));
    }
  return widest;
}

// Up to this many views, every pair's linear point is a candidate start too: a start among the
// inliers even when a third of the views are false.
constexpr std::size_t kPairViews = 12;

int in_front_of(const Vec3& x_W, std::span<const Observation> views) {
  int n = 0;
  for (const Observation& z : views) n += (x_W - z.sensor_W).dot(direction_of(z.bearing)) > 0.0 ? 1 : 0;
  return n;
}

}  // namespace

std::optional<Vec3> solve_normal_equations(const NormalEquations& e) {
  // A is singular exactly when every ray is parallel; near there its smallest eigenvalue (about
  // the squared sine of the widest angle) vanishes.
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(e.A);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 1e-12 * e.A.trace())) return std::nullopt;
  const Vec3 x = ldlt.solve(e.rhs);
  if (!x.allFinite()) return std::nullopt;
  return x;
}

void TriangulationConfig::validate() const {
  require(std::isfinite(bearing_sigma_rad) && bearing_sigma_rad > 0.0, "bearing_sigma", "a finite number > 0", bearing_sigma_rad);
  require(std::isfinite(sensor_sigma_m) && sensor_sigma_m >= 0.0, "sensor_sigma", "a finite number >= 0", sensor_sigma_m);
  require(std::isfinite(robust_scale_rad) && robust_scale_rad > 0.0, "robust_scale", "a finite number > 0", robust_scale_rad);
  require(min_ray_angle_rad >= 0.0 && min_ray_angle_rad < std::numbers::pi / 2, "min_ray_angle", "an angle in [0, pi/2)",
          min_ray_angle_rad);
  require(zenith_margin_rad >= 0.0 && zenith_margin_rad < std::numbers::pi / 2, "zenith_margin", "an angle in [0, pi/2)",
          zenith_margin_rad);
  require(max_age_s >= 0.0, "max_age", "a number >= 0", max_age_s);
  require(max_iterations >= 1, "max_iterations", "a whole number >= 1", max_iterations);
}

const char* to_string(TriangulationStatus status) {
  switch (status) {
    case TriangulationStatus::ok: return "ok";
    case TriangulationStatus::too_few_views: return "too_few_views";
    case TriangulationStatus::zenith: return "zenith";
    case TriangulationStatus::near_parallel: return "near_parallel";
    case TriangulationStatus::behind: return "behind";
    case TriangulationStatus::no_convergence: return "no_convergence";
  }
  return "?";
}

Bearing predicted_bearing(const Vec3& x_W, const Vec3& p_W, Eigen::Matrix<double, 2, 3>* jacobian) {
  const Vec3 d = x_W - p_W;
  const double h2 = d.x() * d.x() + d.y() * d.y(), h = std::sqrt(h2), r2 = h2 + d.z() * d.z();
  if (jacobian != nullptr) {
    // ∂α/∂x = (−d_y, d_x, 0)/h², ∂β/∂x = (−d_z d_x/h, −d_z d_y/h, h)/|d|²; straight above or below
    // the sensor α has no gradient, and at the sensor neither angle has.
    jacobian->setZero();
    if (h2 > 0.0) jacobian->row(0) << -d.y() / h2, d.x() / h2, 0.0;
    if (h2 > 0.0 && r2 > 0.0) jacobian->row(1) << -d.z() * d.x() / (h * r2), -d.z() * d.y() / (h * r2), h / r2;
  }
  return Bearing{std::atan2(d.y(), d.x()), std::atan2(d.z(), h)};
}

std::optional<Vec3> linear_triangulation(std::span<const Observation> views) {
  NormalEquations sum{Eigen::Matrix3d::Zero(), Vec3::Zero()};
  for (const Observation& z : views) {
    const Vec3 b = direction_of(z.bearing);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - b * b.transpose();  // projects out the ray's direction
    sum.A += P;
    sum.rhs += P * z.sensor_W;
  }
  return solve_normal_equations(sum);
}

Triangulation Triangulator::solve(std::span<const Observation> views, double now_s, const TriangulationConfig& config) {
  Triangulation result;
  fresh_.clear();
  int fresh_views = 0;
  const double zenith = std::numbers::pi / 2 - config.zenith_margin_rad;
  for (const Observation& z : views) {
    if (!(now_s - z.t_s <= config.max_age_s)) continue;
    ++fresh_views;
    if (std::abs(z.bearing.elevation_rad) < zenith) fresh_.push_back(z);
  }
  result.views = static_cast<int>(fresh_.size());
  for (const Observation& z : fresh_) result.t_s = std::max(result.t_s, z.t_s);
  if (fresh_views < 2) return result;  // too_few_views
  if (fresh_.size() < 2) return result.status = TriangulationStatus::zenith, result;
  if (widest_ray_angle(fresh_) <= config.min_ray_angle_rad) return result.status = TriangulationStatus::near_parallel, result;

  // The start: the linear point of all views, of each leave-one-out subset or of each pair (up to
  // kPairViews views), whichever has the least robust cost over all views. Each view's normal
  // equations (I − b bᵀ) x = (I − b bᵀ) p are formed once and summed per subset.
  directions_.clear();
  normals_.clear();
  for (const Observation& z : fresh_) {
    const Vec3 b = direction_of(z.bearing);
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - b * b.transpose();
    directions_.push_back(b);
    normals_.push_back(NormalEquations{P, P * z.sensor_W});
  }
  NormalEquations all{Eigen::Matrix3d::Zero(), Vec3::Zero()};
  for (const NormalEquations& e : normals_) all.A += e.A, all.rhs += e.rhs;
  Vec3 start = Vec3::Zero();  // valid once best is finite
  double best = std::numeric_limits<double>::infinity();
  auto consider = [&](const NormalEquations& subset, auto&& in_subset) {
    const std::optional<Vec3> x = solve_normal_equations(subset);
    if (!x) return;
    int ahead = 0;
    for (std::size_t i = 0; i < fresh_.size(); ++i) ahead += in_subset(i) && (*x - fresh_[i].sensor_W).dot(directions_[i]) > 0.0 ? 1 : 0;
    if (ahead < 2) return;
    const double cost = robust_cost(*x, fresh_, config.robust_scale_rad);
    if (cost < best) best = cost, start = *x;
  };
  consider(all, [](std::size_t) { return true; });
  const std::size_t n = fresh_.size();
  for (std::size_t out = 0; n >= 3 && out < n; ++out)
    consider(NormalEquations{all.A - normals_[out].A, all.rhs - normals_[out].rhs}, [&](std::size_t i) { return i != out; });
  for (std::size_t a = 0; n >= 4 && n <= kPairViews && a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      consider(NormalEquations{normals_[a].A + normals_[b].A, normals_[a].rhs + normals_[b].rhs},
               [&](std::size_t i) { return i == a || i == b; });
  if (!(best < std::numeric_limits<double>::infinity())) return result.status = TriangulationStatus::behind, result;

  double x[3] = {start.x(), start.y(), start.z()};
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.enable_fast_removal = false;
  problem_options.disable_all_safety_checks = true;  // the blocks are ours, built right here
  ceres::Problem problem(problem_options);
  ceres::CauchyLoss loss(config.robust_scale_rad);
  for (const Observation& z : fresh_) problem.AddResidualBlock(new AngleResidual(z), &loss, x);
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;  // 3 unknowns: JᵀJ is 3 × 3
  options.max_num_iterations = config.max_iterations;
  options.function_tolerance = 1e-14;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  result.x_W = Vec3(x[0], x[1], x[2]);
  result.status = summary.termination_type == ceres::CONVERGENCE ? TriangulationStatus::ok : TriangulationStatus::no_convergence;
  if (!result.x_W.allFinite()) {
    result.x_W = start;
    result.status = TriangulationStatus::no_convergence;
  }

  // The covariance and residual over the inliers.
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
  double squares = 0.0, variances = 0.0;
  const double sigma2 = config.bearing_sigma_rad * config.bearing_sigma_rad;
  const double outlier = 3.0 * config.robust_scale_rad;
  for (const Observation& z : fresh_) {
    Eigen::Matrix<double, 2, 3> J;
    const Eigen::Vector2d r = angle_residual(result.x_W, z, &J);
    if (!(r.norm() <= outlier)) continue;
    ++result.inliers;
    squares += r.squaredNorm();
    const double lever = config.sensor_sigma_m / (result.x_W - z.sensor_W).norm();
    const double variance = sigma2 + lever * lever;
    variances += variance;
    information += J.transpose() * J / variance;
  }
  if (result.inliers > 0) {
    result.residual_rms_rad = std::sqrt(squares / (2.0 * result.inliers));
    result.noise_rms_rad = std::sqrt(variances / result.inliers);
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(information);
  if (lu.isInvertible()) {
    result.covariance_m2 = lu.inverse();
  } else {  // one inlier: depth unobservable
    result.covariance_m2.setZero();
    result.covariance_m2.diagonal().setConstant(std::numeric_limits<double>::infinity());
  }
  if (in_front_of(result.x_W, fresh_) < 2) result.status = TriangulationStatus::behind;
  return result;
}

}  // namespace voroswarm::perception
