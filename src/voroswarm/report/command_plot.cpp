// The commands figure (thesis fig. 4.7): each drone's commanded velocity, x and y, against time.
// Proportional control that overshoots shows as a saw-tooth about zero; the smooth gain of
// eq. (4.1) flattens it near the centroid.
#include <cmath>
#include <limits>

#include "voroswarm/report/plots.hpp"
#include "voroswarm/report/svg.hpp"

namespace voroswarm::report {
namespace {

constexpr std::size_t kDroneLines = 8;  // more drones than this: the team's mean and range

std::vector<Series> command_series(const sim::RunResult& r, int axis) {
  const std::size_t n = r.commands_W.empty() ? 0 : r.commands_W.back().size();
  const std::vector<std::size_t> samples = thinned_indices(r.command_t_s.size(), 1200);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto value = [&](std::size_t k, std::size_t i) { return i < r.commands_W[k].size() ? r.commands_W[k][i][axis] : nan; };
  std::vector<Series> out;
  if (n <= kDroneLines) {
    for (std::size_t i = 0; i < n; ++i) {
      Series s;
      s.label = "drone " + std::to_string(i);
      for (std::size_t k : samples) s.x.push_back(r.command_t_s[k]), s.y.push_back(value(k, i));
      out.push_back(std::move(s));
    }
    return out;
  }
  Series s;
  s.label = "team mean, band from least to most";
  for (std::size_t k : samples) {
    double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
    std::size_t live = 0;
    for (std::size_t i = 0; i < r.commands_W[k].size(); ++i) {
      const double v = value(k, i);
      if (!std::isfinite(v)) continue;
      sum += v, ++live, lo = std::min(lo, v), hi = std::max(hi, v);
    }
    s.x.push_back(r.command_t_s[k]);
    s.y.push_back(live ? sum / static_cast<double>(live) : nan);
    s.band_lo.push_back(live ? lo : nan), s.band_hi.push_back(live ? hi : nan);
  }
  out.push_back(std::move(s));
  return out;
}

}  // namespace

std::string commands_svg(const scenario::Scenario& s, const sim::RunResult& r, const std::string& title) {
  const double w = 900, h = 260;
  std::vector<Series> legend = command_series(r, 0);
  for (Series& l : legend) l.x.clear(), l.y.clear();
  const double top = 30 + legend_height(legend, w - 40) + 4;
  SvgDocument doc(w, top + 2 * h);
  doc.text(w / 2, 20, title, 15, "middle");
  doc.legend(legend, 20, 26, w - 40);
  const char* law = s.controller.law.law == coverage::ControlLaw::smooth ? "smooth law (4.2)" : "proportional law (2.8)";
  for (int axis = 0; axis < 2; ++axis) {
    Chart c;
    c.title = std::string("Commanded velocity, ") + (axis == 0 ? "x" : "y") + ": " + law;
    c.x_label = "t [s]", c.y_label = axis == 0 ? "u_x [m/s]" : "u_y [m/s]";
    c.series = command_series(r, axis);
    c.legend = false;
    c.y_rules = {{0.0, ""}};
    doc.chart(c, 0, top + axis * h, w, h);
  }
  return doc.str();
}

}  // namespace voroswarm::report
