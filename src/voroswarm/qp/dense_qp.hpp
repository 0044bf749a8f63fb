#pragma once
// A small dense convex quadratic program, solved by the dual active-set method of Goldfarb and
// Idnani (Math. Programming 27, 1983):
//   minimise ½ xᵀ G x + aᵀ x   subject to   n_iᵀ x >= b_i,  i = 1 … m,
// G symmetric positive definite, a few variables (the safety filter has 3) and tens of
// constraints. The dual method starts at the unconstrained minimum −G⁻¹a and adds the most violated
// constraint at a time, dropping those whose multiplier would turn negative; every iterate is dual
// feasible, so it ends at the optimum or proves the feasible set empty. It keeps G = L Lᵀ and the
// QR factors of L⁻¹ N_A (N_A the active normals) and updates them by Givens rotations.
//
// No allocation per solve: the workspace is sized by the constructor for n variables and grows
// only when a problem with more constraints than ever before comes. A solve may start from the
// active set of the previous one (warm start): those constraints are tried first.
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace voroswarm::qp {

enum class QpStatus {
  optimal,     ///< x is the minimiser, multipliers >= 0 on the active set
  infeasible,  ///< no x satisfies every constraint (a certificate was found)
  ill_posed,   ///< G not positive definite, or a non-finite number in the problem
  iteration_limit,  ///< stopped after the iteration cap (cycling on degenerate data)
};

const char* to_string(QpStatus status);

struct QpResult {
  QpStatus status = QpStatus::ill_posed;
  double objective = 0.0;  ///< ½ xᵀGx + aᵀx at x (optimal only)
  int iterations = 0;      ///< constraints added and dropped
};

class DenseQp {
 public:
  /// A solver for problems of `variables` unknowns.
  explicit DenseQp(int variables);

  /// Solves with G (n × n), a (n), and constraints N (n × m, one normal a column) x >= b (m).
  /// x is written on success (optimal); multipliers() and active_set() describe the solution. The
  /// arguments may be blocks of larger storage: nothing is copied.
  QpResult solve(const Eigen::Ref<const Eigen::MatrixXd>& G, const Eigen::Ref<const Eigen::VectorXd>& a,
                 const Eigen::Ref<const Eigen::MatrixXd>& N, const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::VectorXd& x,
                 bool warm_start = false);

  /// The constraint indices active at the last solution, in the order they were added.
  const std::vector<int>& active_set() const { return active_; }
  /// λ_i for each constraint of the last solve (0 for the inactive ones).
  const Eigen::VectorXd& multipliers() const { return lambda_; }

 private:
  bool cholesky(const Eigen::Ref<const Eigen::MatrixXd>& G);
  bool add_constraint(const Eigen::VectorXd& d);  // d = Jᵀ n_p
  void drop_constraint(int k);                    // k-th of the active set

  int n_;
  Eigen::MatrixXd J_, R_;     // J = L⁻ᵀ Q (n × n); R upper triangular, q × q in its top-left
  Eigen::VectorXd d_, dn_, z_, r_, u_;  // work: rotated and plain Jᵀn_p, the primal and dual steps, multipliers of the active set
  Eigen::VectorXd lambda_;
  std::vector<int> active_, previous_;
  std::vector<unsigned char> is_active_;
  Eigen::MatrixXd L_;  // G = L Lᵀ
};

}  // namespace voroswarm::qp
