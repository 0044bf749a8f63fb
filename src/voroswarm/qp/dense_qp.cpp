#include "voroswarm/qp/dense_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace voroswarm::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRelativeZero = 1e-11;  // a step direction this small against its data is none

// Rotates columns (i, j) of M by (c, s): M_i ← c M_i + s M_j, M_j ← −s M_i + c M_j.
void rotate_columns(Eigen::MatrixXd& M, int i, int j, double c, double s) {
  for (int row = 0; row < M.rows(); ++row) {
    const double a = M(row, i), b = M(row, j);
    M(row, i) = c * a + s * b;
    M(row, j) = -s * a + c * b;
  }
}

}  // namespace

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::optimal: return "optimal";
    case QpStatus::infeasible: return "infeasible";
    case QpStatus::ill_posed: return "ill-posed";
    case QpStatus::iteration_limit: return "iteration limit";
  }
  return "?";
}

DenseQp::DenseQp(int variables)
    : n_(variables), J_(variables, variables), R_(variables, variables), d_(variables), dn_(variables), z_(variables), r_(variables),
      u_(variables + 1), L_(variables, variables) {
  active_.reserve(static_cast<std::size_t>(variables));
  previous_.reserve(static_cast<std::size_t>(variables));
}

// G = L Lᵀ into L_ (lower), or false when G is not symmetric positive definite.
bool DenseQp::cholesky(const Eigen::Ref<const Eigen::MatrixXd>& G) {
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j)
      if (std::abs(G(i, j) - G(j, i)) > 1e-12 * (std::abs(G(i, j)) + std::abs(G(j, i)))) return false;
  L_.setZero();
  for (int j = 0; j < n_; ++j) {
    double diagonal = G(j, j);
    for (int k = 0; k < j; ++k) diagonal -= L_(j, k) * L_(j, k);
    if (!(diagonal > 0.0)) return false;
    L_(j, j) = std::sqrt(diagonal);
    for (int i = j + 1; i < n_; ++i) {
      double v = G(i, j);
      for (int k = 0; k < j; ++k) v -= L_(i, k) * L_(j, k);
      L_(i, j) = v / L_(j, j);
    }
  }
  return true;
}

// Appends the constraint whose Jᵀn is d: Givens rotations fold d's tail into d_q, turning the
// columns of J with it, and d's head becomes R's new column. False when the constraint is
// dependent on the active ones (nothing left of d past q).
bool DenseQp::add_constraint(const Eigen::VectorXd& d_in) {
  const int q = static_cast<int>(active_.size());
  d_ = d_in;
  for (int j = n_ - 1; j > q; --j) {
    const double a = d_(j - 1), b = d_(j);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h, s = b / h;
    d_(j - 1) = h, d_(j) = 0.0;
    rotate_columns(J_, j - 1, j, c, s);
  }
  if (!(std::abs(d_(q)) > kRelativeZero * d_.norm())) return false;
  for (int i = 0; i <= q; ++i) R_(i, q) = d_(i);
  return true;
}

// Removes the k-th active constraint: its column of R goes, and rotations of rows k … q−1 (with
// the same rotations of J's columns) bring R back to upper triangular form.
void DenseQp::drop_constraint(int k) {
  const int q = static_cast<int>(active_.size());
  for (int col = k; col + 1 < q; ++col)
    for (int row = 0; row < q; ++row) R_(row, col) = R_(row, col + 1);
  for (int j = k; j + 1 < q; ++j) {
    const double a = R_(j, j), b = R_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::hypot(a, b);
    const double c = a / h, s = b / h;
    for (int col = j; col + 1 < q; ++col) {
      const double top = R_(j, col), bottom = R_(j + 1, col);
      R_(j, col) = c * top + s * bottom;
      R_(j + 1, col) = -s * top + c * bottom;
    }
    rotate_columns(J_, j, j + 1, c, s);
  }
  for (int j = k; j + 1 < q; ++j) u_(j) = u_(j + 1);
  active_.erase(active_.begin() + k);
}

