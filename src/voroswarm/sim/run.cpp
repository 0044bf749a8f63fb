#include "voroswarm/sim/run.hpp"

#include <charconv>
#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "voroswarm/coverage/metrics.hpp"
#include "voroswarm/geometry/proximity_graph.hpp"
#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/sim/hemisphere_observer.hpp"
#include "voroswarm/sim/simulation.hpp"

namespace voroswarm::sim {
namespace {

// Each agent's rows, formatted by row(i, text) chunk by chunk on the pool into `pieces` (kept from
// call to call) and written in agent order: the same bytes for any thread count.
template <class Row>
void write_rows(std::ostream& out, std::size_t agents, parallel::ThreadPool* pool, std::vector<std::string>& pieces, Row&& row) {
  constexpr std::size_t kAgentsPerPiece = 1024;
  pieces.resize((agents + kAgentsPerPiece - 1) / kAgentsPerPiece);
  parallel::for_each_chunk(pool, pieces.size(), 1, [&](std::size_t from, std::size_t to, std::size_t) {
    for (std::size_t piece = from; piece < to; ++piece) {
      std::string& text = pieces[piece];
      text.clear();
      for (std::size_t i = piece * kAgentsPerPiece; i < std::min(agents, (piece + 1) * kAgentsPerPiece); ++i) row(i, text);
    }
  });
  for (const std::string& text : pieces) out << text;
}

// Fixed decimals keep trajectory files compact; 0.1 mm and 0.1 mm/s are below any noise here.
void write_trajectory_rows(std::ostream& out, const Simulation& sim, parallel::ThreadPool* pool, std::vector<std::string>& pieces) {
  const bool with_attitude = sim.scenario().vehicle.model == scenario::VehicleModel::quadrotor;
  write_rows(out, sim.size(), pool, pieces, [&](std::size_t i, std::string& line) {
    if (!sim.alive()[i]) return;
    const vehicle::VehicleState& s = sim.vehicle_state(i);
    append_fixed(line, sim.time_s(), 3);
    line += ',';
    char id[16];
    line.append(id, std::to_chars(id, id + sizeof id, sim.agent(i).id()).ptr);
    for (int k = 0; k < 3; ++k) line += ',', append_fixed(line, s.p_W[k], 4);
    for (int k = 0; k < 3; ++k) line += ',', append_fixed(line, s.v_W[k], 4);
    if (with_attitude) {
      const Eigen::Quaterniond& q = s.q_WB;
      for (const double c : {q.w(), q.x(), q.y(), q.z()}) line += ',', append_fixed(line, c, 6);
      for (int k = 0; k < 4; ++k) line += ',', append_fixed(line, s.rotor_thrust_N[k], 4);
    }
    line += '\n';
  });
}

const char* phase_name(agent::MissionPhase phase) {
  return phase == agent::MissionPhase::takeoff ? "takeoff" : phase == agent::MissionPhase::coverage ? "coverage" : "landing";
}

void append_number(std::string& line, double v) { line += format_number(v); }

void write_command_rows(std::ostream& out, const Simulation& sim, double t_s, parallel::ThreadPool* pool,
                        std::vector<std::string>& pieces) {
  write_rows(out, sim.size(), pool, pieces, [&](std::size_t i, std::string& line) {
    if (!sim.in_mission()[i]) return;
    const agent::Agent& agent = sim.agent(i);
    const agent::SetPoint& sp = agent.set_point();
    const coverage::CoverageCommand& c = agent.coverage_command();
    append_fixed(line, t_s, 3);
    line += ',' + std::to_string(agent.id()) + ',' + phase_name(sp.phase);
    for (int k = 0; k < 3; ++k) line += ',', append_fixed(line, sp.velocity_W[k], 4);
    line += ',';
    if (sp.yaw_W_rad) append_fixed(line, *sp.yaw_W_rad, 6);
    for (int k = 0; k < 2; ++k) line += ',', append_fixed(line, c.target_W[k], 4);
    line += ',', append_number(line, c.mass);
    line += ',' + std::to_string(agent.view().neighbours.size()) + '\n';
  });
}

void write_cell_rows(std::ostream& out, const Simulation& sim, double t_s, parallel::ThreadPool* pool,
                     std::vector<std::string>& pieces) {
  write_rows(out, sim.size(), pool, pieces, [&](std::size_t i, std::string& line) {
    const agent::Agent& agent = sim.agent(i);
    if (!sim.in_mission()[i] || agent.set_point().phase != agent::MissionPhase::coverage) return;
    const geometry::Cell& cell = agent.cell();
    auto row = [&](long piece, const Vec2& q, std::int32_t label) {
      append_fixed(line, t_s, 3);
      line += ',' + std::to_string(agent.id());
      for (int k = 0; k < 2; ++k) line += ',', append_fixed(line, cell.center_W[k], 4);
      line += ',', append_number(line, cell.radius_m);
      line += ',' + std::to_string(piece);
      for (int k = 0; k < 2; ++k) line += ',', append_fixed(line, q[k], 4);
      line += ',' + std::to_string(label) + '\n';
    };
    if (cell.full_disk) row(-1, cell.center_W + Vec2(cell.radius_m, 0.0), geometry::kArcPiece);
    for (std::size_t k = 0; k < cell.piece_count(); ++k) row(static_cast<long>(k), cell.vertices_W[k], cell.labels[k]);
  });
}

// The first detectable target present at t: what the perception figures and statistics compare with.
std::optional<Vec3> perceived_target_W(const Simulation& sim, double t_s) {
  const std::vector<Vec3> targets = sim.detectable_targets_W(t_s);
  if (targets.empty()) return std::nullopt;
  return targets.front();
}

void write_perception_rows(std::ostream& out, const Simulation& sim, double t_s, parallel::ThreadPool* pool,
                           std::vector<std::string>& pieces) {
  const std::optional<Vec3> target = perceived_target_W(sim, t_s);
  write_rows(out, sim.size(), pool, pieces, [&](std::size_t i, std::string& line) {
    if (!sim.in_mission()[i]) return;
    const agent::TargetTracker& tracker = sim.agent(i).tracker();
    const perception::Triangulation& last = tracker.last_triangulation();
    append_fixed(line, t_s, 3);
    line += ',' + std::to_string(sim.agent(i).id()) + ',' + perception::to_string(last.status);
    line += ',' + std::to_string(last.views) + ',' + std::to_string(last.inliers);
    const bool known = tracker.estimate().has_value();
    for (int k = 0; k < 3; ++k) {
      line += ',';
      if (known) append_fixed(line, tracker.estimate_W()[k], 4);
    }
    line += ',';
    if (known) append_fixed(line, tracker.estimate()->spread_m, 4);
    line += ',';
    if (last.has_estimate()) append_fixed(line, last.residual_rms_rad, 7);
    for (int k = 0; k < 2; ++k) {
      line += ',';
      if (target) append_fixed(line, (*target)[k], 4);
    }
    line += ',';
    if (known && target) append_fixed(line, (tracker.estimate()->q_W - target->head<2>()).norm(), 4);
    line += '\n';
  });
}

// The drones' estimates against the truth (PerceptionStats), and the series of the figure.
class PerceptionRecorder {
 public:
  void after_control_tick(const Simulation& sim) {
    for (std::size_t i = 0; i < sim.size(); ++i) {
      const std::optional<perception::Observation>& seen = sim.agent(i).tracker().sighting();
      if (sim.in_mission()[i] && seen && seen->t_s == sim.agent(i).measurement().t_s) ++sightings_;
    }
  }

