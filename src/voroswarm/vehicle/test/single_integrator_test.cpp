#include "voroswarm/vehicle/single_integrator.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace voroswarm::vehicle {
namespace {

TEST(SingleIntegrator, FliesTheReferenceExactly) {
  SingleIntegrator v(Vec3(1, 2, 10));
  v.set_velocity_reference(Vec3(0.5, -1.0, 0.0));
  for (int k = 0; k < 100; ++k) v.step(0.01);
  // p(t) = p0 + u t at t = 1 s.
  EXPECT_NEAR(v.state().p_W.x(), 1.5, 1e-12);
  EXPECT_NEAR(v.state().p_W.y(), 1.0, 1e-12);
  EXPECT_EQ(v.state().p_W.z(), 10.0);
}

// A descent of 1 m/s from 1.05 m over 11 steps of 0.1 s: on the ground after the eleventh, at
// z = 0 and still, while the horizontal motion goes on (x = 0.5 · 1.1 m).
TEST(SingleIntegrator, ADescentStopsOnTheGround) {
  SingleIntegrator v(Vec3(0, 0, 1.05));
  v.set_velocity_reference(Vec3(0.5, 0.0, -1.0));
  for (int k = 0; k < 10; ++k) v.step(0.1);
  EXPECT_NEAR(v.state().p_W.z(), 0.05, 1e-12);
  v.step(0.1);
  EXPECT_EQ(v.state().p_W.z(), 0.0);
  EXPECT_EQ(v.state().v_W.z(), 0.0);
  EXPECT_NEAR(v.state().p_W.x(), 0.55, 1e-12);
  v.set_velocity_reference(Vec3(0.0, 0.0, 2.0));  // and climbs off it again
  v.step(0.5);
  EXPECT_NEAR(v.state().p_W.z(), 1.0, 1e-12);
}

TEST(SingleIntegrator, CapsSpeedKeepingDirection) {
  SingleIntegrator v(Vec3::Zero(), 2.0);
  v.set_velocity_reference(Vec3(30, 40, 0));
  EXPECT_NEAR(v.state().v_W.norm(), 2.0, 1e-12);
  EXPECT_NEAR(v.state().v_W.x() / v.state().v_W.y(), 0.75, 1e-12);
  v.set_velocity_reference(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  EXPECT_EQ(v.state().v_W, Vec3::Zero());
  EXPECT_THROW(SingleIntegrator(Vec3::Zero(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace voroswarm::vehicle
