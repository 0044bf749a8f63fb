#pragma once
// The hemisphere study of thesis 5.3.3 (figs. 5.12–5.13, the 5.3.3.3 comparison): teams of
// several sizes started at seeded random points of the upper hemisphere of radius R, moved by
// Lloyd on the sphere (intrinsic cells, exact or subdivided centroids) and, side by side, by the
// planar-projection baseline (equirectangular map around a reference parallel); every iteration
// measured intrinsically: H (eq. 5.4) and E_CVT (eqs. 5.13–5.14) on the true spherical cells.
#include <cstdint>
#include <map>
#include <utility>
#include <ostream>
#include <string>
#include <vector>

#include "voroswarm/batch/statistics.hpp"
#include "voroswarm/density/sphere/spherical_density.hpp"
#include "voroswarm/report/replay.hpp"

namespace voroswarm::batch {

struct HemisphereStudy {
  std::vector<int> drones = {6, 9, 12};
  int seeds = 10;
  int iterations = 60;
  double radius_m = 15.0;                 ///< R
  density::sphere::SphericalDensity density;  ///< over the unit sphere
  int subdivisions = 4;                   ///< for Gaussians (eqs. 5.9–5.11)
  double reference_lat_rad = 0.5;         ///< φ₀ of the projection (λ₀ = 0)

  /// Throws std::invalid_argument naming the field of the first value out of range.
  void validate() const;
};

struct HemisphereSample {
  std::string method;  ///< "intrinsic" or "projection"
  int drones = 0, seed = 0, iteration = 0;
  double H = 0.0;          ///< [φ·m⁴]
  double cvt_error_m = 0.0;
};

/// Every (method, drones, seed, iteration) sample, iteration 0 being the start.
std::vector<HemisphereSample> run_hemisphere_study(const HemisphereStudy& study);

/// The runs of one seed for the replay viewer: for each team size the intrinsic method and the
/// projection, a frame per iteration with the sites and their true spherical cells on the
/// hemisphere of radius R, and H and E_CVT.
std::vector<report::ReplayRun> hemisphere_replays(const HemisphereStudy& study, int seed = 1);

/// Over the seeds, at one iteration of one method and team size.
struct HemisphereStats {
  MeanSpread H;            ///< [φ·m⁴]
  MeanSpread cvt_error_m;  ///< [m]
};

/// For each (method, team size), the statistics at each iteration.
std::map<std::pair<std::string, int>, std::vector<HemisphereStats>> hemisphere_summary(const std::vector<HemisphereSample>& samples);

/// method,drones,seed,iteration,H,cvt_error rows.
void write_hemisphere_csv(std::ostream& out, const std::vector<HemisphereSample>& samples);

/// H and E_CVT against the iteration, mean ± std over seeds, one line per method and team size.
std::string hemisphere_svg(const std::vector<HemisphereSample>& samples, const std::string& title);

}  // namespace voroswarm::batch
