// The perception figure (thesis fig. 4.10): the target's true east and north coordinates over
// time against the drones' estimates, the team's mean estimate with a band of ±2 s (its spread),
// and each drone's error.
#include <cmath>
#include <limits>

#include "voroswarm/report/plots.hpp"
#include "voroswarm/report/svg.hpp"

namespace voroswarm::report {
namespace {

constexpr std::size_t kDroneLines = 8;  // more drones than this: the team's mean and range
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double coordinate(const sim::PerceptionSample& e, int axis) { return static_cast<double>(axis == 0 ? e.x_m : e.y_m); }

// The truth, the drones, and the team's mean ± 2 mean spread over those with an estimate.
std::vector<Series> coordinate_series(const sim::RunResult& r, const std::vector<std::size_t>& samples, int axis) {
  const std::size_t n = r.estimates.empty() ? 0 : r.estimates.back().size();
  std::vector<Series> out;
  Series truth{"the target (truth)", {}, {}, "#c00000", {}, {}};
  Series mean{"the team's mean estimate ± 2 s", {}, {}, "#999999", {}, {}};
  for (std::size_t k : samples) {
    truth.x.push_back(r.perception_t_s[k]), truth.y.push_back(r.target_W[k][axis]);
    double sum = 0.0, spread = 0.0;
    int known = 0;
    for (const sim::PerceptionSample& e : r.estimates[k])
      if (std::isfinite(e.x_m)) sum += coordinate(e, axis), spread += static_cast<double>(e.spread_m), ++known;
    const double m = known > 0 ? sum / known : kNaN, s = known > 0 ? 2.0 * spread / known : kNaN;
    mean.x.push_back(r.perception_t_s[k]), mean.y.push_back(m), mean.band_lo.push_back(m - s), mean.band_hi.push_back(m + s);
  }
  out.push_back(std::move(mean));
  for (Series& d : team_series(r.perception_t_s, samples, n, kDroneLines, [&](std::size_t k, std::size_t i) {
         return i < r.estimates[k].size() ? coordinate(r.estimates[k][i], axis) : kNaN;
       }))
    out.push_back(std::move(d));
  out.push_back(std::move(truth));
  return out;
}

std::vector<Series> error_series(const sim::RunResult& r, const std::vector<std::size_t>& samples) {
  const std::size_t n = r.estimates.empty() ? 0 : r.estimates.back().size();
  return team_series(r.perception_t_s, samples, n, kDroneLines, [&](std::size_t k, std::size_t i) {
    if (i >= r.estimates[k].size()) return kNaN;
    const sim::PerceptionSample& e = r.estimates[k][i];
    return std::hypot(static_cast<double>(e.x_m) - r.target_W[k].x(), static_cast<double>(e.y_m) - r.target_W[k].y());
  });
}

}  // namespace

std::string perception_svg(const scenario::Scenario& s, const sim::RunResult& r, const std::string& title) {
  const double w = 900, h = 260;
  const std::vector<std::size_t> samples = thinned_indices(r.perception_t_s.size(), 1200);
  std::vector<Series> legend = coordinate_series(r, samples, 0);
  for (Series& l : legend) l.x.clear(), l.y.clear(), l.band_lo.clear(), l.band_hi.clear();
  const double top = 30 + legend_height(legend, w - 40) + 4;
  SvgDocument doc(w, top + 3 * h);
  doc.text(w / 2, 20, title, 15, "middle");
  doc.legend(legend, 20, 26, w - 40);
  const std::vector<RuleLine> from = {{s.perception.from_s, "estimates shape the density"}};
  for (int axis = 0; axis < 2; ++axis) {
    Chart c;
    c.title = axis == 0 ? "East: the target and its estimates" : "North: the target and its estimates";
    c.x_label = "t [s]", c.y_label = axis == 0 ? "x [m]" : "y [m]";
    c.series = coordinate_series(r, samples, axis);
    c.legend = false;
    c.x_rules = from;
    doc.chart(c, 0, top + axis * h, w, h);
  }
  Chart e;
  e.title = "Each drone's error |q̂₀ − q₀| (horizontal)";
  e.x_label = "t [s]", e.y_label = "error [m]";
  e.series = error_series(r, samples);
  e.legend = false;
  e.x_rules = from;
  e.y_rules = {{0.0, ""}};
  doc.chart(e, 0, top + 2 * h, w, h);
  return doc.str();
}

}  // namespace voroswarm::report
