#include "voroswarm/agent/mission.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::agent {

MissionPlan MissionPlan::for_duration(double duration_s, double altitude_m, double climb_rate_m_s, bool takeoff) {
  MissionPlan plan;
  plan.altitude_m = altitude_m;
  plan.climb_rate_m_s = climb_rate_m_s;
  const double transit_s = takeoff ? altitude_m / climb_rate_m_s + 2.0 : 0.0;
  plan.coverage_start_s = transit_s;
  plan.landing_start_s = takeoff ? duration_s - transit_s : std::numeric_limits<double>::infinity();
  return plan;
}

MissionPhase MissionPlan::phase_at(double t_s) const {
  if (t_s < coverage_start_s) return MissionPhase::takeoff;
  if (t_s >= landing_start_s) return MissionPhase::landing;
  return t_s >= hemisphere_start_s && t_s < hemisphere_end_s ? MissionPhase::hemisphere : MissionPhase::coverage;
}

void MissionPlan::validate() const {
  if (!(std::isfinite(altitude_m) && altitude_m > 0.0))
    throw std::invalid_argument("altitude: expected a finite number > 0, got " + format_number(altitude_m));
  if (!(climb_rate_m_s > 0.0))
    throw std::invalid_argument("climb_rate: expected a number > 0, got " + format_number(climb_rate_m_s));
  if (!(coverage_start_s >= 0.0 && landing_start_s > coverage_start_s))
    throw std::invalid_argument("coverage starts at " + format_number(coverage_start_s) + " s and landing at " +
                                format_number(landing_start_s) + " s: no time is left for coverage");
  if (hemisphere_start_s == std::numeric_limits<double>::infinity()) return;  // no hemisphere phase
  if (!(hemisphere_start_s >= coverage_start_s && hemisphere_start_s < landing_start_s))
    throw std::invalid_argument("hemisphere_start: expected a time in coverage, from " + format_number(coverage_start_s) + " s to " +
                                format_number(landing_start_s) + " s, got " + format_number(hemisphere_start_s));
  if (!(hemisphere_end_s > hemisphere_start_s))
    throw std::invalid_argument("hemisphere_end: expected a time after hemisphere_start = " + format_number(hemisphere_start_s) +
                                " s, got " + format_number(hemisphere_end_s));
}

}  // namespace voroswarm::agent
