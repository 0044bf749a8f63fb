#include "voroswarm/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "voroswarm/scenario/internal/scenario_parts.hpp"

namespace voroswarm {
namespace internal {
namespace {

ConvexPolygon read_domain(const YamlReader& in, const YAML::Node& root) {
  const YAML::Node domain = root["domain"];
  if (!domain) in.fail(root, "domain", "missing (expected domain: {polygon: [[x, y], ...]} or {square: a})");
  in.only_keys(domain, "domain", {"polygon", "square"});
  const YAML::Node polygon = domain["polygon"], square = domain["square"];
  if (bool(polygon) == bool(square)) in.fail(domain, "domain", "expected exactly one of 'polygon' and 'square'");
  if (square) {
    const double side = in.finite_positive(square, "domain.square");
    return ConvexPolygon::rectangle(0.0, 0.0, side, side);
  }
  const std::vector<Vec2> vertices = in.points(polygon, "domain.polygon");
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
  const double weight = n["weight"] ? in.non_negative(n["weight"], key + ".weight") : 1.0;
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
  if (density["uniform"]) d.uniform_weight = in.non_negative(density["uniform"], "density.uniform");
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

}  // namespace

CoverageScenario read_coverage(const YamlReader& in, const YAML::Node& root) {
  return CoverageScenario{read_domain(in, root), read_density(in, root), read_range(in, root)};
}

}  // namespace internal

CoverageScenario parse_coverage_scenario(std::string_view yaml_text, const std::string& source_name) {
  const YamlReader in(source_name);
  const YAML::Node root = load_yaml(yaml_text, source_name);
  in.only_keys(root, "", internal::kTopLevelKeys);
  try {
    return internal::read_coverage(in, root);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source_name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

CoverageScenario load_coverage_scenario(const std::string& path) {
  return parse_coverage_scenario(slurp(path), path);
}

std::vector<AgentPosition> read_positions_csv(const std::string& path) {
  return parse_positions_csv(slurp(path), path);
}

}  // namespace voroswarm
