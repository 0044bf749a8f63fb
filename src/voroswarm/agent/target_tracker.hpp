#pragma once
// Perception in the loop, onboard (thesis 4.1.3–4.1.4): the drone's own sightings and those its
// neighbours broadcast are triangulated into an estimate of the target, and the estimate shapes
// the density it covers (eqs. 4.7–4.8) on top of the density its operator gives. The tracker
// sees only detections in its own images, its own pose estimate and what beacons carried.
#include <optional>
#include <span>
#include <vector>

#include "voroswarm/agent/inbox.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"
#include "voroswarm/perception/camera.hpp"
#include "voroswarm/perception/target_density.hpp"
#include "voroswarm/perception/triangulation.hpp"

namespace voroswarm::agent {

struct PerceptionConfig {
  bool enabled = false;
  perception::PinholeCamera camera;
  perception::CameraMount mount;
  perception::TriangulationConfig triangulation;
  perception::EstimateDensityConfig density;
  double min_score = 0.5;  ///< detections scoring less are ignored
  /// From this time on the estimate shapes the density; before it, the operator's alone [s].
  double from_s = 0.0;
  /// With an estimate fresher than density.fade_time, only a box within this angle of its
  /// predicted line of sight is taken, the nearest; without one, the box of the highest score, so
  /// that an estimate gone wrong is given up within a fade time [rad].
  double gate_rad = 0.2;
  /// The target is on the ground: an estimate farther above or below it than this, or outside the
  /// domain, is not believed [m].
  double height_tolerance_m = 10.0;

  /// Throws std::invalid_argument naming the field of the first value out of range.
  void validate() const;
};

class TargetTracker {
 public:
  /// The boxes of one image, taken at pose_WC (from the drone's own pose estimate): at most one
  /// becomes the drone's sighting.
  void see(const PerceptionConfig& config, std::span<const perception::Detection> detections, const perception::CameraPose& pose_WC);

  /// Triangulates the own sighting and the neighbours' fresh ones at now_s; an estimate on which
  /// at least two views and a majority of them agree (its inliers), on the ground in the domain,
  /// replaces the last.
  void update(const PerceptionConfig& config, const geometry::ConvexPolygon& domain, std::span<const SharedSighting> heard, double now_s);

  /// Builds the density to cover at now_s, `operator_density` plus the estimate's Gaussian (faded
  /// by its age), and says whether there is one: not before config.from_s nor without an estimate.
  bool cover(const PerceptionConfig& config, const density::Density& operator_density, double now_s);
  /// The density the last cover() that returned true built.
  const density::Density& covered() const { return density_; }

  /// The drone's latest sighting, if any.
  const std::optional<perception::Observation>& sighting() const { return sighting_; }
  /// The last triangulation and the estimate in use (the last with an estimate).
  const perception::Triangulation& last_triangulation() const { return last_; }
  const std::optional<perception::TargetEstimate>& estimate() const { return estimate_; }
  /// The 3-D point of the estimate in use [m].
  const Vec3& estimate_W() const { return estimate_W_; }

 private:
  std::optional<perception::Observation> sighting_;
  perception::Triangulator triangulator_;
  std::vector<perception::Observation> views_;
  perception::Triangulation last_;
  std::optional<perception::TargetEstimate> estimate_;
  Vec3 estimate_W_ = Vec3::Zero();
  density::Density density_;
};

}  // namespace voroswarm::agent
