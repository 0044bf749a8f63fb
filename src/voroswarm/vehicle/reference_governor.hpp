#pragma once
// Turns the coverage layer's velocity command, which may jump at every tick, into a trajectory
// the flight controller can track (thesis 2.3.4, 3.4.1). The reference acceleration a is
// continuous (the thrust direction b₃d, hence R_d, must not jump: the controller differentiates
// R_d): it follows a wanted acceleration with time constant τ_a, and that wanted acceleration
// aims at the command from where the velocity will be once a has decayed, v + τ_a a:
//   a_want = cap_amax((v_cmd − v − τ_a a) / τ),   ȧ = (a_want − a) / τ_a,   v̇ = a.
// Unsaturated, the error e = v_cmd − v then obeys τ_a τ ë + (τ_a + τ) ė + e = 0, two real poles
// −1/τ_a and −1/τ: the reference settles on a step without overshoot. (Aiming from v alone gives
// τ_a τ s² + τ s + 1, damping ½√(τ/τ_a), 16 % overshoot at τ = τ_a.) The speed is capped, and
// at the cap the acceleration keeps only its part along the sphere; the reference position is
// the velocity's integral, kept on a leash around the vehicle so that it never runs away while
// the vehicle is held back (wind, saturation).
#include <Eigen/Core>
#include <limits>

namespace voroswarm::vehicle {

struct ReferenceLimits {
  double max_speed_m_s = std::numeric_limits<double>::infinity();
  double max_acceleration_m_s2 = 4.0;
  double time_constant_s = 0.3;  ///< τ, lag of the reference velocity behind the command [s]
  double acceleration_time_constant_s = 0.15;  ///< τ_a, smoothing of the reference acceleration (bounds the jerk) [s]
  double leash_m = 2.0;          ///< largest distance of the reference point from the vehicle [m]

  void validate() const;
};

struct TrajectoryPoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d v = Eigen::Vector3d::Zero();  ///< [m/s]
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< [m/s²]
  Eigen::Vector3d j = Eigen::Vector3d::Zero();  ///< jerk [m/s³]
};

class ReferenceGovernor {
 public:
  /// tracking_bandwidth_1_s is the λ = k_x / k_v of the controller that flies the reference.
  ReferenceGovernor(const ReferenceLimits& limits, double tracking_bandwidth_1_s)
      : limits_(limits), lambda_1_s_(tracking_bandwidth_1_s) {}

  /// Restarts at rest at p.
  void reset(const Eigen::Vector3d& p);

  /// Advances the reference by dt_s towards velocity_command, for a vehicle now at p_vehicle.
  const TrajectoryPoint& step(const Eigen::Vector3d& velocity_command, const Eigen::Vector3d& p_vehicle, double dt_s);

  const TrajectoryPoint& reference() const { return ref_; }

 private:
  ReferenceLimits limits_;
  double lambda_1_s_;
  TrajectoryPoint ref_;
};

}  // namespace voroswarm::vehicle
