// Reading a scenario file through the key table: every mapping's keys are checked against the
// table, each key given is read by its entry, defaults that follow from other keys are filled,
// and the checks across keys run last, blamed on a line of the file (or on a --set override).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "voroswarm/scenario/internal/key_table.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::scenario {
namespace {

using internal::Key;

bool is_key(std::string_view path) {
  const auto keys = internal::scenario_keys();
  return std::any_of(keys.begin(), keys.end(), [&](const Key& k) { return k.path == path; });
}

bool is_part_of_key(std::string_view path) {
  for (const Key& k : internal::scenario_keys())
    for (const std::string& part : k.parts)
      if (path == k.path + "." + part) return true;
  return false;
}

bool is_section(std::string_view path) {
  const auto keys = internal::scenario_keys();
  return std::any_of(keys.begin(), keys.end(), [&](const Key& k) {
    return k.path.size() > path.size() && k.path.compare(0, path.size(), path) == 0 && k.path[path.size()] == '.';
  });
}

/// The names one level below a section, in table order ("" is the top level).
std::vector<std::string> children_of(const std::string& section) {
  std::vector<std::string> names;
  const std::string prefix = section.empty() ? "" : section + ".";
  for (const Key& k : internal::scenario_keys()) {
    if (k.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.path.substr(prefix.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

/// A section written as nothing (or as an empty list) is a section left out.
bool left_out(const YAML::Node& n) { return !n.IsDefined() || n.IsNull() || (n.IsSequence() && n.size() == 0); }

void check_section(const YamlReader& in, const YAML::Node& map, const std::string& section) {
  if (!map.IsMap()) in.fail(map, section.empty() ? "(top level)" : section, "expected a mapping, got " + YamlReader::shown(map));
  std::vector<std::pair<std::string, int>> seen;  // name, line
  for (const auto& entry : map) {
    const std::string name = entry.first.as<std::string>();
    const std::string path = section.empty() ? name : section + "." + name;
    for (const auto& [other, line] : seen)
      if (other == name) in.fail(entry.first, path, "given twice (first at line " + std::to_string(line + 1) + ")");
    seen.emplace_back(name, entry.first.Mark().line);
    const bool known = is_key(path) || is_section(path);
    if (known && entry.second.IsNull())
      in.fail(entry.first, path, "expected a value, got nothing (leave the key out for its default)");
    if (is_key(path)) continue;
    if (is_section(path)) {
      if (!left_out(entry.second)) check_section(in, entry.second, path);
      continue;
    }
    std::string list;
    for (const std::string& c : children_of(section)) list += (list.empty() ? "" : ", ") + c;
    in.fail(entry.first, path, "unknown key (expected one of: " + list + ")");
  }
}

/// The node at a dotted path, or an undefined node when it (or a section on the way) is left out.
YAML::Node find(const YAML::Node& root, const std::string& path) {
  YAML::Node at = root;
  std::size_t begin = 0;
  while (true) {
    const auto dot = path.find('.', begin);
    const std::string part = path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    if (!at.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node next = std::as_const(at)[part];  // const access: a lookup must not add the key
    if (!next.IsDefined() || next.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
    if (dot == std::string::npos) return next;
    if (left_out(next)) return YAML::Node(YAML::NodeType::Undefined);
    at.reset(next);
    begin = dot + 1;
  }
}

/// The innermost section of `path` that the file has, for a "missing" message.
YAML::Node nearest(const YAML::Node& root, const std::string& path) {
  for (auto dot = path.rfind('.'); dot != std::string::npos; dot = path.rfind('.', dot - 1)) {
    const YAML::Node n = find(root, path.substr(0, dot));
    if (n.IsDefined()) return n;
    if (dot == 0) break;
  }
  return root;
}

Scenario read(const YamlReader& in, const YAML::Node& root) {
  check_section(in, root, "");
  const auto keys = internal::scenario_keys();
  Scenario s(CoverageScenario{geometry::ConvexPolygon::rectangle(0.0, 0.0, 1.0, 1.0), density::Density::uniform(),
                              geometry::kUnlimitedRange, {}});
  std::vector<YAML::Node> given(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) given[k] = find(root, keys[k].path);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (!given[k].IsDefined()) continue;
    keys[k].read(in, given[k], s);
    s.origins[keys[k].path] = in.origin(given[k], keys[k].path);
  }
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (!given[k].IsDefined() && keys[k].derive_default) keys[k].derive_default(s);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const Key& key = keys[k];
    if (given[k].IsDefined() && key.applies && !key.applies(s)) in.fail(given[k], key.path, key.applies_doc);
    if (!given[k].IsDefined() && key.required && key.required(s))
      in.fail(nearest(root, key.path), key.path, "missing (" + key.required_doc + ")");
  }
  for (const internal::Rule& rule : internal::scenario_rules()) {
    const std::optional<std::string> problem = rule.problem(s);
    if (!problem) continue;
    YAML::Node at = find(root, rule.key);
    if (!at.IsDefined() && !rule.fallback.empty()) at = find(root, rule.fallback);
    in.fail(at.IsDefined() ? at : root, rule.key, *problem);
  }
  validate(s);  // what every scenario passes, however it was made; the checks above said where
  return s;
}

}  // namespace

Scenario parse_scenario(std::string_view yaml_text, const std::string& source_name, std::span<const std::string> overrides) {
  std::vector<Override> parsed;
  for (const std::string& text : overrides) parsed.push_back(parse_override(text));
  YAML::Node root = load_yaml(yaml_text, source_name);
  apply_overrides(root, parsed);
  const YamlReader in(source_name, parsed);
  try {
    return read(in, root);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Scenario load_scenario(const std::string& path, std::span<const std::string> overrides) {
  return parse_scenario(slurp(path), path, overrides);
}

CoverageScenario parse_coverage_scenario(std::string_view yaml_text, const std::string& source_name) {
  return parse_scenario(yaml_text, source_name).coverage;
}

CoverageScenario load_coverage_scenario(const std::string& path) { return parse_coverage_scenario(slurp(path), path); }

std::vector<AgentPosition> read_positions_csv(const std::string& path) { return parse_positions_csv(slurp(path), path); }

bool is_scenario_key(std::string_view path) { return is_key(path) || is_section(path) || is_part_of_key(path); }

}  // namespace voroswarm::scenario
