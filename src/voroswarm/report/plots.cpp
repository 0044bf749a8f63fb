#include "voroswarm/report/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "voroswarm/geometry/number_text.hpp"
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

// World → picture: equal scale on both axes, y up, the domain's bounding box from (left, top).
struct MapFrame {
  double scale = 1.0, x0 = 0.0, y1 = 0.0, left = 60.0, top = 34.0;
  double X(double x) const { return left + (x - x0) * scale; }
  double Y(double y) const { return top + (y1 - y) * scale; }
  // "x y" in pixels to two decimals (the text printf's %.2f writes, without its cost: a large
  // team's picture holds millions of them).
  void append_point(std::string& out, const Vec2& p) const {
    append_fixed(out, X(p.x()), 2);
    out += ' ';
    append_fixed(out, Y(p.y()), 2);
  }
  std::string point(const Vec2& p) const {
    std::string out;
    append_point(out, p);
    return out;
  }
};

// A sequential colour map for φ, light (low) to dark (high): viridis' hues, lightened so that
// the cells drawn over it stay readable.
std::string density_color(double u) {
  static const double stops[][3] = {{253, 231, 37}, {94, 201, 98}, {33, 145, 140}, {59, 82, 139}, {68, 1, 84}};
  const double at = std::clamp(u, 0.0, 1.0) * 4.0;
  const int k = std::min(3, static_cast<int>(at));
  const double t = at - k;
  char b[16];
  int rgb[3];
  for (int c = 0; c < 3; ++c) {
    const double v = stops[k][c] + t * (stops[k + 1][c] - stops[k][c]);
    rgb[c] = static_cast<int>(std::lround(255.0 - 0.55 * (255.0 - v)));
  }
  std::snprintf(b, sizeof b, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return b;
}

struct HeatMap {
  std::string elements;          ///< rectangles, one per run of equal level along a row
  double phi_lo = 0, phi_hi = 0;  ///< the range the colours span
  bool flat = true;               ///< φ constant over the box: no map drawn
};

// φ sampled at the centres of a grid over the box, in `levels` bands, equal neighbours in a row
// merged into one rectangle (smooth densities then take a few thousand rectangles, not 10⁴).
HeatMap density_heat_map(const density::Density& phi, const Vec2& lo, const Vec2& hi, const MapFrame& f) {
  constexpr int kCells = 90, kLevels = 14;
  const double step = std::max(hi.x() - lo.x(), hi.y() - lo.y()) / kCells;
  const int nx = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / step))),
            ny = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / step)));
  std::vector<double> value(static_cast<std::size_t>(nx * ny));
  HeatMap map;
  map.phi_lo = std::numeric_limits<double>::infinity(), map.phi_hi = -map.phi_lo;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double v = phi(Vec2(lo.x() + (i + 0.5) * step, lo.y() + (j + 0.5) * step));
      value[static_cast<std::size_t>(j * nx + i)] = v;
      map.phi_lo = std::min(map.phi_lo, v), map.phi_hi = std::max(map.phi_hi, v);
    }
  map.flat = !(map.phi_hi - map.phi_lo > 1e-9 * std::max(1.0, std::abs(map.phi_hi)));
  if (map.flat) return map;
  auto level = [&](double v) { return std::min(kLevels - 1, static_cast<int>((v - map.phi_lo) / (map.phi_hi - map.phi_lo) * kLevels)); };
  char b[160];
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx;) {
      const int l = level(value[static_cast<std::size_t>(j * nx + i)]);
      int end = i + 1;
      while (end < nx && level(value[static_cast<std::size_t>(j * nx + end)]) == l) ++end;
      // Rectangles overlap their neighbours by a hair so that no seams show.
      std::snprintf(b, sizeof b, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"/>\n",
                    f.X(lo.x() + i * step), f.Y(lo.y() + (j + 1) * step), (end - i) * step * f.scale + 0.3, step * f.scale + 0.3,
                    density_color((l + 0.5) / kLevels).c_str());
      map.elements += b;
      i = end;
    }
  return map;
}

