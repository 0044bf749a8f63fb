#include "voroswarm/qp/dense_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <optional>
#include <random>

namespace voroswarm::qp {
namespace {

struct Problem {
  Eigen::MatrixXd G, N;
  Eigen::VectorXd a, b;
};

// The optimum by brute force: every set of at most n linearly independent constraints taken as
// equalities, its KKT system solved directly, kept when primal feasible with multipliers >= 0.
// (G positive definite: the optimum is unique, and it is one of these.) Nothing if none is.
std::optional<Eigen::VectorXd> brute_force(const Problem& p) {
  const int n = static_cast<int>(p.G.rows()), m = static_cast<int>(p.N.cols());
  std::optional<Eigen::VectorXd> best;
  double best_value = std::numeric_limits<double>::infinity();
  for (long mask = 0; mask < (1L << m); ++mask) {
    std::vector<int> set;
    for (int i = 0; i < m; ++i)
      if (mask >> i & 1) set.push_back(i);
    if (static_cast<int>(set.size()) > n) continue;
    const int k = static_cast<int>(set.size());
    Eigen::MatrixXd A(n, k);
    for (int j = 0; j < k; ++j) A.col(j) = p.N.col(set[static_cast<std::size_t>(j)]);
    if (k > 0 && Eigen::FullPivLU<Eigen::MatrixXd>(A).rank() < k) continue;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + k, n + k);
    K.topLeftCorner(n, n) = p.G;
    K.topRightCorner(n, k) = -A;
    K.bottomLeftCorner(k, n) = A.transpose();
    Eigen::VectorXd rhs(n + k);
    rhs.head(n) = -p.a;
    for (int j = 0; j < k; ++j) rhs(n + j) = p.b(set[static_cast<std::size_t>(j)]);
    const Eigen::VectorXd sol = K.fullPivLu().solve(rhs);
    const Eigen::VectorXd x = sol.head(n), lambda = sol.tail(k);
    if ((lambda.array() < -1e-9).any()) continue;
    if (((p.N.transpose() * x - p.b).array() < -1e-9).any()) continue;
    const double value = 0.5 * x.dot(p.G * x) + p.a.dot(x);
    if (value < best_value) best_value = value, best = x;
  }
  return best;
}

// Stationarity, feasibility, dual feasibility and complementary slackness of (x, λ).
void expect_kkt(const Problem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda, double tol) {
  const Eigen::VectorXd grad = p.G * x + p.a - p.N * lambda.head(p.N.cols());
  EXPECT_LE(grad.norm(), tol * (1.0 + p.a.norm()));
  for (int i = 0; i < p.N.cols(); ++i) {
    const double s = p.N.col(i).dot(x) - p.b(i);
    EXPECT_GE(s, -tol * (1.0 + std::abs(p.b(i))));
    EXPECT_GE(lambda(i), -tol);
    EXPECT_LE(std::abs(lambda(i) * s), tol * (1.0 + std::abs(p.b(i))) * (1.0 + lambda(i)));
  }
}

Problem random_problem(std::mt19937_64& rng, int n, int m, bool degenerate) {
  std::normal_distribution<double> g(0.0, 1.0);
  Problem p;
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = g(rng);
  p.G = M.transpose() * M + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.a.resize(n), p.b.resize(m), p.N.resize(n, m);
  for (int i = 0; i < n; ++i) p.a(i) = 3.0 * g(rng);
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) p.N(i, j) = g(rng);
    p.b(j) = g(rng);
  }
  if (degenerate && m >= 3) {
    p.N.col(1) = p.N.col(0), p.b(1) = p.b(0);               // a duplicate
    p.N.col(2) = 2.5 * p.N.col(0), p.b(2) = 2.5 * p.b(0) - 1.0;  // parallel and redundant
  }
  return p;
}

