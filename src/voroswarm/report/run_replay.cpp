#include "voroswarm/report/run_replay.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>

#include "voroswarm/geometry/team_cells.hpp"
#include "voroswarm/report/internal/csv_fields.hpp"
#include "voroswarm/report/metrics_csv.hpp"
#include "voroswarm/report/run_output.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::report {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct TrajectoryRows {
  std::vector<double> t;                       // the log samples
  std::vector<std::vector<Vec3>> positions_W;  // per sample, per id
};

// The first `count` comma-separated numbers of a line, or false.
bool leading_numbers(const std::string& line, double* out, int count) {
  const char* p = line.data();
  const char* end = p + line.size();
  for (int k = 0; k < count; ++k) {
    const auto [next, error] = std::from_chars(p, end, out[k]);
    if (error != std::errc() || !std::isfinite(out[k])) return false;
    p = next;
    if (k + 1 < count) {
      if (p == end || *p != ',') return false;
      ++p;
    }
  }
  return p == end || *p == ',';
}

TrajectoryRows read_trajectories(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw scenario::ScenarioError(path.string() + ": cannot open file (the run was made with --no-trajectories?)");
  std::string line;
  std::getline(in, line);
  if (line.rfind("t,id,x,y,z,", 0) != 0) throw scenario::ScenarioError(path.string() + ":1: expected a header starting t,id,x,y,z");
  TrajectoryRows rows;
  double f[5];
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    const double id = leading_numbers(line, f, 5) ? f[1] : -1.0;
    if (!(id >= 0.0 && id < 1e7 && id == std::floor(id)))
      throw scenario::ScenarioError(path.string() + ":" + std::to_string(number) + ": expected t,id,x,y,z,... with a whole id, got '" + line + "'");
    if (rows.t.empty() || f[0] > rows.t.back()) rows.t.push_back(f[0]), rows.positions_W.emplace_back();
    else if (f[0] < rows.t.back())
      throw scenario::ScenarioError(path.string() + ":" + std::to_string(number) + ": time " + line.substr(0, line.find(',')) + " goes backwards");
    std::vector<Vec3>& frame = rows.positions_W.back();
    const std::size_t i = static_cast<std::size_t>(id);
    if (frame.size() <= i) frame.resize(i + 1, Vec3::Constant(kNaN));
    frame[i] = Vec3(f[2], f[3], f[4]);
  }
  if (rows.t.empty()) throw scenario::ScenarioError(path.string() + ": holds no sample");
  return rows;
}

// perception.csv by sample time: the true target and each drone's estimate (x, y, spread).
struct PerceptionRows {
  std::map<double, Vec2> target_W;
  std::map<double, std::vector<Vec3>> estimates_W;
};

PerceptionRows read_perception(const fs::path& path) {
  PerceptionRows rows;
  std::ifstream in(path);
  if (!in) return rows;
  std::string line;
  std::getline(in, line);
  if (line.rfind("t,id,status,views,inliers,x,y,z,spread,residual,target_x,target_y", 0) != 0)
    throw scenario::ScenarioError(path.string() + ":1: expected the header t,id,status,views,inliers,x,y,z,spread,residual,target_x,target_y,error");
  std::vector<std::string> f;
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    internal::split_csv_line(line, f);
    auto number_at = [&](std::size_t k) { return f[k].empty() ? kNaN : std::stod(f[k]); };
    try {
      if (f.size() != 13) throw std::invalid_argument("fields");
      const double t = std::stod(f[0]);
      const auto id = static_cast<std::size_t>(std::stoul(f[1]));
      rows.target_W[t] = Vec2(number_at(10), number_at(11));
      std::vector<Vec3>& estimates = rows.estimates_W[t];
      if (estimates.size() <= id) estimates.resize(id + 1, Vec3::Constant(kNaN));
      estimates[id] = Vec3(number_at(5), number_at(6), number_at(8));
    } catch (const std::exception&) {
      throw scenario::ScenarioError(path.string() + ":" + std::to_string(number) + ": expected 13 fields of a perception row, got '" + line + "'");
    }
  }
  return rows;
}

void add_metrics(ReplayRun& r, const std::vector<sim::MetricsSample>& metrics) {
  ReplaySeries H{"H [φ·m⁴] (eq. 3.1)", {}}, A{"A (eq. 3.2)", {}}, E{"E (eq. 3.3)", {}}, cvt{"E_CVT [m] (eq. 5.14)", {}},
      alive{"drones in the mission", {}}, lag{"lag behind the targets [m]", {}}, sphere_H{"H on the hemisphere [φ·m⁴] (eq. 5.4)", {}},
      sphere_cvt{"E_CVT on the hemisphere [m] (eq. 5.14)", {}};
  bool with_E = false, with_lag = false, with_sphere = false;
  for (const sim::MetricsSample& m : metrics) {
    r.metrics_t.push_back(m.t_s);
    H.values.push_back(m.H), A.values.push_back(m.A), cvt.values.push_back(m.cvt_error_m);
    alive.values.push_back(m.alive);
    E.values.push_back(m.E ? *m.E : kNaN), with_E |= m.E.has_value();
    lag.values.push_back(m.lag_m ? *m.lag_m : kNaN), with_lag |= m.lag_m.has_value();
    sphere_H.values.push_back(m.sphere_H.value_or(kNaN)), sphere_cvt.values.push_back(m.sphere_cvt_error_m.value_or(kNaN));
    with_sphere |= m.sphere_H.has_value();
  }
  r.metrics = {std::move(H), std::move(A)};
  if (with_E) r.metrics.push_back(std::move(E));
  r.metrics.push_back(std::move(cvt));
  if (with_lag) r.metrics.push_back(std::move(lag));
  if (with_sphere) r.metrics.push_back(std::move(sphere_H)), r.metrics.push_back(std::move(sphere_cvt));
  r.metrics.push_back(std::move(alive));
}