  // At t_s, just after the control tick at t_s (as the commands' rows).
  void sample(const Simulation& sim, double t_s, RunResult& result, bool keep_series) {
    const std::optional<Vec3> target = perceived_target_W(sim, t_s);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<PerceptionSample> row(sim.size(), PerceptionSample{nan, nan, nan});
    for (std::size_t i = 0; i < sim.size(); ++i) {
      const std::optional<perception::TargetEstimate>& e = sim.agent(i).tracker().estimate();
      if (!sim.in_mission()[i]) continue;
      if (e) row[i] = PerceptionSample{static_cast<float>(e->q_W.x()), static_cast<float>(e->q_W.y()), static_cast<float>(e->spread_m)};
      if (!target || t_s < sim.scenario().perception.from_s) continue;
      ++samples_;
      if (!e) continue;
      errors_.push_back((e->q_W - target->head<2>()).norm());
      spreads_.push_back(e->spread_m);
    }
    if (!keep_series) return;
    result.perception_t_s.push_back(t_s);
    result.target_W.push_back(target ? Vec2(target->head<2>()) : Vec2::Constant(std::numeric_limits<double>::quiet_NaN()));
    result.estimates.push_back(std::move(row));
  }

  PerceptionStats stats() {
    PerceptionStats out;
    out.samples = samples_;
    out.sightings = sightings_;
    if (samples_ > 0) out.estimated_fraction = static_cast<double>(errors_.size()) / static_cast<double>(samples_);
    out.median_error_m = quantile(errors_, 0.5);
    out.p95_error_m = quantile(errors_, 0.95);
    out.median_spread_m = quantile(spreads_, 0.5);
    return out;
  }

