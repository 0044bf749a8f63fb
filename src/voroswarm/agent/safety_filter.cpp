#include "voroswarm/agent/safety_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::agent {

void SafetyConfig::validate() const {
  if (!(min_separation_m > 0.0 && std::isfinite(min_separation_m)))
    throw std::invalid_argument("min_separation: expected a finite number > 0, got " + format_number(min_separation_m));
  if (!(gamma_per_s > 0.0 && std::isfinite(gamma_per_s)))
    throw std::invalid_argument("gamma: expected a finite number > 0, got " + format_number(gamma_per_s));
}

struct SafetyFilter::Workspace {
  qp::DenseQp qp{2};
  Eigen::MatrixXd G = Eigen::MatrixXd::Identity(2, 2), N;
  Eigen::VectorXd a = Eigen::VectorXd::Zero(2), b, u = Eigen::VectorXd::Zero(2);
};

SafetyFilter::SafetyFilter() = default;
SafetyFilter::~SafetyFilter() = default;
SafetyFilter::SafetyFilter(SafetyFilter&&) noexcept = default;
SafetyFilter& SafetyFilter::operator=(SafetyFilter&&) noexcept = default;
SafetyFilter::SafetyFilter(const SafetyFilter& other)
    : workspace_(other.workspace_ ? std::make_unique<Workspace>(*other.workspace_) : nullptr), outcome_(other.outcome_) {}
SafetyFilter& SafetyFilter::operator=(const SafetyFilter& other) {
  if (this != &other) {
    workspace_ = other.workspace_ ? std::make_unique<Workspace>(*other.workspace_) : nullptr;
    outcome_ = other.outcome_;
  }
  return *this;
}

const SafetyOutcome& SafetyFilter::filter(const SafetyConfig& config, const Vec2& nominal_W, const coverage::LocalView& view,
                                          std::span<const Obstacle> obstacles, double now_s, double speed_cap_m_s,
                                          double control_period_s, double position_sigma_m) {
  outcome_ = SafetyOutcome{};
  outcome_.velocity_W = nominal_W;
  const std::size_t m = view.neighbours.size() + obstacles.size();
  if (!config.enabled || m == 0) return outcome_;
  if (!workspace_) workspace_ = std::make_unique<Workspace>();
  Eigen::MatrixXd& N = workspace_->N;
  Eigen::VectorXd &b = workspace_->b, &a = workspace_->a, &u = workspace_->u;
  // Columns of N and entries of b grow to the most constraints ever met, then stay.
  if (static_cast<std::size_t>(N.cols()) < m) N.resize(2, static_cast<Eigen::Index>(std::max<std::size_t>(m, 2 * N.cols())));
  if (static_cast<std::size_t>(b.size()) < m) b.resize(N.cols());
  const double cap = std::isfinite(speed_cap_m_s) ? speed_cap_m_s : 0.0;  // uncapped: no motion margin known
  outcome_.min_barrier = std::numeric_limits<double>::infinity();
  auto keep_away = [&](std::size_t column, const Vec2& d, double margin) {  // −2 dᵀu >= −γ (|d|² − margin²)
    const double h = d.squaredNorm() - margin * margin;
    N(0, static_cast<Eigen::Index>(column)) = -2.0 * d.x();
    N(1, static_cast<Eigen::Index>(column)) = -2.0 * d.y();
    b(static_cast<Eigen::Index>(column)) = -config.gamma_per_s * h;
    outcome_.min_barrier = std::min(outcome_.min_barrier, h / (margin * margin));
  };
  for (std::size_t j = 0; j < view.neighbours.size(); ++j) {
    const double age = std::max(0.0, now_s - view.neighbour_stamps_s[j]);
    keep_away(j, view.neighbours[j].p_W - view.p_W,
              config.min_separation_m + 6.0 * position_sigma_m + cap * (age + control_period_s));
  }
  for (std::size_t k = 0; k < obstacles.size(); ++k)
    keep_away(view.neighbours.size() + k, obstacles[k].center_W - view.p_W,
              config.min_separation_m + obstacles[k].radius_m + 3.0 * position_sigma_m + cap * control_period_s);
  outcome_.constraints = static_cast<int>(m);
  a = -nominal_W;
  const auto cols = static_cast<Eigen::Index>(m);
  const qp::QpResult r = workspace_->qp.solve(workspace_->G, a, N.leftCols(cols), b.head(cols), u, true);
  if (r.status != qp::QpStatus::optimal) {
    outcome_.velocity_W = Vec2::Zero();
    outcome_.boxed_in = true;
    return outcome_;
  }
  outcome_.velocity_W = Vec2(u(0), u(1));
  outcome_.active = static_cast<int>(workspace_->qp.active_set().size());
  return outcome_;
}

}  // namespace voroswarm::agent
