// The domain Q (docs/scenario.md, "domain"): a polygon or a square in the plane, or a field given on
// the globe (WGS84 pairs or a GeoJSON file) and mapped to the plane of a local frame about a
// reference, which the scenario keeps (Scenario::geo) so that outputs can be mapped back.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "voroswarm/geo/geojson.hpp"
#include "voroswarm/scenario/internal/key_builders.hpp"

namespace voroswarm::scenario::internal {
namespace {

// A field polygon on the globe: [[lat, lon], ...] in degrees, or a GeoJSON file's first polygon
// (its path relative to the scenario file's folder).
std::vector<geo::GeoPoint> read_geo_vertices(const YamlReader& in, const YAML::Node& domain) {
  std::vector<geo::GeoPoint> vertices;
  if (const YAML::Node wgs84 = domain["wgs84"]) {
    for (const Vec2& v : in.points(wgs84, "domain.wgs84")) vertices.push_back(geo::GeoPoint{v.x(), v.y(), 0.0});
    for (std::size_t k = 0; k < vertices.size(); ++k)
      if (!(std::abs(vertices[k].latitude_deg) <= 90.0 && std::abs(vertices[k].longitude_deg) <= 180.0))
        in.fail(wgs84, "domain.wgs84", "vertex " + std::to_string(k) + " is not [latitude, longitude] in degrees (|lat| <= 90, |lon| <= 180)");
    return vertices;
  }
  const YAML::Node file = domain["geojson"];
  std::filesystem::path path = file.as<std::string>();
  const std::filesystem::path scenario_file(in.source());
  if (path.is_relative() && std::filesystem::is_regular_file(scenario_file)) path = scenario_file.parent_path() / path;
  std::ifstream stream(path, std::ios::binary);
  if (!stream) in.fail(file, "domain.geojson", "cannot read " + path.string());
  std::ostringstream text;
  text << stream.rdbuf();
  try {
    return geo::read_geojson_polygon(text.str());
  } catch (const std::invalid_argument& e) {
    in.fail(file, "domain.geojson", path.string() + ": " + e.what());
  }
}

geometry::ConvexPolygon read_geo_domain(const YamlReader& in, const YAML::Node& domain, Scenario& s) {
  GeoDomain g;
  g.vertices = read_geo_vertices(in, domain);
  if (g.vertices.size() < 3) in.fail(domain, "domain", "a field polygon needs at least 3 vertices");
  g.reference = geo::centre_of(g.vertices);
  if (const YAML::Node r = domain["reference"]) {
    const Vec2 ll = in.point(r, "domain.reference");
    g.reference = geo::GeoPoint{ll.x(), ll.y(), 0.0};
  }
  std::vector<Vec2> plane;
  try {
    const geo::LocalFrame frame(g.reference);
    for (const geo::GeoPoint& v : g.vertices) plane.push_back(frame.to_plane(v.latitude_deg, v.longitude_deg));
    geometry::ConvexPolygon q = geometry::ConvexPolygon::from_vertices(plane);
    s.geo = std::move(g);
    return q;
  } catch (const std::invalid_argument& e) {
    in.fail(domain, "domain", std::string("the field polygon in the local frame: ") + e.what());
  }
}

geometry::ConvexPolygon read_domain(const YamlReader& in, const YAML::Node& domain, Scenario& s) {
  in.only_keys(domain, "domain", {"polygon", "square", "wgs84", "geojson", "reference"});
  const int forms = int(bool(domain["polygon"])) + int(bool(domain["square"])) + int(bool(domain["wgs84"])) + int(bool(domain["geojson"]));
  if (forms != 1) in.fail(domain, "domain", "expected exactly one of 'polygon', 'square', 'wgs84' and 'geojson'");
  if (domain["reference"] && !domain["wgs84"] && !domain["geojson"]) in.fail(domain["reference"], "domain.reference", "applies to 'wgs84' and 'geojson' only");
  s.geo.reset();
  if (domain["wgs84"] || domain["geojson"]) return read_geo_domain(in, domain, s);
  const YAML::Node polygon = domain["polygon"], square = domain["square"];
  if (square) {
    const double side = in.finite_positive(square, "domain.square");
    return geometry::ConvexPolygon::rectangle(0.0, 0.0, side, side);
  }
  const std::vector<Vec2> vertices = in.points(polygon, "domain.polygon");
  try {
    return geometry::ConvexPolygon::from_vertices(vertices);
  } catch (const std::invalid_argument& e) {
    in.fail(polygon, "domain.polygon", e.what());
  }
}

}  // namespace

Key domain_key() {
  Key k = described("domain", "{polygon: [[x, y], ...]} or {square: a} or {wgs84: [[lat, lon], ...] | geojson: FILE, reference: [lat, lon]}",
                    "m, deg", "(required)",
        "the convex area Q to cover; {square: a} is the a × a square [[0, 0], [a, 0], [a, a], [0, a]]; a field given on the "
        "globe (WGS84 degrees, or a GeoJSON file's first polygon, its path relative to the scenario's folder) is mapped to "
        "the east-north plane of a local frame about `reference` (default: the vertices' mean), and the run also writes "
        "geo.geojson in WGS84");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) { s.coverage.domain = read_domain(in, n, s); };
  k.write = [](YAML::Emitter& out, const Scenario& s) {
    if (s.geo) {
      out << YAML::BeginMap << YAML::Key << "wgs84" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const geo::GeoPoint& v : s.geo->vertices) emit_point(out, Vec2(v.latitude_deg, v.longitude_deg));
      out << YAML::EndSeq << YAML::Key << "reference" << YAML::Value;
      emit_point(out, Vec2(s.geo->reference.latitude_deg, s.geo->reference.longitude_deg));
      out << YAML::EndMap;
      return;
    }
    out << YAML::BeginMap << YAML::Key << "polygon" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const Vec2& v : s.coverage.domain.vertices()) emit_point(out, v);
    out << YAML::EndSeq << YAML::EndMap;
  };
  k.required = [](const Scenario&) { return true; };
  k.required_doc = "expected domain: {polygon: [[x, y], ...]} or {square: a}";
  k.parts = {"polygon", "square", "wgs84", "geojson", "reference"};
  return k;
}

}  // namespace voroswarm::scenario::internal
