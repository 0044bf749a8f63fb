// Perception in the loop (thesis 4.1.3–4.1.4): the simulated detector against its stated model,
// the heading that keeps the target in view, and the closed loop against a team whose operator
// knows where the target is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "voroswarm/scenario/yaml_reader.hpp"
#include "voroswarm/sim/detector.hpp"
#include "voroswarm/sim/run.hpp"
#include "voroswarm/sim/simulation.hpp"
#include "voroswarm/vehicle/single_integrator.hpp"

namespace voroswarm::sim {
namespace {

constexpr double kPi = std::numbers::pi;

scenario::Scenario moving_vehicle(std::vector<std::string> sets = {}) {
  const std::string path = VOROSWARM_SOURCE_DIR "/examples/perception/moving_vehicle.yaml";
  return scenario::parse_scenario(scenario::slurp(path), path, sets);
}

// A drone at 15 m looking east along its body x at a target on the ground east of it.
struct Geometry {
  vehicle::VehicleState drone;
  Vec3 target_W;
};
Geometry looking_east(double range_m, double yaw_rad = 0.0) {
  Geometry g;
  g.drone.p_W = Vec3(0.0, 0.0, 15.0);
  g.drone.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()));
  g.target_W = Vec3(range_m, 0.0, 0.0);
  return g;
}

// The pixel of the target by the pinhole formula, independently of the camera code: the camera
// looks east tilted down by `tilt`, so the target at depression δ below the horizon images
// fy tan(δ − tilt) below the centre.
Vec2 expected_pixel(const scenario::PerceptionSetup& p, const Geometry& g) {
  const double f = 0.5 * p.width_px / std::tan(0.5 * p.fov_rad);
  const double depression = std::atan2(g.drone.p_W.z() - g.target_W.z(), g.target_W.x() - g.drone.p_W.x());
  return Vec2(0.5 * p.width_px, 0.5 * p.height_px + f * std::tan(depression - p.tilt_rad));
}

TEST(Detector, DetectsAtTheStatedRateWithTheStatedPixelNoise) {
  scenario::PerceptionSetup setup;
  setup.detector.false_rate = 0.0;
  const Detector detector(setup);
  const Geometry g = looking_east(120.0);
  const Vec2 pixel = expected_pixel(setup, g);
  const double range = std::hypot(120.0, 15.0);
  const double off_axis = (pixel - Vec2(640.0, 360.0)).norm() / std::hypot(640.0, 360.0);
  const double p = 0.95 / (1.0 + std::pow(range / 150.0, 2)) * (1.0 - 0.5 * off_axis);
  RandomStream rng(11, RandomPurpose::detection, 0);
  std::vector<perception::Detection> boxes;
  const int images = 20000;
  int seen = 0;
  double sum_u = 0.0, sum_u2 = 0.0, sum_v = 0.0;
  for (int k = 0; k < images; ++k) {
    detector.detect(g.drone, std::span(&g.target_W, 1), 0.0, rng, boxes);
    ASSERT_LE(boxes.size(), 1u);
    if (boxes.empty()) continue;
    ++seen;
    const Vec2 d = boxes[0].centre_px - pixel;
    sum_u += d.x(), sum_u2 += d.x() * d.x(), sum_v += d.y();
    EXPECT_NEAR(boxes[0].size_px.x(), 640.0 / std::tan(0.5 * setup.fov_rad) * 4.0 / range, 1e-9);
  }
  const double rate = static_cast<double>(seen) / images;
  EXPECT_NEAR(rate, p, 4.0 * std::sqrt(p * (1 - p) / images));
  EXPECT_NEAR(sum_u / seen, 0.0, 0.1);
  EXPECT_NEAR(sum_v / seen, 0.0, 0.1);
  EXPECT_NEAR(std::sqrt(sum_u2 / seen), 2.0, 0.05);
}

TEST(Detector, SeesNothingBehindBeyondRangeOrOutOfView) {
  scenario::PerceptionSetup setup;
  setup.detector.false_rate = 0.0;
  setup.detector.probability = 1.0;
  setup.detector.half_range_m = 1e9;
  setup.detector.edge_factor = 1.0;
  const Detector detector(setup);
  RandomStream rng(3, RandomPurpose::detection, 0);
  std::vector<perception::Detection> boxes;
  auto count = [&](const Geometry& g) {
    int n = 0;
    for (int k = 0; k < 200; ++k) detector.detect(g.drone, std::span(&g.target_W, 1), 0.0, rng, boxes), n += static_cast<int>(boxes.size());
    return n;
  };
  EXPECT_EQ(count(looking_east(100.0)), 200 * 1);
  EXPECT_EQ(count(looking_east(100.0, kPi)), 0);         // facing away
  EXPECT_EQ(count(looking_east(100.0, kPi / 2)), 0);     // 90° off a 90° field of view
  EXPECT_EQ(count(looking_east(500.0)), 0);              // beyond max_range 400 m
  EXPECT_EQ(count(looking_east(5.0)), 0);                // below the image: 71° down, the camera 20° + 25°
  setup.detector.false_rate = 1.0;
  const Detector noisy(setup);
  const Geometry away = looking_east(100.0, kPi);
  noisy.detect(away.drone, std::span(&away.target_W, 1), 0.0, rng, boxes);
  ASSERT_EQ(boxes.size(), 1u);  // a false box, somewhere in the image
  EXPECT_TRUE(boxes[0].centre_px.x() >= 0 && boxes[0].centre_px.x() <= 1280 && boxes[0].centre_px.y() >= 0 && boxes[0].centre_px.y() <= 720);
}

