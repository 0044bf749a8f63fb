#pragma once
// The builders of the key table's plain values: a number in a range, an integer, text, a flag,
// a choice among names, a point and a 3-vector, each reading, checking and writing one member
// of Scenario (key_table.cpp, hemisphere_keys.cpp).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "voroswarm/scenario/internal/key_builders.hpp"

namespace voroswarm::scenario::internal {

// Scenario members are reached through small functions; the const overloads of the builders
// reuse them on a const Scenario (they never write through it).
template <class T>
using Member = T& (*)(Scenario&);
template <class T>
T& at(Member<T> member, const Scenario& s) {
  return member(const_cast<Scenario&>(s));
}

struct Range {
  const char* expected;  // "a number > 0"
  bool (*ok)(double);
};
constexpr Range kPositive{"a number > 0", [](double v) { return v > 0.0; }};
constexpr Range kFinitePositive{"a finite number > 0", [](double v) { return v > 0.0 && std::isfinite(v); }};
constexpr Range kNonNegative{"a finite number >= 0", [](double v) { return v >= 0.0 && std::isfinite(v); }};
constexpr Range kProbability{"a probability in [0, 1]", [](double v) { return v >= 0.0 && v <= 1.0; }};
constexpr Range kFieldOfView{"an angle in (0, 3.14159)", [](double v) { return v > 0.0 && v < std::numbers::pi; }};
constexpr Range kTilt{"an angle in [0, 1.5708]", [](double v) { return v >= 0.0 && v <= 0.5 * std::numbers::pi; }};
constexpr Range kAcuteAngle{"an angle in [0, 1.5708)", [](double v) { return v >= 0.0 && v < 0.5 * std::numbers::pi; }};

inline std::string value_text(const Range& r) {
  std::string t = r.expected;
  return t.rfind("a ", 0) == 0 ? t.substr(2) : t;
}

inline Key number(std::string path, Range range, std::string unit, std::string def, std::string doc, Member<double> member) {
  Key k = described(path, value_text(range), std::move(unit), std::move(def), std::move(doc));
  k.read = [path, range, member](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    const double v = in.number(n, path);
    if (!range.ok(v)) in.fail(n, path, std::string("expected ") + range.expected + ", got " + YamlReader::shown(n));
    member(s) = v;
  };
  k.write = [member](YAML::Emitter& out, const Scenario& s) { emit_number(out, at(member, s)); };
  k.check = [range, member](const Scenario& s) -> std::optional<std::string> {
    const double v = at(member, s);
    if (range.ok(v)) return std::nullopt;
    return std::string("expected ") + range.expected + ", got " + format_number(v);
  };
  return k;
}

template <class Int>
inline Key integer(std::string path, std::int64_t min, std::int64_t max, std::string def, std::string doc, Member<Int> member) {
  Key k = described(path, "integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]", "", std::move(def),
                    std::move(doc));
  k.read = [path, min, max, member](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    member(s) = static_cast<Int>(in.integer(n, path, min, max));
  };
  k.write = [member](YAML::Emitter& out, const Scenario& s) { out << at(member, s); };
  k.check = [min, max, member](const Scenario& s) -> std::optional<std::string> {
    const auto v = static_cast<std::int64_t>(at(member, s));
    if (v >= min && v <= max) return std::nullopt;
    return "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + std::to_string(v);
  };
  return k;
}

inline Key text(std::string path, std::string doc, Member<std::string> member) {
  Key k = described(path, "text", "", "(empty)", std::move(doc));
  k.read = [path, member](const YamlReader& in, const YAML::Node& n, Scenario& s) { member(s) = in.text(n, path); };
  k.write = [member](YAML::Emitter& out, const Scenario& s) { out << at(member, s); };
  k.omitted = [member](const Scenario& s) { return at(member, s).empty(); };
  return k;
}

inline Key boolean(std::string path, std::string def, std::string doc, Member<bool> member) {
  Key k = described(path, "true | false", "", std::move(def), std::move(doc));
  k.read = [path, member](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, member(s)))
      in.fail(n, path, "expected true or false, got " + YamlReader::shown(n));
  };
  k.write = [member](YAML::Emitter& out, const Scenario& s) { out << at(member, s); };
  return k;
}

/// One of a few names; names[k] stands for the enumerator with value k.
template <class Enum>
inline Key choice(std::string path, std::vector<std::string> names, std::string doc, Member<Enum> member) {
  std::string listed, expected;
  for (std::size_t k = 0; k < names.size(); ++k) {
    listed += (k ? " | " : "") + names[k];
    expected += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  }
  Key k = described(path, listed, "", names[0], std::move(doc));
  k.read = [path, names, expected, member](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    const std::string name = in.text(n, path);
    for (std::size_t i = 0; i < names.size(); ++i)
      if (name == names[i]) {
        member(s) = static_cast<Enum>(i);
        return;
      }
    in.fail(n, path, "expected " + expected + ", got '" + name + "'");
  };
  k.write = [names, member](YAML::Emitter& out, const Scenario& s) { out << names[static_cast<std::size_t>(at(member, s))]; };
  return k;
}

inline Key point(std::string path, std::string def, std::string doc, Member<Vec2> member) {
  Key k = described(path, "[x, y]", "m", std::move(def), std::move(doc));
  k.read = [path, member](const YamlReader& in, const YAML::Node& n, Scenario& s) { member(s) = in.point(n, path); };
  k.write = [member](YAML::Emitter& out, const Scenario& s) { emit_point(out, at(member, s)); };
  k.check = [member](const Scenario& s) -> std::optional<std::string> {
    if (at(member, s).allFinite()) return std::nullopt;
    return "expected finite coordinates";
  };
  return k;
}

inline Key vec3(std::string path, std::string unit, std::string def, std::string doc, Member<Vec3> member) {
  Key k = described(path, "[x, y, z]", std::move(unit), std::move(def), std::move(doc));
  k.read = [path, member](const YamlReader& in, const YAML::Node& n, Scenario& s) { member(s) = in.vec3(n, path); };
  k.write = [member](YAML::Emitter& out, const Scenario& s) { emit_vec3(out, at(member, s)); };
  k.check = [member](const Scenario& s) -> std::optional<std::string> {
    if (at(member, s).allFinite()) return std::nullopt;
    return "expected finite coordinates";
  };
  return k;
}

/// A key whose default follows from other keys.
inline Key derived(Key k, std::function<void(Scenario&)> derive) {
  k.derive_default = std::move(derive);
  return k;
}

}  // namespace voroswarm::scenario::internal
