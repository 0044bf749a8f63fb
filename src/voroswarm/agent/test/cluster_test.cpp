#include "voroswarm/agent/cluster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "voroswarm/agent/agent.hpp"

namespace voroswarm::agent {
namespace {

// Clusters of three in a 100 × 100 m square, uniform density, ρ = 5 m, Lloyd gain 0.5 at 10 Hz.
AgentConfig cluster_mission() {
  AgentConfig c;
  c.domain = geometry::ConvexPolygon::rectangle(0, 0, 100, 100);
  c.law.gain = 0.5;
  c.mission = MissionPlan::for_duration(100.0, 10.0, 1.0, false);
  c.formation.cluster_size = 3;
  c.formation.radius_m = 5.0;
  c.formation.link_range_m = 30.0;
  return c;
}

Agent drone(AgentId id) { return Agent(id, cluster_mission(), DensityBelief{density::Density::uniform(), 0.0}); }

Beacon beacon_of(AgentId id, const Vec2& p_W, double sent_s, const Vec2& psi_W = Vec2::Zero(), double psi_stamp_s = kNoPsiNews) {
  return Beacon{.sender_id = id, .sent_s = sent_s, .p_W = p_W, .psi_stamp_s = psi_stamp_s, .psi_W = psi_W};
}

// The chord of the regular n-gon of radius ρ (eq. 4.17): for n = 3, R_s sin 60° with R_s = 2ρ.
TEST(Formation, DesiredDistancesAreTheChordsOfTheRegularPolygon) {
  FormationConfig f;
  f.cluster_size = 3, f.radius_m = 5.0;
  EXPECT_NEAR(f.desired_distance_m(0, 1), 10.0 * std::sin(std::numbers::pi / 3.0), 1e-12);
  EXPECT_NEAR(f.desired_distance_m(2, 0), 10.0 * std::sin(std::numbers::pi / 3.0), 1e-12);
  f.cluster_size = 4;
  EXPECT_NEAR(f.desired_distance_m(0, 1), 5.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(f.desired_distance_m(1, 3), 10.0, 1e-12);
  EXPECT_EQ(f.cluster_of(7), 1);
  EXPECT_EQ(f.slot_of(7), 3);
}

// A member that does not hear its leader still gets ψ through a mate's relay, and it is not the
// leader while it hears a mate with a lower id.
TEST(Formation, AMemberTakesTheFreshestVirtualAgentItHearsOf) {
  Agent five = drone(5);  // cluster 1: drones 3, 4, 5
  five.measure(Measurement{1.0, Vec2(50, 45), 10.0});
  five.receive(beacon_of(4, Vec2(45, 50), 0.95, Vec2(50, 50), 0.9));  // 4 relays the leader's ψ
  five.receive(beacon_of(6, Vec2(80, 80), 0.95, Vec2(81, 80), 0.9));  // another cluster's
  five.tick(1.0);
  EXPECT_FALSE(five.cluster().leads);
  ASSERT_TRUE(five.cluster().psi_W.has_value());
  EXPECT_EQ(*five.cluster().psi_W, Vec2(50, 50));
  EXPECT_EQ(five.cluster().mates.size(), 1u);
  ASSERT_EQ(five.cluster().other_psis_W.size(), 1u);
  EXPECT_EQ(five.cluster().other_psis_W[0].id, 2);
  // Its beacon relays the news with the leader's stamp.
  const Beacon b = five.beacon(1.05);
  EXPECT_EQ(b.psi_W, Vec2(50, 50));
  EXPECT_EQ(b.psi_stamp_s, 0.9);
  // The camera points at ψ: straight up +y from (50, 45).
  ASSERT_TRUE(five.set_point().yaw_W_rad.has_value());
  EXPECT_NEAR(*five.set_point().yaw_W_rad, std::numbers::pi / 2.0, 1e-12);
}

// Its leader silent for the neighbour timeout, drone 4 leads from the last ψ it held. With the
// other cluster's ψ_j 2 m away, ψ's cell is the disc of radius ρ cut by the bisector 1 m from ψ:
// its centroid lies opposite the cut-off cap, at A_s c_s / (πρ² − A_s) from ψ, with the cap's
// area A_s = ρ² acos(a/ρ) − a √(ρ² − a²) and centroid c_s = 2 (ρ² − a²)^{3/2} / (3 A_s), a = 1.
// ψ moves one control period of Lloyd (eq. 4.25) towards it.
TEST(Formation, WhenTheLeaderFallsSilentTheNextIdTakesOverFromTheLastVirtualAgent) {
  Agent four = drone(4);
  four.measure(Measurement{1.0, Vec2(45, 50), 10.0});
  four.receive(beacon_of(3, Vec2(55, 50), 0.95, Vec2(50, 50), 0.95));
  four.tick(1.0);
  EXPECT_FALSE(four.cluster().leads);
  four.measure(Measurement{2.5, Vec2(45, 50), 10.0});
  four.receive(beacon_of(6, Vec2(60, 50), 2.45, Vec2(52, 50), 2.4));
  four.tick(2.5);  // 3 last heard at 0.95 < 2.5 − 1
  EXPECT_TRUE(four.cluster().leads);
  const double rho = 5.0, a = 1.0;
  const double cap_area = rho * rho * std::acos(a / rho) - a * std::sqrt(rho * rho - a * a);
  const double cap_centroid = 2.0 * std::pow(rho * rho - a * a, 1.5) / (3.0 * cap_area);
  const double shift = cap_area * cap_centroid / (std::numbers::pi * rho * rho - cap_area);
  const Vec2 centroid(50.0 - shift, 50.0);
  const Vec2 expected = Vec2(50, 50) + 0.1 * 0.5 * (centroid - Vec2(50, 50));
  ASSERT_TRUE(four.cluster().psi_W.has_value());
  EXPECT_NEAR((*four.cluster().psi_W - expected).norm(), 0.0, 1e-9);
  EXPECT_EQ(four.cluster().psi_stamp_s, 2.5);
  EXPECT_EQ(four.beacon(2.55).psi_stamp_s, 2.5);
}

// The formation's nominal command (eq. 4.22): the cluster's centroid G steered to ψ, the same for
// every member. Mates in place (the triangle of side D_des) leave it unchanged.
TEST(Formation, MembersInPlaceMoveAsOneTowardsTheVirtualAgent) {
  const double side = 10.0 * std::sin(std::numbers::pi / 3.0);
  const Vec2 a(40, 40), b = a + Vec2(side, 0), c = a + side * Vec2(0.5, std::sqrt(3.0) / 2.0);
  const Vec2 g = (a + b + c) / 3.0, psi = g + Vec2(1.0, -0.5);
  Agent four = drone(4);
  four.measure(Measurement{1.0, b, 10.0});
  four.receive(beacon_of(3, a, 0.95, psi, 0.95));
  four.receive(beacon_of(5, c, 0.95, psi, 0.95));
  const Vec3 u = four.tick(1.0).velocity_W;
  EXPECT_NEAR((four.cluster().centroid_W - g).norm(), 0.0, 1e-12);
  EXPECT_NEAR(u.x(), 0.5 * 1.0, 1e-9);
  EXPECT_NEAR(u.y(), 0.5 * -0.5, 1e-9);
  EXPECT_LT(four.safety().formation_nu_m2, 1e-20);
}

}  // namespace
}  // namespace voroswarm::agent
