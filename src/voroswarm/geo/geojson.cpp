#include "voroswarm/geo/geojson.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace voroswarm::geo {
namespace {

const nlohmann::json* first_polygon(const nlohmann::json& j) {
  if (!j.is_object()) return nullptr;
  const std::string type = j.value("type", "");
  if (type == "Polygon") return &j;
  if (type == "Feature" && j.contains("geometry")) return first_polygon(j["geometry"]);
  if (type == "FeatureCollection" && j.contains("features") && j["features"].is_array())
    for (const nlohmann::json& f : j["features"])
      if (const nlohmann::json* p = first_polygon(f)) return p;
  return nullptr;
}

double degrees(const nlohmann::json& v, const char* what, std::size_t k) {
  if (!v.is_number()) throw std::invalid_argument(std::string("position ") + std::to_string(k) + ": expected a number for its " + what);
  return v.get<double>();
}

}  // namespace

std::vector<GeoPoint> read_geojson_polygon(std::string_view text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(std::string("not JSON: ") + e.what());
  }
  const nlohmann::json* polygon = first_polygon(j);
  if (polygon == nullptr) throw std::invalid_argument("no Polygon (as a geometry, a Feature or in a FeatureCollection)");
  const nlohmann::json& rings = (*polygon)["coordinates"];
  if (!rings.is_array() || rings.empty() || !rings[0].is_array()) throw std::invalid_argument("the Polygon has no outer ring");
  std::vector<GeoPoint> ring;
  for (std::size_t k = 0; k < rings[0].size(); ++k) {
    const nlohmann::json& p = rings[0][k];
    if (!p.is_array() || p.size() < 2) throw std::invalid_argument("position " + std::to_string(k) + ": expected [longitude, latitude]");
    ring.push_back(GeoPoint{degrees(p[1], "latitude", k), degrees(p[0], "longitude", k), 0.0});
  }
  if (ring.size() > 1 && ring.front().latitude_deg == ring.back().latitude_deg && ring.front().longitude_deg == ring.back().longitude_deg)
    ring.pop_back();
  return ring;
}

nlohmann::json position(const GeoPoint& p) {
  auto rounded = [](double deg) { return std::round(deg * 1e9) / 1e9; };
  return nlohmann::json::array({rounded(p.longitude_deg), rounded(p.latitude_deg)});
}

}  // namespace voroswarm::geo
