#include "voroswarm/scenario/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cmath>
#include <limits>
#include <fstream>
#include <sstream>
#include <vector>

#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::scenario {

namespace {

// Sees only where each document starts; the tree is built by YAML::Load afterwards.
struct DocumentStarts final : YAML::EventHandler {
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark& mark) override { marks.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YAML::Node load_one_document(const std::string& text, const std::string& where) {
  // yaml-cpp skips a ',' outside any [ ] or { } without consuming it: YAML::Load drops it and
  // what follows in silence, YAML::LoadAll loops on it forever. A document that starts where the
  // previous one did is that token; a second document that makes progress is refused too.
  std::istringstream stream(text);
  YAML::Parser parser(stream);
  DocumentStarts starts;
  try {
    while (starts.marks.size() < 3 && parser.HandleNextDocument(starts)) {
      const auto& m = starts.marks;
      if (m.size() >= 2 && m[m.size() - 1].pos == m[m.size() - 2].pos) {
        const auto at = static_cast<std::size_t>(m.back().pos);
        throw ScenarioError(where + std::to_string(m.back().line + 1) + ": unexpected '" +
                            text.substr(at, 1) + "' outside a [ ] or { } collection");
      }
    }
    if (starts.marks.size() > 1)
      throw ScenarioError(where + std::to_string(starts.marks[1].line + 1) +
                          ": a second YAML document; a scenario file holds one");
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(where + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

YAML::Node load_yaml(std::string_view yaml_text, const std::string& source_name) {
  const YAML::Node root = load_one_document(std::string(yaml_text), source_name + ":");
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
// replaces what was there. `blame` starts any error.
void merge_into(YAML::Node& parent, const std::string& key, const YAML::Node& value, const std::string& blame) {
  YAML::Node existing = parent[key];
  if (!value.IsMap() || !existing.IsMap()) {
    parent[key] = value;
    return;
  }
  for (const auto& entry : value) {
    if (!entry.first.IsScalar()) throw ScenarioError(blame + "a key must be a name, not a mapping or a list");
    merge_into(existing, entry.first.Scalar(), entry.second, blame);
  }
}

}  // namespace

void apply_overrides(YAML::Node& root, std::span<const Override> overrides) {
  for (const Override& o : overrides) {
    const std::string blame = "--set " + o.key + "=" + o.value + ": ";
    const YAML::Node value = load_one_document(o.value, blame + "line ");
    YAML::Node at = root;
    std::size_t begin = 0;
    while (true) {
      const auto dot = o.key.find('.', begin);
      const std::string part = o.key.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
      if (part.empty()) throw ScenarioError(blame + "empty part in the key");
      if (dot == std::string::npos) {
        merge_into(at, part, value, blame);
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

std::string YamlReader::origin(const YAML::Node& at, const std::string& key) const {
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
  if (blamed) return "--set " + blamed->key + "=" + blamed->value;
  if (at.IsDefined() && at.Mark().line >= 0) return source_ + ":" + std::to_string(at.Mark().line + 1);
  return source_;
}

void YamlReader::fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
  std::string message = origin(at, key);
  message.append(": ").append(key).append(": ").append(what);
  throw ScenarioError(message);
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