 private:
  static double quantile(std::vector<double>& v, double q) {
    if (v.empty()) return 0.0;
    const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;  // nearest rank
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
  }

  std::size_t samples_ = 0;
  std::uint64_t sightings_ = 0;
  std::vector<double> errors_, spreads_;
};

std::vector<FlightState> flight_states(const Simulation& sim) {
  std::vector<FlightState> out(sim.size());
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const vehicle::VehicleState& v = sim.vehicle_state(i);
    if (!sim.alive()[i]) {
      const float nan = std::numeric_limits<float>::quiet_NaN();
      out[i] = FlightState{nan, nan, nan, nan, nan};
      continue;
    }
    const double up = std::clamp((v.q_WB * Vec3::UnitZ()).z(), -1.0, 1.0);
    out[i] = FlightState{static_cast<float>(v.p_W.z()), static_cast<float>(std::acos(up) * 180.0 / std::numbers::pi),
                         static_cast<float>(v.rotor_thrust_N.mean()), static_cast<float>(v.rotor_thrust_N.minCoeff()),
                         static_cast<float>(v.rotor_thrust_N.maxCoeff())};
  }
  return out;
}

// Each drone's commanded horizontal velocity at its last control tick; NaN out of the mission
// or before coverage.
std::vector<Vec2> commanded_velocities(const Simulation& sim) {
  std::vector<Vec2> out(sim.size(), Vec2::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const agent::SetPoint& sp = sim.set_point(i);
    if (sim.in_mission()[i] && sp.phase == agent::MissionPhase::coverage) out[i] = sp.velocity_W.head<2>();
  }
  return out;
}

class MetricsRecorder {
 public:
  explicit MetricsRecorder(const scenario::Scenario& s) : observer_(s.coverage.domain, s.coverage.density, s.coverage.range_m) {}

  /// The least distance between two drones over the samples so far, and when [m, s].
  double closest_m() const { return closest_m_; }
  double closest_t_s() const { return closest_t_s_; }
  /// The least clearance from a drone to an obstacle's edge so far, and when [m, s].
  double clearance_m() const { return clearance_m_; }
  double clearance_t_s() const { return clearance_t_s_; }

  MetricsSample sample(const Simulation& sim, parallel::ThreadPool* pool) {
    live_.clear();
    for (std::size_t i = 0; i < sim.size(); ++i)
      if (sim.in_mission()[i]) live_.push_back(sim.true_positions_W()[i]);
    MetricsSample m;
    m.t_s = sim.time_s();
    m.alive = static_cast<std::int32_t>(live_.size());
    if (live_.empty()) return m;
    const bool moving = !sim.field().is_static();
    if (moving) {  // the truth of this instant, and its ∫_Q φ
      sim.field().at(m.t_s, truth_);
      observer_.set_density(truth_);
    }
    const coverage::CoverageMetrics& c = observer_.evaluate(live_, pool);
    m.H = c.H, m.A = c.A, m.E = c.E, m.cvt_error_m = c.cvt_error_m;
    const double closest = geometry::closest_pair_distance(live_, grid_);
    if (closest < closest_m_) closest_m_ = closest, closest_t_s_ = m.t_s;
    for (const agent::Obstacle& o : sim.scenario().obstacles)
      for (const Vec2& p : live_) {
        const double clearance = (p - o.center_W).norm() - o.radius_m;
        if (clearance < clearance_m_) clearance_m_ = clearance, clearance_t_s_ = m.t_s;
      }
    if (moving) m.lag_m = lag(sim.field().target_centroid_W(m.t_s), c);
    if (const std::optional<HemisphereMetrics> h = hemisphere_.sample(sim)) m.sphere_H = h->H, m.sphere_cvt_error_m = h->cvt_error_m;
    return m;
  }

