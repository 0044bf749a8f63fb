#include "voroswarm/sim/simulation.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/sim/spawn.hpp"
#include "voroswarm/vehicle/quadrotor.hpp"
#include "voroswarm/vehicle/single_integrator.hpp"

namespace voroswarm::sim {
namespace {

std::unique_ptr<vehicle::Vehicle> make_vehicle(const scenario::Scenario& s, const std::optional<vehicle::QuadrotorConfig>& flight,
                                               const Vec3& start_W) {
  if (flight) return std::make_unique<vehicle::Quadrotor>(*flight, start_W, 0.0);
  return std::make_unique<vehicle::SingleIntegrator>(start_W, scenario::vehicle_speed_cap(s), s.vehicle.quadrotor.heading);
}

const char* divergence_hint(const scenario::Scenario& s) {
  return s.vehicle.model == scenario::VehicleModel::quadrotor
             ? "the flight stack diverged; check vehicle.mass, vehicle.inertia, vehicle.drag and vehicle.gains"
             : "the coverage loop diverged; check controller.gain against controller.rate";
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : std::numeric_limits<double>::infinity();
}

std::string gigabytes(double bytes) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f GB", bytes / 1e9);
  return b;
}

// Each agent's neighbours at the start, when the team is most crowded: those within reach (the
// lesser of radio.range and what can bound its cell) in the area the team starts in.
double neighbours_per_agent(const scenario::Scenario& s, double relevance_m) {
  const double reach = std::min(s.radio.range_m, relevance_m);
  double area = s.coverage.domain.area();
  if (s.team.positions_W.empty()) area = std::min(area, std::numbers::pi * s.team.spawn_radius_m * s.team.spawn_radius_m);
  const double share = std::isfinite(reach) && area > 0.0 ? std::min(1.0, std::numbers::pi * reach * reach / area) : 1.0;
  return (s.team.count - 1.0) * share;
}

double relevance_of(const scenario::Scenario& s) { return agent::relevance_range_m(scenario::agent_config(s)); }

double view_bytes(const scenario::Scenario& s, double relevance_m) {
  return 400.0 * s.team.count * neighbours_per_agent(s, relevance_m) + 20e3 * s.team.count;
}

// Refuses, before anything is allocated, a team whose views of each other cannot fit.
void check_memory(const scenario::Scenario& s) {
  const double relevance_m = relevance_of(s);
  const double need = view_bytes(s, relevance_m), have = physical_memory_bytes();
  if (need <= 0.8 * have) return;
  const auto shown = [](double v) { return std::isfinite(v) ? format_number(std::round(v)) : std::string(".inf"); };
  throw scenario::ScenarioError(scenario::blame(s, "team.count", {"team.count"}) + std::to_string(s.team.count) + " agents would each hold about " +
                                shown(neighbours_per_agent(s, relevance_m)) + " neighbours (radio.range = " +
                                shown(s.radio.range_m) + " m; a cell can be bounded by neighbours " + shown(relevance_m) +
                                " m away): about " + gigabytes(need) + ", more than the " + gigabytes(have) +
                                " of this machine can hold; give a finite radio.range or sensing.range, a speed cap, or fewer agents");
}

}  // namespace

double estimated_view_bytes(const scenario::Scenario& s) { return view_bytes(s, relevance_of(s)); }

std::optional<std::string> divergence(const vehicle::VehicleState& s, const Vec2& lo, const Vec2& hi, double margin_m,
                                      double ceiling_m) {
  // One sum first, the usual answer without a test per value: a NaN or an infinity anywhere makes
  // it non-finite (a finite state whose sum overflows only asks the parts in vain).
  if (!std::isfinite(s.p_W.sum() + s.v_W.sum() + s.q_WB.coeffs().sum() + s.rotor_thrust_N.sum())) {
    if (!s.p_W.allFinite()) return "position is not finite";
    if (!s.v_W.allFinite()) return "velocity is not finite";
    if (!s.q_WB.coeffs().allFinite()) return "attitude is not finite";
    if (!s.rotor_thrust_N.allFinite()) return "rotor thrust is not finite";
  }
  const double outside = (lo - s.p_W.head<2>()).cwiseMax(s.p_W.head<2>() - hi).maxCoeff();
  if (outside > margin_m || s.p_W.z() > ceiling_m || s.p_W.z() < -margin_m)
    return "ran away to (" + format_number(s.p_W.x()) + ", " + format_number(s.p_W.y()) + ", " + format_number(s.p_W.z()) +
           ") m, more than " + format_number(margin_m) + " m outside the domain";
  return std::nullopt;
}

