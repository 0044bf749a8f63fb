#pragma once
// The simulated object detector (scenario::DetectorConfig): from the true pose of a drone's
// camera and the true positions of the detectable targets, the boxes a YOLO-family detector
// would report in one image, with pixel noise, misses, and now and then a false box. It stands
// in for the onboard network; the agent takes its boxes exactly as it would a real detector's.
#include <span>
#include <vector>

#include "voroswarm/perception/observation.hpp"
#include "voroswarm/scenario/scenario.hpp"
#include "voroswarm/sim/random.hpp"
#include "voroswarm/vehicle/vehicle.hpp"

namespace voroswarm::sim {

class Detector {
 public:
  explicit Detector(const scenario::PerceptionSetup& setup);

  /// The boxes of the image taken at t_s by the drone in state `truth`, with targets_W the points
  /// to detect (replaces `boxes`). Draws from `rng` only.
  void detect(const vehicle::VehicleState& truth, std::span<const Vec3> targets_W, double t_s, RandomStream& rng,
              std::vector<perception::Detection>& boxes) const;

  /// The chance of detecting a point at range_m imaged at `off_axis` (0: the image centre, 1: a corner).
  double probability(double range_m, double off_axis) const;

 private:
  scenario::DetectorConfig config_;
  perception::PinholeCamera camera_;
  perception::CameraMount mount_;
};

}  // namespace voroswarm::sim
