#include "voroswarm/agent/agent.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "voroswarm/agent/internal/prefetch.hpp"
#include "voroswarm/agent/internal/prefixed.hpp"
#include "voroswarm/geometry/angle.hpp"
#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::agent {

using internal::prefixed;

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
  prefixed("hemisphere.", [&] { hemisphere.validate(); });
  prefixed("heading.", [&] { heading.validate(); });
  prefixed("safety.", [&] { safety.validate(); });
  prefixed("formation.", [&] { formation.validate(); });
  if (perception.enabled) prefixed("perception.", [&] { perception.validate(); });
  if (!(control_period_s > 0.0 && std::isfinite(control_period_s)))
    throw std::invalid_argument("control_period: expected a finite number > 0, got " + format_number(control_period_s));
}

double relevance_range_m(const AgentConfig& c) {
  if (c.formation.enabled() || c.perception.enabled || std::isfinite(c.mission.hemisphere_start_s))
    return std::numeric_limits<double>::infinity();
  const double speed_m_s = std::min(c.max_speed_m_s, c.law.max_speed);
  return 2.0 * c.sensing_range_m + 1.1 * speed_m_s * c.neighbour_timeout_s + 8.0 * std::sqrt(2.0) * c.position_sigma_m;
}

Agent::Agent(AgentId id, AgentConfig config, DensityBelief belief)
    : Agent(id, std::make_shared<const AgentConfig>(std::move(config)), std::move(belief)) {}

Agent::Agent(AgentId id, std::shared_ptr<const AgentConfig> config, DensityBelief belief)
    : config_(std::move(config)), belief_(std::move(belief)) {
  if (id < 0) throw std::invalid_argument("agent id: expected a number >= 0, got " + std::to_string(id));
  if (!config_) throw std::invalid_argument("config: expected a configuration, got none");
  config_->validate();
  if (!belief_.snapshot) throw std::invalid_argument("belief: expected a density, got none");
  view_.self_id = id;
  inbox_.keep_sightings(config_->perception.enabled);
  set_point_.altitude_m = config_->mission.altitude_m;
  relevance_m_ = agent::relevance_range_m(*config_);
}

void Agent::see(std::span<const perception::Detection> detections) {
  if (!config_->perception.enabled) return;
  const Vec3 p_WB(measurement_.p_W.x(), measurement_.p_W.y(), measurement_.altitude_m);
  tracker_.see(config_->perception, detections, perception::camera_pose(config_->perception.mount, p_WB, measurement_.q_WB));
}

void Agent::update_view(double now_s) {
  internal::prefetch_lines<internal::Access::write>(std::span(view_.neighbours));  // about the size it will take
  internal::prefetch_lines<internal::Access::write>(std::span(view_.neighbour_stamps_s));
  inbox_.refresh(now_s - config_->neighbour_timeout_s);
  view_.p_W = measurement_.p_W;
  view_.t_s = measurement_.t_s;
  const std::span<const NeighbourReport> heard = inbox_.neighbours();
  view_.neighbours.resize(heard.size());
  view_.neighbour_stamps_s.resize(heard.size());
  for (std::size_t k = 0; k < heard.size(); ++k) {
    view_.neighbours[k] = geometry::NeighbourPosition{heard[k].sender_id, heard[k].p_W};
    view_.neighbour_stamps_s[k] = heard[k].sent_s;
  }
}

double Agent::vertical_velocity(MissionPhase phase) const {
  const MissionPlan& m = config_->mission;
  if (phase == MissionPhase::landing) return -m.climb_rate_m_s;
  return std::clamp(m.altitude_m - measurement_.altitude_m, -m.climb_rate_m_s, m.climb_rate_m_s);
}

const SetPoint& Agent::tick(double now_s) {
  update_view(now_s);
  covers_estimate_ = false;
  if (config_->perception.enabled) {
    tracker_.update(config_->perception, config_->domain, inbox_.sightings(), now_s);
    covers_estimate_ = tracker_.cover(config_->perception, belief_.density(), now_s);
  }
  const MissionPhase phase = config_->mission.phase_at(now_s);
  set_point_.phase = phase;
  set_point_.velocity_W = Vec3(0.0, 0.0, vertical_velocity(phase));
  set_point_.yaw_W_rad.reset();
  if (phase == MissionPhase::hemisphere) {
    cover_hemisphere(now_s);
    return set_point_;
  }
  if (phase != MissionPhase::coverage) {
    command_ = coverage::CoverageCommand{};
    command_.target_W = view_.p_W;
    return set_point_;
  }
  if (config_->formation.enabled())
    cover_in_cluster(now_s);
  else
    cover(now_s);
  return set_point_;
}

