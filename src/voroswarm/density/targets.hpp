#pragma once
// Targets that move, jump, appear and disappear (thesis 4.1.2): the time-varying density
//   φ(q, t) = w₀ + Σ_k g_k(q) + Σ_ℓ [a_ℓ <= t < d_ℓ] w_ℓ exp(−½ (q − μ_ℓ(t))ᵀ Σ_ℓ⁻¹ (q − μ_ℓ(t))),
// the fixed Gaussians g_k of Density plus each target ℓ while it is present, its mean on a path.
// At any t it is a mixture (TimeVaryingDensity::at), so the exact moments apply unchanged. With no
// target present φ is w₀ alone (zero included: every cell then has no mass, and agents spread by
// area).
#include <Eigen/Core>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "voroswarm/density/density.hpp"

namespace voroswarm::density {

/// Where a target's mean is at time t.
struct TargetPath {
  enum class Kind {
    fixed,      ///< at points[0], or where the last jump at or before t put it
    waypoints,  ///< along the polyline points at `speed`, from points[0] at the target's appearance; stops at
                ///< the last point, or starts over from the first when `loop`
    line,       ///< back and forth between points[0] and points[1] at `speed`
    circle,     ///< around `center` at radius `radius` (counter-clockwise unless `clockwise`), `speed` along it, from angle `phase`
    lissajous,  ///< center + (a_x sin(2π f_x τ + phase), a_y sin(2π f_y τ)), τ the time since appearance
  };
  Kind kind = Kind::fixed;
  std::vector<Vec2> points;                 ///< fixed: the start; waypoints: the polyline; line: its two ends [m]
  double speed_m_s = 0.0;                   ///< waypoints, line, circle [m/s]
  bool loop = false;                        ///< waypoints: start over after the last
  bool clockwise = false;                   ///< circle: turn the other way
  Vec2 center_W = Vec2::Zero();             ///< circle, lissajous [m]
  double radius_m = 0.0;                    ///< circle [m]
  Vec2 amplitude_m = Vec2::Zero();          ///< lissajous [m]
  Vec2 frequency_hz = Vec2::Zero();         ///< lissajous [Hz]
  double phase_rad = 0.0;                   ///< circle: start angle; lissajous: phase of x [rad]

  struct Jump {
    double t_s = 0.0;   ///< when [s]
    Vec2 to_W;          ///< where [m]
  };
  std::vector<Jump> jumps;  ///< fixed only, in increasing time

  /// The mean at time tau_s after the target appeared (jumps are at absolute times: t_s).
  Vec2 position(double tau_s, double t_s) const;
};

/// A value over time: linear between (t, value) knots in increasing t, held before the first and
/// after the last.
struct Schedule {
  std::vector<std::pair<double, double>> knots;
  double at(double t_s) const;
};

struct MovingTarget {
  TargetPath path;
  Eigen::Matrix2d covariance_m2 = Eigen::Matrix2d::Identity();  ///< Σ [m²]
  double weight = 1.0;                                        ///< w
  Schedule weight_schedule;  ///< w(t) when it has knots (instead of weight)
  Schedule sigma_schedule;   ///< σ(t) [m] when it has knots: Σ = σ(t)² I (instead of covariance_m2)
  double appear_s = 0.0;                                      ///< present from [s]
  double disappear_s = std::numeric_limits<double>::infinity();  ///< until, exclusive [s]
  /// A physical object cameras can see (perception), rather than an area the operator marks.
  bool detectable = false;

  bool present(double t_s) const { return t_s >= appear_s && t_s < disappear_s; }
  Vec2 mean_W(double t_s) const { return path.position(t_s - appear_s, t_s); }
  double weight_at(double t_s) const { return weight_schedule.knots.empty() ? weight : weight_schedule.at(t_s); }
  Eigen::Matrix2d covariance_at(double t_s) const;
};

struct TimeVaryingDensity {
  Density fixed;                     ///< w₀ and the Gaussians that never move
  std::vector<MovingTarget> targets;

  bool is_static() const { return targets.empty(); }
  /// φ(·, t): the fixed part and the targets present at t, in order.
  Density at(double t_s) const;
  /// Writes φ(·, t) into `out`, reusing its storage.
  void at(double t_s, Density& out) const;
  /// The same without the detectable targets: what an operator who marks areas knows.
  TimeVaryingDensity without_detectable() const;
  /// The weighted mean of the present targets' means at t, or nothing when none is present.
  std::optional<Vec2> target_centroid_W(double t_s) const;
};

}  // namespace voroswarm::density
