// Perception onboard, driven by hand as a real detector and radio would drive it: boxes in, beacons
// between drones, the estimate and the density it gives out.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "voroswarm/agent/agent.hpp"

namespace voroswarm::agent {
namespace {

AgentConfig perceiving_mission() {
  AgentConfig c;
  c.domain = geometry::ConvexPolygon::rectangle(0, 0, 200, 200);
  c.mission = MissionPlan::for_duration(100.0, 15.0, 1.0, false);
  c.perception.enabled = true;
  c.perception.camera = perception::PinholeCamera::from_field_of_view(1.5, 1280, 720);
  c.perception.mount.tilt_down_rad = 0.3;
  c.perception.density.sigma_min_m = 12.0;
  return c;
}

struct Drone {
  Agent agent;
  Vec3 p_W;
  Eigen::Quaterniond q_WB;
};

// Three drones at 15 m around the target, each with its nose on it.
std::vector<Drone> team_around(const Vec3& target_W) {
  std::vector<Drone> team;
  const Vec2 at[3] = {{60, 50}, {150, 70}, {110, 160}};
  for (int i = 0; i < 3; ++i) {
    const Vec3 p(at[i].x(), at[i].y(), 15.0);
    const double yaw = std::atan2(target_W.y() - p.y(), target_W.x() - p.x()) + 0.1 * (i - 1);
    team.push_back(Drone{Agent(i, perceiving_mission(), DensityBelief{density::Density::uniform(0.1), 0.0}), p,
                         Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ()))});
  }
  return team;
}

// The box a perfect detector reports: the target's pixel through the drone's camera.
perception::Detection box_of(const Drone& d, const Vec3& target_W, double t_s) {
  const AgentConfig& c = d.agent.config();
  const perception::CameraPose pose = perception::camera_pose(c.perception.mount, d.p_W, d.q_WB);
  const std::optional<Vec2> pixel = c.perception.camera.project(pose.R_WC.transpose() * (target_W - pose.p_WC));
  EXPECT_TRUE(pixel.has_value());
  return perception::Detection{pixel.value_or(Vec2::Zero()), Vec2(20, 20), 0.9, t_s};
}

void one_round(std::vector<Drone>& team, const Vec3& target_W, double t_s, const std::vector<perception::Detection>& extra = {}) {
  for (Drone& d : team) {
    d.agent.measure(Measurement{t_s, d.p_W.head<2>(), d.p_W.z(), d.q_WB});
    std::vector<perception::Detection> boxes = extra;
    boxes.push_back(box_of(d, target_W, t_s));
    d.agent.see(boxes);
  }
  for (Drone& from : team)
    for (Drone& to : team)
      if (&from != &to) to.agent.receive(from.agent.beacon(t_s));
  for (Drone& d : team) d.agent.tick(t_s);
}

TEST(TargetTracker, DronesTriangulateTheTargetFromEachOthersSightings) {
  const Vec3 target(100.0, 90.0, 0.5);
  std::vector<Drone> team = team_around(target);
  one_round(team, target, 0.0);  // the first beacons carry no sighting yet: ticks see one view
  one_round(team, target, 0.1);
  for (const Drone& d : team) {
    const TargetTracker& t = d.agent.tracker();
    ASSERT_TRUE(t.estimate().has_value());
    EXPECT_EQ(t.last_triangulation().views, 3);
    EXPECT_LT((t.estimate_W() - target).norm(), 1e-6);
    // Eq. 4.8 on top of the operator's density: A exp(−d²/2σ²), σ = √(σ_min² + (3 s)²) with s
    // the spread the angle noise model gives these three views (well under a metre).
    const double s = t.estimate()->spread_m, sigma = std::hypot(12.0, 3.0 * s);
    EXPECT_LT(s, 1.0);
    const density::Density& phi = d.agent.covered_density();
    ASSERT_EQ(phi.gaussians.size(), 1u);
    EXPECT_NEAR(phi.gaussians[0].sigma_max(), sigma, 1e-12);
    EXPECT_NEAR(phi(Vec2(110.0, 90.0)), 0.1 + std::exp(-100.0 / (2 * sigma * sigma)), 1e-12);  // the Gaussian at (100, 90)
    // The nose on the estimate (thesis 4.1.4).
    const std::optional<double> yaw = d.agent.set_point().yaw_W_rad;
    ASSERT_TRUE(yaw.has_value());
    EXPECT_NEAR(*yaw, std::atan2(target.y() - d.p_W.y(), target.x() - d.p_W.x()), 1e-6);
  }
}

TEST(TargetTracker, WithAnEstimateOnlyABoxNearItsLineOfSightIsTaken) {
  const Vec3 target(100.0, 90.0, 0.5);
  std::vector<Drone> team = team_around(target);
  one_round(team, target, 0.0);
  one_round(team, target, 0.1);
  // A false box at the image's corner, scored higher than the true one, is passed over.
  one_round(team, target, 0.2, {perception::Detection{Vec2(30, 40), Vec2(20, 20), 0.99, 0.2}});
  for (const Drone& d : team) EXPECT_LT((d.agent.tracker().estimate_W() - target).norm(), 1e-6);
  // An image holding only the false box leaves the sighting as it was.
  Drone& d = team[0];
  const perception::Observation before = *d.agent.tracker().sighting();
  d.agent.measure(Measurement{0.3, d.p_W.head<2>(), d.p_W.z(), d.q_WB});
  const std::vector<perception::Detection> false_only = {perception::Detection{Vec2(30, 40), Vec2(20, 20), 0.99, 0.3}};
  d.agent.see(false_only);
  EXPECT_EQ(d.agent.tracker().sighting()->t_s, before.t_s);
  // Without an estimate (a fresh drone), the highest score is taken.
  Drone fresh = team_around(target)[1];
  fresh.agent.measure(Measurement{0.3, fresh.p_W.head<2>(), fresh.p_W.z(), fresh.q_WB});
  fresh.agent.see(false_only);
  ASSERT_TRUE(fresh.agent.tracker().sighting().has_value());
  // Its beacon carries that sighting: sensor position, angles and capture time.
  const Beacon b = fresh.agent.beacon(0.35);
  EXPECT_EQ(b.seen_s, 0.3);
  EXPECT_EQ(b.seen_from_W, fresh.agent.tracker().sighting()->sensor_W);
  EXPECT_EQ(b.seen_azimuth_rad, fresh.agent.tracker().sighting()->bearing.azimuth_rad);
  EXPECT_FALSE(std::isfinite(fresh.agent.beacon(5.0).seen_s));  // stale after the window
}

TEST(TargetTracker, WithoutAnEstimateTheDroneTurnsToSearch) {
  Drone d = team_around(Vec3(100, 90, 0))[0];
  d.agent.measure(Measurement{0.0, d.p_W.head<2>(), d.p_W.z(), d.q_WB});
  d.agent.see({});
  const SetPoint& sp = d.agent.tick(0.0);
  const Vec3 x = d.q_WB * Vec3::UnitX();
  ASSERT_TRUE(sp.yaw_W_rad.has_value());
  EXPECT_NEAR(*sp.yaw_W_rad, std::atan2(x.y(), x.x()) + std::atan(1.0), 1e-12);  // 45° ahead
}

}  // namespace
}  // namespace voroswarm::agent
