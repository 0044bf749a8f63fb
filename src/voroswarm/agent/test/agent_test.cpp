#include "voroswarm/agent/agent.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace voroswarm::agent {
namespace {

// A 10 × 10 m square, uniform density, unlimited range, Lloyd with gain 0.5, no take-off.
AgentConfig square_mission() {
  AgentConfig c;
  c.domain = geometry::ConvexPolygon::rectangle(0, 0, 10, 10);
  c.law.gain = 0.5;
  c.mission = MissionPlan::for_duration(100.0, 10.0, 1.0, false);
  return c;
}

Agent make_agent(AgentConfig config = square_mission()) {
  return Agent(7, std::move(config), DensityBelief{density::Density::uniform(), 0.0});
}

TEST(Agent, AloneItSteersToTheCentreOfTheDomain) {
  Agent agent = make_agent();
  agent.measure(Measurement{0.0, Vec2(2, 3), 10.0});
  const SetPoint& sp = agent.tick(0.0);
  EXPECT_EQ(sp.phase, MissionPhase::coverage);
  // u = k (C − p) with C = (5, 5) (eq. 2.8).
  EXPECT_NEAR(sp.velocity_W.x(), 0.5 * 3.0, 1e-12);
  EXPECT_NEAR(sp.velocity_W.y(), 0.5 * 2.0, 1e-12);
  EXPECT_EQ(sp.velocity_W.z(), 0.0);
  EXPECT_FALSE(sp.yaw_W_rad.has_value());
}

TEST(Agent, ANeighbourItHeardHalvesItsCellUntilTheTimeoutForgetsIt) {
  Agent agent = make_agent();
  agent.measure(Measurement{0.0, Vec2(2, 5), 10.0});
  agent.receive(Beacon{.sender_id = 3, .sent_s = 0.0, .p_W = Vec2(8, 5)});
  // The bisector x = 5 leaves [0, 5] × [0, 10], centroid (2.5, 5).
  const Vec3 u = agent.tick(0.1).velocity_W;
  EXPECT_NEAR(u.x(), 0.5 * 0.5, 1e-12);
  EXPECT_NEAR(u.y(), 0.0, 1e-12);
  ASSERT_EQ(agent.view().neighbours.size(), 1u);
  EXPECT_EQ(agent.view().neighbours[0].id, 3);
  EXPECT_EQ(agent.view().neighbour_stamps_s[0], 0.0);
  // Not heard for longer than the 1 s timeout: the cell is Q again, centroid (5, 5).
  const Vec3 later = agent.tick(1.5).velocity_W;
  EXPECT_TRUE(agent.view().neighbours.empty());
  EXPECT_NEAR(later.x(), 0.5 * 3.0, 1e-12);
}

// With r = 3 m, a 2 m/s cap, a 1 s timeout and σ = 0.5 m, a neighbour can bound the cell from
// up to 2·3 + 1.1·2·1 + 8√2·0.5 = 13.857 m away; a beacon from farther is dropped on arrival.
TEST(Agent, KeepsOnlyTheBeaconsThatCanShapeItsCell) {
  AgentConfig c = square_mission();
  c.domain = geometry::ConvexPolygon::rectangle(0, 0, 100, 100);
  c.sensing_range_m = 3.0;
  c.max_speed_m_s = 2.0;
  c.position_sigma_m = 0.5;
  Agent agent = make_agent(c);
  EXPECT_NEAR(agent.relevance_range_m(), 6.0 + 2.2 + 8.0 * std::sqrt(2.0) * 0.5, 1e-12);
  agent.receive(Beacon{.sender_id = 1, .sent_s = 0.0, .p_W = Vec2(90, 90)});  // before any fix of its own: kept
  agent.measure(Measurement{0.0, Vec2(50, 50), 10.0});
  agent.receive(Beacon{.sender_id = 2, .sent_s = 0.0, .p_W = Vec2(50 + 13.8, 50)});
  agent.receive(Beacon{.sender_id = 3, .sent_s = 0.0, .p_W = Vec2(50, 50 - 13.9)});
  agent.tick(0.1);
  ASSERT_EQ(agent.view().neighbours.size(), 2u);
  EXPECT_EQ(agent.view().neighbours[0].id, 1);
  EXPECT_EQ(agent.view().neighbours[1].id, 2);
  // Unlimited range: every beacon counts.
  Agent everyone = make_agent();
  everyone.measure(Measurement{0.0, Vec2(2, 5), 10.0});
  everyone.receive(Beacon{.sender_id = 3, .sent_s = 0.0, .p_W = Vec2(1e6, 5)});
  everyone.tick(0.1);
  EXPECT_EQ(everyone.view().neighbours.size(), 1u);
  EXPECT_TRUE(std::isinf(everyone.relevance_range_m()));
}

TEST(Agent, ClimbsHoldsTheAltitudeAndLandsByThePlan) {
  AgentConfig c = square_mission();
  c.mission = MissionPlan::for_duration(40.0, 8.0, 2.0, true);  // transit 8 / 2 + 2 = 6 s
  EXPECT_EQ(c.mission.coverage_start_s, 6.0);
  EXPECT_EQ(c.mission.landing_start_s, 34.0);
  Agent agent = make_agent(c);
  agent.measure(Measurement{0.0, Vec2(2, 3), 0.0});
  const SetPoint climb = agent.tick(0.0);
  EXPECT_EQ(climb.phase, MissionPhase::takeoff);
  EXPECT_EQ(climb.velocity_W, Vec3(0, 0, 2));  // 8 m below: climb at the limit
  agent.measure(Measurement{7.0, Vec2(2, 3), 7.5});
  const SetPoint cover = agent.tick(7.0);
  EXPECT_EQ(cover.phase, MissionPhase::coverage);
  EXPECT_NEAR(cover.velocity_W.z(), 0.5, 1e-15);  // unit-gain approach: 0.5 m below
  EXPECT_NEAR(cover.velocity_W.x(), 1.5, 1e-12);
  const SetPoint land = agent.tick(35.0);
  EXPECT_EQ(land.phase, MissionPhase::landing);
  EXPECT_EQ(land.velocity_W, Vec3(0, 0, -2));
}

// Told to land mid-coverage (its host lost): straight down at the climb rate, the heading held,
// the mission's altitude kept in the set-point, whatever the plan says of now.
TEST(Agent, LandsWhenToldWhateverThePlanSays) {
  AgentConfig c = square_mission();
  c.mission = MissionPlan::for_duration(40.0, 8.0, 2.0, true);
  c.heading = HeadingConfig{HeadingMode::face_point, Vec2(5, 7), 0.5};
  Agent agent = make_agent(c);
  agent.measure(Measurement{7.0, Vec2(2, 3), 8.0});
  ASSERT_EQ(agent.tick(7.0).phase, MissionPhase::coverage);
  ASSERT_TRUE(agent.set_point().yaw_W_rad.has_value());
  ASSERT_NE(agent.beacon(7.0).v_W, Vec2::Zero());  // covering: on its way
  const SetPoint land = agent.land();
  EXPECT_EQ(land.phase, MissionPhase::landing);
  EXPECT_EQ(land.velocity_W, Vec3(0, 0, -2));
  EXPECT_EQ(land.altitude_m, 8.0);
  EXPECT_FALSE(land.yaw_W_rad.has_value());
  EXPECT_EQ(agent.beacon(7.1).v_W, Vec2::Zero());  // its neighbours hear it hold its place
}

TEST(Agent, FacesThePointItIsToldUnlessItIsTooClose) {
  AgentConfig c = square_mission();
  c.heading = HeadingConfig{HeadingMode::face_point, Vec2(5, 7), 2.0};
  Agent agent = make_agent(c);
  agent.measure(Measurement{0.0, Vec2(2, 3), 10.0});
  ASSERT_TRUE(agent.tick(0.0).yaw_W_rad.has_value());
  EXPECT_NEAR(*agent.set_point().yaw_W_rad, std::atan2(4.0, 3.0), 1e-15);
  agent.measure(Measurement{0.1, Vec2(4, 6), 10.0});  // √2 m from the point
  EXPECT_FALSE(agent.tick(0.1).yaw_W_rad.has_value());
}

TEST(Agent, ItsBeaconCarriesItsEstimateAndItsCommand) {
  Agent agent = make_agent();
  agent.measure(Measurement{0.0, Vec2(2, 3), 10.0});
  const Beacon before = agent.beacon(0.0);
  EXPECT_EQ(before.sender_id, 7);
  EXPECT_EQ(before.p_W, Vec2(2, 3));
  EXPECT_EQ(before.v_W, Vec2::Zero());
  agent.tick(0.0);
  const Beacon after = agent.beacon(0.05);
  EXPECT_EQ(after.sent_s, 0.05);
  EXPECT_EQ(after.v_W, agent.set_point().velocity_W.head<2>());
}

TEST(Agent, ABadConfigurationIsRefusedNamingTheField) {
  AgentConfig c = square_mission();
  c.law.gain = -1.0;
  EXPECT_THROW(make_agent(c), std::invalid_argument);
  c = square_mission();
  c.neighbour_timeout_s = 0.0;
  try {
    make_agent(c);
    FAIL() << "accepted a zero timeout";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("neighbour_timeout"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Agent(-1, square_mission(), DensityBelief{density::Density::uniform(), 0.0}), std::invalid_argument);
  EXPECT_THROW(Agent(1, square_mission(), DensityBelief{std::shared_ptr<const density::Density>(), 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace voroswarm::agent
