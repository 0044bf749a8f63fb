#include "voroswarm/report/geojson_output.hpp"

#include <nlohmann/json.hpp>

#include <numbers>
#include <stdexcept>

#include "voroswarm/geo/geojson.hpp"
#include "voroswarm/geometry/team_cells.hpp"

namespace voroswarm::report {
namespace {

nlohmann::json feature(nlohmann::json geometry, const char* kind, std::optional<std::size_t> id = std::nullopt) {
  nlohmann::json properties = {{"kind", kind}};
  if (id) properties["id"] = *id;
  return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

// A closed ring of plane points on the globe.
nlohmann::json ring(const geo::LocalFrame& frame, const std::vector<Vec2>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Vec2& p : points) out.push_back(geo::position(frame.to_globe(p)));
  if (!points.empty()) out.push_back(out.front());
  return out;
}

}  // namespace

std::string run_geojson(const scenario::Scenario& s, const sim::RunResult& r) {
  if (!s.geo) throw std::invalid_argument("run_geojson: the scenario's domain is not on the globe");
  const geo::LocalFrame frame(s.geo->reference);
  nlohmann::json features = nlohmann::json::array();
  features.push_back(feature({{"type", "Polygon"}, {"coordinates", {ring(frame, s.coverage.domain.vertices())}}}, "domain"));
  for (std::size_t i = 0; i < r.tracks_W.size(); ++i) {
    nlohmann::json line = nlohmann::json::array();
    for (const Vec2& p : r.tracks_W[i]) line.push_back(geo::position(frame.to_globe(p)));
    if (line.size() >= 2) features.push_back(feature({{"type", "LineString"}, {"coordinates", line}}, "trajectory", i));
  }
  for (std::size_t i = 0; i < r.final_W.size(); ++i)
    features.push_back(feature({{"type", "Point"}, {"coordinates", geo::position(frame.to_globe(r.final_W[i]))}}, "drone", i));
  std::vector<geometry::Cell> cells;
  geometry::build_team_cells(s.coverage.domain, r.final_W, s.coverage.range_m, cells);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].empty()) continue;
    const std::vector<Vec2> boundary = geometry::outline(cells[i], std::numbers::pi / 90.0);
    features.push_back(feature({{"type", "Polygon"}, {"coordinates", {ring(frame, boundary)}}}, "cell", i));
  }
  const geo::GeoPoint& ref = s.geo->reference;
  nlohmann::json out = {{"type", "FeatureCollection"},
                        {"reference", {{"latitude", ref.latitude_deg}, {"longitude", ref.longitude_deg}}},
                        {"features", std::move(features)}};
  return out.dump(1) + "\n";
}

}  // namespace voroswarm::report
