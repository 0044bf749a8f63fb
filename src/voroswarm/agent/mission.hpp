#pragma once
// The phases of a mission, known to every drone in advance (thesis 3.2.1): climb to the common
// altitude, coverage, and landing for the last stretch. Coverage runs only in the middle one.
#include <limits>

namespace voroswarm::agent {

enum class MissionPhase { takeoff, coverage, landing };

struct MissionPlan {
  double coverage_start_s = 0.0;                                   ///< end of the climb [s]
  double landing_start_s = std::numeric_limits<double>::infinity(); ///< start of the descent [s]
  double altitude_m = 10.0;                                         ///< altitude held in coverage, ENU z [m]
  double climb_rate_m_s = 1.0;                                      ///< vertical speed limit [m/s]

  /// A mission of duration_s: with take-off, a climb at climb_rate_m_s to altitude_m and 2 s to
  /// settle before coverage, and the same stretch before the end for the descent; without it,
  /// coverage all along.
  static MissionPlan for_duration(double duration_s, double altitude_m, double climb_rate_m_s, bool takeoff);

  MissionPhase phase_at(double t_s) const;

  /// Throws std::invalid_argument naming the field unless the altitude and climb rate are finite
  /// and positive and coverage starts before landing.
  void validate() const;
};

}  // namespace voroswarm::agent
