#pragma once
// The phases of a mission, known to every drone in advance (thesis 3.2.1, 5.3.2.1): climb to the
// common altitude, planar coverage, and landing for the last stretch; with a hemisphere, planar
// coverage gives way to coverage of the hemisphere for a stretch in the middle (the planar
// dispersion before it, the planar disengagement after).
#include <limits>

namespace voroswarm::agent {

/// The values are the wire's (voroswarm_msgs/SetPoint.phase).
enum class MissionPhase { takeoff = 0, coverage = 1, landing = 2, hemisphere = 3 };

struct MissionPlan {
  double coverage_start_s = 0.0;                                   ///< end of the climb [s]
  double landing_start_s = std::numeric_limits<double>::infinity(); ///< start of the descent [s]
  double altitude_m = 10.0;                                         ///< altitude held in coverage, ENU z [m]
  double climb_rate_m_s = 1.0;                                      ///< vertical speed limit [m/s]
  /// Coverage of the hemisphere from hemisphere_start_s until hemisphere_end_s, within the
  /// coverage phase; never by default [s].
  double hemisphere_start_s = std::numeric_limits<double>::infinity();
  double hemisphere_end_s = std::numeric_limits<double>::infinity();

  /// A mission of duration_s: with take-off, a climb at climb_rate_m_s to altitude_m and 2 s to
  /// settle before coverage, and the same stretch before the end for the descent; without it,
  /// coverage all along.
  static MissionPlan for_duration(double duration_s, double altitude_m, double climb_rate_m_s, bool takeoff);

  MissionPhase phase_at(double t_s) const;

  /// Throws std::invalid_argument naming the field unless the altitude and climb rate are finite
  /// and positive, coverage starts before landing, and a hemisphere stretch, when there is one,
  /// starts in coverage and ends after it starts.
  void validate() const;
};

}  // namespace voroswarm::agent