const SetPoint& Agent::land() {
  set_point_.phase = MissionPhase::landing;
  set_point_.velocity_W = Vec3(0.0, 0.0, vertical_velocity(MissionPhase::landing));
  set_point_.yaw_W_rad.reset();
  command_ = coverage::CoverageCommand{};
  command_.target_W = view_.p_W;
  return set_point_;
}

namespace {
// The cell's scratch buffers, one set per thread rather than per agent: they hold nothing from
// one tick to the next, and a simulated team's ticks on one thread then share buffers that stay
// in cache instead of each agent's own set coming in from memory.
geometry::CellWorkspace& cell_scratch() {
  thread_local geometry::CellWorkspace workspace;
  return workspace;
}
}  // namespace

void Agent::cover(double now_s) {
  const coverage::CoverageProblem problem{&config_->domain, &covered_density(), config_->sensing_range_m, config_->law};
  command_ = coverage::agent_step(problem, view_, cell_scratch(), cell_);
  set_point_.velocity_W.head<2>() = filter(command_.velocity_W, now_s);
  set_point_.yaw_W_rad =
      config_->perception.enabled ? perception_heading() : heading_to_face(config_->heading, view_.p_W, command_.target_W);
}

void Agent::cover_hemisphere(double now_s) {
  const HemisphereConfig& h = config_->hemisphere;
  neighbours_3d_W_.clear();
  for (const NeighbourReport& b : inbox_.neighbours()) neighbours_3d_W_.emplace_back(b.p_W.x(), b.p_W.y(), b.altitude_m);
  const coverage::sphere::HemisphereProblem problem{.centre_W = h.centre_W,
                                                    .radius_m = h.radius_at(now_s),
                                                    .density = &h.density,
                                                    .subdivisions = h.subdivisions,
                                                    .method = h.centroid,
                                                    .min_elevation_rad = h.min_elevation_rad,
                                                    .sensing_angle_rad = h.sensing_angle_at(now_s),
                                                    .gain_per_s = config_->law.gain,
                                                    .max_speed_m_s = std::min(config_->max_speed_m_s, config_->law.max_speed)};
  const Vec3 p_W(view_.p_W.x(), view_.p_W.y(), measurement_.altitude_m);
  hemisphere_command_ = coverage::sphere::hemisphere_step(problem, p_W, neighbours_3d_W_, hemisphere_workspace_);
  cell_.clear();
  command_ = coverage::CoverageCommand{};
  command_.velocity_W = hemisphere_command_.velocity_W.head<2>();
  command_.target_W = hemisphere_command_.target_W.head<2>();
  command_.mass = hemisphere_command_.mass;
  command_.target = hemisphere_command_.has_cell ? coverage::TargetKind::density_centroid : coverage::TargetKind::none;
  set_point_.velocity_W = hemisphere_command_.velocity_W;
  // The camera on the object (fig. 5.9), whatever the team's heading mode; within
  // heading.min_distance of straight above it the bearing is position noise, and the heading held.
  HeadingConfig camera = config_->heading;
  camera.mode = HeadingMode::face_point;
  camera.point_W = h.centre_W.head<2>();
  set_point_.yaw_W_rad = heading_to_face(camera, view_.p_W, view_.p_W);
}

std::optional<double> Agent::perception_heading() const {
  // Thesis 4.1.4: ψ* from the target's horizontal bearing; without an estimate, 45° ahead of the
  // current heading, so that the drone turns on the spot at its heading controller's pace.
  const Vec3 x_B = measurement_.q_WB * Vec3::UnitX();
  const double yaw_now = std::atan2(x_B.y(), x_B.x());
  if (!tracker_.estimate()) return wrap_angle(yaw_now + 0.25 * std::numbers::pi);
  HeadingConfig camera = config_->heading;
  camera.mode = HeadingMode::face_point;
  camera.point_W = tracker_.estimate()->q_W;
  return heading_to_face(camera, view_.p_W, view_.p_W);
}

