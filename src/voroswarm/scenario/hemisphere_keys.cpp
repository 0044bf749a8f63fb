// The keys of the hemisphere phase (thesis 5.3.2): when the drones leave planar coverage for the
// hemisphere around an object and when they return, the hemisphere (its radius and changes,
// the lowest elevation covered), its density and the centroid method (coverage/sphere).
#include <yaml-cpp/yaml.h>

#include <limits>
#include <string>
#include <vector>

#include "voroswarm/scenario/internal/value_keys.hpp"

namespace voroswarm::scenario::internal {
namespace {

constexpr Range kTimeOrNever{"a time >= 0, or .inf", [](double v) { return v >= 0.0; }};

Key with_hemisphere_only(Key k) {
  k.applies = [](const Scenario& s) { return s.hemisphere.enabled(); };
  k.applies_doc = "applies with hemisphere.start only";
  return k;
}

Key centre_key() {
  Key k = described("hemisphere.center", "[x, y, z]", "m", "centroid of Q, z = 0", "o, the centre of the object the drones look at");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) { s.hemisphere.centre_W = in.vec3(n, "hemisphere.center"); };
  k.write = [](YAML::Emitter& out, const Scenario& s) { emit_vec3(out, *s.hemisphere.centre_W); };
  k.omitted = [](const Scenario& s) { return !s.hemisphere.centre_W.has_value(); };
  return k;
}

Key radius_changes_key() {
  Key k = described("hemisphere.radius_changes", "list of [t, R]", "s, m", "[]",
                    "from each time t on, the hemisphere's radius is R (fig. 5.16); times increasing");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    const std::string key = "hemisphere.radius_changes";
    if (!n.IsSequence()) in.fail(n, key, "expected a list of [t, R], got " + YamlReader::shown(n));
    s.hemisphere.radius_changes.clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string at = key + "[" + std::to_string(i) + "]";
      const Vec2 change = in.point(n[i], at);
      if (!(change.x() >= 0.0)) in.fail(n[i], at, "expected a time >= 0, got " + format_number(change.x()));
      if (i > 0 && !(change.x() > s.hemisphere.radius_changes.back().t_s))
        in.fail(n[i], at, format_number(change.x()) + " s is not after the change before it");
      if (!(change.y() > 0.0)) in.fail(n[i], at, "expected a radius > 0, got " + format_number(change.y()));
      s.hemisphere.radius_changes.push_back({change.x(), change.y()});
    }
  };
  k.write = [](YAML::Emitter& out, const Scenario& s) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const agent::RadiusChange& c : s.hemisphere.radius_changes) emit_point(out, Vec2(c.t_s, c.radius_m));
    out << YAML::EndSeq;
  };
  k.omitted = [](const Scenario& s) { return s.hemisphere.radius_changes.empty(); };
  return k;
}

