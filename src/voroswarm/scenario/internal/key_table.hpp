#pragma once
// The one description of every scenario key: where its value lives in Scenario and how it is
// read, checked, written and documented. The reader, the resolved-scenario writer, validate(),
// `--set` and the key reference (docs/scenario.md) all walk this table.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "voroswarm/scenario/scenario.hpp"
#include "voroswarm/scenario/yaml_reader.hpp"

namespace voroswarm::scenario::internal {

using ScenarioTest = std::function<bool(const Scenario&)>;
/// What is wrong with a value of a scenario, or nothing.
using Problem = std::function<std::optional<std::string>(const Scenario&)>;

struct Key {
  std::string path;         ///< dotted, e.g. "radio.range"
  std::string value;        ///< what the reference says a value is: "number > 0", "[x, y]", ...
  std::string unit;         ///< SI unit, or empty
  std::string default_doc;  ///< the default, as the reference shows it
  std::string doc;          ///< one line
  std::function<void(const YamlReader&, const YAML::Node&, Scenario&)> read;
  std::function<void(YAML::Emitter&, const Scenario&)> write;
  Problem check;              ///< the value's own range, for a scenario built in code
  ScenarioTest applies;       ///< if set and false: the key may not be given and is not written
  std::string applies_doc;    ///< why not, e.g. "applies to model quadrotor only"
  ScenarioTest omitted;       ///< if set and true: not written (an optional value left unset)
  std::function<void(Scenario&)> derive_default;  ///< a default that follows from other keys
  ScenarioTest required;      ///< if set and true, the key must be given
  std::string required_doc;   ///< e.g. "needed by face_point"
  /// Names inside a value that is a mapping of its own ("domain": polygon, square), so that
  /// "domain.square" can be set and swept like a key.
  std::vector<std::string> parts;
};

/// A condition across keys. A problem is blamed on `key`, at the line of `key` in the file or,
/// when only `fallback` was given there, at the line of `fallback`.
struct Rule {
  std::string key, fallback;
  std::string doc;
  Problem problem;
};

/// Every key, in the order the resolved scenario lists them.
std::span<const Key> scenario_keys();
std::span<const Rule> scenario_rules();

/// Steps of step_s in one period of rate_hz, when that is a whole number (>= 1).
std::optional<std::int64_t> whole_steps(double rate_hz, double step_s);

/// Why a period of 1/rate_hz is no whole number of steps of step_s, or nothing when it is.
std::optional<std::string> period_problem(double rate_hz, double step_s);

}  // namespace voroswarm::scenario::internal