Simulation::Simulation(const scenario::Scenario& scenario, std::unique_ptr<SimulatedTransport> transport)
    : scenario_(scenario), transport_(std::move(transport)) {
  const scenario::Scenario& s = scenario_;
  scenario::validate(s);
  check_memory(s);
  if (!transport_) transport_ = std::make_unique<Radio>(s.radio, s.seed);
  config_ = std::make_shared<const agent::AgentConfig>(scenario::agent_config(s));
  mission_ = config_->mission;
  field_ = s.coverage.field();
  operator_field_ = s.perception.enabled ? field_.without_detectable() : field_;
  if (s.perception.enabled) detector_.emplace(s.perception);
  total_steps_ = static_cast<std::int64_t>(std::llround(s.duration_s / s.time_step_s));
  control_period_ = scenario::steps_per_period(s.controller.rate_hz, s.time_step_s, "controller.rate");
  beacon_period_ = scenario::steps_per_period(s.radio.rate_hz, s.time_step_s, "radio.rate");
  log_period_ = scenario::steps_per_period(s.log_rate_hz, s.time_step_s, "log_rate");
  metrics_period_ = scenario::steps_per_period(s.metrics_rate_hz, s.time_step_s, "metrics_rate");
  if (!field_.is_static()) {
    uplink_period_ = scenario::steps_per_period(s.uplink.rate_hz, s.time_step_s, "uplink.rate");
    uplink_.emplace(s.uplink, s.uplink.position_W.value_or(s.coverage.domain.centroid()), s.seed);
  }
  p_true_W_ = initial_positions(s);
  start_W_ = p_true_W_;
  // A vehicle this far from the domain has run away: a domain's diagonal, and at least 100 m.
  runaway_margin_m_ = std::max(100.0, (s.coverage.domain.box_hi() - s.coverage.domain.box_lo()).norm());
  ceiling_m_ = s.vehicle.altitude_m + runaway_margin_m_;
  if (s.hemisphere.enabled()) {  // room above the top of the largest hemisphere
    double radius_m = config_->hemisphere.radius_m;
    for (const agent::RadiusChange& c : config_->hemisphere.radius_changes) radius_m = std::max(radius_m, c.radius_m);
    ceiling_m_ = std::max(ceiling_m_, config_->hemisphere.centre_W.z() + radius_m + runaway_margin_m_);
  }
  const std::size_t n = p_true_W_.size();
  const auto joins = static_cast<std::size_t>(
      std::count_if(s.events.begin(), s.events.end(), [](const scenario::TeamEvent& e) { return e.kind == scenario::TeamEvent::Kind::join; }));
  alive_.assign(n, 1);
  in_mission_.assign(n, 1);
  landing_.assign(n, 0);
  gust_W_.assign(n, Vec3::Zero());
  seen_.resize(n);
  if (detector_) boxes_.resize(n);
  if (s.vehicle.model == scenario::VehicleModel::quadrotor) flight_ = scenario::quadrotor_config(s);
  // One snapshot of the mission's density, shared by every agent's belief (never the truth the
  // observer measures on, which stays in the scenario); with targets, the density at take-off.
  briefing_ = std::make_shared<const density::Density>(operator_field_.at(0.0));
  for (auto* v : {&alive_, &in_mission_, &landing_}) v->reserve(n + joins);
  gust_W_.reserve(n + joins);
  p_true_W_.reserve(n + joins);
  agents_.reserve(n + joins);
  vehicles_.reserve(n + joins);
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = static_cast<agent::AgentId>(i);
    ids_.push_back(id);
    slot_of_id_.push_back(static_cast<std::int32_t>(i));
    agents_.emplace_back(id, config_, agent::DensityBelief{briefing_, 0.0});
    noise_.emplace_back(s.seed, RandomPurpose::position_noise, i);
    wind_noise_.emplace_back(s.seed, RandomPurpose::wind, i);
    if (detector_) detection_noise_.emplace_back(s.seed, RandomPurpose::detection, i);
    const Vec3 start_W(p_true_W_[i].x(), p_true_W_[i].y(), s.vehicle.takeoff ? 0.0 : s.vehicle.altitude_m);
    vehicles_.push_back(make_vehicle(s, flight_, start_W));
  }
  next_join_id_ = static_cast<agent::AgentId>(n);
  set_points_.resize(n);
}

