#pragma once
// The observer's metrics on the hemisphere (thesis 5.3.2.3), in the mission's hemisphere phase:
// the drones' true positions seen as directions from the object's centre, their spherical Voronoi
// cells within the upper hemisphere (above the minimum elevation), H (eq. 5.4, chord distance, at the radius of the moment) and
// E_CVT (eqs. 5.13–5.14, Σ R ‖û_i − Ĉ_i‖ with exact centroids under φ). What the drones believe
// plays no part.
#include <optional>
#include <vector>

#include "voroswarm/coverage/sphere/sphere_coverage.hpp"
#include "voroswarm/sim/simulation.hpp"

namespace voroswarm::sim {

struct HemisphereMetrics {
  double H = 0.0;            ///< [φ·m⁴]
  double cvt_error_m = 0.0;  ///< [m]
};

class HemisphereObserver {
 public:
  /// The metrics now, over the drones in the mission; none outside the hemisphere phase.
  std::optional<HemisphereMetrics> sample(const Simulation& sim);

 private:
  geometry::sphere::SphericalPolygon upper_ = geometry::sphere::SphericalPolygon::hemisphere(Vec3::UnitZ());
  std::vector<Vec3> sites_;
  coverage::sphere::SphereCoverage coverage_;
};

}  // namespace voroswarm::sim
