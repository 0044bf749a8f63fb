#pragma once
// Turns the coverage layer's velocity command, which may jump at every tick, into a trajectory
// the flight controller can track (thesis 2.3.4, 3.4.1). The reference velocity follows the
// command as a first-order lag whose acceleration is capped; the acceleration itself is
// low-passed so that it is continuous (the thrust direction b₃d, hence R_d, must not jump: the
// controller differentiates R_d); the speed is capped; and the reference position is the
// velocity's integral, kept on a leash around the vehicle so that it never runs away while the
// vehicle is held back (wind, saturation).
#include <Eigen/Core>
#include <limits>

namespace voroswarm::vehicle {

struct ReferenceLimits {
  double max_speed_m_s = std::numeric_limits<double>::infinity();
  double max_acceleration_m_s2 = 4.0;
  double time_constant_s = 0.3;  ///< lag of the reference velocity behind the command [s]
  double acceleration_time_constant_s = 0.3;  ///< smoothing of the reference acceleration (bounds the jerk) [s]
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
  explicit ReferenceGovernor(const ReferenceLimits& limits) : limits_(limits) {}

  /// Restarts at rest at p.
  void reset(const Eigen::Vector3d& p);

  /// Advances the reference by dt_s towards velocity_command, for a vehicle now at p_vehicle.
  const TrajectoryPoint& step(const Eigen::Vector3d& velocity_command, const Eigen::Vector3d& p_vehicle, double dt_s);

  const TrajectoryPoint& reference() const { return ref_; }

 private:
  ReferenceLimits limits_;
  TrajectoryPoint ref_;
};

}  // namespace voroswarm::vehicle
