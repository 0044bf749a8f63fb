#include "voroswarm/report/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "voroswarm/geometry/team_cells.hpp"
#include "voroswarm/report/svg.hpp"

namespace voroswarm::report {
namespace {

Chart metric_chart(const std::vector<sim::MetricsSample>& metrics, const char* title, const char* y_label,
                   double (*value)(const sim::MetricsSample&)) {
  Series s;
  for (std::size_t k : thinned_indices(metrics.size(), 600)) {
    s.x.push_back(metrics[k].t_s);
    s.y.push_back(value(metrics[k]));
  }
  Chart c;
  c.title = title, c.x_label = "t [s]", c.y_label = y_label;
  c.series.push_back(std::move(s));
  return c;
}

// World → picture: equal scale on both axes, y up.
struct MapFrame {
  double scale = 1.0, x0 = 0.0, y1 = 0.0, margin = 20.0;
  double X(double x) const { return margin + (x - x0) * scale; }
  double Y(double y) const { return margin + (y1 - y) * scale; }
  std::string point(const Vec2& p) const {
    char b[64];
    std::snprintf(b, sizeof b, "%.2f %.2f", X(p.x()), Y(p.y()));
    return b;
  }
};

std::string cell_path(const geometry::Cell& cell, const MapFrame& f) {
  char b[128];
  if (cell.full_disk) {
    std::snprintf(b, sizeof b, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"", f.X(cell.center_W.x()), f.Y(cell.center_W.y()),
                  cell.radius_m * f.scale);
    return b;
  }
  std::string d = "<path d=\"M" + f.point(cell.vertices_W[0]);
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    const Vec2& end = cell.piece_end(k);
    if (cell.is_arc(k)) {
      // The world's counter-clockwise arc is counter-clockwise on screen too: SVG sweep-flag 0.
      const double sweep = geometry::arc_sweep(cell, k), r = cell.radius_m * f.scale;
      std::snprintf(b, sizeof b, " A%.2f %.2f 0 %d 0 ", r, r, sweep > std::numbers::pi ? 1 : 0);
      d += b + f.point(end);
    } else {
      d += " L" + f.point(end);
    }
  }
  return d + " Z\"";
}

}  // namespace

std::string metrics_svg(const std::vector<sim::MetricsSample>& metrics, const std::string& title) {
  SvgDocument doc(900, 640);
  doc.text(450, 18, title, 15, "middle");
  doc.chart(metric_chart(metrics, "H (3.1)", "H", [](const sim::MetricsSample& m) { return m.H; }), 0, 25, 450, 300);
  doc.chart(metric_chart(metrics, "A (3.2)", "A", [](const sim::MetricsSample& m) { return m.A; }), 450, 25, 450, 300);
  doc.chart(metric_chart(metrics, "E (3.3)", "E",
                         [](const sim::MetricsSample& m) { return m.E.value_or(std::numeric_limits<double>::quiet_NaN()); }),
            0, 330, 450, 300);
  doc.chart(
      metric_chart(metrics, "CVT error (5.14)", "sum |p - C| [m]", [](const sim::MetricsSample& m) { return m.cvt_error_m; }),
      450, 330, 450, 300);
  return doc.str();
}

std::string cells_svg(const scenario::Scenario& scenario, const sim::RunResult& result, const std::string& title) {
  const geometry::ConvexPolygon& q = scenario.coverage.domain;
  Vec2 lo = q.vertex(0), hi = q.vertex(0);
  for (const Vec2& v : q.vertices()) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const double span = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  MapFrame f{.scale = 640.0 / span, .x0 = lo.x(), .y1 = hi.y()};
  const double width = 2 * f.margin + (hi.x() - lo.x()) * f.scale, height = 2 * f.margin + (hi.y() - lo.y()) * f.scale + 24;
  SvgDocument doc(width, height);
  std::string outline = "<path d=\"M" + f.point(q.vertex(0));
  for (std::size_t k = 1; k < q.size(); ++k) outline += " L" + f.point(q.vertex(k));
  doc.add(outline + " Z\" fill=\"#f7f7f7\" stroke=\"#222\" stroke-width=\"1.5\"/>");
  std::vector<geometry::Cell> cells;
  geometry::build_team_cells(q, result.final_W, scenario.coverage.range_m, cells);
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (!cells[i].empty())
      doc.add(cell_path(cells[i], f) + " fill=\"" + palette_color(i) + "\" fill-opacity=\"0.18\" stroke=\"" + palette_color(i) +
              "\" stroke-width=\"1\"/>");
  const double dot = std::clamp(2.5 * std::sqrt(64.0 / static_cast<double>(std::max<std::size_t>(1, cells.size()))), 0.8, 4.0);
  char b[160];
  for (std::size_t i = 0; i < result.tracks_W.size(); ++i) {
    std::string d;
    for (std::size_t k : thinned_indices(result.tracks_W[i].size(), 600))
      d += (d.empty() ? "M" : " L") + f.point(result.tracks_W[i][k]);
    if (!d.empty()) doc.add("<path d=\"" + d + "\" fill=\"none\" stroke=\"" + palette_color(i) + "\" stroke-width=\"1\"/>");
    std::snprintf(b, sizeof b, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"none\" stroke=\"%s\"/>",
                  f.X(result.initial_W[i].x()), f.Y(result.initial_W[i].y()), dot, palette_color(i).c_str());
    doc.add(b);
  }
  for (std::size_t i = 0; i < result.final_W.size(); ++i) {
    std::snprintf(b, sizeof b, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"%s\"/>", f.X(result.final_W[i].x()),
                  f.Y(result.final_W[i].y()), dot, palette_color(i).c_str());
    doc.add(b);
  }
  doc.text(width / 2, height - 8, title, 13, "middle");
  return doc.str();
}

}  // namespace voroswarm::report