 private:
  std::optional<double> lag(const std::optional<Vec2>& targets_W, const coverage::CoverageMetrics& c) const {
    if (!targets_W) return std::nullopt;
    Vec2 weighted = Vec2::Zero();
    double mass = 0.0;
    for (std::size_t k = 0; k < live_.size(); ++k) weighted += c.agents[k].mass * live_[k], mass += c.agents[k].mass;
    if (!(mass > 0.0)) return std::nullopt;
    return (weighted / mass - *targets_W).norm();
  }

  coverage::CoverageObserver observer_;
  HemisphereObserver hemisphere_;
  std::vector<Vec2> live_;
  density::Density truth_;
  geometry::SpatialGrid grid_;
  double closest_m_ = std::numeric_limits<double>::infinity(), closest_t_s_ = 0.0;
  double clearance_m_ = std::numeric_limits<double>::infinity(), clearance_t_s_ = 0.0;
};

// Clusters, as the observer sees them: each mate pair's true distance against the formation's.
class FormationRecorder {
 public:
  double longest_m() const { return longest_m_; }
  double longest_t_s() const { return longest_t_s_; }
  double error_m() const { return error_m_; }

  void sample(const Simulation& sim) {
    const agent::FormationConfig& f = sim.scenario().clusters;
    if (!f.enabled()) return;
    members_.clear();
    for (std::size_t i = 0; i < sim.size(); ++i)
      if (sim.in_mission()[i]) members_.emplace_back(f.cluster_of(sim.agent(i).id()), i);
    std::sort(members_.begin(), members_.end());
    double squares = 0.0;
    std::size_t pairs = 0;
    for (std::size_t a = 0; a < members_.size(); ++a)
      for (std::size_t b = a + 1; b < members_.size() && members_[b].first == members_[a].first; ++b) {
        const std::size_t i = members_[a].second, j = members_[b].second;
        const double d = (sim.true_positions_W()[i] - sim.true_positions_W()[j]).norm();
        if (d > longest_m_) longest_m_ = d, longest_t_s_ = sim.time_s();
        const double e = d - f.desired_distance_m(f.slot_of(sim.agent(i).id()), f.slot_of(sim.agent(j).id()));
        squares += e * e, ++pairs;
      }
    error_m_ = pairs > 0 ? std::sqrt(squares / static_cast<double>(pairs)) : 0.0;
  }

 private:
  std::vector<std::pair<std::int32_t, std::size_t>> members_;  // (cluster, agent index)
  double longest_m_ = 0.0, longest_t_s_ = 0.0, error_m_ = 0.0;
};

std::vector<SafetySample> safety_samples(const Simulation& sim) {
  std::vector<SafetySample> out(sim.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const agent::Agent& a = sim.agent(i);
    if (!sim.in_mission()[i] || a.set_point().phase != agent::MissionPhase::coverage) {
      out[i] = SafetySample{nan, nan, nan};
      continue;
    }
    const agent::SafetyOutcome& o = a.safety();
    out[i] = SafetySample{std::isfinite(o.min_barrier) ? static_cast<float>(o.min_barrier) : nan, static_cast<float>(o.formation_nu_m2),
                          static_cast<float>(o.slack)};
  }
  return out;
}

// Each cluster's virtual agent as the freshest news among its members in the mission has it.
std::vector<Vec2> virtual_agents(const Simulation& sim) {
  const agent::FormationConfig& f = sim.scenario().clusters;
  std::vector<Vec2> psi;
  std::vector<double> stamp;
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const auto k = static_cast<std::size_t>(f.cluster_of(sim.agent(i).id()));
    if (psi.size() <= k) psi.resize(k + 1, Vec2::Constant(std::numeric_limits<double>::quiet_NaN())), stamp.resize(k + 1, agent::kNoPsiNews);
    const agent::ClusterView& c = sim.agent(i).cluster();
    if (sim.in_mission()[i] && c.psi_W && c.psi_stamp_s > stamp[k]) psi[k] = *c.psi_W, stamp[k] = c.psi_stamp_s;
  }
  return psi;
}

