#include "voroswarm/agent/agent.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::agent {
namespace {

void prefixed(const char* prefix, auto&& check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(prefix) + e.what());
  }
}

}  // namespace

void AgentConfig::validate() const {
  if (!(sensing_range_m > 0.0))
    throw std::invalid_argument("sensing_range: expected a number > 0, got " + format_number(sensing_range_m));
  if (!(neighbour_timeout_s > 0.0))
    throw std::invalid_argument("neighbour_timeout: expected a number > 0, got " + format_number(neighbour_timeout_s));
  if (!(max_speed_m_s > 0.0)) throw std::invalid_argument("max_speed: expected a number > 0, got " + format_number(max_speed_m_s));
  if (!(position_sigma_m >= 0.0 && std::isfinite(position_sigma_m)))
    throw std::invalid_argument("position_sigma: expected a finite number >= 0, got " + format_number(position_sigma_m));
  prefixed("law.", [&] { law.validate(); });
  prefixed("mission.", [&] { mission.validate(); });
  prefixed("heading.", [&] { heading.validate(); });
  prefixed("safety.", [&] { safety.validate(); });
  if (!(control_period_s > 0.0 && std::isfinite(control_period_s)))
    throw std::invalid_argument("control_period: expected a finite number > 0, got " + format_number(control_period_s));
}

double relevance_range_m(const AgentConfig& c) {
  const double speed_m_s = std::min(c.max_speed_m_s, c.law.max_speed);
  return 2.0 * c.sensing_range_m + 1.1 * speed_m_s * c.neighbour_timeout_s + 8.0 * std::sqrt(2.0) * c.position_sigma_m;
}

Agent::Agent(AgentId id, AgentConfig config, DensityBelief belief) : config_(std::move(config)), belief_(std::move(belief)) {
  if (id < 0) throw std::invalid_argument("agent id: expected a number >= 0, got " + std::to_string(id));
  config_.validate();
  if (!belief_.snapshot) throw std::invalid_argument("belief: expected a density, got none");
  view_.self_id = id;
  set_point_.altitude_m = config_.mission.altitude_m;
  relevance_m_ = agent::relevance_range_m(config_);
}

void Agent::update_view(double now_s) {
  inbox_.refresh(now_s - config_.neighbour_timeout_s);
  view_.p_W = measurement_.p_W;
  view_.t_s = measurement_.t_s;
  view_.neighbours.clear();
  view_.neighbour_velocities_W.clear();
  view_.neighbour_stamps_s.clear();
  for (const Beacon& b : inbox_.neighbours()) {
    view_.neighbours.push_back(geometry::NeighbourPosition{b.sender_id, b.p_W});
    view_.neighbour_velocities_W.push_back(b.v_W);
    view_.neighbour_stamps_s.push_back(b.sent_s);
  }
}

double Agent::vertical_velocity(MissionPhase phase) const {
  const MissionPlan& m = config_.mission;
  if (phase == MissionPhase::landing) return -m.climb_rate_m_s;
  return std::clamp(m.altitude_m - measurement_.altitude_m, -m.climb_rate_m_s, m.climb_rate_m_s);
}

const SetPoint& Agent::tick(double now_s) {
  update_view(now_s);
  const MissionPhase phase = config_.mission.phase_at(now_s);
  set_point_.phase = phase;
  set_point_.velocity_W = Vec3(0.0, 0.0, vertical_velocity(phase));
  set_point_.yaw_W_rad.reset();
  if (phase != MissionPhase::coverage) {
    command_ = coverage::CoverageCommand{};
    command_.target_W = view_.p_W;
    return set_point_;
  }
  const coverage::CoverageProblem problem{&config_.domain, &belief_.density(), config_.sensing_range_m, config_.law};
  command_ = coverage::agent_step(problem, view_, workspace_, cell_);
  set_point_.velocity_W.head<2>() = filter(command_.velocity_W, now_s);
  set_point_.yaw_W_rad = heading_to_face(config_.heading, view_.p_W, command_.target_W);
  return set_point_;
}

Vec2 Agent::filter(const Vec2& velocity_W, double now_s) {
  if (!config_.safety.enabled) return velocity_W;
  const double cap = std::min(config_.max_speed_m_s, config_.law.max_speed);
  const Vec2 safe = safety_.filter(config_.safety, velocity_W, view_, obstacles_, now_s, cap, config_.control_period_s,
                                   config_.position_sigma_m).velocity_W;
  return coverage::saturate(safe, config_.law.max_speed);
}

Beacon Agent::beacon(double now_s) const {
  return Beacon{id(), measurement_.p_W, set_point_.velocity_W.head<2>(), now_s};
}

}  // namespace voroswarm::agent
