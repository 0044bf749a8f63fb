#pragma once
// From a detection in the image to a line of sight in the world (thesis 4.1.3–4.1.4): the
// bounding box's centre back-projected through the camera (eq. 4.3) and written as the sensor's
// position with azimuth and elevation (eqs. 4.4–4.5). This is what drones share.
#include <optional>

#include "voroswarm/perception/camera.hpp"

namespace voroswarm::perception {

/// One bounding box as an object detector gives it, in the layout of a YOLO-family detector's
/// output (and of vision_msgs/Detection2D): the box's centre and size in pixels of the image it
/// came from, the detector's score, and the capture time. The simulated detector fills the same
/// message; a real detector's boxes are fed to Agent::see() unchanged.
struct Detection {
  Vec2 centre_px = Vec2::Zero();  ///< (u, v), from the image's top-left corner [px]
  Vec2 size_px = Vec2::Zero();    ///< width, height [px]
  double score = 1.0;             ///< the detector's confidence, in [0, 1]
  double t_s = 0.0;               ///< capture time [s]
};

/// z_i of eq. 4.5: where the sensor was, the line of sight's angles, and when.
struct Observation {
  Vec3 sensor_W = Vec3::Zero();  ///< ᵂp_C [m]
  Bearing bearing;               ///< α, β [rad]
  double t_s = 0.0;              ///< capture time [s]
};

/// The observation of a detection seen by a camera at pose_WC: ᵂb = ᵂR_C ᶜb (eq. 4.3).
Observation observe(const Detection& detection, const PinholeCamera& camera, const CameraPose& pose_WC);

}  // namespace voroswarm::perception
