#pragma once
// The onboard camera (thesis 4.1.3, "LoS observation model"): pinhole intrinsics, where it sits
// on the body, and the line of sight of an image point in the camera, body and world frames.
// Frames: the camera's optical frame C has x right, y down, z forward along the optical axis;
// the body frame B is FLU (x forward, y left, z up); the world frame W is ENU.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::perception {

/// Pinhole intrinsics: a point (x, y, z) of C with z > 0 images at (fx x/z + cx, fy y/z + cy),
/// pixels counted from the top-left corner of an image width × height.
struct PinholeCamera {
  double fx_px = 640.0, fy_px = 640.0;  ///< focal lengths [px]
  double cx_px = 640.0, cy_px = 360.0;  ///< principal point [px]
  double width_px = 1280.0, height_px = 720.0;  ///< image size [px]

  /// A camera of the given horizontal field of view [rad] on an image width × height, square
  /// pixels and the principal point at the image centre.
  static PinholeCamera from_field_of_view(double horizontal_fov_rad, double width_px, double height_px);

  /// The unit line of sight ᶜb through pixel (u, v).
  Vec3 line_of_sight_C(const Vec2& pixel) const;
  /// Where a point of C images, or nothing when it is behind the camera or outside the image.
  std::optional<Vec2> project(const Vec3& point_C) const;
  /// Half the horizontal field of view [rad].
  double half_horizontal_fov_rad() const;

  /// Throws std::invalid_argument naming the field unless every value is finite, the focal
  /// lengths and the image size positive, and the principal point inside the image.
  void validate() const;
};

/// The camera's pose on the body: its optical axis along the body's x axis turned down by
/// `tilt_down_rad` (0: looking ahead, π/2: looking straight down), at `offset_B` from the body's
/// origin.
struct CameraMount {
  double tilt_down_rad = 0.0;      ///< [rad], in [0, π/2]
  Vec3 offset_B = Vec3::Zero();    ///< [m]

  /// ᴮR_C, the camera-to-body rotation.
  Eigen::Matrix3d rotation_BC() const;
  /// Throws std::invalid_argument naming the field unless the tilt is in [0, π/2] and the offset finite.
  void validate() const;
};

/// The camera's pose in the world, ᵂT_C = ᵂT_B ᴮT_C, for a body at p_WB with attitude q_WB.
struct CameraPose {
  Eigen::Matrix3d R_WC = Eigen::Matrix3d::Identity();
  Vec3 p_WC = Vec3::Zero();  ///< the sensor position ᵂp_C [m]
};
CameraPose camera_pose(const CameraMount& mount, const Vec3& p_WB, const Eigen::Quaterniond& q_WB);

/// A line of sight as angles in the world frame (eq. 4.4): azimuth α = atan2(b_y, b_x) about z
/// from x, elevation β = atan2(b_z, √(b_x² + b_y²)) above the horizontal [rad].
struct Bearing {
  double azimuth_rad = 0.0;    ///< in [−π, π]
  double elevation_rad = 0.0;  ///< in [−π/2, π/2]
};
Bearing bearing_of(const Vec3& direction_W);
/// The unit vector of a bearing (the inverse of bearing_of for unit vectors).
Vec3 direction_of(const Bearing& bearing);

}  // namespace voroswarm::perception
