#pragma once
// GeoJSON (RFC 7946) as GIS tools write and read it: positions are [longitude, latitude] in
// degrees of WGS84.
#include <nlohmann/json.hpp>

#include <string_view>
#include <vector>

#include "voroswarm/geo/local_frame.hpp"

namespace voroswarm::geo {

/// The outer ring of the first polygon in a GeoJSON text: a Polygon geometry, a Feature holding
/// one, or the first such Feature of a FeatureCollection; the ring's closing repeat of its first
/// position dropped. Throws std::invalid_argument saying what was missing or malformed.
std::vector<GeoPoint> read_geojson_polygon(std::string_view text);

/// [longitude, latitude] of a point, rounded to 1e-9 degrees (0.1 mm).
nlohmann::json position(const GeoPoint& p);

}  // namespace voroswarm::geo
