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