// Each drone's commanded horizontal velocity at its last control tick, for CommandStats.
class CommandRecorder {
 public:
  void after_control_tick(const Simulation& sim) {
    last_.resize(sim.size(), Vec2::Zero());
    known_.resize(sim.size(), 0);
    for (std::size_t i = 0; i < sim.size(); ++i) {
      const agent::SetPoint& sp = sim.set_point(i);
      if (!sim.in_mission()[i] || sp.phase != agent::MissionPhase::coverage) {
        known_[i] = 0;
        continue;
      }
      const Vec2 u = sp.velocity_W.head<2>();
      if (known_[i]) {
        variation_ += std::abs(u.norm() - last_[i].norm());
        if (u.dot(last_[i]) < 0.0) ++reversals_;
      }
      last_[i] = u, known_[i] = 1;
      ++ticks_;
    }
  }

  CommandStats stats(double control_period_s) const {
    CommandStats s;
    const double drone_s = static_cast<double>(ticks_) * control_period_s;  // drone-seconds in coverage
    if (drone_s > 0.0) {
      s.speed_variation_m_s2 = variation_ / drone_s;
      s.reversals_per_min = 60.0 * static_cast<double>(reversals_) / drone_s;
    }
    return s;
  }

 private:
  std::vector<Vec2> last_;
  std::vector<std::uint8_t> known_;
  double variation_ = 0.0;
  std::uint64_t reversals_ = 0, ticks_ = 0;
};

}  // namespace

std::optional<double> recovery_time_s(const std::vector<MetricsSample>& metrics, double t_jump_s, double band, double until_s) {
  const MetricsSample* before = nullptr;
  for (const MetricsSample& m : metrics)
    if (m.t_s < t_jump_s) before = &m;
  if (!before) return std::nullopt;
  const double half_width = band * std::abs(before->H);
  bool left = false;
  for (const MetricsSample& m : metrics) {
    if (m.t_s < t_jump_s) continue;
    if (m.t_s >= until_s) break;
    const bool inside = std::abs(m.H - before->H) <= half_width;
    if (!inside) left = true;
    if (inside && left) return m.t_s - t_jump_s;
  }
  if (!left) return 0.0;
  return std::nullopt;
}