void Simulation::set_thread_pool(parallel::ThreadPool* pool) {
  pool_ = pool;
  transport_->share_delivery(pool);
}

namespace {
// Agents per chunk of shared-out work: a tick costs microseconds, a flight step far less.
constexpr std::size_t kTicksPerChunk = 64, kFlightsPerChunk = 512;
// A landing vehicle of a failed drone this low is on the ground, and leaves the world.
constexpr double kLandedAltitude_m = 0.05;
}  // namespace

// Events due by now (an event at t happens at the first step at or after t).
void Simulation::apply_events(double now_s) {
  const std::vector<scenario::TeamEvent>& events = scenario_.events;
  for (; next_event_ < events.size() && events[next_event_].t_s <= now_s + 1e-9; ++next_event_) {
    const scenario::TeamEvent& e = events[next_event_];
    if (e.kind == scenario::TeamEvent::Kind::join) {
      join(e.at_W, now_s);
    } else {
      fail(e);
    }
  }
}

// The drone's software stops: no beacon, no tick, out of the metrics. Its vehicle then holds
// still, descends, or leaves at once.
void Simulation::fail(const scenario::TeamEvent& event) {
  const auto slot = static_cast<std::size_t>(slot_of_id_[static_cast<std::size_t>(event.id)]);
  if (!in_mission_[slot]) return;  // crashed before it could fail
  in_mission_[slot] = 0;
  switch (event.then) {
    case scenario::TeamEvent::Then::drop:
      alive_[slot] = 0;
      break;
    case scenario::TeamEvent::Then::hover:
      vehicles_[slot]->set_velocity_reference(Vec3::Zero());
      break;
    case scenario::TeamEvent::Then::land:
      landing_[slot] = 1;
      vehicles_[slot]->set_velocity_reference(Vec3(0.0, 0.0, -scenario_.vehicle.climb_rate_m_s));
      break;
  }
}

// A new drone, briefed with the density of the moment, at the mission's altitude (on the ground
// with take-off: it climbs while it covers).
void Simulation::join(const Vec2& at_W, double now_s) {
  const std::size_t slot = size();
  const agent::AgentId id = next_join_id_++;
  ids_.push_back(id);
  if (slot_of_id_.size() <= static_cast<std::size_t>(id)) slot_of_id_.resize(static_cast<std::size_t>(id) + 1, -1);
  slot_of_id_[static_cast<std::size_t>(id)] = static_cast<std::int32_t>(slot);
  const auto briefing = operator_field_.is_static() ? briefing_ : std::make_shared<const density::Density>(operator_field_.at(now_s));
  agents_.emplace_back(id, config_, agent::DensityBelief{briefing, now_s});
  set_points_.emplace_back();
  noise_.emplace_back(scenario_.seed, RandomPurpose::position_noise, slot);
  wind_noise_.emplace_back(scenario_.seed, RandomPurpose::wind, slot);
  if (detector_) detection_noise_.emplace_back(scenario_.seed, RandomPurpose::detection, slot), boxes_.emplace_back();
  gust_W_.push_back(Vec3::Zero());
  seen_.emplace_back();
  p_true_W_.push_back(at_W);
  start_W_.push_back(at_W);
  alive_.push_back(1);
  in_mission_.push_back(1);
  landing_.push_back(0);
  vehicles_.push_back(make_vehicle(scenario_, flight_, Vec3(at_W.x(), at_W.y(), scenario_.vehicle.takeoff ? 0.0 : scenario_.vehicle.altitude_m)));
}

