#include "voroswarm/perception/observation.hpp"

namespace voroswarm::perception {

Observation observe(const Detection& detection, const PinholeCamera& camera, const CameraPose& pose_WC) {
  const Vec3 b_W = pose_WC.R_WC * camera.line_of_sight_C(detection.centre_px);
  return Observation{pose_WC.p_WC, bearing_of(b_W), detection.t_s};
}

}  // namespace voroswarm::perception