TEST(SingleIntegrator, TurnsToItsHeadingReferenceAtThePidsRate) {
  vehicle::SingleIntegrator v(Vec3(0.0, 0.0, 10.0), 5.0, vehicle::HeadingPidGains{});
  EXPECT_EQ(v.state().q_WB.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  v.set_heading_reference(-2.5);  // 143° clockwise, the short way round
  double yaw = 0.0;
  for (int k = 0; k < 100; ++k) {  // 1 s at the rate limit of 1.5 rad/s
    v.step(0.01);
    const Vec3 x = v.state().q_WB * Vec3::UnitX();
    yaw = std::atan2(x.y(), x.x());
  }
  EXPECT_NEAR(yaw, -1.5, 0.02);
  for (int k = 0; k < 1000; ++k) v.step(0.01);
  const Vec3 x = v.state().q_WB * Vec3::UnitX();
  EXPECT_NEAR(std::atan2(x.y(), x.x()), -2.5, 1e-6);
}

// Every drone's estimate stays near the vehicle driving at 2 m/s, and the team covers about as
// well as one whose operator sends the vehicle's true density.
TEST(Perception, TheTeamsEstimateFollowsAMovingVehicleAndCoversLikeAnOracle) {
  const scenario::Scenario perceiving = moving_vehicle({"duration=90"});
  scenario::Scenario oracle = perceiving;
  oracle.perception.enabled = false;  // the ground station now sends the vehicle's true density
  const RunResult seen = run_scenario(perceiving), told = run_scenario(oracle);
  EXPECT_GT(seen.perception.estimated_fraction, 0.99);
  EXPECT_LT(seen.perception.median_error_m, 1.5);
  EXPECT_LT(seen.perception.p95_error_m, 3.0);
  EXPECT_GT(seen.perception.sightings, 6u * 900u / 2u);  // each drone sees it at most of its ticks
  // Coverage after the switch at 60 s, once the team has moved (70–90 s).
  auto late_mean = [](const RunResult& r, auto field) {
    double sum = 0.0;
    int n = 0;
    for (const MetricsSample& m : r.metrics)
      if (m.t_s >= 70.0) sum += field(m), ++n;
    return sum / n;
  };
  const double H_seen = late_mean(seen, [](const MetricsSample& m) { return m.H; });
  const double H_told = late_mean(told, [](const MetricsSample& m) { return m.H; });
  EXPECT_NEAR(H_seen / H_told, 1.0, 0.1);
  const double lag_seen = late_mean(seen, [](const MetricsSample& m) { return *m.lag_m; });
  const double lag_told = late_mean(told, [](const MetricsSample& m) { return *m.lag_m; });
  EXPECT_NEAR(lag_seen, lag_told, 2.0);
}

TEST(Perception, ManyFalseBoxesDoNotDragTheEstimate) {
  // A false box in every other image of every drone; the first seconds pass in search.
  const RunResult r = run_scenario(moving_vehicle({"duration=40", "perception.detector.false_rate=0.5", "perception.from=0"}));
  EXPECT_GT(r.perception.estimated_fraction, 0.9);
  EXPECT_LT(r.perception.p95_error_m, 3.5);
}

// The operator never knows the vehicle: until the estimates count (never, here), every Gaussian
// of each drone's density is one of the operator's two points.
TEST(Perception, TheDetectableTargetReachesTheDronesOnlyThroughTheirCameras) {
  Simulation sim(moving_vehicle({"duration=70", "perception.from=1000"}));
  while (!sim.finished()) {
    sim.step();
    for (std::size_t i = 0; i < sim.size(); ++i)
      for (const density::Gaussian& g : sim.agent(i).covered_density().gaussians)
        ASSERT_TRUE(g.mean_W() == Vec2(60.0, 70.0) || g.mean_W() == Vec2(140.0, 130.0)) << "drone " << i << " at " << sim.time_s();
  }
  for (std::size_t i = 0; i < sim.size(); ++i) EXPECT_TRUE(sim.agent(i).tracker().estimate().has_value());
}

}  // namespace
}  // namespace voroswarm::sim
