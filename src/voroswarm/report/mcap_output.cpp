#include "voroswarm/report/mcap_output.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "voroswarm/geometry/team_cells.hpp"
#include "voroswarm/report/mcap_writer.hpp"
#include "voroswarm/report/run_output.hpp"

namespace voroswarm::report {
namespace {

// The parts of Foxglove's published SceneUpdate schema these messages use.
constexpr const char* kSceneUpdateSchema = R"({"title": "foxglove.SceneUpdate", "type": "object", "properties": {
  "deletions": {"type": "array"},
  "entities": {"type": "array", "items": {"type": "object", "properties": {
    "timestamp": {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}},
    "frame_id": {"type": "string"}, "id": {"type": "string"},
    "lifetime": {"type": "object", "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer"}}},
    "frame_locked": {"type": "boolean"}, "metadata": {"type": "array"},
    "arrows": {"type": "array"}, "cubes": {"type": "array"}, "spheres": {"type": "array"}, "cylinders": {"type": "array"},
    "lines": {"type": "array"}, "triangles": {"type": "array"}, "texts": {"type": "array"}, "models": {"type": "array"}}}}}})";

constexpr const char* kMetricsSchema = R"({"title": "voroswarm.Metrics", "type": "object", "properties": {
  "t": {"type": "number", "description": "simulated time [s]"},
  "H": {"type": "number", "description": "eq. 3.1"}, "A": {"type": "number", "description": "eq. 3.2"},
  "E": {"type": ["number", "null"], "description": "eq. 3.3; null for an unlimited range"},
  "cvt_error": {"type": "number", "description": "eq. 5.14 [m]"}, "alive": {"type": "integer"}}})";

nlohmann::json stamp(double t_s) {
  const double sec = std::floor(t_s);
  return {{"sec", static_cast<std::int64_t>(sec)}, {"nsec", static_cast<std::int64_t>(std::llround((t_s - sec) * 1e9))}};
}

nlohmann::json point(const Vec2& p, double z) { return {{"x", p.x()}, {"y", p.y()}, {"z", z}}; }

nlohmann::json color(std::size_t k, double alpha) {
  // Okabe–Ito, as the SVG figures.
  static const double rgb[8][3] = {{0.0, 0.45, 0.70}, {0.90, 0.62, 0.0}, {0.0, 0.62, 0.45}, {0.80, 0.47, 0.65},
                                   {0.34, 0.71, 0.91}, {0.84, 0.37, 0.0}, {0.94, 0.89, 0.26}, {0.0, 0.0, 0.0}};
  const double* c = rgb[k % 8];
  return {{"r", c[0]}, {"g", c[1]}, {"b", c[2]}, {"a", alpha}};
}

nlohmann::json entity(const std::string& id, double t_s) {
  nlohmann::json e = {{"timestamp", stamp(t_s)}, {"frame_id", "world"}, {"id", id}, {"lifetime", stamp(0.0)}, {"frame_locked", false}};
  for (const char* list : {"metadata", "arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"})
    e[list] = nlohmann::json::array();
  return e;
}