Key gaussians_key() {
  Key k = described("hemisphere.density.gaussians", "list of {elevation, azimuth, sigma, weight}", "rad", "[]",
                    "geodesic Gaussians w exp(−d²/2σ²) (eq. 5.8) about the directions of these elevations and azimuths (from "
                    "east, counter-clockwise) seen from the centre; weight 1 when not given");
  k.read = [](const YamlReader& in, const YAML::Node& n, Scenario& s) {
    const std::string key = "hemisphere.density.gaussians";
    if (!n.IsSequence()) in.fail(n, key, "expected a list, got " + YamlReader::shown(n));
    s.hemisphere.gaussians.clear();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string at = key + "[" + std::to_string(i) + "]";
      in.only_keys(n[i], at, {"elevation", "azimuth", "sigma", "weight"});
      if (!n[i]["elevation"] || !n[i]["azimuth"] || !n[i]["sigma"]) in.fail(n[i], at, "expected {elevation, azimuth, sigma, weight}");
      HemisphereGaussian g;
      g.elevation_rad = in.number(n[i]["elevation"], at + ".elevation");
      if (!(std::abs(g.elevation_rad) <= 0.5 * std::numbers::pi))
        in.fail(n[i]["elevation"], at + ".elevation", "expected an angle in [-1.5708, 1.5708], got " + YamlReader::shown(n[i]["elevation"]));
      g.azimuth_rad = in.number(n[i]["azimuth"], at + ".azimuth");
      if (!std::isfinite(g.azimuth_rad)) in.fail(n[i]["azimuth"], at + ".azimuth", "expected a finite angle");
      g.sigma_rad = in.finite_positive(n[i]["sigma"], at + ".sigma");
      if (n[i]["weight"]) g.weight = in.non_negative(n[i]["weight"], at + ".weight");
      s.hemisphere.gaussians.push_back(g);
    }
  };
  k.write = [](YAML::Emitter& out, const Scenario& s) {
    out << YAML::BeginSeq;
    for (const HemisphereGaussian& g : s.hemisphere.gaussians) {
      out << YAML::Flow << YAML::BeginMap;
      for (const auto& [name, v] : {std::pair{"elevation", g.elevation_rad}, {"azimuth", g.azimuth_rad}, {"sigma", g.sigma_rad}, {"weight", g.weight}}) {
        out << YAML::Key << name << YAML::Value;
        emit_number(out, v);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  };
  k.omitted = [](const Scenario& s) { return s.hemisphere.gaussians.empty(); };
  return k;
}

}  // namespace

std::vector<Key> hemisphere_keys() {
  std::vector<Key> keys = {
      number("hemisphere.start", kTimeOrNever, "s", ".inf",
             "the drones leave planar coverage for the hemisphere around hemisphere.center (thesis 5.3.2); .inf: never",
             [](Scenario& s) -> auto& { return s.hemisphere.start_s; }),
  };
  auto add = [&](Key k) { keys.push_back(with_hemisphere_only(std::move(k))); };
  add(number("hemisphere.end", kTimeOrNever, "s", ".inf", "back to planar coverage at this time; .inf: the hemisphere until landing",
             [](Scenario& s) -> auto& { return s.hemisphere.end_s; }));
  add(centre_key());
  add(number("hemisphere.radius", kFinitePositive, "m", "15", "R, the radius the drones keep from the centre",
             [](Scenario& s) -> auto& { return s.hemisphere.radius_m; }));
  add(radius_changes_key());
  add(number("hemisphere.min_elevation", kAcuteAngle, "rad", "0",
             "the lowest elevation covered: the cells are clipped to the cap above it (0: the whole upper hemisphere)",
             [](Scenario& s) -> auto& { return s.hemisphere.min_elevation_rad; }));
  add(number("hemisphere.sensing_range", kPositive, "m", ".inf",
             "how far along the sphere a drone senses: its cell is the part within this distance of it (a spherical cap); "
             "less than a quarter great circle at every radius, not with min_elevation; .inf: unlimited",
             [](Scenario& s) -> auto& { return s.hemisphere.sensing_range_m; }));
  add(derived(number("hemisphere.density.uniform", kNonNegative, "", "1 (with gaussians: 0)", "the constant part of φ on the sphere",
                     [](Scenario& s) -> auto& { return s.hemisphere.uniform_weight; }),
              [](Scenario& s) { s.hemisphere.uniform_weight = s.hemisphere.gaussians.empty() ? 1.0 : 0.0; }));
  add(gaussians_key());
  add(choice<coverage::sphere::CentroidMethod>("hemisphere.centroid", {"exact", "vertex_mean"},
                                               "the cell's centroid under φ, projected (eqs. 5.5–5.6, 5.9–5.11), or the "
                                               "normalised mean of its vertices (eq. 5.7, φ ignored)",
                                               [](Scenario& s) -> auto& { return s.hemisphere.centroid; }));
  add(integer<std::int32_t>("hemisphere.subdivisions", 0, 8, "4", "Gaussian integration: 4^s triangles per fan triangle",
                            [](Scenario& s) -> auto& { return s.hemisphere.subdivisions; }));
  return keys;
}

}  // namespace voroswarm::scenario::internal
