#pragma once
// Multi-view triangulation (thesis 4.1.3, eq. 4.6): the point x whose lines of sight from the
// sensors best agree with the measured angles,
//   x̂ = argmin_x Σ_i ρ(‖[wrap(α(x; p_i) − α_i), β(x; p_i) − β_i]‖²),
// by Levenberg–Marquardt (Ceres) with a Cauchy loss ρ of scale `robust_scale_rad`, so that a false
// detection among good ones costs little and pulls little. It starts from the closed-form point
// nearest every ray in the least-squares sense (linear_triangulation), taken over all views, over
// each leave-one-out subset and, up to 12 views, over each pair, whichever has the lowest robust
// cost: outliers drag the all-views start, but some pair holds none of them.
#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "voroswarm/perception/observation.hpp"

namespace voroswarm::perception {

struct TriangulationConfig {
  /// 1σ of each measured angle, for the covariance; a camera with σ_px of pixel noise and focal
  /// length f gives about σ_px / f [rad].
  double bearing_sigma_rad = 0.005;
  /// 1σ of each sensor position per axis (the drones' position fixes), for the covariance: at
  /// range d it adds (σ_p / d)² to a view's angle variance [m].
  double sensor_sigma_m = 0.0;
  /// Scale of the Cauchy loss: a view whose angles disagree by more than this counts less and
  /// less; a view beyond 3× it is an outlier (not an inlier of the result) [rad].
  double robust_scale_rad = 0.05;
  /// The widest angle between two views' rays must exceed this, or depth is unobservable [rad].
  double min_ray_angle_rad = 0.035;
  /// Views within this of straight up or down have no azimuth and are dropped [rad].
  double zenith_margin_rad = 0.0175;
  double max_age_s = 1.0;     ///< views older than this at the time asked are dropped [s]
  int max_iterations = 25;    ///< Levenberg–Marquardt iterations

  /// Throws std::invalid_argument naming the field of the first value out of range.
  void validate() const;
};

enum class TriangulationStatus {
  ok,              ///< an estimate from at least two views
  too_few_views,   ///< fewer than two fresh views
  zenith,          ///< fewer than two once views straight up or down are dropped
  near_parallel,   ///< every pair of rays within min_ray_angle of each other
  behind,          ///< the rays meet behind the sensors (no point in front of at least two)
  no_convergence,  ///< Levenberg–Marquardt hit its iteration limit; x_W is its last iterate
};
const char* to_string(TriangulationStatus status);

struct Triangulation {
  TriangulationStatus status = TriangulationStatus::too_few_views;
  Vec3 x_W = Vec3::Zero();  ///< the estimate x̂ [m]; meaningful for ok and no_convergence
  /// (Σ_i J_iᵀ J_i / σ_i²)⁻¹ over the inliers, J_i a view's angle Jacobian at x̂ and
  /// σ_i² = bearing_sigma² + (sensor_sigma / d_i)²: the Cramér–Rao bound of the estimate under
  /// that noise [m²].
  Eigen::Matrix3d covariance_m2 = Eigen::Matrix3d::Zero();
  double noise_rms_rad = 0.0;     ///< RMS of the inliers' σ_i: what residual_rms_rad should be [rad]
  double residual_rms_rad = 0.0;  ///< RMS of the inliers' angle residuals [rad]
  int views = 0;                  ///< fresh views used (after the zenith rule)
  int inliers = 0;                ///< views within 3 robust_scale_rad of x̂
  double t_s = 0.0;               ///< the newest view's time [s]

  bool has_estimate() const { return status == TriangulationStatus::ok || status == TriangulationStatus::no_convergence; }
};

/// The point nearest every ray in the least-squares sense, Σ_i (I − b_i b_iᵀ)(x − p_i) = 0, or
/// nothing when the rays are all parallel. Exact for exact, non-parallel rays.
std::optional<Vec3> linear_triangulation(std::span<const Observation> views);

/// The normal equations A x = rhs of linear_triangulation, summed over some views, and their
/// solution (nothing when A is singular: the views' rays all parallel).
struct NormalEquations {
  Eigen::Matrix3d A;
  Vec3 rhs;
};
std::optional<Vec3> solve_normal_equations(const NormalEquations& equations);

/// Triangulates from the views no older than config.max_age_s at now_s. Reuses its buffers: one
/// Triangulator per agent.
class Triangulator {
 public:
  Triangulation solve(std::span<const Observation> views, double now_s, const TriangulationConfig& config);

 private:
  std::vector<Observation> fresh_;
  std::vector<Vec3> directions_;
  std::vector<NormalEquations> normals_;
};

/// The angles of the ray from p_W to x_W, and their Jacobian with respect to x (rows α, β).
Bearing predicted_bearing(const Vec3& x_W, const Vec3& p_W, Eigen::Matrix<double, 2, 3>* jacobian = nullptr);

}  // namespace voroswarm::perception
