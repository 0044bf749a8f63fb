#pragma once
// Heading control (thesis 4.1.4, 5.3): a PID on the wrapped yaw error e_ψ = wrap(ψ* − ψ) that
// gives a yaw rate, for "face the centroid", "face a point" and "keep heading".
#include <limits>

#include "voroswarm/geometry/angle.hpp"

namespace voroswarm::vehicle {

struct HeadingPidGains {
  double k_p = 2.0;        ///< [1/s]
  double k_i = 0.0;        ///< [1/s²]
  double k_d = 0.0;        ///< [-]
  double max_rate_rad_s = 1.5;
  double integral_limit_rad_s = 0.5;  ///< largest yaw rate the integral term may ask for

  void validate() const;
};

class HeadingPid {
 public:
  explicit HeadingPid(const HeadingPidGains& gains) : gains_(gains) {}

  /// Yaw rate [rad/s] towards yaw_target from yaw_measured, saturated to max_rate.
  double update(double yaw_target_rad, double yaw_measured_rad, double dt_s);

 private:
  HeadingPidGains gains_;
  double integral_ = 0.0, previous_error_ = 0.0;
  bool first_ = true;
};

}  // namespace voroswarm::vehicle
