#pragma once
// Reads typed values out of a YAML tree, naming file, line and dotted key on any error. Values
// that came from a command-line override are blamed on the override, not on a line of the file.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <span>
#include <string_view>
#include <string>
#include <utility>
#include <vector>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::scenario {

/// Parses text that holds one YAML document; throws ScenarioError starting with `where` and the
/// line on a syntax error, a second document or a stray ','.
YAML::Node load_one_document(const std::string& text, const std::string& where);

/// Parses the text; throws ScenarioError with the line on a YAML syntax error or a non-mapping.
YAML::Node load_yaml(std::string_view yaml_text, const std::string& source_name);

/// The file's bytes; throws ScenarioError naming the path when it cannot be read.
std::string slurp(const std::string& path);

/// One `--set key=value` override: dotted key path and the YAML text of its value.
struct Override {
  std::string key;
  std::string value;
};

/// Parses "a.b.c=value"; throws ScenarioError naming the text when there is no '=' or no key.
Override parse_override(const std::string& text);

/// Writes each override's value into the tree (a mapping), creating mappings on the way. A
/// mapping value is merged into a mapping already there: it changes only the keys it names.
void apply_overrides(YAML::Node& root, std::span<const Override> overrides);

class YamlReader {
 public:
  explicit YamlReader(std::string source, std::vector<Override> overrides = {})
      : source_(std::move(source)), overrides_(std::move(overrides)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& what) const;

  /// Where the value at `key` came from: "--set key=value" when an override gave it, else
  /// "file:line" (or the file alone for a node without a line).
  std::string origin(const YAML::Node& at, const std::string& key) const;
  /// The name of the text being read (a file's path, or a label).
  const std::string& source() const { return source_; }

  static std::string shown(const YAML::Node& n);

  void only_keys(const YAML::Node& map, const std::string& key, std::initializer_list<const char*> allowed) const;

  double number(const YAML::Node& n, const std::string& key) const;
  double positive(const YAML::Node& n, const std::string& key) const;
  double finite_positive(const YAML::Node& n, const std::string& key) const;
  double non_negative(const YAML::Node& n, const std::string& key) const;
  double probability(const YAML::Node& n, const std::string& key) const;
  std::int64_t integer(const YAML::Node& n, const std::string& key, std::int64_t min, std::int64_t max) const;
  std::string text(const YAML::Node& n, const std::string& key) const;
  Vec2 point(const YAML::Node& n, const std::string& key) const;
  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& key) const;  ///< [x, y, z], finite
  std::vector<Vec2> points(const YAML::Node& n, const std::string& key) const;

  /// The node at `key` of `map`, or an undefined node; accepts only a mapping as `map`.
  YAML::Node child(const YAML::Node& map, const char* key) const {
    return map.IsDefined() && map.IsMap() ? map[key] : YAML::Node();
  }

 private:
  std::string source_;
  std::vector<Override> overrides_;
};

}  // namespace voroswarm::scenario