// The ground station: a snapshot of the truth at its rate, and what is due handed to the drones
// that still listen.
void Simulation::uplink(double now_s) {
  if (on_tick(step_, uplink_period_)) uplink_->send(now_s, operator_field_.at(now_s));
  uplink_->deliver(now_s, ids_, p_true_W_, in_mission_, [this](std::size_t slot, const agent::DensityBelief& belief) {
    if (crew_) crew_->update_belief(slot, belief);
    else agents_[slot].update_belief(belief);
    if (uplink_listener_) uplink_listener_(ids_[slot], belief.stamp_s);
  });
}

std::vector<Vec3> Simulation::detectable_targets_W(double t_s) const {
  std::vector<Vec3> out;
  for (const density::MovingTarget& t : field_.targets)
    if (t.detectable && t.present(t_s)) out.emplace_back(t.mean_W(t_s).x(), t.mean_W(t_s).y(), scenario_.perception.detector.target_height_m);
  return out;
}

// Each drone's fix (and attitude, exact: the autopilot's estimator), the obstacles in its range
// and, with perception, the boxes of its camera's image.
void Simulation::sense(double now_s) {
  const double sigma = scenario_.noise.position_m;
  if (detector_) targets_now_W_ = detectable_targets_W(now_s);
  parallel::for_each_chunk(pool_, size(), kFlightsPerChunk, [&](std::size_t from, std::size_t to, std::size_t) {
    for (std::size_t i = from; i < to; ++i) {
      if (!in_mission_[i]) continue;
      const Vec2 p_W = sigma > 0.0 ? Vec2(p_true_W_[i] + sigma * noise_[i].normal2()) : p_true_W_[i];
      const vehicle::VehicleState& truth = vehicles_[i]->state();
      const agent::Measurement measurement{now_s, p_W, truth.p_W.z(), truth.q_WB};
      if (crew_) crew_->measure(i, measurement);
      else agents_[i].measure(measurement);
      if (!scenario_.obstacles.empty()) see_obstacles(i);
      if (detector_) {
        detector_->detect(truth, targets_now_W_, now_s, detection_noise_[i], boxes_[i]);
        if (crew_) crew_->see(i, boxes_[i]);
        else agents_[i].see(boxes_[i]);
      }
    }
  });
}

// The obstacles whose edge lies within sensing range of the drone's true position.
void Simulation::see_obstacles(std::size_t i) {
  std::vector<agent::Obstacle>& seen = seen_[i];
  seen.clear();
  for (const agent::Obstacle& o : scenario_.obstacles)
    if ((o.center_W - p_true_W_[i]).norm() - o.radius_m <= scenario_.coverage.range_m) seen.push_back(o);
  if (crew_) crew_->see_obstacles(i, seen);
  else agents_[i].see_obstacles(seen);
}

void Simulation::broadcast(double now_s) {
  transport_->place_antennas(ids_, p_true_W_, in_mission_);
  if (crew_) {
    crew_->beacons(step_, now_s, in_mission_, beacons_);
    for (std::size_t i = 0; i < size(); ++i)
      if (in_mission_[i] && beacons_[i]) transport_->send(*beacons_[i]);
    return;
  }
  for (std::size_t i = 0; i < size(); ++i)
    if (in_mission_[i]) transport_->send(agents_[i].beacon(now_s));
}

void Simulation::control(double now_s) {
  set_points_.resize(size());
  auto fly_on = [&](std::size_t i, const agent::SetPoint& set_point) {
    set_points_[i] = set_point;
    vehicles_[i]->set_velocity_reference(set_point.velocity_W);
    if (set_point.yaw_W_rad) vehicles_[i]->set_heading_reference(*set_point.yaw_W_rad);
  };
  if (crew_) {
    crew_->tick(step_, now_s, in_mission_, answers_);
    for (std::size_t i = 0; i < size(); ++i) {
      if (!in_mission_[i]) continue;
      agent::SetPoint hold = set_points_[i];  // no answer: hold still, heading held
      hold.velocity_W = Vec3::Zero(), hold.yaw_W_rad.reset();
      fly_on(i, answers_[i] ? *answers_[i] : hold);
    }
    return;
  }
  parallel::for_each_chunk(pool_, size(), kTicksPerChunk, [&](std::size_t from, std::size_t to, std::size_t) {
    for (std::size_t i = from; i < to; ++i)
      if (in_mission_[i]) fly_on(i, agents_[i].tick(now_s));
  });
}

