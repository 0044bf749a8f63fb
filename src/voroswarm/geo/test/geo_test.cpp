#include "voroswarm/geo/local_frame.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "voroswarm/geo/geojson.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"

namespace voroswarm::geo {
namespace {

// A field of about 1.2 × 0.9 km in the Al Mirfa region (thesis 4.1.4), corners as a GIS tool
// would give them.
const std::vector<GeoPoint> kField = {{23.9012, 53.3021, 0}, {23.9020, 53.3138, 0}, {23.9101, 53.3141, 0}, {23.9095, 53.3019, 0}};

TEST(LocalFrame, RoundTripOfAFieldPolygonWithinAMillimetre) {
  const LocalFrame frame(centre_of(kField));
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  for (const GeoPoint& v : kField) {
    const GeoPoint back = frame.to_globe(frame.to_plane(v.latitude_deg, v.longitude_deg));
    double distance_m = 0.0;
    wgs84.Inverse(v.latitude_deg, v.longitude_deg, back.latitude_deg, back.longitude_deg, distance_m);
    EXPECT_LT(distance_m, 1e-3);
    EXPECT_LT(distance_m, 1e-6);  // in fact far better
  }
}

// Distances in the plane against geodesic distances on the ellipsoid (GeographicLib's Inverse,
// an independent computation): within 1e-6 relative across a field.
TEST(LocalFrame, PlaneDistancesAreGeodesicDistancesOverAField) {
  const LocalFrame frame(centre_of(kField));
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  for (std::size_t a = 0; a < kField.size(); ++a)
    for (std::size_t b = a + 1; b < kField.size(); ++b) {
      double geodesic_m = 0.0;
      wgs84.Inverse(kField[a].latitude_deg, kField[a].longitude_deg, kField[b].latitude_deg, kField[b].longitude_deg, geodesic_m);
      const double plane_m =
          (frame.to_plane(kField[a].latitude_deg, kField[a].longitude_deg) - frame.to_plane(kField[b].latitude_deg, kField[b].longitude_deg)).norm();
      EXPECT_NEAR(plane_m / geodesic_m, 1.0, 1e-6);
    }
  // East is east and north is north, and the reference is the origin.
  const GeoPoint c = frame.reference();
  EXPECT_NEAR(frame.to_plane(c.latitude_deg, c.longitude_deg).norm(), 0.0, 1e-9);
  EXPECT_GT(frame.to_plane(c.latitude_deg, c.longitude_deg + 0.001).x(), 100.0);
  EXPECT_NEAR(frame.to_plane(c.latitude_deg + 0.001, c.longitude_deg).x(), 0.0, 1e-6);
}

TEST(LocalFrame, MappedAreaIsTheGeodesicArea) {
  const LocalFrame frame(centre_of(kField));
  std::vector<Vec2> plane;
  for (const GeoPoint& v : kField) plane.push_back(frame.to_plane(v.latitude_deg, v.longitude_deg));
  const geometry::ConvexPolygon q = geometry::ConvexPolygon::from_vertices(plane);
  EXPECT_NEAR(q.area() / geodesic_area_m2(kField), 1.0, 1e-6);
  EXPECT_GT(q.area(), 1.0e6);
}

TEST(LocalFrame, RefusesAReferenceOffTheGlobe) {
  EXPECT_THROW(LocalFrame(GeoPoint{91.0, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(LocalFrame(GeoPoint{0.0, 181.0, 0.0}), std::invalid_argument);
  const GeoPoint across = centre_of(std::vector<GeoPoint>{{10, 179.9, 0}, {10, -179.9, 0}});
  EXPECT_NEAR(std::abs(across.longitude_deg), 180.0, 1e-9);  // not 0: unwrapped across the antimeridian
}

TEST(GeoJson, ReadsTheOuterRingOfTheFirstPolygon) {
  const std::string text = R"({"type": "FeatureCollection", "features": [
      {"type": "Feature", "geometry": {"type": "Point", "coordinates": [1, 2]}, "properties": {}},
      {"type": "Feature", "properties": {"name": "field"}, "geometry": {"type": "Polygon", "coordinates": [
        [[53.3021, 23.9012], [53.3138, 23.9020], [53.3141, 23.9101], [53.3019, 23.9095], [53.3021, 23.9012]]]}}]})";
  const std::vector<GeoPoint> ring = read_geojson_polygon(text);
  ASSERT_EQ(ring.size(), 4u);
  EXPECT_EQ(ring[1].latitude_deg, 23.9020);
  EXPECT_EQ(ring[1].longitude_deg, 53.3138);
  EXPECT_EQ(position(ring[1]), nlohmann::json::parse("[53.3138, 23.902]"));
  EXPECT_THROW(read_geojson_polygon(R"({"type": "Point", "coordinates": [1, 2]})"), std::invalid_argument);
  EXPECT_THROW(read_geojson_polygon("{not json"), std::invalid_argument);
  try {
    read_geojson_polygon(R"({"type": "Polygon", "coordinates": [[[1, 2], ["x", 3], [4, 5]]]})");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "position 1: expected a number for its longitude");
  }
}

}  // namespace
}  // namespace voroswarm::geo
