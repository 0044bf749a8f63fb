#include "voroswarm/agent/agent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace voroswarm::agent {
namespace {

constexpr double kPi = std::numbers::pi;

// A 100 × 100 m field, planar coverage from 0 s, the hemisphere of R = 15 m about (50, 50, 0)
// from 20 s to 80 s, landing at 100 s.
AgentConfig hemisphere_mission() {
  AgentConfig c;
  c.domain = geometry::ConvexPolygon::rectangle(0, 0, 100, 100);
  c.law.gain = 0.5;
  c.law.max_speed = 8.0;
  c.mission.coverage_start_s = 0.0;
  c.mission.landing_start_s = 100.0;
  c.mission.hemisphere_start_s = 20.0;
  c.mission.hemisphere_end_s = 80.0;
  c.hemisphere.centre_W = Vec3(50, 50, 0);
  c.hemisphere.radius_m = 15.0;
  c.hemisphere.radius_changes = {{60.0, 10.0}};
  return c;
}

TEST(Mission, TheHemisphereStretchSitsInsideCoverage) {
  const MissionPlan m = hemisphere_mission().mission;
  EXPECT_EQ(m.phase_at(19.9), MissionPhase::coverage);
  EXPECT_EQ(m.phase_at(20.0), MissionPhase::hemisphere);
  EXPECT_EQ(m.phase_at(79.9), MissionPhase::hemisphere);
  EXPECT_EQ(m.phase_at(80.0), MissionPhase::coverage);
  EXPECT_EQ(m.phase_at(100.0), MissionPhase::landing);
  EXPECT_EQ(MissionPlan{}.phase_at(1e9), MissionPhase::coverage);  // no hemisphere by default
}

TEST(Mission, AHemisphereStretchOutsideCoverageIsRefusedByName) {
  AgentConfig c = hemisphere_mission();
  c.mission.hemisphere_start_s = 120.0;
  c.mission.hemisphere_end_s = 130.0;
  try {
    Agent(1, c, DensityBelief{density::Density::uniform(), 0.0});
    FAIL() << "accepted a hemisphere after landing";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mission.hemisphere_start"), std::string::npos) << e.what();
  }
  c = hemisphere_mission();
  c.hemisphere.radius_changes = {{60.0, 10.0}, {50.0, 12.0}};
  EXPECT_THROW(Agent(1, c, DensityBelief{density::Density::uniform(), 0.0}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(hemisphere_mission().hemisphere.radius_at(59.0), 15.0);
  EXPECT_DOUBLE_EQ(hemisphere_mission().hemisphere.radius_at(60.0), 10.0);
}

// Each bad value of the hemisphere's density is refused with its field's full name.
TEST(Mission, ABadHemisphereDensityIsRefusedByName) {
  const std::pair<void (*)(density::sphere::SphericalDensity&), const char*> cases[] = {
      {[](density::sphere::SphericalDensity& d) { d.uniform_weight = -1.0; }, "hemisphere.density.uniform: expected a finite number >= 0"},
      {[](density::sphere::SphericalDensity& d) { d.gaussians = {{Vec3(0, 0, 2), 0.3, 1.0}}; }, "hemisphere.density.gaussians[0].mean"},
      {[](density::sphere::SphericalDensity& d) { d.gaussians = {{Vec3::UnitZ(), 0.3, 1.0}, {Vec3::UnitX(), 0.0, 1.0}}; },
       "hemisphere.density.gaussians[1].sigma: expected a finite number > 0"},
      {[](density::sphere::SphericalDensity& d) { d.gaussians = {{Vec3::UnitZ(), 0.3, std::nan("")}}; },
       "hemisphere.density.gaussians[0].weight"},
  };
  for (const auto& [spoil, message] : cases) {
    AgentConfig c = hemisphere_mission();
    spoil(c.hemisphere.density);
    try {
      Agent(1, c, DensityBelief{density::Density::uniform(), 0.0});
      ADD_FAILURE() << "accepted: " << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// Six drones on the centroidal parallel tan e* = 2 / (6 sin 30°) of the hemisphere: a drone
// that hears the other five (their altitudes included) holds still and faces the centre; after
// the radius change, alone (its beacons timed out), it steers to the pole of the new sphere of 10 m:
// k (R (π/2 − e) t̂ + (R − 15) û) with k = 0.5, t̂ the upward tangent, û its direction.
TEST(Agent, OnTheCentroidalParallelItHoldsStillFacingTheObject) {
  const Vec3 o(50, 50, 0);
  const double e = std::atan(2.0 / 3.0);
  std::vector<Vec3> team;
  for (int i = 0; i < 6; ++i) {
    const double az = kPi / 3 * i + 0.2;
    team.push_back(o + 15.0 * Vec3(std::cos(e) * std::cos(az), std::cos(e) * std::sin(az), std::sin(e)));
  }
  Agent agent(0, hemisphere_mission(), DensityBelief{density::Density::uniform(), 0.0});
  EXPECT_EQ(agent.relevance_range_m(), std::numeric_limits<double>::infinity());
  agent.measure(Measurement{30.0, team[0].head<2>(), team[0].z()});
  for (int i = 1; i < 6; ++i) {
    const Vec3& p_W = team[static_cast<std::size_t>(i)];
    agent.receive(Beacon{.sender_id = i, .sent_s = 29.95, .p_W = p_W.head<2>(), .altitude_m = p_W.z()});
  }
  const SetPoint& sp = agent.tick(30.0);
  EXPECT_EQ(sp.phase, MissionPhase::hemisphere);
  EXPECT_LT(sp.velocity_W.norm(), 1e-6);  // the altitudes travel as floats: 2 µm
  ASSERT_TRUE(sp.yaw_W_rad.has_value());
  EXPECT_NEAR(*sp.yaw_W_rad, 0.2 - kPi, 1e-12);
  EXPECT_EQ(agent.beacon(30.0).altitude_m, team[0].z());

  agent.measure(Measurement{60.0, team[0].head<2>(), team[0].z()});
  const Vec3 inward = agent.tick(60.0).velocity_W;  // the beacons are 30 s old: alone now
  EXPECT_TRUE(agent.view().neighbours.empty());
  const Vec3 u = (team[0] - o) / 15.0, up_tangent(-std::sin(e) * std::cos(0.2), -std::sin(e) * std::sin(0.2), std::cos(e));
  const Vec3 expected = 0.5 * (10.0 * (kPi / 2 - e) * up_tangent + (10.0 - 15.0) * u);
  EXPECT_LT((inward - expected).norm(), 1e-12 * expected.norm());
}

// A lone drone with a sensing range of 6 m along the sphere senses a cap of ρ = 6/15 rad before
// the radius change and 6/10 after. At elevation 0.5 the cap clears the rim: its cell is the
// whole cap, centred on it, and it holds still (without the range it climbs to the pole). On the
// sphere of 10 m the cap of 0.6 rad crosses the rim: it rises.
TEST(Agent, ASensingRangeOnTheSphereLimitsTheCellToACapAboutTheDrone) {
  AgentConfig c = hemisphere_mission();
  c.hemisphere.sensing_range_m = 6.0;
  const double e = 0.5;
  const Vec3 o(50, 50, 0);
  const auto on_sphere = [&](double r) { return Vec3(o + r * Vec3(std::cos(e), 0.0, std::sin(e))); };
  Agent limited(0, c, DensityBelief{density::Density::uniform(), 0.0});
  Agent unlimited(0, hemisphere_mission(), DensityBelief{density::Density::uniform(), 0.0});
  for (Agent* a : {&limited, &unlimited}) a->measure(Measurement{30.0, on_sphere(15).head<2>(), on_sphere(15).z()});
  EXPECT_LT(limited.tick(30.0).velocity_W.norm(), 1e-12);
  EXPECT_GT(unlimited.tick(30.0).velocity_W.z(), 1.0);
  limited.measure(Measurement{61.0, on_sphere(10).head<2>(), on_sphere(10).z()});
  EXPECT_GT(limited.tick(61.0).velocity_W.z(), 0.0);
  c.hemisphere.min_elevation_rad = 0.1;
  EXPECT_THROW(Agent(0, c, DensityBelief{density::Density::uniform(), 0.0}), std::invalid_argument);
  c.hemisphere.min_elevation_rad = 0.0;
  c.hemisphere.sensing_range_m = 16.0;  // a quarter great circle of the 10 m sphere is 15.7 m
  EXPECT_THROW(Agent(0, c, DensityBelief{density::Density::uniform(), 0.0}), std::invalid_argument);
}

TEST(Agent, AfterTheHemisphereItCoversThePlaneAgainAndHoldsItsAltitude) {
  Agent agent(0, hemisphere_mission(), DensityBelief{density::Density::uniform(), 0.0});
  agent.measure(Measurement{85.0, Vec2(50, 60), 14.0});
  const SetPoint& sp = agent.tick(85.0);
  EXPECT_EQ(sp.phase, MissionPhase::coverage);
  EXPECT_NEAR(sp.velocity_W.x(), 0.0, 1e-12);  // alone, towards the field's centre (50, 50)
  EXPECT_NEAR(sp.velocity_W.y(), -5.0, 1e-12);
  EXPECT_NEAR(sp.velocity_W.z(), -1.0, 1e-12);  // down to 10 m at the 1 m/s climb rate
}

}  // namespace
}  // namespace voroswarm::agent
