#pragma once
// What the key table's files share: the small builders of a key's description and the writers of
// numbers and points, and the keys of the mission's time-varying parts (mission_keys.cpp).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "voroswarm/geometry/number_text.hpp"
#include "voroswarm/scenario/internal/key_table.hpp"

namespace voroswarm::scenario::internal {

// Shortest text that reads back to the same double (YAML spells infinity .inf), [x, y] and [x, y, z].
inline void emit_number(YAML::Emitter& out, double v) { out << (std::isinf(v) ? (v > 0 ? ".inf" : "-.inf") : format_number(v)); }

inline void emit_point(YAML::Emitter& out, const Vec2& p) {
  out << YAML::Flow << YAML::BeginSeq;
  emit_number(out, p.x());
  emit_number(out, p.y());
  out << YAML::EndSeq;
}

inline void emit_vec3(YAML::Emitter& out, const Vec3& v) {  // [x, y, z]
  out << YAML::Flow << YAML::BeginSeq;
  for (int i = 0; i < 3; ++i) emit_number(out, v[i]);
  out << YAML::EndSeq;
}

inline Key described(std::string path, std::string value, std::string unit, std::string default_doc, std::string doc) {
  Key k;
  k.path = std::move(path);
  k.value = std::move(value);
  k.unit = std::move(unit);
  k.default_doc = std::move(default_doc);
  k.doc = std::move(doc);
  return k;
}

/// domain (domain_key.cpp); density.targets, events, obstacles, clusters.paths and
/// uplink.position: lists and optional points with their own readers and writers.
Key domain_key();
Key targets_key();
Key cluster_paths_key();
Key events_key();
Key obstacles_key();
Key uplink_position_key();
/// The hemisphere phase's keys (hemisphere_keys.cpp).
std::vector<Key> hemisphere_keys();

}  // namespace voroswarm::scenario::internal
