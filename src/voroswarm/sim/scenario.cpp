#include "voroswarm/sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

namespace voroswarm {
namespace {

// Reads typed values out of a YAML tree, naming file, line and dotted key on any error.
class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
    std::ostringstream out;
    out << source_;
    if (at.IsDefined() && at.Mark().line >= 0) out << ":" << at.Mark().line + 1;
    out << ": " << key << ": " << what;
    throw ScenarioError(out.str());
  }

  static std::string shown(const YAML::Node& n) {
    if (!n.IsDefined() || n.IsNull()) return "nothing";
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    return n.IsSequence() ? "a list" : "a mapping";
  }

  void only_keys(const YAML::Node& map, const std::string& key, std::initializer_list<const char*> allowed) const {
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

  double number(const YAML::Node& n, const std::string& key) const {
    double value = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, value) || std::isnan(value))
      fail(n, key, "expected a number, got " + shown(n));
    return value;
  }

  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0.0)) fail(n, key, "expected a number > 0, got " + shown(n));
    return v;
  }

  Vec2 point(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, key, "expected a point [x, y], got " + shown(n));
    const Vec2 p(number(n[0], key + "[0]"), number(n[1], key + "[1]"));
    if (!p.allFinite()) fail(n, key, "expected finite coordinates");
    return p;
  }

 private:
  std::string source_;
};

ConvexPolygon read_domain(const YamlReader& in, const YAML::Node& root) {
  const YAML::Node domain = root["domain"];
  if (!domain) in.fail(root, "domain", "missing (expected domain: {polygon: [[x, y], ...]})");
  in.only_keys(domain, "domain", {"polygon"});
  const YAML::Node polygon = domain["polygon"];
  if (!polygon || !polygon.IsSequence()) in.fail(polygon ? polygon : domain, "domain.polygon", "expected a list of [x, y] points");
  std::vector<Vec2> vertices;
  for (std::size_t k = 0; k < polygon.size(); ++k)
    vertices.push_back(in.point(polygon[k], "domain.polygon[" + std::to_string(k) + "]"));
  try {
    return ConvexPolygon::from_vertices(vertices);
  } catch (const std::invalid_argument& e) {
    in.fail(polygon, "domain.polygon", e.what());
  }
}

Gaussian read_gaussian(const YamlReader& in, const YAML::Node& n, const std::string& key) {
  in.only_keys(n, key, {"mean", "sigma", "covariance", "weight"});
  if (!n["mean"]) in.fail(n, key + ".mean", "missing");
  const Vec2 mean = in.point(n["mean"], key + ".mean");
  const double weight = n["weight"] ? in.number(n["weight"], key + ".weight") : 1.0;
  if (!(weight >= 0.0) || !std::isfinite(weight)) in.fail(n["weight"], key + ".weight", "expected a finite number >= 0");
  const bool has_sigma = bool(n["sigma"]), has_cov = bool(n["covariance"]);
  if (has_sigma == has_cov) in.fail(n, key, "expected exactly one of 'sigma' and 'covariance'");
  if (has_sigma) return Gaussian::isotropic(mean, in.positive(n["sigma"], key + ".sigma"), weight);
  const YAML::Node c = n["covariance"];
  if (!c.IsSequence() || c.size() != 2) in.fail(c, key + ".covariance", "expected [[a, b], [b, c]]");
  Eigen::Matrix2d cov;
  for (int r = 0; r < 2; ++r) {
    const Vec2 row = in.point(c[r], key + ".covariance[" + std::to_string(r) + "]");
    cov.row(r) = row.transpose();
  }
  try {
    return Gaussian::with_covariance(mean, cov, weight);
  } catch (const std::invalid_argument& e) {
    in.fail(c, key + ".covariance", e.what());
  }
}

