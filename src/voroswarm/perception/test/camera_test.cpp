#include "voroswarm/perception/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "voroswarm/perception/observation.hpp"

namespace voroswarm::perception {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(PinholeCamera, BackProjectsWhatItProjects) {
  const PinholeCamera camera{600.0, 610.0, 620.0, 350.0, 1280.0, 720.0};
  const Vec3 point_C(3.0, -1.5, 12.0);
  const std::optional<Vec2> pixel = camera.project(point_C);
  ASSERT_TRUE(pixel);
  EXPECT_NEAR(pixel->x(), 600.0 * 3.0 / 12.0 + 620.0, 1e-12);
  EXPECT_NEAR(pixel->y(), 610.0 * -1.5 / 12.0 + 350.0, 1e-12);
  EXPECT_NEAR((camera.line_of_sight_C(*pixel) - point_C.normalized()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((camera.line_of_sight_C({620.0, 350.0}) - Vec3::UnitZ()).norm(), 0.0, 0.0);
}

TEST(PinholeCamera, SeesNothingBehindOrOutsideTheImage) {
  const PinholeCamera camera = PinholeCamera::from_field_of_view(kPi / 2, 1280.0, 720.0);
  EXPECT_DOUBLE_EQ(camera.fx_px, 640.0);  // f = (w/2) / tan(45°)
  EXPECT_NEAR(camera.half_horizontal_fov_rad(), kPi / 4, 1e-15);
  EXPECT_FALSE(camera.project(Vec3(0.0, 0.0, -1.0)));
  EXPECT_FALSE(camera.project(Vec3(1.01, 0.0, 1.0)));  // just beyond 45° to the right
  EXPECT_TRUE(camera.project(Vec3(0.99, 0.0, 1.0)));
}

TEST(PinholeCamera, ValidateNamesTheField) {
  PinholeCamera camera;
  camera.cx_px = 2000.0;
  EXPECT_THROW(
      {
        try {
          camera.validate();
        } catch (const std::invalid_argument& e) {
          EXPECT_EQ(std::string(e.what()), "cx: expected a pixel column within the image, got 2000");
          throw;
        }
      },
      std::invalid_argument);
  EXPECT_THROW(PinholeCamera::from_field_of_view(kPi, 640, 480), std::invalid_argument);
}

TEST(CameraMount, OpticalAxisAheadOrDown) {
  CameraMount ahead;
  const Eigen::Matrix3d R = ahead.rotation_BC();
  EXPECT_NEAR((R * Vec3::UnitZ() - Vec3::UnitX()).norm(), 0.0, 1e-15);   // optical axis: forward
  EXPECT_NEAR((R * Vec3::UnitX() + Vec3::UnitY()).norm(), 0.0, 1e-15);   // image right: the body's right (−y)
  EXPECT_NEAR((R * Vec3::UnitY() + Vec3::UnitZ()).norm(), 0.0, 1e-15);   // image down: down
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  const CameraMount down{kPi / 2, Vec3::Zero()};
  EXPECT_NEAR((down.rotation_BC() * Vec3::UnitZ() + Vec3::UnitZ()).norm(), 0.0, 1e-15);
  const CameraMount tilted{kPi / 6, Vec3::Zero()};
  EXPECT_NEAR((tilted.rotation_BC() * Vec3::UnitZ() - Vec3(std::cos(kPi / 6), 0.0, -0.5)).norm(), 0.0, 1e-15);
}

TEST(Bearing, AnglesOfKnownDirections) {
  const Bearing b = bearing_of(Vec3(1.0, 1.0, std::sqrt(2.0)));
  EXPECT_NEAR(b.azimuth_rad, kPi / 4, 1e-15);
  EXPECT_NEAR(b.elevation_rad, kPi / 4, 1e-15);
  EXPECT_NEAR(bearing_of(Vec3(0.0, 0.0, -3.0)).elevation_rad, -kPi / 2, 0.0);
  const Vec3 d = Vec3(-0.3, -0.8, -0.2).normalized();
  EXPECT_NEAR((direction_of(bearing_of(d)) - d).norm(), 0.0, 1e-15);
}

// A target imaged by a yawed, tilted, offset camera and observed back from its pixel: the
// bearing is that of the target seen from the sensor, computed without the camera.
TEST(Observe, BearingOfTheTargetFromItsPixel) {
  const PinholeCamera camera = PinholeCamera::from_field_of_view(1.6, 1280.0, 720.0);
  const CameraMount mount{0.4, Vec3(0.1, 0.0, -0.05)};
  const Vec3 p_WB(10.0, -4.0, 15.0), target_W(40.0, 20.0, 0.0);
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(0.7, Vec3::UnitZ()) * Eigen::AngleAxisd(0.05, Vec3::UnitX()));
  const CameraPose pose = camera_pose(mount, p_WB, q_WB);
  EXPECT_NEAR((pose.p_WC - (p_WB + q_WB * mount.offset_B)).norm(), 0.0, 1e-14);
  const std::optional<Vec2> pixel = camera.project(pose.R_WC.transpose() * (target_W - pose.p_WC));
  ASSERT_TRUE(pixel);
  const Observation z = observe(Detection{*pixel, Vec2(20.0, 10.0), 0.9, 3.5}, camera, pose);
  const Bearing truth = bearing_of(target_W - pose.p_WC);
  EXPECT_NEAR(z.bearing.azimuth_rad, truth.azimuth_rad, 1e-13);
  EXPECT_NEAR(z.bearing.elevation_rad, truth.elevation_rad, 1e-13);
  EXPECT_EQ(z.t_s, 3.5);
  EXPECT_EQ(z.sensor_W, pose.p_WC);
}

}  // namespace
}  // namespace voroswarm::perception
