#include "voroswarm/density/targets.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace voroswarm::density {
namespace {

constexpr double kPi = std::numbers::pi;

MovingTarget on(TargetPath path) {
  MovingTarget t;
  t.path = std::move(path);
  t.covariance_m2 = 25.0 * Eigen::Matrix2d::Identity();
  return t;
}

// A target on a circle at constant speed: the closed form c + R (cos(φ₀ + v τ / R), sin(…)),
// τ counted from its appearance.
TEST(Targets, ACircleAtConstantSpeedFollowsTheClosedForm) {
  TargetPath p;
  p.kind = TargetPath::Kind::circle;
  p.center_W = {100, 80};
  p.radius_m = 40;
  p.speed_m_s = 5;
  p.phase_rad = 0.3;
  MovingTarget t = on(p);
  t.appear_s = 10;
  for (const double time : {10.0, 11.5, 27.0, 60.0, 200.0}) {
    const double angle = 0.3 + 5.0 * (time - 10.0) / 40.0;
    EXPECT_NEAR((t.mean_W(time) - Vec2(100 + 40 * std::cos(angle), 80 + 40 * std::sin(angle))).norm(), 0.0, 1e-9) << time;
  }
  // Speed along it: the chord over a short step over the step.
  EXPECT_NEAR((t.mean_W(30.001) - t.mean_W(30.0)).norm() / 0.001, 5.0, 1e-6);
}

TEST(Targets, ALineGoesBackAndForthAndWaypointsStopOrLoop) {
  TargetPath line;
  line.kind = TargetPath::Kind::line;
  line.points = {{0, 0}, {30, 40}};  // 50 m long
  line.speed_m_s = 10;
  EXPECT_NEAR((line.position(2.5, 0) - Vec2(15, 20)).norm(), 0.0, 1e-12);  // halfway out
  EXPECT_NEAR((line.position(5.0, 0) - Vec2(30, 40)).norm(), 0.0, 1e-12);  // the far end
  EXPECT_NEAR((line.position(7.5, 0) - Vec2(15, 20)).norm(), 0.0, 1e-12);  // halfway back
  EXPECT_NEAR((line.position(10.0, 0) - Vec2(0, 0)).norm(), 0.0, 1e-12);

  TargetPath w;
  w.kind = TargetPath::Kind::waypoints;
  w.points = {{0, 0}, {10, 0}, {10, 10}};
  w.speed_m_s = 2;
  EXPECT_NEAR((w.position(7.5, 0) - Vec2(10, 5)).norm(), 0.0, 1e-12);   // 15 m along
  EXPECT_NEAR((w.position(100, 0) - Vec2(10, 10)).norm(), 0.0, 1e-12);  // stopped at the end
  w.loop = true;  // 20 m + 10√2 m back to the start
  const double round = 20.0 + 10.0 * std::sqrt(2.0);
  EXPECT_NEAR((w.position((20.0 + 5.0 * std::sqrt(2.0)) / 2.0, 0) - Vec2(5, 5)).norm(), 0.0, 1e-9);  // halfway home
  EXPECT_NEAR((w.position(round / 2.0 + 7.5, 0) - Vec2(10, 5)).norm(), 0.0, 1e-9);                  // round two
}

TEST(Targets, LissajousJumpsAndPresence) {
  TargetPath l;
  l.kind = TargetPath::Kind::lissajous;
  l.center_W = {50, 50};
  l.amplitude_m = {20, 10};
  l.frequency_hz = {0.1, 0.2};
  l.phase_rad = kPi / 2;
  EXPECT_NEAR((l.position(0, 0) - Vec2(70, 50)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((l.position(1.25, 0) - Vec2(50 + 20 * std::sin(2 * kPi * 0.125 + kPi / 2), 50 + 10 * std::sin(2 * kPi * 0.25))).norm(),
              0.0, 1e-12);

  TargetPath f;
  f.points = {{10, 10}};
  f.jumps = {{30, {150, 20}}, {60, {40, 170}}};
  MovingTarget t = on(f);
  t.appear_s = 5;
  t.disappear_s = 90;
  EXPECT_EQ(t.mean_W(29.999), Vec2(10, 10));
  EXPECT_EQ(t.mean_W(30.0), Vec2(150, 20));  // jumps are at absolute times
  EXPECT_EQ(t.mean_W(75.0), Vec2(40, 170));
  EXPECT_FALSE(t.present(4.9));
  EXPECT_TRUE(t.present(5.0));
  EXPECT_FALSE(t.present(90.0));
}

// φ(·, t) is the fixed part and the targets present then; with none present, w₀ alone (never
// NaN, zero included).
TEST(Targets, TheDensityAtAnInstantIsTheMixtureOfWhatIsPresent) {
  TimeVaryingDensity d;
  d.fixed = Density{0.25, {Gaussian::isotropic({0, 0}, 10, 2)}};
  TargetPath f;
  f.points = {{40, 0}};
  MovingTarget a = on(f);
  a.weight = 3;
  a.disappear_s = 10;
  MovingTarget b = on(f);
  b.path.points = {{0, 40}};
  b.appear_s = 5;
  d.targets = {a, b};
  const Vec2 q(20, 15);
  auto g = [&](const Vec2& mean, double w) { return w * std::exp(-0.5 * (q - mean).squaredNorm() / 25.0); };
  const double fixed = 0.25 + 2.0 * std::exp(-0.5 * q.squaredNorm() / 100.0);
  EXPECT_NEAR(d.at(0)(q), fixed + g({40, 0}, 3), 1e-15);
  EXPECT_NEAR(d.at(7)(q), fixed + g({40, 0}, 3) + g({0, 40}, 1), 1e-15);
  EXPECT_NEAR(d.at(12)(q), fixed + g({0, 40}, 1), 1e-15);
  EXPECT_EQ(d.at(7).gaussians.size(), 3u);
  EXPECT_EQ(*d.target_centroid_W(7), Vec2(30, 10));  // (3·(40, 0) + (0, 40)) / 4

  TimeVaryingDensity empty;
  empty.fixed = Density{0.0, {}};
  empty.targets = {b};
  EXPECT_EQ(empty.at(1)(q), 0.0);
  EXPECT_FALSE(empty.target_centroid_W(1).has_value());
}

// Weight and spread on schedules: linear between knots, held outside them.
TEST(Targets, WeightAndSpreadFollowTheirSchedules) {
  TargetPath f;
  f.points = {{0, 0}};
  MovingTarget t = on(f);
  t.weight_schedule.knots = {{10, 1.0}, {30, 0.2}};
  t.sigma_schedule.knots = {{0, 5.0}, {40, 25.0}};
  EXPECT_EQ(t.weight_at(0), 1.0);
  EXPECT_NEAR(t.weight_at(20), 0.6, 1e-15);
  EXPECT_EQ(t.weight_at(99), 0.2);
  EXPECT_NEAR(t.covariance_at(10)(0, 0), 100.0, 1e-12);  // σ = 10
  EXPECT_EQ(t.covariance_at(10)(0, 1), 0.0);
  TimeVaryingDensity d{Density{0.0, {}}, {t}};
  const Vec2 q(3, 4);
  EXPECT_NEAR(d.at(20)(q), 0.6 * std::exp(-0.5 * 25.0 / 225.0), 1e-15);  // σ = 15 at t = 20
}

}  // namespace
}  // namespace voroswarm::density
