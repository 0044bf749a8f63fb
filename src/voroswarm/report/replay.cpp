#include "voroswarm/report/replay.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

#include "voroswarm/report/svg.hpp"
#include "voroswarm/report/viewer_bundle.hpp"

namespace voroswarm::report {
namespace {

using nlohmann::json;

// Millimetres are finer than anything the picture shows, and keep the page small.
double mm(double v) { return std::round(v * 1000.0) / 1000.0; }

// A point list flattened to [x, y, (z,) ...]; NaN is written as null.
json flat(const std::vector<Vec3>& points, int dim) {
  json out = json::array();
  for (const Vec3& p : points)
    for (int k = 0; k < dim; ++k) out.push_back(std::isfinite(p[k]) ? json(mm(p[k])) : json(nullptr));
  return out;
}

json plane_density(const density::Density& d) {
  json gaussians = json::array();
  for (const density::Gaussian& g : d.gaussians) {
    const Eigen::Matrix2d& s = g.covariance();
    gaussians.push_back({g.mean_W().x(), g.mean_W().y(), s(0, 0), s(0, 1), s(1, 1), g.weight()});
  }
  return {{"uniform", d.uniform_weight}, {"gaussians", std::move(gaussians)}};
}

json sphere_density(const density::sphere::SphericalDensity& d) {
  json gaussians = json::array();
  for (const density::sphere::GeodesicGaussian& g : d.gaussians)
    gaussians.push_back({g.mean.x(), g.mean.y(), g.mean.z(), g.sigma_rad, g.weight});
  return {{"uniform", d.uniform_weight}, {"gaussians", std::move(gaussians)}};
}

json run_json(const ReplayRun& r) {
  r.validate();
  const bool plane = r.surface == ReplayRun::Surface::plane;
  const int dim = plane ? 2 : 3;
  json out = {{"name", r.name}, {"surface", plane ? "plane" : "hemisphere"}, {"time_label", r.time_label}, {"drones", r.drones()}};
  if (plane) {
    json domain = json::array();
    for (const Vec2& p : r.domain_W) domain.push_back(p.x()), domain.push_back(p.y());
    out["domain"] = std::move(domain);
    out["obstacles"] = json::array();
    for (const auto& [c, radius] : r.obstacles_W) out["obstacles"].push_back({c.x(), c.y(), radius});
    out["altitude"] = r.altitude_m;
    if (r.own_altitude) out["position_dim"] = 3;
    if (r.hemisphere_centre_W) {
      json radius = json::array();
      for (const double R : r.hemisphere_radius_m) radius.push_back(std::isfinite(R) ? json(R) : json(nullptr));
      out["hemisphere"] = {{"center", {r.hemisphere_centre_W->x(), r.hemisphere_centre_W->y(), r.hemisphere_centre_W->z()}}, {"radius", std::move(radius)}};
    }
  } else {
    out["radius"] = r.radius_m;
    out["min_elevation"] = r.min_elevation_rad;
  }
  out["t"] = r.t;
  json& positions = out["positions"] = json::array();
  for (const std::vector<Vec3>& frame : r.positions_W) positions.push_back(flat(frame, r.own_altitude ? 3 : dim));
  if (!r.cells_W.empty()) {
    json& cells = out["cells"] = json::array();
    for (const auto& frame : r.cells_W) {
      json rings = json::array();
      for (const std::vector<Vec3>& ring : frame) rings.push_back(ring.empty() ? json(nullptr) : flat(ring, dim));
      cells.push_back(std::move(rings));
    }
  }
  json& densities = out["densities"] = json::array();
  if (plane)
    for (const density::Density& d : r.plane_densities) densities.push_back(plane_density(d));
  else
    for (const density::sphere::SphericalDensity& d : r.sphere_densities) densities.push_back(sphere_density(d));
  out["density_of_frame"] = r.density_of_frame;
  if (!r.target_W.empty()) {
    json& target = out["target"] = json::array();
    for (const Vec2& p : r.target_W) target.push_back(p.allFinite() ? json{mm(p.x()), mm(p.y())} : json(nullptr));
    json& estimates = out["estimates"] = json::array();
    for (const std::vector<Vec3>& frame : r.estimates_W) estimates.push_back(flat(frame, 3));
  }
  json series = json::array();
  for (const ReplaySeries& s : r.metrics) series.push_back({{"label", s.label}, {"values", s.values}});
  out["metrics"] = {{"t", r.metrics_t}, {"series", std::move(series)}};
  return out;
}

// Text inside <script> ends at the first "</": JSON may spell '/' as "\/" anywhere it matters.
std::string script_safe(std::string text) {
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3)) text.replace(at, 2, "<\\/");
  return text;
}

}  // namespace

void ReplayRun::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("replay run: " + what);
  };
  const std::size_t frames = t.size();
  require(frames > 0, "t: expected at least one frame");
  for (std::size_t k = 1; k < frames; ++k) require(t[k] > t[k - 1], "t: expected increasing times");
  require(positions_W.size() == frames, "positions_W: expected one entry per frame");
  const std::size_t drones = this->drones();
  for (const auto& frame : positions_W) require(frame.size() == drones, "positions_W: expected one position per drone per frame");
  require(cells_W.empty() || cells_W.size() == frames, "cells_W: expected none or one entry per frame");
  for (const auto& frame : cells_W) require(frame.size() == drones, "cells_W: expected one outline per drone per frame");
  require(density_of_frame.size() == frames, "density_of_frame: expected one index per frame");
  const std::size_t densities = surface == Surface::plane ? plane_densities.size() : sphere_densities.size();
  for (const std::size_t d : density_of_frame) require(d < densities, "density_of_frame: index past the densities");
  require(target_W.empty() || target_W.size() == frames, "target_W: expected none or one entry per frame");
  require(estimates_W.size() == target_W.size(), "estimates_W: expected one entry per frame with target_W");
  for (const auto& frame : estimates_W) require(frame.size() == drones, "estimates_W: expected one estimate per drone per frame");
  for (const ReplaySeries& s : metrics) require(s.values.size() == metrics_t.size(), "metrics: '" + s.label + "' has not one value per sample");
  require(!hemisphere_centre_W || hemisphere_radius_m.size() == frames, "hemisphere_radius_m: expected one radius per frame with a centre");
  if (surface == Surface::plane) require(domain_W.size() >= 3, "domain_W: expected a polygon");
  else require(radius_m > 0.0 && std::isfinite(radius_m), "radius_m: expected a finite radius > 0");
}

void require_replay_viewer() {
  if (kViewerScript[0] == '\0')
    throw std::runtime_error("this build has no replay viewer: its npm packages (viewer/) were not installed when it was built; "
                             "run scripts/setup.sh, then build again");
}

std::string replay_html(const std::vector<ReplayRun>& runs, const std::string& title) {
  require_replay_viewer();
  if (runs.empty()) throw std::invalid_argument("replay: expected at least one run");
  json data = {{"format", "voroswarm-replay"}, {"version", 1}, {"title", title}, {"runs", json::array()}};
  for (const ReplayRun& r : runs) data["runs"].push_back(run_json(r));
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escaped(title) +
                     "</title>\n<style>\n";
  page += kViewerStyle;
  page += "</style>\n</head>\n<body>\n<script id=\"voroswarm-replay\" type=\"application/json\">\n";
  page += script_safe(data.dump());
  page += "\n</script>\n<script>\n";
  page += kViewerScript;
  page += "</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace voroswarm::report
