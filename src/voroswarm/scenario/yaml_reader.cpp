#include "voroswarm/scenario/yaml_reader.hpp"

#include <cmath>
#include <limits>
#include <fstream>
#include <sstream>
#include <vector>

#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::scenario {

YAML::Node load_yaml(std::string_view yaml_text, const std::string& source_name) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  // A second document would be ignored without a word: refuse it where it starts.
  if (documents.size() > 1)
    throw ScenarioError(source_name + ":" + std::to_string(documents[1].Mark().line + 1) +
                        ": a second YAML document; a scenario file holds one");
  const YAML::Node root = documents.empty() ? YAML::Node() : documents[0];
  if (!root.IsMap()) YamlReader(source_name).fail(root, "(top level)", "expected a mapping of scenario keys");
  return root;
}

std::string slurp(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ScenarioError(path + ": cannot open file");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError("--set " + text + ": expected key=value, e.g. controller.gain=2");
  return Override{text.substr(0, eq), text.substr(eq + 1)};
}

namespace {

// A mapping written onto a mapping changes only the keys it names, recursively; anything else
// replaces what was there.
void merge_into(YAML::Node& parent, const std::string& key, const YAML::Node& value) {
  YAML::Node existing = parent[key];
  if (!value.IsMap() || !existing.IsMap()) {
    parent[key] = value;
    return;
  }
  for (const auto& entry : value) merge_into(existing, entry.first.as<std::string>(), entry.second);
}

}  // namespace

void apply_overrides(YAML::Node& root, std::span<const Override> overrides) {
  for (const Override& o : overrides) {
    YAML::Node value;
    try {
      value = YAML::Load(o.value);
    } catch (const YAML::Exception& e) {
      throw ScenarioError("--set " + o.key + "=" + o.value + ": not a valid YAML value: " + e.msg);
    }
    YAML::Node at = root;
    std::size_t begin = 0;
    while (true) {
      const auto dot = o.key.find('.', begin);
      const std::string part = o.key.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
      if (part.empty()) throw ScenarioError("--set " + o.key + "=" + o.value + ": empty part in the key");
      if (dot == std::string::npos) {
        merge_into(at, part, value);
        break;
      }
      YAML::Node next = at[part];
      if (!next.IsMap()) {
        at[part] = YAML::Node(YAML::NodeType::Map);
        next = at[part];
      }
      at.reset(next);  // rebind, not assign: `at = next` would overwrite the parent's value
      begin = dot + 1;
    }
  }
}

void YamlReader::fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
  std::ostringstream out;
  const Override* blamed = nullptr;
  for (const Override& o : overrides_) {
    const bool under = key == o.key || (key.size() > o.key.size() && key.compare(0, o.key.size(), o.key) == 0 &&
                                        (key[o.key.size()] == '.' || key[o.key.size()] == '['));
    // An override also made every section on its way: an unknown one is its doing.
    const bool made = o.key.size() > key.size() && o.key.compare(0, key.size(), key) == 0 && o.key[key.size()] == '.';
    if (made && !at.IsDefined()) blamed = &o;
    if (made && at.IsDefined() && at.Mark().line < 0) blamed = &o;
    if (under) blamed = &o;
  }
  if (blamed) {
    out << "--set " << blamed->key << "=" << blamed->value;
  } else {
    out << source_;
    if (at.IsDefined() && at.Mark().line >= 0) out << ":" << at.Mark().line + 1;
  }
  out << ": " << key << ": " << what;
  throw ScenarioError(out.str());
}

std::string YamlReader::shown(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  return n.IsSequence() ? "a list" : "a mapping";
}

void YamlReader::only_keys(const YAML::Node& map, const std::string& key, std::initializer_list<const char*> allowed) const {
  if (!map.IsMap()) fail(map, key, "expected a mapping, got " + shown(map));
  for (const auto& entry : map) {
    const std::string name = entry.first.as<std::string>();
    bool known = false;
    std::string list;
    for (const char* a : allowed) {
      known = known || name == a;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!known) fail(entry.first, key.empty() ? name : key + "." + name, "unknown key (expected one of: " + list + ")");
  }
}

double YamlReader::number(const YAML::Node& n, const std::string& key) const {
  double value = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, value) || std::isnan(value))
    fail(n, key, "expected a number, got " + shown(n));
  return value;
}

double YamlReader::positive(const YAML::Node& n, const std::string& key) const {
  const double v = number(n, key);
  if (!(v > 0.0)) fail(n, key, "expected a number > 0, got " + shown(n));
  return v;
}

double YamlReader::finite_positive(const YAML::Node& n, const std::string& key) const {
  const double v = number(n, key);
  if (!(v > 0.0) || !std::isfinite(v)) fail(n, key, "expected a finite number > 0, got " + shown(n));
  return v;
}

double YamlReader::non_negative(const YAML::Node& n, const std::string& key) const {
  const double v = number(n, key);
  if (!(v >= 0.0) || !std::isfinite(v)) fail(n, key, "expected a finite number >= 0, got " + shown(n));
  return v;
}

double YamlReader::probability(const YAML::Node& n, const std::string& key) const {
  const double v = number(n, key);
  if (!(v >= 0.0 && v <= 1.0)) fail(n, key, "expected a probability in [0, 1], got " + shown(n));
  return v;
}

std::int64_t YamlReader::integer(const YAML::Node& n, const std::string& key, std::int64_t min, std::int64_t max) const {
  long long value = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, value) || value < min || value > max)
    fail(n, key, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + shown(n));
  return value;
}

std::string YamlReader::text(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "expected a string, got " + shown(n));
  return n.Scalar();
}

// A point of N finite coordinates; `what` names it in the message.
template <int N>
Eigen::Matrix<double, N, 1> read_coordinates(const YamlReader& in, const YAML::Node& n, const std::string& key, const char* what) {
  if (!n.IsSequence() || n.size() != N) in.fail(n, key, std::string("expected ") + what + ", got " + YamlReader::shown(n));
  Eigen::Matrix<double, N, 1> p;
  for (int k = 0; k < N; ++k) p[k] = in.number(n[k], key + "[" + std::to_string(k) + "]");
  if (!p.allFinite()) in.fail(n, key, "expected finite coordinates");
  return p;
}

Vec2 YamlReader::point(const YAML::Node& n, const std::string& key) const {
  return read_coordinates<2>(*this, n, key, "a point [x, y]");
}

Eigen::Vector3d YamlReader::vec3(const YAML::Node& n, const std::string& key) const {
  return read_coordinates<3>(*this, n, key, "[x, y, z]");
}

std::vector<Vec2> YamlReader::points(const YAML::Node& n, const std::string& key) const {
  if (!n.IsSequence()) fail(n, key, "expected a list of [x, y] points, got " + shown(n));
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < n.size(); ++k) out.push_back(point(n[k], key + "[" + std::to_string(k) + "]"));
  return out;
}

}  // namespace voroswarm::scenario