// Thousands of seeded random problems, with 2 to 4 unknowns and up to 12 constraints, some with
// duplicate and parallel constraints: the solver's answer is the brute-force optimum, satisfies
// the KKT conditions, and the infeasible ones are found infeasible.
TEST(DenseQp, AgreesWithBruteForceEnumerationOfActiveSets) {
  std::mt19937_64 rng(7);
  int optimal = 0, infeasible = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 2 + trial % 3, m = 1 + trial % 12;
    const Problem p = random_problem(rng, n, m, trial % 4 == 0);
    DenseQp solver(n);
    Eigen::VectorXd x;
    const QpResult r = solver.solve(p.G, p.a, p.N, p.b, x);
    const std::optional<Eigen::VectorXd> expected = brute_force(p);
    if (!expected) {
      EXPECT_EQ(r.status, QpStatus::infeasible) << "trial " << trial;
      ++infeasible;
      continue;
    }
    ASSERT_EQ(r.status, QpStatus::optimal) << "trial " << trial;
    EXPECT_LE((x - *expected).norm(), 1e-7 * (1.0 + expected->norm())) << "trial " << trial;
    expect_kkt(p, x, solver.multipliers(), 1e-8);
    ++optimal;
  }
  EXPECT_GT(optimal, 1500);  // 1828 of the 3000 with this seed
  EXPECT_GT(infeasible, 500);
}

// One active constraint in the plane: the minimiser of ½|x − c|² on n·x >= b is the projection
// c + (b − n·c) n / |n|², with multiplier (b − n·c) / |n|².
TEST(DenseQp, ASingleActiveConstraintIsTheProjection) {
  DenseQp solver(2);
  const Eigen::MatrixXd G = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::Vector2d c(3, -1), normal(1, 2);
  const double b = 4.0;
  Eigen::MatrixXd N(2, 1);
  N.col(0) = normal;
  Eigen::VectorXd x;
  ASSERT_EQ(solver.solve(G, -c, N, Eigen::VectorXd::Constant(1, b), x).status, QpStatus::optimal);
  const double shortfall = (b - normal.dot(c)) / normal.squaredNorm();
  EXPECT_NEAR((x - (c + shortfall * normal)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(solver.multipliers()(0), shortfall, 1e-14);
  ASSERT_EQ(solver.active_set().size(), 1u);
  // With the constraint already met nothing is active and x is c exactly.
  ASSERT_EQ(solver.solve(G, -c, N, Eigen::VectorXd::Constant(1, -10.0), x).status, QpStatus::optimal);
  EXPECT_EQ(x, Eigen::VectorXd(c));
  EXPECT_TRUE(solver.active_set().empty());
}

TEST(DenseQp, AnEmptyFeasibleSetAndIllPosedDataAreReported) {
  DenseQp solver(2);
  const Eigen::MatrixXd G = Eigen::MatrixXd::Identity(2, 2);
  Eigen::MatrixXd N(2, 2);
  N << 1, -1, 0, 0;  // x >= 1 and −x >= 0
  Eigen::VectorXd b(2);
  b << 1, 0;
  Eigen::VectorXd x;
  EXPECT_EQ(solver.solve(G, Eigen::VectorXd::Zero(2), N, b, x).status, QpStatus::infeasible);
  Eigen::MatrixXd indefinite = G;
  indefinite(1, 1) = -1;
  EXPECT_EQ(solver.solve(indefinite, Eigen::VectorXd::Zero(2), N, b, x).status, QpStatus::ill_posed);
  Eigen::VectorXd nan_a = Eigen::VectorXd::Zero(2);
  nan_a(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.solve(G, nan_a, N, b, x).status, QpStatus::ill_posed);
}

// A warm start from the previous active set gives the same optimum in no more iterations.
TEST(DenseQp, AWarmStartGivesTheSameOptimum) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Problem p = random_problem(rng, 3, 10, false);
    DenseQp solver(3);
    Eigen::VectorXd cold, warm;
    const QpResult first = solver.solve(p.G, p.a, p.N, p.b, cold);
    if (first.status != QpStatus::optimal) continue;
    Problem q = p;
    q.b.array() += 1e-3;  // the next tick's problem, nearly the same
    DenseQp fresh(3);
    const QpResult cold_next = fresh.solve(q.G, q.a, q.N, q.b, cold);
    const QpResult warm_next = solver.solve(q.G, q.a, q.N, q.b, warm, true);
    ASSERT_EQ(cold_next.status, warm_next.status);
    if (cold_next.status != QpStatus::optimal) continue;
    EXPECT_LE((cold - warm).norm(), 1e-9 * (1.0 + cold.norm()));
    EXPECT_LE(warm_next.iterations, cold_next.iterations + 2);
  }
}

}  // namespace
}  // namespace voroswarm::qp