nlohmann::json line_strip(const std::vector<Vec2>& ring, const nlohmann::json& rgba, double thickness) {
  nlohmann::json points = nlohmann::json::array();
  for (const Vec2& p : ring) points.push_back(point(p, 0.0));
  if (!ring.empty()) points.push_back(point(ring.front(), 0.0));
  return {{"type", 0},  // LINE_STRIP
          {"pose", {{"position", point(Vec2::Zero(), 0.0)}, {"orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 1}}}}},
          {"thickness", thickness}, {"scale_invariant", true}, {"points", std::move(points)}, {"color", rgba},
          {"colors", nlohmann::json::array()}, {"indices", nlohmann::json::array()}};
}

// An entity of one sphere of the given diameter at (p, z).
nlohmann::json marker(const std::string& id, double t_s, const Vec2& p, double z, double diameter_m, const nlohmann::json& rgba) {
  nlohmann::json e = entity(id, t_s);
  e["spheres"].push_back({{"pose", {{"position", point(p, z)}, {"orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 1}}}}},
                          {"size", {{"x", diameter_m}, {"y", diameter_m}, {"z", diameter_m}}},
                          {"color", rgba}});
  return e;
}

std::uint64_t nanoseconds(double t_s) { return static_cast<std::uint64_t>(std::llround(t_s * 1e9)); }

}  // namespace

void write_run_mcap(std::ostream& out, const scenario::Scenario& s, const sim::RunResult& r) {
  McapWriter mcap(out, "", std::string("voroswarm ") + version());
  const std::uint16_t scene = mcap.add_channel("/scene", mcap.add_schema("foxglove.SceneUpdate", "jsonschema", kSceneUpdateSchema), "json");
  const std::uint16_t metrics = mcap.add_channel("/metrics", mcap.add_schema("voroswarm.Metrics", "jsonschema", kMetricsSchema), "json");

  std::size_t next_metrics = 0;
  auto write_metrics = [&](const sim::MetricsSample& m) {
    const nlohmann::json sample = {{"t", m.t_s}, {"H", m.H}, {"A", m.A}, {"E", m.E ? nlohmann::json(*m.E) : nlohmann::json(nullptr)},
                                   {"cvt_error", m.cvt_error_m}, {"alive", m.alive}};
    mcap.add_message(metrics, nanoseconds(m.t_s), sample.dump());
  };
  const double altitude_m = s.vehicle.altitude_m;
  // With perception: at the sample of the same time, the true target and each drone's estimate,
  // a sphere of diameter 2 s (its spread) on the ground.
  std::size_t next_estimate = 0;
  auto add_perception = [&](nlohmann::json& entities, std::size_t, double t_s) {
    while (next_estimate < r.perception_t_s.size() && r.perception_t_s[next_estimate] < t_s - 1e-9) ++next_estimate;
    if (next_estimate >= r.perception_t_s.size() || std::abs(r.perception_t_s[next_estimate] - t_s) > 1e-9) return;
    const Vec2& target = r.target_W[next_estimate];
    if (target.allFinite()) entities.push_back(marker("target", t_s, target, 0.0, 2.0, {{"r", 0.8}, {"g", 0.0}, {"b", 0.0}, {"a", 1.0}}));
    const std::vector<sim::PerceptionSample>& row = r.estimates[next_estimate];
    for (std::size_t i = 0; i < row.size(); ++i)
      if (std::isfinite(row[i].x_m))
        entities.push_back(marker("estimate " + std::to_string(i), t_s, Vec2(row[i].x_m, row[i].y_m), 0.0,
                                  std::max(0.5, 2.0 * static_cast<double>(row[i].spread_m)), color(i, 0.4)));
  };
  std::vector<Vec2> positions;
  std::vector<std::size_t> drones;
  std::vector<geometry::Cell> cells;
  for (std::size_t k = 0; k < r.command_t_s.size(); ++k) {
    const double t_s = r.command_t_s[k];
    positions.clear(), drones.clear();
    for (std::size_t i = 0; i < r.tracks_W.size(); ++i) {
      const std::size_t first = i < r.track_first_sample.size() ? r.track_first_sample[i] : 0;
      if (k >= first && k - first < r.tracks_W[i].size()) positions.push_back(r.tracks_W[i][k - first]), drones.push_back(i);
    }
    geometry::build_team_cells(s.coverage.domain, positions, s.coverage.range_m, cells);
    nlohmann::json entities = nlohmann::json::array();
    nlohmann::json domain = entity("domain", t_s);
    domain["lines"].push_back(line_strip(s.coverage.domain.vertices(), {{"r", 0.2}, {"g", 0.2}, {"b", 0.2}, {"a", 1.0}}, 2.0));
    entities.push_back(std::move(domain));
    for (std::size_t j = 0; j < drones.size(); ++j) {
      nlohmann::json e = marker("drone " + std::to_string(drones[j]), t_s, positions[j], altitude_m, 1.0, color(drones[j], 1.0));
      if (!cells[j].empty()) e["lines"].push_back(line_strip(geometry::outline(cells[j], std::numbers::pi / 36.0), color(drones[j], 0.8), 1.5));
      // The horizontal velocity it commanded at its latest tick: an arrow 1 s of flight long.
      const Vec2 u = k < r.commands_W.size() && drones[j] < r.commands_W[k].size() ? r.commands_W[k][drones[j]] : Vec2::Zero();
      if (u.allFinite() && u.norm() > 1e-3) {
        const double yaw = std::atan2(u.y(), u.x());
        e["arrows"].push_back({{"pose", {{"position", point(positions[j], altitude_m)},
                                          {"orientation", {{"x", 0}, {"y", 0}, {"z", std::sin(0.5 * yaw)}, {"w", std::cos(0.5 * yaw)}}}}},
                               {"shaft_length", 0.8 * u.norm()}, {"shaft_diameter", 0.15},
                               {"head_length", 0.2 * u.norm()}, {"head_diameter", 0.4}, {"color", color(drones[j], 1.0)}});
      }
      entities.push_back(std::move(e));
    }
    add_perception(entities, k, t_s);
    for (std::size_t c = 0; c < r.virtual_tracks_W.size(); ++c)  // clusters' virtual agents ψ_k
      if (k < r.virtual_tracks_W[c].size() && r.virtual_tracks_W[c][k].allFinite())
        entities.push_back(marker("virtual agent " + std::to_string(c), t_s, r.virtual_tracks_W[c][k], altitude_m, 0.6, color(c, 0.5)));
    const nlohmann::json update = {{"deletions", nlohmann::json::array()}, {"entities", std::move(entities)}};
    // The metrics due by this sample first: the messages go out in time order.
    for (; next_metrics < r.metrics.size() && r.metrics[next_metrics].t_s <= t_s; ++next_metrics) write_metrics(r.metrics[next_metrics]);
    mcap.add_message(scene, nanoseconds(t_s), update.dump());
  }
  for (; next_metrics < r.metrics.size(); ++next_metrics) write_metrics(r.metrics[next_metrics]);
  mcap.finish();
}

}  // namespace voroswarm::report
