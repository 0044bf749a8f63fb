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
  return team_series(r.command_t_s, thinned_indices(r.command_t_s.size(), 1200), n, kDroneLines, [&](std::size_t k, std::size_t i) {
    return i < r.commands_W[k].size() ? r.commands_W[k][i][axis] : std::numeric_limits<double>::quiet_NaN();
  });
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