QpResult DenseQp::solve(const Eigen::Ref<const Eigen::MatrixXd>& G, const Eigen::Ref<const Eigen::VectorXd>& a,
                        const Eigen::Ref<const Eigen::MatrixXd>& N, const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd& x,
                        bool warm_start) {
  QpResult result;
  const auto m = static_cast<int>(N.cols());
  if (G.rows() != n_ || G.cols() != n_ || a.size() != n_ || N.rows() != n_ || b.size() != m) return result;
  if (!G.allFinite() || !a.allFinite() || !N.allFinite() || !b.allFinite()) return result;
  previous_.assign(warm_start ? active_.begin() : active_.end(), active_.end());
  active_.clear();
  if (lambda_.size() < m) lambda_.resize(std::max<Eigen::Index>(m, 2 * lambda_.size()));
  lambda_.head(m).setZero();
  is_active_.assign(static_cast<std::size_t>(m), 0);

  if (!cholesky(G)) return result;
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) J_(i, j) = i == j ? 1.0 : 0.0;
  L_.triangularView<Eigen::Lower>().transpose().solveInPlace(J_);  // J = L⁻ᵀ: G⁻¹ = J Jᵀ
  x = -a;  // the unconstrained minimum −G⁻¹a: L y = −a, Lᵀ x = y
  L_.triangularView<Eigen::Lower>().solveInPlace(x);
  L_.triangularView<Eigen::Lower>().transpose().solveInPlace(x);

  auto slack = [&](int i) { return N.col(i).dot(x) - b(i); };
  auto tolerance = [&](int i) { return 1e-12 * (1.0 + std::abs(b(i)) + N.col(i).norm() * x.norm()); };
  const int limit = 10 * (m + n_) + 50;
  while (true) {
    // Step 1: a violated constraint, one of the last solution's first when warm.
    int p = -1;
    double worst = 0.0;
    for (const int i : previous_)
      if (i < m && !is_active_[static_cast<std::size_t>(i)] && slack(i) < -tolerance(i)) {
        p = i;
        break;
      }
    for (int i = 0; p < 0 && i < m; ++i) {
      if (is_active_[static_cast<std::size_t>(i)]) continue;
      const double s = slack(i);
      if (s < -tolerance(i) && s < worst) worst = s, p = i;
    }
    if (p < 0) break;  // every constraint holds: optimal
    double u_p = 0.0;
    // Step 2: steps towards satisfying p, dropping what blocks the way, until p is added.
    while (true) {
      if (++result.iterations > limit) {
        result.status = QpStatus::iteration_limit;
        return result;
      }
      const int q = static_cast<int>(active_.size());
      Eigen::VectorXd& d = dn_;
      d.noalias() = J_.transpose() * N.col(p);
      z_.setZero();
      for (int j = q; j < n_; ++j) z_ += d(j) * J_.col(j);
      for (int i = q - 1; i >= 0; --i) {  // r = R⁻¹ d_head
        double v = d(i);
        for (int j = i + 1; j < q; ++j) v -= R_(i, j) * r_(j);
        r_(i) = v / R_(i, i);
      }
      double t_dual = kInf;  // the largest step before an active multiplier reaches 0
      int drop = -1;
      for (int j = 0; j < q; ++j)
        if (r_(j) > 0.0 && u_(j) / r_(j) < t_dual) t_dual = u_(j) / r_(j), drop = j;
      const double tail_sq = d.tail(n_ - q).squaredNorm();
      const bool primal_step = tail_sq > kRelativeZero * kRelativeZero * d.squaredNorm();
      const double t_primal = primal_step ? -slack(p) / tail_sq : kInf;  // zᵀn_p = |d_tail|²
      const double t = std::min(t_dual, t_primal);
      if (t == kInf) {  // p is a combination of active normals that cannot be met: empty set
        result.status = QpStatus::infeasible;
        return result;
      }
      for (int j = 0; j < q; ++j) u_(j) -= t * r_(j);
      u_p += t;
      if (primal_step) x += t * z_;
      if (primal_step && t == t_primal) {
        if (!add_constraint(d)) {  // numerically dependent after all: treat as satisfied
          break;
        }
        u_(q) = u_p;
        active_.push_back(p);
        is_active_[static_cast<std::size_t>(p)] = 1;
        break;
      }
      is_active_[static_cast<std::size_t>(active_[static_cast<std::size_t>(drop)])] = 0;
      drop_constraint(drop);
    }
  }
  for (std::size_t j = 0; j < active_.size(); ++j) lambda_(active_[j]) = u_(static_cast<Eigen::Index>(j));
  result.status = QpStatus::optimal;
  z_.noalias() = G * x;
  result.objective = 0.5 * x.dot(z_) + a.dot(x);
  return result;
}

}  // namespace voroswarm::qp