Density read_density(const YamlReader& in, const YAML::Node& root) {
  const YAML::Node density = root["density"];
  if (!density || density.IsNull() || (density.IsSequence() && density.size() == 0)) return Density::uniform();
  in.only_keys(density, "density", {"uniform", "gaussians"});
  Density d;
  const YAML::Node gaussians = density["gaussians"];
  if (gaussians && !gaussians.IsNull()) {
    if (!gaussians.IsSequence()) in.fail(gaussians, "density.gaussians", "expected a list, got " + YamlReader::shown(gaussians));
    for (std::size_t k = 0; k < gaussians.size(); ++k)
      d.gaussians.push_back(read_gaussian(in, gaussians[k], "density.gaussians[" + std::to_string(k) + "]"));
  }
  // Without Gaussians the density is uniform; with them, the uniform level defaults to 0.
  d.uniform_weight = d.gaussians.empty() ? 1.0 : 0.0;
  if (density["uniform"]) {
    d.uniform_weight = in.number(density["uniform"], "density.uniform");
    if (!(d.uniform_weight >= 0.0) || !std::isfinite(d.uniform_weight))
      in.fail(density["uniform"], "density.uniform", "expected a finite number >= 0");
  }
  if (d.uniform_weight == 0.0 && d.gaussians.empty()) in.fail(density, "density", "is zero everywhere");
  return d;
}

double read_range(const YamlReader& in, const YAML::Node& root) {
  const YAML::Node sensing = root["sensing"];
  if (!sensing || sensing.IsNull()) return kUnlimitedRange;
  in.only_keys(sensing, "sensing", {"range"});
  if (!sensing["range"] || sensing["range"].IsNull()) return kUnlimitedRange;
  return in.positive(sensing["range"], "sensing.range");
}

// Top-level keys the later parts of a scenario use (simulator, vehicles, radio, ...); eval
// reads only domain, density and sensing but must not reject a full scenario file.
constexpr std::initializer_list<const char*> kTopLevelKeys = {
    "domain", "density", "sensing", "seed", "duration", "time_step", "log_rate", "team", "controller",
    "radio", "noise", "vehicle", "events", "name", "description"};

}  // namespace

CoverageScenario parse_coverage_scenario(std::string_view yaml_text, const std::string& source_name) {
  const YamlReader in(source_name);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) in.fail(root, "(top level)", "expected a mapping of scenario keys");
  in.only_keys(root, "", kTopLevelKeys);
  try {
    return CoverageScenario{read_domain(in, root), read_density(in, root), read_range(in, root)};
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

namespace {
std::string slurp(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ScenarioError(path + ": cannot open file");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}
}  // namespace

CoverageScenario load_coverage_scenario(const std::string& path) { return parse_coverage_scenario(slurp(path), path); }

std::vector<AgentPosition> read_positions_csv(const std::string& path) { return parse_positions_csv(slurp(path), path); }

std::vector<AgentPosition> parse_positions_csv(std::string_view text, const std::string& source_name) {
  auto fail = [&](std::size_t line, const std::string& what) -> void {
    throw ScenarioError(source_name + ":" + std::to_string(line) + ": " + what);
  };
  auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  std::vector<AgentPosition> agents;
  std::set<std::int32_t> seen;
  std::istringstream lines{std::string(text)};
  std::string line;
  std::size_t number = 0;
  bool header = false;
  while (std::getline(lines, line)) {
    ++number;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string f; std::getline(cells, f, ',');) fields.push_back(trim(f));
    if (!header) {
      if (fields != std::vector<std::string>{"id", "x", "y"}) fail(number, "expected the header 'id,x,y', got '" + trim(line) + "'");
      header = true;
      continue;
    }
    if (fields.size() != 3) fail(number, "expected 3 fields id,x,y, got " + std::to_string(fields.size()));
    AgentPosition a;
    std::size_t used = 0;
    try {
      const long id = std::stol(fields[0], &used);
      if (used != fields[0].size() || id < 0 || id > 2147483647L) throw std::invalid_argument("id");
      a.id = static_cast<std::int32_t>(id);
    } catch (const std::exception&) {
      fail(number, "id: expected a non-negative integer, got '" + fields[0] + "'");
    }
    for (int c = 0; c < 2; ++c) {
      const char* name = c == 0 ? "x" : "y";
      try {
        a.p_W[c] = std::stod(fields[1 + c], &used);
        if (used != fields[1 + c].size() || !std::isfinite(a.p_W[c])) throw std::invalid_argument(name);
      } catch (const std::exception&) {
        fail(number, std::string(name) + ": expected a finite number, got '" + fields[1 + c] + "'");
      }
    }
    if (!seen.insert(a.id).second) fail(number, "id: " + std::to_string(a.id) + " appears twice");
    agents.push_back(a);
  }
  if (!header) fail(number, "expected the header 'id,x,y'");
  if (agents.empty()) fail(number, "no agents listed");
  return agents;
}

}  // namespace voroswarm
