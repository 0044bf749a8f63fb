#pragma once
// Runs as the replay viewer shows them (docs/viewer.md): frames of drone positions and cells over
// the density, on the plane or on the hemisphere, with the metric curves; written as one
// self-contained HTML page that embeds the viewer (viewer/, three.js and uPlot) and the data.
#include <optional>
#include <string>
#include <vector>

#include "voroswarm/density/density.hpp"
#include "voroswarm/density/sphere/spherical_density.hpp"
#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::report {

/// A metric against the frames' clock; NaN values are gaps.
struct ReplaySeries {
  std::string label;  ///< the chart's title, with the unit: "H [φ·m⁴]"
  std::vector<double> values;
};

struct ReplayRun {
  enum class Surface { plane, hemisphere };
  std::string name;
  Surface surface = Surface::plane;
  std::string time_label = "t [s]";  ///< what the frames' clock counts
  /// Plane: the domain Q's outline counter-clockwise, the obstacles (centre, radius) and the
  /// altitude the drones are drawn at [m].
  std::vector<Vec2> domain_W;
  std::vector<std::pair<Vec2, double>> obstacles_W;
  double altitude_m = 0.0;
  /// Plane: each drone drawn at its own altitude (positions' z) instead of altitude_m, and, for a
  /// mission with a hemisphere phase, the hemisphere's centre and per frame its radius (NaN
  /// outside the phase) [m].
  bool own_altitude = false;
  std::optional<Vec3> hemisphere_centre_W;
  std::vector<double> hemisphere_radius_m;
  /// Hemisphere: the radius R and the lowest elevation covered [m, rad].
  double radius_m = 1.0, min_elevation_rad = 0.0;

  std::vector<double> t;  ///< the frames' times, increasing
  /// Per frame, per drone: on the plane (x, y, ·), on the hemisphere (x, y, z) [m]; NaN: not in
  /// the world at that frame. Every frame holds every drone.
  std::vector<std::vector<Vec3>> positions_W;
  std::size_t drones() const { return positions_W.empty() ? 0 : positions_W.front().size(); }
  /// Per frame, per drone: its cell's outline (plane: z ignored), empty for none; may be empty
  /// altogether (no cells drawn).
  std::vector<std::vector<std::vector<Vec3>>> cells_W;
  /// The densities the frames show and each frame's index into them: plane_densities on the
  /// plane, sphere_densities (over the unit sphere) on the hemisphere.
  std::vector<density::Density> plane_densities;
  std::vector<density::sphere::SphericalDensity> sphere_densities;
  std::vector<std::size_t> density_of_frame;
  /// With perception, per frame (or empty): the true target (NaN: none present) and each
  /// drone's estimate of it as (x, y, its spread s) [m], NaN without one.
  std::vector<Vec2> target_W;
  std::vector<std::vector<Vec3>> estimates_W;

  std::vector<double> metrics_t;  ///< the metric samples' clock, the frames' units
  std::vector<ReplaySeries> metrics;

  /// Throws std::invalid_argument naming the first field whose size or value does not fit.
  void validate() const;
};

/// The page: the viewer with the runs (a menu picks one when there are several) under `title`.
/// Throws as require_replay_viewer() does, and std::invalid_argument for no run or a run that
/// does not validate.
std::string replay_html(const std::vector<ReplayRun>& runs, const std::string& title);

/// Throws std::runtime_error saying how to get one when this build has no viewer bundle (the
/// viewer's npm packages were not installed when it was built).
void require_replay_viewer();

}  // namespace voroswarm::report
