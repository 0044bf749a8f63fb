#include "voroswarm/agent/safety_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

namespace voroswarm::agent {
namespace {

coverage::LocalView view_with(const Vec2& p_W, std::vector<Vec2> neighbours_W, double stamp_s = 0.0) {
  coverage::LocalView v;
  v.p_W = p_W;
  for (std::size_t j = 0; j < neighbours_W.size(); ++j) {
    v.neighbours.push_back({static_cast<std::int32_t>(j + 1), neighbours_W[j]});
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

// A mate exactly at the formation distance, well inside the link range, others far: the
// formation terms leave the command as it was.
TEST(SafetyFilter, AMateInPlaceLeavesTheCommandAsItWas) {
  SafetyFilter f;
  const Vec2 u(0.4, 0.9);
  const auto view = view_with({0, 0}, {{6, 8}, {40, 0}});  // |d| = 10
  const std::vector<MateTerm> mates = {{0, 10.0}};
  const FormationTerms terms{mates, 30.0, 0.1, 1.0};
  const SafetyOutcome& out = f.filter(on(), u, view, {}, 0.0, 2.0, 0.1, 0.0, terms);
  EXPECT_EQ(out.velocity_W, u);
  EXPECT_EQ(out.slack, 0.0);
  EXPECT_EQ(out.formation_nu_m2, 0.0);
}

// One mate too far, the nominal command not closing in: the CLF condition c ᵀu + ε >= κν, with
// c = 2 (|d| − D) d̂, binds. KKT: u = u* + λ c, ε = λ / w, λ = (κν − cᵀu*) / (|c|² + 1/w).
TEST(SafetyFilter, TheFormationTermMatchesItsClosedForm) {
  SafetyFilter f;
  const Vec2 p(1, 2), q(9, 8), u_star(-0.5, 0.2);  // |d| = 10, drifting away
  const double desired = 7.0, kappa = 0.1, weight = 2.0;
  SafetyConfig off = on();
  off.enabled = false;  // the formation terms alone
  const std::vector<MateTerm> mates = {{0, desired}};
  const SafetyOutcome& out = f.filter(off, u_star, view_with(p, {q}), {}, 0.0, 2.0, 0.1, 0.0,
                                      FormationTerms{mates, std::numeric_limits<double>::infinity(), kappa, weight});
  const Vec2 d = q - p;
  const double e = d.norm() - desired, nu = e * e;
  const Vec2 c = 2.0 * e / d.norm() * d;
  const double lambda = (kappa * nu - c.dot(u_star)) / (c.squaredNorm() + 1.0 / weight);
  ASSERT_GT(lambda, 0.0);
  EXPECT_NEAR((out.velocity_W - (u_star + lambda * c)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(out.slack, lambda / weight, 1e-12);
  EXPECT_NEAR(out.formation_nu_m2, nu, 1e-12);
}

// The brute force: every active set of at most three constraints, its KKT system solved, the
// primal-feasible one with nonnegative multipliers kept (for a strictly convex QP, the optimum).
Eigen::Vector3d brute_force(const Eigen::Matrix3d& G, const Eigen::Vector3d& a, const std::vector<Eigen::Vector3d>& normals,
                            const std::vector<double>& bounds, bool& found) {
  const int m = static_cast<int>(normals.size());
  found = false;
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_cost = std::numeric_limits<double>::infinity();
  for (int mask = 0; mask < (1 << m); ++mask) {
    std::vector<int> act;
    for (int i = 0; i < m; ++i)
      if (mask & (1 << i)) act.push_back(i);
    if (act.size() > 3) continue;
    const int q = static_cast<int>(act.size());
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(3 + q, 3 + q);
    Eigen::VectorXd rhs(3 + q);
    K.topLeftCorner(3, 3) = G;
    rhs.head(3) = -a;
    for (int k = 0; k < q; ++k) {
      K.block(0, 3 + k, 3, 1) = -normals[static_cast<std::size_t>(act[static_cast<std::size_t>(k)])];
      K.block(3 + k, 0, 1, 3) = normals[static_cast<std::size_t>(act[static_cast<std::size_t>(k)])].transpose();
      rhs(3 + k) = bounds[static_cast<std::size_t>(act[static_cast<std::size_t>(k)])];
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (lu.rank() < 3 + q) continue;
    const Eigen::VectorXd sol = lu.solve(rhs);
    const Eigen::Vector3d x = sol.head(3);
    bool ok = (sol.tail(q).array() >= -1e-9).all();
    for (int i = 0; i < m && ok; ++i) ok = normals[static_cast<std::size_t>(i)].dot(x) >= bounds[static_cast<std::size_t>(i)] - 1e-9;
    const double cost = 0.5 * x.dot(G * x) + a.dot(x);
    if (ok && cost < best_cost) best_cost = cost, best = x, found = true;
  }
  return best;
}

// Three drones — a mate and a stranger around the agent — and a rock, on seeded random
// configurations: the filter's command against the brute force over the constraints written out
// here from the documented margins (D_s + 6σ + v_max (a + T + 2 t_r), D_s + R_o + 3σ +
// v_max (T + t_r), R_c − 6σ − v_max (a + T + 2 t_r)) and the CLF condition with its slack.
TEST(SafetyFilter, ThreeDronesAndARockMatchTheBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-9.0, 9.0), speed(-3.0, 3.0);
  const double d_s = 2.0, gamma = 5.0, sigma = 0.05, cap = 3.0, period = 0.1, age = 0.1, link = 12.0, desired = 8.66;
  const double kappa = 0.1, weight = 1.0, response = 0.2;
  SafetyConfig config = on(d_s, gamma);
  config.response_time_s = response;
  int compared = 0, boxed = 0, active = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Vec2 mate(coord(rng), coord(rng)), stranger(coord(rng), coord(rng)), rock(coord(rng), coord(rng));
    const Vec2 u_star(speed(rng), speed(rng));
    const std::vector<Obstacle> rocks = {{rock, 1.0}};
    const std::vector<MateTerm> mates = {{0, desired}};
    SafetyFilter f;
    const SafetyOutcome& out = f.filter(config, u_star, view_with({0, 0}, {mate, stranger}, -age), rocks, 0.0, cap, period,
                                        sigma, FormationTerms{mates, link, kappa, weight});
    std::vector<Eigen::Vector3d> n;
    std::vector<double> b;
    auto away = [&](const Vec2& d, double margin) {
      n.emplace_back(-2 * d.x(), -2 * d.y(), 0.0);
      b.push_back(-gamma * (d.squaredNorm() - margin * margin));
    };
    away(mate, d_s + 6 * sigma + cap * (age + period + 2 * response));
    away(stranger, d_s + 6 * sigma + cap * (age + period + 2 * response));
    away(rock, d_s + 1.0 + 3 * sigma + cap * (period + response));
    const double reach = link - 6 * sigma - cap * (age + period + 2 * response);
    n.emplace_back(2 * mate.x(), 2 * mate.y(), 0.0);
    b.push_back(-gamma * (reach * reach - mate.squaredNorm()));
    const double e = mate.norm() - desired;
    n.emplace_back(2 * e * mate.x() / mate.norm(), 2 * e * mate.y() / mate.norm(), 1.0);
    b.push_back(kappa * e * e);
    n.emplace_back(0.0, 0.0, 1.0);
    b.push_back(0.0);
    bool found = false;
    const Eigen::Vector3d x = brute_force(Eigen::Vector3d(1, 1, weight).asDiagonal(), Eigen::Vector3d(-u_star.x(), -u_star.y(), 0), n, b, found);
    EXPECT_EQ(out.boxed_in, !found) << trial;
    if (!found) {
      ++boxed;
      continue;
    }
    EXPECT_NEAR((out.velocity_W - Vec2(x(0), x(1))).norm(), 0.0, 1e-7) << trial;
    EXPECT_NEAR(out.slack, x(2), 1e-7) << trial;
    ++compared, active += out.active;
  }
  EXPECT_GT(compared, 200);  // most configurations are feasible ...
  EXPECT_GT(boxed, 0);       // ... some are not
  EXPECT_GT(active, compared / 2);  // and constraints do bind
}

}  // namespace
}  // namespace voroswarm::agent
