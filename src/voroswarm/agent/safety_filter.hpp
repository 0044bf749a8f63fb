#pragma once
// The safety filter of the agent's pipeline (thesis 4.2.4.1): the coverage command u* changed as
// little as possible so that no known neighbour comes closer than the safety distance,
//   u = argmin ½ |u − u*|²   s.t.   ḣ_j(u) >= −γ h_j  for every neighbour j   (eqs. 4.9, 4.16),
// with h_j = |p_j − p|² − D_j² (eq. 4.11, h₁ and h₃), ḣ_j ≈ −2 (p_j − p)ᵀ u (the neighbour taken
// as still, eq. 4.15) and α(h) = γ h (eq. 4.13). A small dense QP (qp::DenseQp), warm-started from
// the last tick's active set.
//
// What the agent knows is stale and noisy, so each neighbour is kept D_j away, more than D_s:
//   D_j = D_s + 2 · 3σ + v_max (a_j + T + 2 t_r)
// — each of the two position fixes off by up to 3σ per axis in the direction that matters; the
// neighbour flying at the team's speed cap towards the agent for the age a_j of its beacon and the
// control period T the command holds; both flight stacks taking t_r (the response time) to
// follow a new command. An obstacle seen (a disc of radius R_o) is kept
// D_s + R_o + 3σ + v_max (T + t_r) away (h₄ of eq. 4.12; only the agent's own fix is uncertain,
// and it does not move). A command the constraints leave no room for (boxed in) is a hover: zero.
//
// In a cluster (thesis 4.2.4) each mate j adds two terms. A hard one keeps it within the link
// range R_c (h₂ = R_c'² − |d_j|², ḣ₂ ≈ 2 d_jᵀu, R_c' = R_c − 6σ − v_max (a_j + T + 2 t_r)); a soft one
// draws it to the formation distance D_j by the CLF ν_j = (|d_j| − D_j)² (eq. 4.18):
//   ν̇_j ≈ −2 (|d_j| − D_j) d̂_jᵀ u <= −κ ν_j + ε,   ε >= 0,   cost ½ |u − u*|² + ½ w ε²   (eq. 4.21),
// one slack ε for all mates so that the safety terms, which have none, always win. (The thesis
// prints the right-hand side as +κν + ε; the decreasing form is the CLF condition of eq. 4.10.)
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "voroswarm/coverage/agent_step.hpp"
#include "voroswarm/qp/dense_qp.hpp"

namespace voroswarm::agent {

/// A disc the drone must keep clear of, as its sensors report it (world frame).
struct Obstacle {
  Vec2 center_W = Vec2::Zero();  ///< [m]
  double radius_m = 0.0;         ///< [m]
};

/// A cluster mate, for the formation terms: its index in the LocalView's neighbours and the
/// distance D_j the formation wants between the two (eq. 4.17).
struct MateTerm {
  std::size_t neighbour = 0;
  double desired_m = 0.0;  ///< [m]
};

/// The formation terms of a cluster member's filter (none: the plain safety filter).
struct FormationTerms {
  std::span<const MateTerm> mates;
  double link_range_m = std::numeric_limits<double>::infinity();  ///< R_c [m]
  double kappa_per_s = 0.1;   ///< κ (eq. 4.20) [1/s]
  double slack_weight = 1.0;  ///< w of ½ w ε²
};

struct SafetyConfig {
  bool enabled = false;             ///< the team-wide "never collide" switch
  double min_separation_m = 2.0;    ///< D_s: the true distance no two drones may come within [m]
  double gamma_per_s = 5.0;         ///< γ of α(h) = γ h (eq. 4.13) [1/s]
  double response_time_s = 0.0;     ///< t_r: how long the flight stack takes to follow a new command [s]

  /// Throws std::invalid_argument naming the field of the first value out of range.
  void validate() const;
};

/// How the filter changed one command.
struct SafetyOutcome {
  Vec2 velocity_W = Vec2::Zero();  ///< the filtered command [m/s]
  int constraints = 0;             ///< neighbours and obstacles constrained
  int active = 0;                  ///< constraints active at the solution
  bool boxed_in = false;           ///< no command met them all: hovering
  /// The least h / D² over the barrier constraints (< 0: inside a margin; ∞: none constrained).
  double min_barrier = std::numeric_limits<double>::infinity();
  double formation_nu_m2 = 0.0;    ///< the largest ν_j = (|d_j| − D_j)² over the mates [m²]
  double slack = 0.0;              ///< ε at the solution: how far the formation condition was relaxed
};

class SafetyFilter {
 public:
  SafetyFilter();
  ~SafetyFilter();
  SafetyFilter(const SafetyFilter& other);
  SafetyFilter& operator=(const SafetyFilter& other);
  SafetyFilter(SafetyFilter&&) noexcept;
  SafetyFilter& operator=(SafetyFilter&&) noexcept;

  /// u for the nominal command u* of an agent at view.p_W at now_s; each neighbour's margin from
  /// its stamp. speed_cap_m_s (the team's) and control_period_s size the margin rule above;
  /// position_sigma_m is the 1σ error per axis of a position fix. Without config.enabled the
  /// neighbours and obstacles are not constrained; the formation terms still are.
  const SafetyOutcome& filter(const SafetyConfig& config, const Vec2& nominal_W, const coverage::LocalView& view,
                              std::span<const Obstacle> obstacles, double now_s, double speed_cap_m_s,
                              double control_period_s, double position_sigma_m, const FormationTerms& formation = {});

  const SafetyOutcome& last() const { return outcome_; }

 private:
  // The solver and its matrices, made at the first enabled call: a drone without the filter
  // carries one pointer of it.
  struct Workspace;
  std::unique_ptr<Workspace> workspace_;
  SafetyOutcome outcome_;
};

}  // namespace voroswarm::agent
