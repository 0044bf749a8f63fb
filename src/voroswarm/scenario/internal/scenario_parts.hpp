#pragma once
// Pieces shared by the coverage and the simulator halves of the scenario reader.
#include <initializer_list>
#include <string>
#include <string_view>

#include "voroswarm/scenario/yaml_reader.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::internal {

inline constexpr std::initializer_list<const char*> kTopLevelKeys = {
    "domain", "density", "sensing", "seed", "duration", "time_step", "log_rate", "metrics_rate", "team",
    "controller", "radio", "noise", "vehicle", "wind", "name", "description"};

CoverageScenario read_coverage(const YamlReader& in, const YAML::Node& root);

/// Reads `vehicle` and `wind` (vehicle_scenario.cpp).
void read_vehicle(const YamlReader& in, const YAML::Node& root, Scenario& s);
void emit_vehicle(YAML::Emitter& out, const Scenario& s);

/// Shortest text that reads back to the same double (".inf" for infinity), and [x, y] points.
void emit_number(YAML::Emitter& out, double v);
void emit_point(YAML::Emitter& out, const Vec2& p);

/// Calls read(node) when map has the key with a non-null value.
template <class Read>
void optional(const YAML::Node& map, const char* key, Read&& read) {
  if (map.IsMap() && map[key] && !map[key].IsNull()) read(map[key]);
}

}  // namespace voroswarm::internal