void Simulation::blow_wind() {
  const scenario::WindConfig& w = scenario_.wind;
  // First-order Gauss–Markov gusts, exact discretisation: g ← φ g + σ √(1 − φ²) n.
  const double phi = std::exp(-scenario_.time_step_s / w.gust_time_constant_s);
  const double kick = w.gust_std_m_s * std::sqrt(1.0 - phi * phi);
  parallel::for_each_chunk(pool_, size(), kFlightsPerChunk, [&](std::size_t from, std::size_t to, std::size_t) {
    for (std::size_t i = from; i < to; ++i) {
      if (!alive_[i]) continue;
      if (kick > 0.0) {
        const Vec2 a = wind_noise_[i].normal2(), b = wind_noise_[i].normal2();
        gust_W_[i] = phi * gust_W_[i] + kick * Vec3(a.x(), a.y(), b.x());
      }
      vehicles_[i]->set_wind(w.velocity_W + gust_W_[i]);
    }
  });
}

void Simulation::fly_vehicles() {
  const double after_s = static_cast<double>(step_ + 1) * scenario_.time_step_s;
  const geometry::ConvexPolygon& q = scenario_.coverage.domain;
  auto diverged = [&](std::size_t i) {
    return divergence(vehicles_[i]->state(), q.box_lo(), q.box_hi(), runaway_margin_m_, ceiling_m_);
  };
  diverged_.assign(size(), 0);
  parallel::for_each_chunk(pool_, size(), kFlightsPerChunk, [&](std::size_t from, std::size_t to, std::size_t) {
    for (std::size_t i = from; i < to; ++i) {
      if (!alive_[i]) continue;
      vehicles_[i]->step(scenario_.time_step_s);
      if (diverged(i)) {
        diverged_[i] = 1;  // p_true_W_ keeps the last sound position
      } else {
        p_true_W_[i] = vehicles_[i]->state().p_W.head<2>();
        if (landing_[i] && vehicles_[i]->state().p_W.z() <= kLandedAltitude_m) alive_[i] = 0;  // down: it leaves
      }
    }
  });
  for (std::size_t i = 0; i < size(); ++i) {  // in agent order, whatever thread found them
    if (!diverged_[i]) continue;
    alive_[i] = in_mission_[i] = 0;
    crashes_.push_back(Crash{ids_[i], after_s, *diverged(i) + " (" + divergence_hint(scenario_) + ")"});
  }
}

void Simulation::step() { fly(); }  // fly() thinks first when the step has not

void Simulation::think() {
  if (finished() || thought_) return;
  const double now_s = time_s();
  apply_events(now_s);
  const bool control_tick = on_tick(step_, control_period_);
  if (control_tick) sense(now_s);
  if (control_tick && crew_) crew_->sensed(step_, now_s, in_mission_);
  if (on_tick(step_, beacon_period_)) broadcast(now_s);
  transport_->deliver(now_s, [this](agent::AgentId receiver, std::span<const agent::Beacon* const> beacons) {
    const auto id = static_cast<std::size_t>(receiver);
    if (id >= slot_of_id_.size() || slot_of_id_[id] < 0) return;
    const auto slot = static_cast<std::size_t>(slot_of_id_[id]);
    if (!in_mission_[slot]) return;
    if (crew_) {
      for (const agent::Beacon* beacon : beacons) crew_->receive(slot, *beacon);
      return;
    }
    agent::Agent& agent = agents_[slot];
    for (const agent::Beacon* beacon : beacons) agent.receive(*beacon);
  });
  if (uplink_) uplink(now_s);
  if (control_tick) control(now_s);
  thought_ = true;
}

void Simulation::fly() {
  if (finished()) return;
  if (!thought_) think();
  if (scenario_.wind.gust_std_m_s > 0.0 || !scenario_.wind.velocity_W.isZero()) blow_wind();
  fly_vehicles();
  thought_ = false;
  ++step_;
}

}  // namespace voroswarm::sim
