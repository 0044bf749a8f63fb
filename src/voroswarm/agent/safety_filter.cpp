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
  if (!(response_time_s >= 0.0 && std::isfinite(response_time_s)))
    throw std::invalid_argument("response_time: expected a finite number >= 0, got " + format_number(response_time_s));
}

// One solver per shape: (u_x, u_y) for the plain filter, (u_x, u_y, ε) with formation terms.
struct SafetyFilter::Workspace {
  qp::DenseQp plain{2}, with_slack{3};
  Eigen::MatrixXd G = Eigen::MatrixXd::Identity(3, 3), N;
  Eigen::VectorXd a = Eigen::VectorXd::Zero(3), b, x2 = Eigen::VectorXd::Zero(2), x3 = Eigen::VectorXd::Zero(3);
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
                                          double control_period_s, double position_sigma_m, const FormationTerms& formation) {
  outcome_ = SafetyOutcome{};
  outcome_.velocity_W = nominal_W;
  const std::size_t barriers = config.enabled ? view.neighbours.size() + obstacles.size() : 0;
  const std::size_t mates = formation.mates.size();
  const std::size_t most = barriers + 2 * mates + (mates > 0 ? 1 : 0);
  if (most == 0) return outcome_;
  if (!workspace_) workspace_ = std::make_unique<Workspace>();
  Workspace& w = *workspace_;
  // Columns of N and entries of b grow to the most constraints ever met, then stay.
  if (static_cast<std::size_t>(w.N.cols()) < most) w.N.resize(3, static_cast<Eigen::Index>(std::max<std::size_t>(most, 2 * w.N.cols())));
  if (static_cast<std::size_t>(w.b.size()) < most) w.b.resize(w.N.cols());
  const double cap = std::isfinite(speed_cap_m_s) ? speed_cap_m_s : 0.0;  // uncapped: no motion margin known
  const double gamma = config.gamma_per_s;
  const double period = control_period_s, response = config.response_time_s;  // T, t_r
  Eigen::Index column = 0;
  auto constraint = [&](const Vec2& normal, double slack_coefficient, double bound) {  // nᵀu + c ε >= bound
    w.N(0, column) = normal.x(), w.N(1, column) = normal.y(), w.N(2, column) = slack_coefficient;
    w.b(column++) = bound;
  };
  auto keep_away = [&](const Vec2& d, double margin) {  // −2 dᵀu >= −γ (|d|² − margin²)
    const double h = d.squaredNorm() - margin * margin;
    constraint(-2.0 * d, 0.0, -gamma * h);
    outcome_.min_barrier = std::min(outcome_.min_barrier, h / (margin * margin));
  };
  auto age_of = [&](std::size_t j) { return std::max(0.0, now_s - view.neighbour_stamps_s[j]); };
  if (config.enabled) {
    for (std::size_t j = 0; j < view.neighbours.size(); ++j)
      keep_away(view.neighbours[j].p_W - view.p_W, config.min_separation_m + 6.0 * position_sigma_m + cap * (age_of(j) + period + 2.0 * response));
    for (const Obstacle& o : obstacles)
      keep_away(o.center_W - view.p_W, config.min_separation_m + o.radius_m + 3.0 * position_sigma_m + cap * (period + response));
  }
  for (const MateTerm& mate : formation.mates) {
    const Vec2 d = view.neighbours[mate.neighbour].p_W - view.p_W;
    if (std::isfinite(formation.link_range_m)) {  // 2 dᵀu >= −γ (R_c'² − |d|²)
      const double reach =
          std::max(0.0, formation.link_range_m - 6.0 * position_sigma_m - cap * (age_of(mate.neighbour) + period + 2.0 * response));
      const double h = reach * reach - d.squaredNorm();
      constraint(2.0 * d, 0.0, -gamma * h);
      outcome_.min_barrier = std::min(outcome_.min_barrier, reach > 0.0 ? h / (reach * reach) : -1.0);
    }
    const double distance = d.norm();
    if (!(distance > 1e-9)) continue;  // on top of each other: no direction to draw along
    const double e = distance - mate.desired_m, nu = e * e;  // 2 e d̂ᵀu + ε >= κ ν
    constraint((2.0 * e / distance) * d, 1.0, formation.kappa_per_s * nu);
    outcome_.formation_nu_m2 = std::max(outcome_.formation_nu_m2, nu);
  }
  if (mates > 0) constraint(Vec2::Zero(), 1.0, 0.0);  // ε >= 0
  outcome_.constraints = static_cast<int>(column);
  w.a.head<2>() = -nominal_W;
  qp::QpResult r;
  if (mates == 0) {
    r = w.plain.solve(w.G.topLeftCorner(2, 2), w.a.head(2), w.N.topLeftCorner(2, column), w.b.head(column), w.x2, true);
  } else {
    w.G(2, 2) = formation.slack_weight;
    r = w.with_slack.solve(w.G, w.a, w.N.leftCols(column), w.b.head(column), w.x3, true);
  }
  if (r.status != qp::QpStatus::optimal) {
    outcome_.velocity_W = Vec2::Zero();
    outcome_.boxed_in = true;
    return outcome_;
  }
  const Eigen::VectorXd& x = mates == 0 ? w.x2 : w.x3;
  outcome_.velocity_W = Vec2(x(0), x(1));
  outcome_.slack = mates == 0 ? 0.0 : x(2);
  outcome_.active = static_cast<int>((mates == 0 ? w.plain : w.with_slack).active_set().size());
  return outcome_;
}

}  // namespace voroswarm::agent
