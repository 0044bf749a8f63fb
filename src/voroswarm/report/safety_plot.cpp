// The safety figure (thesis fig. 4.15): over time, each drone's least barrier value h / D² (the
// filter keeps it >= 0: no neighbour or obstacle inside its margin, no mate beyond the link range)
// and, in clusters, its formation CLF ν and the slack ε that let the formation yield to safety.
#include <cmath>
#include <limits>

#include "voroswarm/report/plots.hpp"
#include "voroswarm/report/svg.hpp"

namespace voroswarm::report {
namespace {

constexpr std::size_t kDroneLines = 8;  // more drones than this: the team's mean and range

using Field = float sim::SafetySample::*;

std::vector<Series> safety_series(const sim::RunResult& r, Field field) {
  const std::size_t n = r.safety.empty() ? 0 : r.safety.back().size();
  return team_series(r.safety_t_s, thinned_indices(r.safety_t_s.size(), 1200), n, kDroneLines, [&](std::size_t k, std::size_t i) {
    return i < r.safety[k].size() ? static_cast<double>(r.safety[k][i].*field) : std::numeric_limits<double>::quiet_NaN();
  });
}

}  // namespace

std::string safety_svg(const scenario::Scenario& s, const sim::RunResult& r, const std::string& title) {
  const double w = 900, h = 240;
  std::vector<Series> legend = safety_series(r, &sim::SafetySample::barrier);
  for (Series& l : legend) l.x.clear(), l.y.clear();
  const bool clustered = s.clusters.enabled();
  const int panels = clustered ? 3 : 1;
  const double top = 30 + legend_height(legend, w - 40) + 4;
  SvgDocument doc(w, top + panels * h);
  doc.text(w / 2, 20, title, 15, "middle");
  doc.legend(legend, 20, 26, w - 40);
  struct Panel {
    Field field;
    const char *title, *y_label;
  };
  const Panel all[] = {
      {&sim::SafetySample::barrier, "Least barrier value h / D² over the drone's constraints (>= 0: safe)", "h / D²"},
      {&sim::SafetySample::nu_m2, "Formation CLF ν = (|d| − D_des)², largest over the drone's mates", "ν [m²]"},
      {&sim::SafetySample::slack, "Slack ε of the formation condition ν̇ <= −κ ν + ε", "ε"},
  };
  for (int p = 0; p < panels; ++p) {
    Chart c;
    c.title = all[p].title;
    c.x_label = "t [s]", c.y_label = all[p].y_label;
    c.series = safety_series(r, all[p].field);
    c.legend = false;
    c.y_rules = {{0.0, ""}};
    doc.chart(c, 0, top + p * h, w, h);
  }
  return doc.str();
}

}  // namespace voroswarm::report
