#include "voroswarm/agent/safety_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace voroswarm::agent {
namespace {

coverage::LocalView view_with(const Vec2& p_W, std::vector<Vec2> neighbours_W, double stamp_s = 0.0) {
  coverage::LocalView v;
  v.p_W = p_W;
  for (std::size_t j = 0; j < neighbours_W.size(); ++j) {
    v.neighbours.push_back({static_cast<std::int32_t>(j + 1), neighbours_W[j]});
    v.neighbour_velocities_W.push_back(Vec2::Zero());
    v.neighbour_stamps_s.push_back(stamp_s);
  }
  return v;
}

SafetyConfig on(double d_s = 2.0, double gamma = 5.0) {
  SafetyConfig c;
  c.enabled = true, c.min_separation_m = d_s, c.gamma_per_s = gamma;
  return c;
}

// Far from everyone, or with the filter off, the command passes unchanged, bit for bit.
TEST(SafetyFilter, WithNoConstraintActiveTheCommandIsTheNominalOne) {
  SafetyFilter f;
  const Vec2 u(0.7, -1.3);
  const auto view = view_with({10, 10}, {{40, 10}, {10, -30}});
  EXPECT_EQ(f.filter(on(), u, view, {}, 0.0, 2.0, 0.1, 0.0).velocity_W, u);
  EXPECT_EQ(f.last().active, 0);
  SafetyConfig off = on();
  off.enabled = false;
  EXPECT_EQ(f.filter(off, u, view_with({0, 0}, {{0.5, 0}}), {}, 0.0, 2.0, 0.1, 0.0).velocity_W, u);
}

// Two agents: with one constraint active the answer is the projection of u* on the half-plane
// −2 dᵀu >= −γ h, u = u* − (−γh + 2 dᵀu*) d / (2 |d|²) — the closed form, margins included.
TEST(SafetyFilter, TwoAgentsMatchTheClosedFormOfOneActiveConstraint) {
  SafetyFilter f;
  const Vec2 p(0, 0), q(4, 1), u_star(3, 0.5);  // heading straight at the neighbour
  const double sigma = 0.1, cap = 3.0, period = 0.1, age = 0.2, gamma = 5.0;
  const auto view = view_with(p, {q}, -age);
  const SafetyOutcome& out = f.filter(on(2.0, gamma), u_star, view, {}, 0.0, cap, period, sigma);
  const double margin = 2.0 + 6 * sigma + cap * (age + period);
  const Vec2 d = q - p;
  const double h = d.squaredNorm() - margin * margin;
  ASSERT_LT(-2 * d.dot(u_star), -gamma * h);  // u* would break it
  const Vec2 expected = u_star - (-gamma * h + 2 * d.dot(u_star)) / (2 * d.squaredNorm()) * d;
  EXPECT_NEAR((out.velocity_W - expected).norm(), 0.0, 1e-12);
  EXPECT_EQ(out.active, 1);
  EXPECT_NEAR(-2 * d.dot(out.velocity_W), -gamma * h, 1e-12);  // on the boundary
}

// Boxed in by four neighbours inside their margins on every side: no command meets them all, so
// the drone hovers.
TEST(SafetyFilter, BoxedInItHovers) {
  SafetyFilter f;
  const auto view = view_with({0, 0}, {{1, 0}, {-1, 0}, {0, 1}, {0, -1}});
  const SafetyOutcome& out = f.filter(on(), {1, 1}, view, {}, 0.0, 2.0, 0.1, 0.0);
  EXPECT_TRUE(out.boxed_in);
  EXPECT_EQ(out.velocity_W, Vec2::Zero());
  EXPECT_LT(out.min_barrier, 0.0);
}

// An obstacle ahead: the command is turned along its margin circle, D_s + R_o + 3σ + v_max T
// away, exactly as the projection on the one constraint.
TEST(SafetyFilter, AnObstacleAheadIsSkirted) {
  SafetyFilter f;
  const std::vector<Obstacle> rock = {{{4.1, 0.3}, 1.5}};
  const Vec2 u_star(2, 0);
  const SafetyOutcome& out = f.filter(on(), u_star, view_with({0, 0}, {}), rock, 0.0, 2.0, 0.1, 0.1);
  const double margin = 2.0 + 1.5 + 0.3 + 0.2;
  const Vec2 d(4.1, 0.3);
  const double h = d.squaredNorm() - margin * margin;
  ASSERT_LT(-2 * d.dot(u_star), -5.0 * h);  // u* would break it
  const Vec2 expected = u_star - (-5.0 * h + 2 * d.dot(u_star)) / (2 * d.squaredNorm()) * d;
  EXPECT_NEAR((out.velocity_W - expected).norm(), 0.0, 1e-12);
  EXPECT_EQ(out.constraints, 1);
}

}  // namespace
}  // namespace voroswarm::agent
