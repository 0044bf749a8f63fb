#include "voroswarm/report/run_output.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/report/geojson_output.hpp"
#include "voroswarm/report/metrics_csv.hpp"
#include "voroswarm/report/plots.hpp"
#include "voroswarm/report/run_folder.hpp"

namespace voroswarm::report {
namespace {

std::string positions_csv(const std::vector<Vec2>& p) {
  std::string out = "id,x,y\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out += std::to_string(i) + "," + format_number(p[i].x()) + "," + format_number(p[i].y()) + "\n";
  return out;
}

nlohmann::json sample_json(const sim::MetricsSample& m) {
  nlohmann::json out = {{"t", m.t_s}, {"H", m.H}, {"A", m.A}, {"E", m.E ? nlohmann::json(*m.E) : nlohmann::json(nullptr)},
                        {"cvt_error", m.cvt_error_m}, {"alive", m.alive}, {"lag", m.lag_m ? nlohmann::json(*m.lag_m) : nlohmann::json(nullptr)}};
  if (m.sphere_H) out["sphere_H"] = *m.sphere_H, out["sphere_cvt_error"] = *m.sphere_cvt_error_m;
  return out;
}

// How the team tracked: the commands' oscillation for any run; with targets, the mean lag, the
// ground station's counts and H's recovery after each jump.
nlohmann::json tracking_json(const scenario::Scenario& s, const sim::RunResult& r) {
  nlohmann::json out = {{"speed_variation", r.commands.speed_variation_m_s2}, {"reversals_per_min", r.commands.reversals_per_min}};
  if (s.coverage.targets.empty()) return out;
  double lag = 0.0;
  std::size_t lags = 0;
  for (const sim::MetricsSample& m : r.metrics)
    if (m.lag_m) lag += *m.lag_m, ++lags;
  out["mean_lag"] = lags > 0 ? nlohmann::json(lag / static_cast<double>(lags)) : nlohmann::json(nullptr);
  out["updates_sent"] = r.updates_sent;
  out["updates_delivered"] = r.updates_delivered;
  nlohmann::json& recoveries = out["recoveries"] = nlohmann::json::array();
  std::vector<double> jumps;  // of every target, in time order: each recovery ends at the next jump
  for (const density::MovingTarget& t : s.coverage.targets)
    for (const density::TargetPath::Jump& j : t.path.jumps)
      if (j.t_s <= r.simulated_s) jumps.push_back(j.t_s);
  std::sort(jumps.begin(), jumps.end());
  for (std::size_t k = 0; k < jumps.size(); ++k) {
    const double until = k + 1 < jumps.size() ? jumps[k + 1] : std::numeric_limits<double>::infinity();
    const std::optional<double> seconds = sim::recovery_time_s(r.metrics, jumps[k], 0.05, until);
    recoveries.push_back({{"t", jumps[k]}, {"seconds", seconds ? nlohmann::json(*seconds) : nlohmann::json(nullptr)}});
  }
  return out;
}

}  // namespace

const char* version() { return VOROSWARM_VERSION; }

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  OutputFile file(path);
  file.stream() << text;
  file.commit();
}

std::string summary_json(const scenario::Scenario& s, const sim::RunResult& r) {
  nlohmann::json out;
  out["version"] = version();
  out["status"] = r.failed() ? "failed" : r.interrupted ? "interrupted" : "complete";
  out["name"] = s.name;
  out["seed"] = s.seed;
  out["agents"] = r.initial_W.size();
  out["simulated_time"] = r.simulated_s;
  out["final"] = r.metrics.empty() ? nlohmann::json(nullptr) : sample_json(r.metrics.back());
  if (s.hemisphere.enabled()) {  // the last sample on the hemisphere, before the drones left it
    const auto last = std::find_if(r.metrics.rbegin(), r.metrics.rend(), [](const sim::MetricsSample& m) { return m.sphere_H.has_value(); });
    out["hemisphere"] = last == r.metrics.rend() ? nlohmann::json(nullptr) : sample_json(*last);
  }
  out["crashed"] = nlohmann::json::array();
  for (const sim::Crash& c : r.crashes) out["crashed"].push_back({{"id", c.id}, {"t", c.t_s}, {"reason", c.reason}});
  out["beacons_sent"] = r.beacons_sent;
  out["beacons_delivered"] = r.beacons_delivered;
  out["tracking"] = tracking_json(s, r);
  out["closest_approach"] = std::isfinite(r.closest_approach_m)
                                ? nlohmann::json{{"distance", r.closest_approach_m}, {"t", r.closest_approach_t_s}}
                                : nlohmann::json(nullptr);
  if (!s.obstacles.empty())
    out["obstacle_clearance"] = {{"distance", r.obstacle_clearance_m}, {"t", r.obstacle_clearance_t_s}};
  if (s.clusters.enabled())
    out["formation"] = {{"cluster_size", s.clusters.cluster_size},
                        {"longest_link", {{"distance", r.longest_link_m}, {"t", r.longest_link_t_s}}},
                        {"link_range", std::isfinite(s.clusters.link_range_m) ? nlohmann::json(s.clusters.link_range_m) : nlohmann::json(nullptr)},
                        {"formation_error", r.formation_error_m}};
  if (s.perception.enabled) {
    const sim::PerceptionStats& p = r.perception;
    out["perception"] = {{"samples", p.samples},
                         {"estimated_fraction", p.estimated_fraction},
                         {"median_error", p.median_error_m},
                         {"p95_error", p.p95_error_m},
                         {"median_spread", p.median_spread_m},
                         {"sightings", p.sightings}};
  }
  out["wall_time"] = r.wall_s;
  out["real_time_factor"] = r.real_time_factor();
  return out.dump(2) + "\n";
}

void write_run_outputs(const std::filesystem::path& dir, const scenario::Scenario& s, const sim::RunResult& r, bool cells_figure) {
  write_text_file(dir / "scenario.yaml", scenario::to_yaml(s));
  std::ostringstream metrics;
  write_metrics_csv(metrics, r.metrics, s.hemisphere.enabled());
  write_text_file(dir / "metrics.csv", metrics.str());
  write_text_file(dir / "initial_positions.csv", positions_csv(r.initial_W));
  write_text_file(dir / "final_positions.csv", positions_csv(r.final_W));
  const std::string title = (s.name.empty() ? std::string("run") : s.name) + ", seed " + std::to_string(s.seed);
  write_text_file(dir / "metrics.svg", metrics_svg(r.metrics, title));
  if (cells_figure) write_text_file(dir / "cells.svg", cells_svg(s, r, title + ": final cells and trajectories"));
  if (!r.flight.empty()) write_text_file(dir / "flight.svg", flight_svg(s, r, title + ": flight"));
  if (cells_figure && !r.commands_W.empty()) write_text_file(dir / "commands.svg", commands_svg(s, r, title + ": commands"));
  if (cells_figure && !r.safety.empty()) write_text_file(dir / "safety.svg", safety_svg(s, r, title + ": safety filter"));
  if (cells_figure && !r.estimates.empty()) write_text_file(dir / "perception.svg", perception_svg(s, r, title + ": the target's estimates"));
  if (s.geo) write_text_file(dir / "geo.geojson", run_geojson(s, r));
  write_text_file(dir / "summary.json", summary_json(s, r));
}

}  // namespace voroswarm::report