void Agent::cover_in_cluster(double now_s) {
  const FormationConfig& f = config_->formation;
  cluster_.update(f, id(), view_.p_W, inbox_.neighbours(), inbox_.news(), now_s - config_->neighbour_timeout_s);
  cell_.clear();
  command_ = coverage::CoverageCommand{};
  if (cluster_.leads) advance_virtual_agent(now_s);
  const Vec2 psi_W = cluster_.psi_W.value_or(cluster_.centroid_W);
  // Eq. 4.22: the cluster moved as a rigid body, its centroid G_k steered to ψ_k.
  command_.velocity_W = coverage::saturate(config_->law.gain * (psi_W - cluster_.centroid_W), config_->law.max_speed);
  command_.target_W = psi_W;
  const FormationTerms terms{cluster_.mates, f.link_range_m, f.kappa_per_s, f.slack_weight};
  set_point_.velocity_W.head<2>() = filter(command_.velocity_W, now_s, terms);
  HeadingConfig camera = config_->heading;  // the camera on ψ_k, whatever the team's heading mode
  camera.mode = HeadingMode::face_centroid;
  set_point_.yaw_W_rad = heading_to_face(camera, view_.p_W, psi_W);
}

void Agent::advance_virtual_agent(double now_s) {
  const FormationConfig& f = config_->formation;
  const auto k = static_cast<std::size_t>(cluster_.cluster);
  if (k < f.paths.size()) {
    cluster_.psi_W = f.paths[k].position(now_s, now_s);
  } else {
    // Eqs. 4.23–4.25: Lloyd on ψ_k's cell of radius ρ among the ψ_j heard of, one control period.
    if (!cluster_.psi_W) cluster_.psi_W = cluster_.centroid_W;
    virtual_view_.self_id = cluster_.cluster;
    virtual_view_.p_W = *cluster_.psi_W;
    virtual_view_.t_s = now_s;
    virtual_view_.neighbours.assign(cluster_.other_psis_W.begin(), cluster_.other_psis_W.end());
    virtual_view_.neighbour_stamps_s.assign(cluster_.other_psis_W.size(), now_s);
    const coverage::CoverageProblem problem{&config_->domain, &covered_density(), f.radius_m, config_->law};
    const coverage::CoverageCommand moved = coverage::agent_step(problem, virtual_view_, cell_scratch(), cell_);
    *cluster_.psi_W += config_->control_period_s * moved.velocity_W;
    command_.mass = moved.mass;
    command_.area_m2 = moved.area_m2;
    command_.target = moved.target;
  }
  cluster_.psi_stamp_s = now_s;
}

Vec2 Agent::filter(const Vec2& velocity_W, double now_s, const FormationTerms& formation) {
  if (!config_->safety.enabled && formation.mates.empty()) return velocity_W;
  const double cap = std::min(config_->max_speed_m_s, config_->law.max_speed);
  auto filtered = [&](const Vec2& nominal_W) {
    return safety_.filter(config_->safety, nominal_W, view_, obstacles_, now_s, cap, config_->control_period_s, config_->position_sigma_m,
                          formation);
  };
  safety_outcome_ = filtered(velocity_W);
  // Held up: the barriers cancel nearly all of a command that is not small, the symmetric
  // deadlock of barrier filters (two drones head-on, a drone square against an obstacle). The
  // command turned 45° clockwise is tried too and kept if it gets further: every drone turns the
  // same way, so two that meet head-on pass each other on the right.
  const double speed = velocity_W.norm(), small = std::isfinite(cap) ? kHeldUp * cap : 0.0;
  if (safety_outcome_.velocity_W.norm() < kHeldUp * speed && speed > small) {
    const double c = std::sqrt(0.5);
    const SafetyOutcome& turned = filtered(Vec2(c * velocity_W.x() + c * velocity_W.y(), -c * velocity_W.x() + c * velocity_W.y()));
    if (turned.velocity_W.norm() > safety_outcome_.velocity_W.norm()) safety_outcome_ = turned;
  }
  return coverage::saturate(safety_outcome_.velocity_W, config_->law.max_speed);
}

Beacon Agent::beacon(double now_s) const {
  const bool news = cluster_.psi_W.has_value();
  Beacon b{.sender_id = id(),
           .sent_s = now_s,
           .p_W = measurement_.p_W,
           .v_W = set_point_.velocity_W.head<2>(),
           .altitude_m = measurement_.altitude_m,
           .psi_stamp_s = news ? cluster_.psi_stamp_s : kNoPsiNews,
           .psi_W = cluster_.psi_W.value_or(Vec2::Zero())};
  const std::optional<perception::Observation>& seen = tracker_.sighting();
  if (seen && now_s - seen->t_s <= config_->perception.triangulation.max_age_s) {
    b.seen_from_W = seen->sensor_W;
    b.seen_azimuth_rad = seen->bearing.azimuth_rad;
    b.seen_elevation_rad = seen->bearing.elevation_rad;
    b.seen_s = seen->t_s;
  }
  return b;
}

}  // namespace voroswarm::agent