// Appends the cell's outline element, without its closing "/>".
void append_cell_path(std::string& out, const geometry::Cell& cell, const MapFrame& f) {
  if (cell.full_disk) {
    out += "<circle cx=\"";
    append_fixed(out, f.X(cell.center_W.x()), 2);
    out += "\" cy=\"";
    append_fixed(out, f.Y(cell.center_W.y()), 2);
    out += "\" r=\"";
    append_fixed(out, cell.radius_m * f.scale, 2);
    out += '"';
    return;
  }
  out += "<path d=\"M";
  f.append_point(out, cell.vertices_W[0]);
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    if (cell.is_arc(k)) {
      // The world's counter-clockwise arc is counter-clockwise on screen too: SVG sweep-flag 0.
      const double r = cell.radius_m * f.scale;
      out += " A";
      append_fixed(out, r, 2);
      out += ' ';
      append_fixed(out, r, 2);
      out += geometry::arc_sweep(cell, k) > std::numbers::pi ? " 0 1 0 " : " 0 0 0 ";
    } else {
      out += " L";
    }
    f.append_point(out, cell.piece_end(k));
  }
  out += " Z\"";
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

namespace {

// Ticks in metres along the lower and left edges of the domain's box, and the axis names.
void draw_map_axes(SvgDocument& doc, const MapFrame& f, const Vec2& lo, const Vec2& hi) {
  char b[200];
  const double bottom = f.Y(lo.y()), left = f.X(lo.x());
  for (double t : nice_ticks(lo.x(), hi.x(), 6)) {
    std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#444\"/>", f.X(t), bottom, f.X(t),
                  bottom + 4);
    doc.add(b);
    doc.text(f.X(t), bottom + 15, tick_label(t), 10, "middle");
  }
  for (double t : nice_ticks(lo.y(), hi.y(), 6)) {
    std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#444\"/>", left - 4, f.Y(t), left,
                  f.Y(t));
    doc.add(b);
    doc.text(left - 6, f.Y(t) + 3, tick_label(t), 10, "end");
  }
  doc.text((f.X(lo.x()) + f.X(hi.x())) / 2, bottom + 30, "x [m]", 11, "middle");
  std::snprintf(b, sizeof b, "<text x=\"14\" y=\"%.1f\" font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 14 %.1f)\">y [m]</text>",
                (f.Y(lo.y()) + f.Y(hi.y())) / 2, (f.Y(lo.y()) + f.Y(hi.y())) / 2);
  doc.add(b);
}

// The colour bar of the heat map, from φ_lo at the bottom to φ_hi at the top.
void draw_color_bar(SvgDocument& doc, const HeatMap& map, double x, double top, double height) {
  char b[200];
  constexpr int kSteps = 14;
  for (int k = 0; k < kSteps; ++k) {
    std::snprintf(b, sizeof b, "<rect x=\"%.1f\" y=\"%.1f\" width=\"14\" height=\"%.1f\" fill=\"%s\"/>", x,
                  top + height * (kSteps - 1 - k) / kSteps, height / kSteps + 0.3, density_color((k + 0.5) / kSteps).c_str());
    doc.add(b);
  }
  std::snprintf(b, sizeof b, "<rect x=\"%.1f\" y=\"%.1f\" width=\"14\" height=\"%.1f\" fill=\"none\" stroke=\"#444\"/>", x, top, height);
  doc.add(b);
  doc.text(x + 7, top - 6, "φ", 12, "middle");
  // Three digits are all a colour can tell; a minimum that is zero but for rounding reads 0.
  auto label = [&](double v) {
    char b3[32];
    std::snprintf(b3, sizeof b3, "%.3g", std::abs(v) < 1e-6 * std::abs(map.phi_hi) ? 0.0 : v);
    return std::string(b3);
  };
  doc.text(x + 18, top + 4, label(map.phi_hi), 10);
  doc.text(x + 18, top + height, label(map.phi_lo), 10);
}

