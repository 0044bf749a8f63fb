#pragma once
// The hemisphere a drone covers in the mission's hemisphere phase (thesis 5.2.3, 5.3.2): around
// an object's centre, above a minimum elevation, of a radius that may change mid-mission (fig. 5.16), under a density over
// the directions from the centre, with the centroid method and integration resolution of
// coverage::sphere. The drone's heading points at the centre.
#include <limits>
#include <vector>

#include "voroswarm/coverage/sphere/hemisphere_step.hpp"

namespace voroswarm::agent {

/// From t_s on, the hemisphere's radius is radius_m.
struct RadiusChange {
  double t_s = 0.0;        ///< [s]
  double radius_m = 15.0;  ///< [m]
};

struct HemisphereConfig {
  Vec3 centre_W = Vec3::Zero();  ///< the object's centre o, world frame (ENU) [m]
  double radius_m = 15.0;        ///< R at the start [m]
  std::vector<RadiusChange> radius_changes;  ///< in time order
  double min_elevation_rad = 0.0;  ///< the lowest elevation covered, in [0, π/2): 0 the whole upper hemisphere [rad]
  /// How far along the sphere a drone senses: its cell is the part within R ρ of it, ρ < π/2 at
  /// every radius; not with a minimum elevation. ∞: unlimited [m]
  double sensing_range_m = std::numeric_limits<double>::infinity();
  /// φ over directions from o (z up, x east); the unit uniform density by default.
  density::sphere::SphericalDensity density;
  coverage::sphere::CentroidMethod centroid = coverage::sphere::CentroidMethod::exact;
  int subdivisions = 4;  ///< Gaussian integration: 4^s triangles per fan triangle (eqs. 5.9–5.11)

  /// R at t_s [m].
  double radius_at(double t_s) const;
  /// ρ at t_s: the sensing range as an angle, sensing_range_m / R [rad].
  double sensing_angle_at(double t_s) const { return sensing_range_m / radius_at(t_s); }

  /// Throws std::invalid_argument naming the field of the first value out of range.
  void validate() const;
};

}  // namespace voroswarm::agent
