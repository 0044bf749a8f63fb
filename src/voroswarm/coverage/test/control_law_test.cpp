#include "voroswarm/coverage/control_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "voroswarm/coverage/agent_step.hpp"
#include "voroswarm/coverage/metrics.hpp"

namespace voroswarm::coverage {
namespace {

LocalView view_of(std::int32_t id, const Vec2& p_W, std::vector<geometry::NeighbourPosition> neighbours) {
  LocalView view;
  view.self_id = id;
  view.p_W = p_W;
  view.neighbours = std::move(neighbours);
  return view;
}

TEST(ControlLaw, LloydIsProportionalToTheCentroidError) {
  ControlLawParams p;
  p.gain = 0.5;
  const Vec2 u = coverage_velocity({1, 1}, {5, 4}, p);
  EXPECT_DOUBLE_EQ(u.x(), 2.0);
  EXPECT_DOUBLE_EQ(u.y(), 1.5);
}

TEST(ControlLaw, SmoothGainMatchesEquation4_1) {
  // s = 1: k(0) = 2/(1+e), k(1) = 1/(1+e²) + 1/2; k → 1 far away.
  EXPECT_NEAR(smooth_gain(0.0, 1.0), 0.53788284273999024, 1e-15);
  EXPECT_NEAR(smooth_gain(1.0, 1.0), 0.61920292202211755, 1e-15);
  EXPECT_NEAR(smooth_gain(1e3, 1.0), 1.0, 1e-15);
  EXPECT_EQ(smooth_gain(1e308, 0.5), 1.0);  // no overflow into NaN
  EXPECT_LT(smooth_gain(0.0, 3.0), 0.1);    // sharper s: less authority near the centroid
}

TEST(ControlLaw, SaturationKeepsTheDirection) {
  ControlLawParams p;
  p.gain = 10.0;
  p.max_speed = 2.0;
  const Vec2 u = coverage_velocity({0, 0}, {3, 4}, p);
  EXPECT_NEAR(u.norm(), 2.0, 1e-15);
  EXPECT_NEAR(u.x() / u.y(), 0.75, 1e-15);
  EXPECT_EQ(saturate(Vec2(0.1, 0.0), 1.0), Vec2(0.1, 0.0));
}

TEST(ControlLaw, RejectsBadParametersByName) {
  ControlLawParams p;
  p.gain = -1.0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gain"), std::string::npos);
  }
  EXPECT_THROW(parse_control_law("pid"), std::invalid_argument);
  EXPECT_EQ(parse_control_law("smooth"), ControlLaw::smooth);
}

TEST(AgentStep, ZeroMassCellSteersToTheAreaCentroid) {
  const auto q = geometry::ConvexPolygon::rectangle(0, 0, 10, 10);
  density::Density d;
  d.uniform_weight = 0.0;
  d.gaussians = {density::Gaussian::isotropic({1e4, 1e4}, 1.0, 1.0)};  // underflows to 0 over Q
  CoverageProblem problem{&q, &d, geometry::kUnlimitedRange, {}};
  const LocalView view = view_of(0, {2, 3}, {});
  geometry::CellWorkspace ws;
  geometry::Cell cell;
  const CoverageCommand c = agent_step(problem, view, ws, cell);
  EXPECT_EQ(c.target, TargetKind::area_centroid);
  EXPECT_NEAR(c.target_W.x(), 5.0, 1e-12);
  EXPECT_NEAR(c.velocity_W.y(), 2.0, 1e-12);
}

TEST(AgentStep, EmptyCellHoldsStill) {
  const auto q = geometry::ConvexPolygon::rectangle(0, 0, 10, 10);
  const density::Density d = density::Density::uniform();
  CoverageProblem problem{&q, &d, geometry::kUnlimitedRange, {}};
  const LocalView view = view_of(0, {100, 5}, {{1, {9, 5}}});
  geometry::CellWorkspace ws;
  geometry::Cell cell;
  const CoverageCommand c = agent_step(problem, view, ws, cell);
  EXPECT_EQ(c.target, TargetKind::none);
  EXPECT_EQ(c.velocity_W, Vec2::Zero());
}

// Discrete Lloyd (gain 1/dt) on [0, 2] x [0, 1] with uniform density: the two-agent CVT is the
// pair of half-square centres, and H never decreases along the iteration (Lloyd is a descent on
// the cost, thesis 2.2.2).
TEST(AgentStep, LloydIterationReachesTheKnownCentroidalConfiguration) {
  const auto q = geometry::ConvexPolygon::rectangle(0, 0, 2, 1);
  const density::Density d = density::Density::uniform();
  CoverageProblem problem{&q, &d, geometry::kUnlimitedRange, {}};
  std::vector<Vec2> team = {{0.2, 0.9}, {0.4, 0.1}};
  CoverageObserver observer(q, d, geometry::kUnlimitedRange);
  double previous_H = -1e300;
  geometry::CellWorkspace ws;
  geometry::Cell cell;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double H = observer.evaluate(team).H;
    EXPECT_GE(H, previous_H - 1e-12);
    previous_H = H;
    std::vector<Vec2> next = team;
    for (int i = 0; i < 2; ++i) {
      const LocalView view = view_of(i, team[i], {{1 - i, team[1 - i]}});
      next[i] = team[i] + agent_step(problem, view, ws, cell).velocity_W;  // dt = 1, k = 1
    }
    team = next;
  }
  const Vec2 left = team[0].x() < team[1].x() ? team[0] : team[1];
  const Vec2 right = team[0].x() < team[1].x() ? team[1] : team[0];
  EXPECT_NEAR((left - Vec2(0.5, 0.5)).norm(), 0.0, 1e-6);
  EXPECT_NEAR((right - Vec2(1.5, 0.5)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(previous_H, -2.0 * (1.0 / 6.0), 1e-9);  // two unit squares, a⁴/6 each
}

}  // namespace
}  // namespace voroswarm::coverage