RunResult run_scenario(const scenario::Scenario& scenario, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  Simulation sim(scenario);
  RunResult result = run_simulation(sim, options);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

RunResult run_simulation(Simulation& sim, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const scenario::Scenario& scenario = sim.scenario();
  MetricsRecorder recorder(scenario);
  FormationRecorder formation_recorder;
  CommandRecorder command_recorder;
  PerceptionRecorder perception_recorder;
  const bool perceiving = records_perception(sim);
  // The pool lives for this run; the simulation forgets it on the way out, however that is.
  std::optional<parallel::ThreadPool> pool;
  if (parallel::thread_count(options.threads) > 1 && sim.size() > 1) pool.emplace(options.threads);
  parallel::ThreadPool* const threads = pool ? &*pool : nullptr;
  struct Detach {
    Simulation& sim;
    ~Detach() { sim.set_thread_pool(nullptr); }
  } detach{sim};
  sim.set_thread_pool(threads);
  RunResult result;
  result.initial_W.assign(sim.true_positions_W().begin(), sim.true_positions_W().end());
  const bool keep_tracks = sim.size() <= options.track_limit;
  const bool keep_flight = keep_tracks && scenario.vehicle.model == scenario::VehicleModel::quadrotor;
  // A filter's barriers and a cluster's virtual agent live in the drones' minds: not recorded when
  // those run elsewhere.
  const bool keep_safety = keep_tracks && (scenario.safety.enabled || scenario.clusters.enabled()) && !sim.minds_elsewhere();
  if (options.trajectories_csv)
    *options.trajectories_csv << (scenario.vehicle.model == scenario::VehicleModel::quadrotor
                                      ? "t,id,x,y,z,vx,vy,vz,qw,qx,qy,qz,f1,f2,f3,f4\n"
                                      : "t,id,x,y,z,vx,vy,vz\n");
  if (options.commands_csv) *options.commands_csv << "t,id,phase,vx,vy,vz,yaw,target_x,target_y,mass,neighbours\n";
  if (options.cells_csv) *options.cells_csv << "t,id,cx,cy,r,piece,x,y,label\n";
  if (options.perception_csv && perceiving)
    *options.perception_csv << "t,id,status,views,inliers,x,y,z,spread,residual,target_x,target_y,error\n";
  std::vector<std::string> pieces;  // rows being formatted, kept from tick to tick
  auto last_progress = wall_start;
  while (true) {
    const std::int64_t k = sim.step_index();
    const bool last = sim.finished();
    if (Simulation::on_tick(k, sim.metrics_period()) || last) {
      result.metrics.push_back(recorder.sample(sim, threads));
      formation_recorder.sample(sim);
    }
    if (Simulation::on_tick(k, sim.log_period()) || last) {
      if (options.trajectories_csv) write_trajectory_rows(*options.trajectories_csv, sim, threads, pieces);
      if (keep_tracks) {
        result.tracks_W.resize(sim.size());
        result.track_first_sample.resize(sim.size(), 0);
        for (std::size_t i = 0; i < sim.size(); ++i) {
          if (!sim.alive()[i]) continue;
          if (result.tracks_W[i].empty()) result.track_first_sample[i] = result.command_t_s.size();
          result.tracks_W[i].push_back(sim.true_positions_W()[i]);
        }
        result.command_t_s.push_back(sim.time_s());
        result.commands_W.push_back(commanded_velocities(sim));
      }
      if (keep_flight) result.flight_t_s.push_back(sim.time_s()), result.flight.push_back(flight_states(sim));
      if (keep_safety) result.safety_t_s.push_back(sim.time_s()), result.safety.push_back(safety_samples(sim));
      if (keep_tracks && scenario.clusters.enabled() && !sim.minds_elsewhere()) {
        const std::vector<Vec2> psi = virtual_agents(sim);
        const std::size_t samples = result.command_t_s.size();  // this one included
        result.virtual_tracks_W.resize(std::max(result.virtual_tracks_W.size(), psi.size()));
        for (std::size_t c = 0; c < psi.size(); ++c) {  // a cluster that joined late: NaN before
          result.virtual_tracks_W[c].resize(samples - 1, Vec2::Constant(std::numeric_limits<double>::quiet_NaN()));
          result.virtual_tracks_W[c].push_back(psi[c]);
        }
      }
    }
    if (last) break;
    if (sim.crashes().size() == sim.size()) break;  // nobody left to fly
    if (options.stop && options.stop->load(std::memory_order_relaxed)) {
      result.interrupted = true;
      break;
    }
    const double t_s = sim.time_s();
    sim.step();
    if (Simulation::on_tick(k, sim.control_period())) {
      command_recorder.after_control_tick(sim);
      if (perceiving) perception_recorder.after_control_tick(sim);
    }
    if (Simulation::on_tick(k, sim.log_period())) {
      if (options.commands_csv) write_command_rows(*options.commands_csv, sim, t_s, threads, pieces);
      if (options.cells_csv) write_cell_rows(*options.cells_csv, sim, t_s, threads, pieces);
      if (options.perception_csv && perceiving) write_perception_rows(*options.perception_csv, sim, t_s, threads, pieces);
      if (perceiving) perception_recorder.sample(sim, t_s, result, keep_tracks);
    }
    if (options.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::milliseconds(250)) {
        options.progress(sim.time_s(), scenario.duration_s);
        last_progress = now;
      }
    }
  }
  if (options.progress) options.progress(sim.time_s(), scenario.duration_s);
  result.initial_W.assign(sim.start_positions_W().begin(), sim.start_positions_W().end());  // joined drones too
  result.final_W.assign(sim.true_positions_W().begin(), sim.true_positions_W().end());
  result.crashes.assign(sim.crashes().begin(), sim.crashes().end());
  result.simulated_s = sim.time_s();
  result.beacons_sent = sim.transport().stats().sent;
  result.beacons_delivered = sim.transport().stats().delivered;
  result.closest_approach_m = recorder.closest_m();
  result.closest_approach_t_s = recorder.closest_t_s();
  result.obstacle_clearance_m = recorder.clearance_m();
  result.obstacle_clearance_t_s = recorder.clearance_t_s();
  result.longest_link_m = formation_recorder.longest_m();
  result.longest_link_t_s = formation_recorder.longest_t_s();
  result.formation_error_m = formation_recorder.error_m();
  result.updates_sent = sim.uplink_sent();
  result.updates_delivered = sim.uplink_delivered();
  if (perceiving) result.perception = perception_recorder.stats();
  result.commands = command_recorder.stats(static_cast<double>(sim.control_period()) * scenario.time_step_s);
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace voroswarm::sim
