#pragma once
// A run on a field given in WGS84, mapped back to the globe for GIS tools (RFC 7946 GeoJSON,
// positions [longitude, latitude]): the field, each drone's trajectory and final position, and
// the final cells.
#include <string>

#include "voroswarm/scenario/scenario.hpp"
#include "voroswarm/sim/run.hpp"

namespace voroswarm::report {

/// A FeatureCollection: the domain (Polygon, "kind": "domain"), per drone its trajectory
/// (LineString, "kind": "trajectory", for teams small enough to keep tracks), its final position
/// (Point, "kind": "drone") and its final cell V_i ∩ Q ∩ B(p_i, r) (Polygon, "kind": "cell", arcs
/// as points 2° apart), each with "id". The scenario must have a GeoDomain.
std::string run_geojson(const scenario::Scenario& scenario, const sim::RunResult& result);

}  // namespace voroswarm::report