// What the marks mean, in one row under the map.
void draw_map_legend(SvgDocument& doc, double x, double y, double dot, double range_m, bool clustered) {
  char b[240];
  std::snprintf(b, sizeof b, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"none\" stroke=\"#222\"/>", x + 4, y - 4, std::max(dot, 3.0));
  doc.add(b);
  doc.text(x + 12, y, "start", 10);
  std::snprintf(b, sizeof b, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\" fill=\"#222\"/>", x + 54, y - 4, std::max(dot, 3.0));
  doc.add(b);
  doc.text(x + 62, y, "end", 10);
  std::snprintf(b, sizeof b, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#222\"/>", x + 96, y - 4, x + 116, y - 4);
  doc.add(b);
  doc.text(x + 120, y, "trajectory", 10);
  std::snprintf(b, sizeof b, "<rect x=\"%.1f\" y=\"%.1f\" width=\"16\" height=\"10\" fill=\"#0072B2\" fill-opacity=\"0.18\" stroke=\"#0072B2\"/>",
                x + 186, y - 9);
  doc.add(b);
  if (clustered) {
    doc.text(x + 206, y, "virtual agent's final cell, V_k ∩ disk of ρ = " + format_number(range_m) + " m; its track dashed, + its end", 10);
    return;
  }
  doc.text(x + 206, y, std::isfinite(range_m) ? "final cell, V_i ∩ disk of r = " + format_number(range_m) + " m" : "final cell V_i",
           10);
}

// The last position each cluster's virtual agent had news of (NaN: none).
std::vector<Vec2> final_virtual_agents(const sim::RunResult& r) {
  std::vector<Vec2> out;
  for (const std::vector<Vec2>& track : r.virtual_tracks_W) {
    out.push_back(Vec2::Constant(std::numeric_limits<double>::quiet_NaN()));
    for (auto p = track.rbegin(); p != track.rend(); ++p)
      if (p->allFinite()) {
        out.back() = *p;
        break;
      }
  }
  return out;
}

}  // namespace

