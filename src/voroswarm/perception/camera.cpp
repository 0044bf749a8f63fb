#include "voroswarm/perception/camera.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/perception/internal/require.hpp"

namespace voroswarm::perception {

using internal::require;

PinholeCamera PinholeCamera::from_field_of_view(double horizontal_fov_rad, double width_px, double height_px) {
  if (!(horizontal_fov_rad > 0.0 && horizontal_fov_rad < std::numbers::pi))
    throw std::invalid_argument("field_of_view: expected an angle in (0, pi), got " + format_number(horizontal_fov_rad));
  const double f = 0.5 * width_px / std::tan(0.5 * horizontal_fov_rad);
  PinholeCamera camera{f, f, 0.5 * width_px, 0.5 * height_px, width_px, height_px};
  camera.validate();
  return camera;
}

Vec3 PinholeCamera::line_of_sight_C(const Vec2& pixel) const {
  return Vec3((pixel.x() - cx_px) / fx_px, (pixel.y() - cy_px) / fy_px, 1.0).normalized();
}

std::optional<Vec2> PinholeCamera::project(const Vec3& point_C) const {
  if (!(point_C.z() > 0.0)) return std::nullopt;
  const Vec2 pixel(fx_px * point_C.x() / point_C.z() + cx_px, fy_px * point_C.y() / point_C.z() + cy_px);
  if (!(pixel.x() >= 0.0 && pixel.x() <= width_px && pixel.y() >= 0.0 && pixel.y() <= height_px)) return std::nullopt;
  return pixel;
}

double PinholeCamera::half_horizontal_fov_rad() const {
  return std::atan(std::max(cx_px, width_px - cx_px) / fx_px);
}

void PinholeCamera::validate() const {
  require(std::isfinite(fx_px) && fx_px > 0.0, "fx", "a finite number > 0", fx_px);
  require(std::isfinite(fy_px) && fy_px > 0.0, "fy", "a finite number > 0", fy_px);
  require(std::isfinite(width_px) && width_px > 0.0, "width", "a finite number > 0", width_px);
  require(std::isfinite(height_px) && height_px > 0.0, "height", "a finite number > 0", height_px);
  require(cx_px >= 0.0 && cx_px <= width_px, "cx", "a pixel column within the image", cx_px);
  require(cy_px >= 0.0 && cy_px <= height_px, "cy", "a pixel row within the image", cy_px);
}

Eigen::Matrix3d CameraMount::rotation_BC() const {
  // Looking ahead, the optical axes in body coordinates: x_C = −y_B, y_C = −z_B, z_C = x_B.
  Eigen::Matrix3d ahead;
  ahead << 0.0, 0.0, 1.0,  //
      -1.0, 0.0, 0.0,      //
      0.0, -1.0, 0.0;
  // Tilting down is a pitch about y_B by +tilt (it turns x_B towards −z_B).
  return Eigen::AngleAxisd(tilt_down_rad, Vec3::UnitY()).toRotationMatrix() * ahead;
}

void CameraMount::validate() const {
  require(tilt_down_rad >= 0.0 && tilt_down_rad <= 0.5 * std::numbers::pi, "tilt", "an angle in [0, pi/2]", tilt_down_rad);
  if (!offset_B.allFinite()) throw std::invalid_argument("offset: expected finite coordinates");
}

CameraPose camera_pose(const CameraMount& mount, const Vec3& p_WB, const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R_WB = q_WB.normalized().toRotationMatrix();
  return CameraPose{R_WB * mount.rotation_BC(), p_WB + R_WB * mount.offset_B};
}

Bearing bearing_of(const Vec3& b) {
  return Bearing{std::atan2(b.y(), b.x()), std::atan2(b.z(), std::hypot(b.x(), b.y()))};
}

Vec3 direction_of(const Bearing& bearing) {
  const double c = std::cos(bearing.elevation_rad);
  return Vec3(c * std::cos(bearing.azimuth_rad), c * std::sin(bearing.azimuth_rad), std::sin(bearing.elevation_rad));
}

}  // namespace voroswarm::perception