// Each drone's true cell among those in the world at the frame.
std::vector<std::vector<Vec3>> frame_cells(const scenario::Scenario& s, const std::vector<Vec3>& frame) {
  std::vector<Vec2> positions;
  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (frame[i].allFinite()) positions.emplace_back(frame[i].head<2>()), ids.push_back(i);
  std::vector<geometry::Cell> cells;
  geometry::build_team_cells(s.coverage.domain, positions, s.coverage.range_m, cells);
  std::vector<std::vector<Vec3>> out(frame.size());
  for (std::size_t j = 0; j < ids.size(); ++j)
    for (const Vec2& p : geometry::outline(cells[j], std::numbers::pi / 36.0)) out[ids[j]].emplace_back(p.x(), p.y(), 0.0);
  return out;
}

}  // namespace

ReplayRun read_run_replay(const fs::path& dir, const RunReplayOptions& options) {
  if (!fs::is_directory(dir)) throw scenario::ScenarioError(dir.string() + ": not a run folder");
  const scenario::Scenario s = scenario::load_scenario((dir / "scenario.yaml").string());
  TrajectoryRows rows = read_trajectories(dir / "trajectories.csv");
  ReplayRun r;
  r.name = (s.name.empty() ? std::string("run") : s.name) + ", seed " + std::to_string(s.seed);
  r.domain_W = s.coverage.domain.vertices();
  for (const agent::Obstacle& o : s.obstacles) r.obstacles_W.emplace_back(o.center_W, o.radius_m);
  r.altitude_m = s.vehicle.altitude_m;
  // A mission that leaves its altitude (take-off, landing, the hemisphere) is drawn as flown.
  r.own_altitude = s.vehicle.takeoff || s.hemisphere.enabled();
  const agent::AgentConfig briefing = scenario::agent_config(s);
  if (s.hemisphere.enabled()) r.hemisphere_centre_W = briefing.hemisphere.centre_W;
  std::size_t drones = 0;  // the highest id in any sample, and one
  for (const auto& frame : rows.positions_W) drones = std::max(drones, frame.size());
  const std::size_t samples = rows.t.size();
  const std::size_t frames = std::max<std::size_t>(2, std::min(options.max_frames, options.max_positions / std::max<std::size_t>(1, drones)));
  const std::size_t stride = (samples + frames - 1) / frames;
  const density::TimeVaryingDensity field = s.coverage.field();
  const PerceptionRows seen = read_perception(dir / "perception.csv");
  for (std::size_t k = 0; k < samples; k += stride) {
    if (k + stride >= samples) k = samples - 1;  // the last sample always
    std::vector<Vec3>& frame = rows.positions_W[k];
    frame.resize(drones, Vec3::Constant(kNaN));
    const bool on_hemisphere = briefing.mission.phase_at(rows.t[k]) == agent::MissionPhase::hemisphere;
    if (r.hemisphere_centre_W) r.hemisphere_radius_m.push_back(on_hemisphere ? briefing.hemisphere.radius_at(rows.t[k]) : kNaN);
    if (drones <= options.max_cells)  // no planar cells on the hemisphere
      r.cells_W.push_back(on_hemisphere ? std::vector<std::vector<Vec3>>(drones) : frame_cells(s, frame));
    r.t.push_back(rows.t[k]);
    r.positions_W.push_back(std::move(frame));
    if (!field.is_static() || r.plane_densities.empty()) r.plane_densities.push_back(field.at(rows.t[k]));
    r.density_of_frame.push_back(r.plane_densities.size() - 1);
    if (seen.target_W.empty()) continue;
    const auto target = seen.target_W.find(rows.t[k]);
    const auto estimates = seen.estimates_W.find(rows.t[k]);
    r.target_W.push_back(target == seen.target_W.end() ? Vec2::Constant(kNaN) : target->second);
    r.estimates_W.push_back(estimates == seen.estimates_W.end() ? std::vector<Vec3>{} : estimates->second);
    r.estimates_W.back().resize(drones, Vec3::Constant(kNaN));
  }
  add_metrics(r, read_metrics_csv(dir / "metrics.csv"));
  return r;
}

fs::path write_replay_page(const fs::path& dir, const fs::path& page) {
  const ReplayRun run = read_run_replay(dir);
  const fs::path out = page.empty() ? dir / "run.html" : page;
  write_text_file(out, replay_html({run}, "voroswarm replay: " + run.name));
  return out;
}

}  // namespace voroswarm::report