std::string cells_svg(const scenario::Scenario& scenario, const sim::RunResult& result, const std::string& title) {
  const geometry::ConvexPolygon& q = scenario.coverage.domain;
  const Vec2 &lo = q.box_lo(), &hi = q.box_hi();
  const double span = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  MapFrame f{.scale = 640.0 / span, .x0 = lo.x(), .y1 = hi.y()};
  const HeatMap map = density_heat_map(scenario.coverage.density, lo, hi, f);
  const double map_w = (hi.x() - lo.x()) * f.scale, map_h = (hi.y() - lo.y()) * f.scale;
  const double width = f.left + map_w + (map.flat ? 20 : 90), height = f.top + map_h + 62;
  SvgDocument doc(width, height);
  doc.text(f.left + map_w / 2, 20, title, 13, "middle");
  std::string outline = "M" + f.point(q.vertex(0));
  for (std::size_t k = 1; k < q.size(); ++k) outline += " L" + f.point(q.vertex(k));
  outline += " Z";
  if (!map.flat) {
    doc.add("<clipPath id=\"domain\"><path d=\"" + outline + "\"/></clipPath>");
    doc.add("<g clip-path=\"url(#domain)\">\n" + map.elements + "</g>");
    draw_color_bar(doc, map, f.left + map_w + 22, f.top + 14, std::min(map_h - 14, 260.0));
  }
  doc.add("<path d=\"" + outline + "\" fill=\"" + (map.flat ? "#f7f7f7" : "none") + "\" stroke=\"#222\" stroke-width=\"1.5\"/>");
  draw_map_axes(doc, f, lo, hi);
  char b[200];
  for (const agent::Obstacle& o : scenario.obstacles) {
    std::snprintf(b, sizeof b, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"#555\" fill-opacity=\"0.6\" stroke=\"#222\"/>",
                  f.X(o.center_W.x()), f.Y(o.center_W.y()), o.radius_m * f.scale);
    doc.add(b);
  }
  // In clusters the cells are the virtual agents', and a drone wears its cluster's colour.
  const agent::FormationConfig& clusters = scenario.clusters;
  const bool clustered = clusters.enabled() && !result.virtual_tracks_W.empty();
  std::vector<Vec2> sites = clustered ? final_virtual_agents(result) : result.final_W;
  const double range_m = clustered ? clusters.radius_m : scenario.coverage.range_m;
  std::vector<std::size_t> site_color(sites.size());
  for (std::size_t c = 0; c < sites.size(); ++c) site_color[c] = c;
  if (clustered) {  // only the virtual agents there is news of
    std::size_t kept = 0;
    for (std::size_t c = 0; c < sites.size(); ++c)
      if (sites[c].allFinite()) sites[kept] = sites[c], site_color[kept++] = c;
    sites.resize(kept), site_color.resize(kept);
  }
  const bool by_cluster = clustered && result.virtual_tracks_W.size() > 1;  // one cluster: a colour per drone
  auto color_of_drone = [&](std::size_t i) {
    return palette_color(by_cluster ? static_cast<std::size_t>(clusters.cluster_of(static_cast<agent::AgentId>(i))) : i);
  };
  std::vector<geometry::Cell> cells;
  geometry::build_team_cells(q, sites, range_m, cells);
  const char* cell_opacity = map.flat ? "0.18" : "0.12";
  std::string element;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].empty()) continue;
    element.clear();
    append_cell_path(element, cells[i], f);
    const std::string& color = palette_color(site_color[i]);
    element.append(" fill=\"").append(color).append("\" fill-opacity=\"").append(cell_opacity);
    element.append("\" stroke=\"").append(color).append("\" stroke-width=\"1.2\"/>");
    doc.add(element);
  }
  const double dot =
      std::clamp(2.5 * std::sqrt(64.0 / static_cast<double>(std::max<std::size_t>(1, result.final_W.size()))), 0.8, 4.0);
  for (std::size_t c = 0; clustered && c < result.virtual_tracks_W.size(); ++c) {
    std::string d;
    for (std::size_t k : thinned_indices(result.virtual_tracks_W[c].size(), 600))
      if (result.virtual_tracks_W[c][k].allFinite()) d += (d.empty() ? "M" : " L") + f.point(result.virtual_tracks_W[c][k]);
    if (!d.empty())
      doc.add("<path d=\"" + d + "\" fill=\"none\" stroke=\"" + palette_color(c) + "\" stroke-width=\"1.6\" stroke-dasharray=\"5 3\"/>");
  }
  for (std::size_t k = 0; clustered && k < sites.size(); ++k) {
    const double x = f.X(sites[k].x()), y = f.Y(sites[k].y());
    std::snprintf(b, sizeof b, "<path d=\"M%.2f %.2f H%.2f M%.2f %.2f V%.2f\" stroke=\"%s\" stroke-width=\"2\"/>", x - 5, y, x + 5, x,
                  y - 5, y + 5, palette_color(site_color[k]).c_str());
    doc.add(b);
  }
  for (std::size_t i = 0; i < result.tracks_W.size(); ++i) {
    const std::vector<std::size_t> samples = thinned_indices(result.tracks_W[i].size(), 600);
    if (!samples.empty()) {
      element = "<path d=\"";
      for (std::size_t k : samples) {
        element += k == samples.front() ? "M" : " L";
        f.append_point(element, result.tracks_W[i][k]);
      }
      element.append("\" fill=\"none\" stroke=\"").append(color_of_drone(i)).append("\" stroke-width=\"1\"/>");
      doc.add(element);
    }
    std::snprintf(b, sizeof b, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"none\" stroke=\"%s\"/>",
                  f.X(result.initial_W[i].x()), f.Y(result.initial_W[i].y()), dot, color_of_drone(i).c_str());
    doc.add(b);
  }
  for (std::size_t i = 0; i < result.final_W.size(); ++i) {
    std::snprintf(b, sizeof b, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"%s\"/>", f.X(result.final_W[i].x()),
                  f.Y(result.final_W[i].y()), dot, color_of_drone(i).c_str());
    doc.add(b);
  }
  draw_map_legend(doc, f.left, height - 10, dot, range_m, clustered);
  return doc.str();
}

}  // namespace voroswarm::report
