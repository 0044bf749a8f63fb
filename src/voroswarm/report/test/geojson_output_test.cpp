// A field given on the globe: read from WGS84 or GeoJSON, covered in the local frame, and the run
// mapped back (geo.geojson), read back here with an independent parser and GeographicLib.
#include "voroswarm/report/geojson_output.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <GeographicLib/Geodesic.hpp>
#include <filesystem>
#include <fstream>
#include <map>

#include "voroswarm/geo/local_frame.hpp"

namespace voroswarm::report {
namespace {

constexpr const char* kField = R"(
name: field
duration: 5
domain: {wgs84: [[23.9012, 53.3021], [23.9020, 53.3138], [23.9101, 53.3141], [23.9095, 53.3019]]}
sensing: {range: 150}
team: {count: 5, spawn: {radius: 100}}
controller: {max_speed: 5}
)";

TEST(GeoDomain, AFieldInWgs84IsCoveredInItsLocalFrameAndReadsBackEqual) {
  const scenario::Scenario s = scenario::parse_scenario(kField, "field.yaml");
  ASSERT_TRUE(s.geo.has_value());
  EXPECT_NEAR(s.coverage.domain.area() / geo::geodesic_area_m2(s.geo->vertices), 1.0, 1e-6);
  EXPECT_NEAR(s.geo->reference.latitude_deg, (23.9012 + 23.9020 + 23.9101 + 23.9095) / 4, 1e-12);
  const scenario::Scenario again = scenario::parse_scenario(scenario::to_yaml(s), "resolved.yaml");
  EXPECT_EQ(again.coverage.domain.vertices(), s.coverage.domain.vertices());
  EXPECT_EQ(scenario::to_yaml(again), scenario::to_yaml(s));
}

TEST(GeoDomain, BadFieldsNameTheKey) {
  auto message = [](const std::string& text) {
    try {
      scenario::parse_scenario(text, "f.yaml");
    } catch (const scenario::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message("domain: {wgs84: [[0, 0], [0, 0.01], [0.001, 0.005], [0.01, 0.01], [0.01, 0]]}\n").find("f.yaml:1: domain: the field polygon"),
            std::string::npos);
  EXPECT_NE(message("domain: {square: 10, reference: [1, 2]}\n").find("domain.reference: applies to 'wgs84' and 'geojson' only"), std::string::npos);
  EXPECT_NE(message("domain: {wgs84: [[95, 0], [0, 1], [1, 1]]}\n").find("domain.wgs84: vertex 0"), std::string::npos);
  EXPECT_NE(message("domain: {geojson: /nonexistent/field.geojson}\n").find("cannot read /nonexistent/field.geojson"), std::string::npos);
}

TEST(GeoDomain, AGeoJsonFieldIsThePolygonItHolds) {
  const auto dir = std::filesystem::temp_directory_path() / "voroswarm_geojson_field";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "field.geojson") << R"({"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates":
      [[[53.3021, 23.9012], [53.3138, 23.9020], [53.3141, 23.9101], [53.3019, 23.9095], [53.3021, 23.9012]]]}})";
  std::ofstream(dir / "s.yaml") << "domain: {geojson: field.geojson}\n";  // relative to the scenario's folder
  const scenario::Scenario from_file = scenario::load_scenario((dir / "s.yaml").string());
  const scenario::Scenario from_list = scenario::parse_scenario(kField, "field.yaml");
  EXPECT_EQ(from_file.coverage.domain.vertices(), from_list.coverage.domain.vertices());
  std::filesystem::remove_all(dir);
}

TEST(GeoJsonOutput, TheRunReadBackOnTheGlobeIsTheRunInThePlane) {
  const scenario::Scenario s = scenario::parse_scenario(kField, "field.yaml");
  const sim::RunResult r = sim::run_scenario(s);
  const nlohmann::json j = nlohmann::json::parse(run_geojson(s, r));
  ASSERT_EQ(j["type"], "FeatureCollection");
  const geo::LocalFrame frame(s.geo->reference);
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  std::map<std::string, int> kinds;
  for (const nlohmann::json& f : j["features"]) {
    const std::string kind = f["properties"]["kind"];
    ++kinds[kind];
    const nlohmann::json& c = f["geometry"]["coordinates"];
    if (kind == "drone") {
      const auto i = f["properties"]["id"].get<std::size_t>();
      EXPECT_LT((frame.to_plane(c[1], c[0]) - r.final_W[i]).norm(), 1e-3) << i;  // 1e-9° rounding: 0.1 mm
    } else if (kind == "domain") {
      ASSERT_EQ(c[0].size(), 5u);  // closed ring
      for (std::size_t k = 0; k < 4; ++k) {
        double distance_m = 0.0;
        // The domain's plane vertices mapped back land on the field's given corners.
        bool found = false;
        for (const geo::GeoPoint& v : s.geo->vertices) {
          wgs84.Inverse(v.latitude_deg, v.longitude_deg, c[0][k][1], c[0][k][0], distance_m);
          found = found || distance_m < 1e-3;
        }
        EXPECT_TRUE(found) << k;
      }
    } else if (kind == "trajectory") {
      const auto i = f["properties"]["id"].get<std::size_t>();
      EXPECT_EQ(c.size(), r.tracks_W[i].size());
    }
  }
  EXPECT_EQ(kinds["domain"], 1);
  EXPECT_EQ(kinds["drone"], 5);
  EXPECT_EQ(kinds["trajectory"], 5);
  EXPECT_EQ(kinds["cell"], 5);
}

}  // namespace
}  // namespace voroswarm::report
