#include "voroswarm/report/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <iterator>
#include <limits>

namespace voroswarm::report {
namespace {

std::string px(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  // An empty or flat range still gets a visible extent.
  void settle() {
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
      const double pad = std::max(1.0, std::abs(hi)) * 0.05;
      lo -= pad, hi += pad;
    }
  }
};

}  // namespace

const std::string& palette_color(std::size_t k) {
  static const std::vector<std::string> colors = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                  "#E69F00", "#56B4E9", "#000000", "#F0E442"};
  return colors[k % colors.size()];
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  const double raw = (hi - lo) / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

std::vector<std::size_t> thinned_indices(std::size_t n, std::size_t max_points) {
  std::vector<std::size_t> out;
  const std::size_t stride = std::max<std::size_t>(1, (n + max_points - 1) / std::max<std::size_t>(1, max_points));
  for (std::size_t k = 0; k < n; k += stride) out.push_back(k);
  if (n > 0 && out.back() != n - 1) out.push_back(n - 1);
  return out;
}

std::vector<Series> team_series(const std::vector<double>& t_s, const std::vector<std::size_t>& samples, std::size_t drones,
                                std::size_t max_lines, const TeamValue& value, const TeamValue& lo, const TeamValue& hi) {
  std::vector<Series> out;
  if (drones <= max_lines) {
    for (std::size_t i = 0; i < drones; ++i) {
      Series s;
      s.label = "drone " + std::to_string(i);
      for (std::size_t k : samples) s.x.push_back(t_s[k]), s.y.push_back(value(k, i));
      out.push_back(std::move(s));
    }
    return out;
  }
  const TeamValue& least = lo ? lo : value;
  const TeamValue& most = hi ? hi : value;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Series s;
  s.label = "team mean, band from least to most";
  for (std::size_t k : samples) {
    double sum = 0.0, low = std::numeric_limits<double>::infinity(), high = -low;
    std::size_t live = 0;
    for (std::size_t i = 0; i < drones; ++i) {
      const double v = value(k, i);
      if (!std::isfinite(v)) continue;
      sum += v, ++live, low = std::min(low, least(k, i)), high = std::max(high, most(k, i));
    }
    s.x.push_back(t_s[k]);
    s.y.push_back(live ? sum / static_cast<double>(live) : nan);
    s.band_lo.push_back(live ? low : nan), s.band_hi.push_back(live ? high : nan);
  }
  out.push_back(std::move(s));
  return out;
}

std::string tick_label(double v) {
  char buffer[32];
  if (v != 0.0 && (std::abs(v) >= 1e5 || std::abs(v) < 1e-3)) std::snprintf(buffer, sizeof buffer, "%.1e", v);
  else std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

void SvgDocument::text(double x, double y, const std::string& s, double size_px, const char* anchor) {
  add("<text x=\"" + px(x) + "\" y=\"" + px(y) + "\" font-size=\"" + px(size_px) + "\" text-anchor=\"" + anchor + "\">" +
      escaped(s) + "</text>");
}

namespace {

// Series k of a chart with several: a dash pattern and a marker shape of its own.
const char* dash_pattern(std::size_t k) {
  static const char* const dashes[] = {"", "7 3", "2 2.5", "9 3 2 3", "4 4", "1 3"};
  return dashes[k % std::size(dashes)];
}

std::string marker(std::size_t k, double cx, double cy, const std::string& color) {
  const double r = 3.2;
  const std::string style = "\" fill=\"" + color + "\" stroke=\"white\" stroke-width=\"0.6\"/>";
  auto polygon = [&](std::initializer_list<std::pair<double, double>> corners) {
    std::string points;
    for (const auto& [dx, dy] : corners) {
      if (!points.empty()) points += ' ';
      points.append(px(cx + dx * r)).append(",").append(px(cy + dy * r));
    }
    return "<polygon points=\"" + points + style;
  };
  switch (k % 6) {
    case 0: return "<circle cx=\"" + px(cx) + "\" cy=\"" + px(cy) + "\" r=\"" + px(r) + style;
    case 1: return polygon({{-0.9, -0.9}, {0.9, -0.9}, {0.9, 0.9}, {-0.9, 0.9}});
    case 2: return polygon({{0, -1.2}, {1.1, 0.8}, {-1.1, 0.8}});
    case 3: return polygon({{0, -1.25}, {1.1, 0}, {0, 1.25}, {-1.1, 0}});
    case 4: return polygon({{0, 1.2}, {1.1, -0.8}, {-1.1, -0.8}});
    default: return polygon({{-0.4, -1.1}, {0.4, -1.1}, {0.4, -0.4}, {1.1, -0.4}, {1.1, 0.4}, {0.4, 0.4}, {0.4, 1.1},
                             {-0.4, 1.1}, {-0.4, 0.4}, {-1.1, 0.4}, {-1.1, -0.4}, {-0.4, -0.4}});
  }
}

const std::string& series_color(const Series& s, std::size_t k) { return s.color.empty() ? palette_color(k) : s.color; }

std::string stroke(const Series& s, std::size_t k, std::size_t count, double width) {
  std::string out = "fill=\"none\" stroke=\"" + series_color(s, k) + "\" stroke-width=\"" + px(width) + "\"";
  if (count > 1 && *dash_pattern(k)) out += std::string(" stroke-dasharray=\"") + dash_pattern(k) + "\"";
  return out;
}

// About 6.2 px per character at 10 px, plus the sample line.
double legend_entry_width(const Series& s) { return 34.0 + 6.2 * static_cast<double>(s.label.size()) + 12.0; }

// Data → picture coordinates inside a chart's plot box.
struct Frame {
  double left, right, top, bottom, x_lo, x_hi, y_lo, y_hi;
  double X(double v) const { return left + (v - x_lo) / (x_hi - x_lo) * (right - left); }
  double Y(double v) const { return bottom - (v - y_lo) / (y_hi - y_lo) * (bottom - top); }
};

// The band of series k: its upper edge forward, its lower edge back; gaps end a piece.
std::string band_element(const Series& s, std::size_t k, const Frame& f) {
  const std::size_t n = std::min({s.x.size(), s.band_lo.size(), s.band_hi.size()});
  std::string d;
  std::size_t start = 0;
  auto close_piece = [&](std::size_t end) {
    if (end - start < 2) return;
    for (std::size_t i = start; i < end; ++i) d += (i == start ? " M" : " L") + px(f.X(s.x[i])) + " " + px(f.Y(s.band_hi[i]));
    for (std::size_t i = end; i-- > start;) d += " L" + px(f.X(s.x[i])) + " " + px(f.Y(s.band_lo[i]));
    d += " Z";
  };
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::isfinite(s.x[i]) && std::isfinite(s.band_lo[i]) && std::isfinite(s.band_hi[i]))) close_piece(i), start = i + 1;
  close_piece(n);
  if (d.empty()) return "";
  return "<path d=\"" + d + "\" fill=\"" + series_color(s, k) + "\" fill-opacity=\"0.15\" stroke=\"none\"/>";
}

// The line of series k, and with several series its markers at six places along it, shifted
// by k so that the markers of curves lying on each other do not hide each other.
std::string series_elements(const Series& s, std::size_t k, std::size_t count, const Frame& f) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  std::string path, out;
  bool pen_down = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      pen_down = false;
      continue;
    }
    path += (pen_down ? " L" : " M") + px(f.X(s.x[i])) + " " + px(f.Y(s.y[i]));
    pen_down = true;
  }
  if (path.empty()) return "";
  out = "<path d=\"" + path + "\" " + stroke(s, k, count, 1.5) + "/>";
  if (count < 2 || n == 0) return out;
  for (int m = 0; m < 6; ++m) {
    const double at = (m + (static_cast<double>(k % count) + 1.0) / (static_cast<double>(count) + 1.0)) / 6.0;
    const auto i = std::min(n - 1, static_cast<std::size_t>(at * static_cast<double>(n)));
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) out.append("\n").append(marker(k, f.X(s.x[i]), f.Y(s.y[i]), series_color(s, k)));
  }
  return out;
}

}  // namespace

double legend_height(const std::vector<Series>& series, double width) {
  double row_x = 0, rows = 0;
  for (const Series& s : series) {
    if (s.label.empty()) continue;
    if (rows == 0 || row_x + legend_entry_width(s) > width) rows += 1, row_x = 0;
    row_x += legend_entry_width(s);
  }
  return 14.0 * rows;
}

double SvgDocument::legend(const std::vector<Series>& series, double x, double y, double width) {
  double row_x = 0, row = -1;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    if (s.label.empty()) continue;
    if (row < 0 || row_x + legend_entry_width(s) > width) row += 1, row_x = 0;
    const double lx = x + row_x, ly = y + 14.0 * row + 10.0;
    if (!s.band_lo.empty() && s.y.empty()) {  // a band alone: a swatch of it
      add("<rect x=\"" + px(lx) + "\" y=\"" + px(ly - 9) + "\" width=\"26\" height=\"10\" fill=\"" + series_color(s, k) +
          "\" fill-opacity=\"0.3\"/>");
      text(lx + 31, ly, s.label, 10);
      row_x += legend_entry_width(s);
      continue;
    }
    add("<line x1=\"" + px(lx) + "\" y1=\"" + px(ly - 4) + "\" x2=\"" + px(lx + 26) + "\" y2=\"" + px(ly - 4) + "\" " +
        stroke(s, k, series.size(), 2.0) + "/>");
    if (series.size() > 1) add(marker(k, lx + 13, ly - 4, series_color(s, k)));
    text(lx + 31, ly, s.label, 10);
    row_x += legend_entry_width(s);
  }
  return 14.0 * (row + 1);
}

std::pair<double, double> fitted_y_range(const Chart& c) {
  Range ry;
  for (const Series& s : c.series) {
    for (double v : s.y) ry.add(v);
    for (double v : s.band_lo) ry.add(v);
    for (double v : s.band_hi) ry.add(v);
  }
  for (const RuleLine& r : c.y_rules) ry.add(r.value);
  ry.settle();
  const double pad = 0.04 * (ry.hi - ry.lo);  // keep curves off the frame
  return {ry.lo - pad, ry.hi + pad};
}

void SvgDocument::chart(const Chart& c, double x, double y, double w, double h) {
  const double legend_h = c.legend ? legend_height(c.series, w - 70) : 0.0;
  const double left = x + 62, right = x + w - 14, top = y + 24, bottom = y + h - 40 - legend_h;
  Range rx;
  for (const Series& s : c.series)
    for (double v : s.x) rx.add(v);
  for (const RuleLine& r : c.x_rules) rx.add(r.value);
  rx.settle();
  const auto [y_lo, y_hi] = c.y_range ? *c.y_range : fitted_y_range(c);
  const Frame f{left, right, top, bottom, rx.lo, rx.hi, y_lo, y_hi};
  const auto X = [&f](double v) { return f.X(v); };
  const auto Y = [&f](double v) { return f.Y(v); };
  const double title_px = std::min(13.0, (right - left) / (0.58 * static_cast<double>(std::max<std::size_t>(1, c.title.size()))));
  text((left + right) / 2, y + 15, c.title, title_px, "middle");
  const std::string clip = std::string("c").append(std::to_string(++charts_));
  add("<clipPath id=\"" + clip + "\"><rect x=\"" + px(left) + "\" y=\"" + px(top) + "\" width=\"" + px(right - left) +
      "\" height=\"" + px(bottom - top) + "\"/></clipPath>");
  for (double t : nice_ticks(rx.lo, rx.hi, std::max(4, static_cast<int>((right - left) / 110)))) {
    add("<line x1=\"" + px(X(t)) + "\" y1=\"" + px(top) + "\" x2=\"" + px(X(t)) + "\" y2=\"" + px(bottom) + "\" stroke=\"#ddd\"/>");
    text(X(t), bottom + 14, tick_label(t), 10, "middle");
  }
  for (double t : nice_ticks(y_lo, y_hi)) {
    add("<line x1=\"" + px(left) + "\" y1=\"" + px(Y(t)) + "\" x2=\"" + px(right) + "\" y2=\"" + px(Y(t)) + "\" stroke=\"#ddd\"/>");
    text(left - 4, Y(t) + 3, tick_label(t), 10, "end");
  }
  add("<rect x=\"" + px(left) + "\" y=\"" + px(top) + "\" width=\"" + px(right - left) + "\" height=\"" + px(bottom - top) +
      "\" fill=\"none\" stroke=\"#444\"/>");
  text((left + right) / 2, bottom + 30, c.x_label, 11, "middle");
  add("<text x=\"" + px(x + 12) + "\" y=\"" + px((top + bottom) / 2) +
      "\" font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 " + px(x + 12) + " " + px((top + bottom) / 2) + ")\">" +
      escaped(c.y_label) + "</text>");
  add("<g clip-path=\"url(#" + clip + ")\">");
  for (const RuleLine& r : c.x_rules) {
    add("<line x1=\"" + px(X(r.value)) + "\" y1=\"" + px(top) + "\" x2=\"" + px(X(r.value)) + "\" y2=\"" + px(bottom) +
        "\" stroke=\"#888\" stroke-dasharray=\"3 3\"/>");
    text(X(r.value) + 3, top + 11, r.label, 9);
  }
  for (const RuleLine& r : c.y_rules) {
    add("<line x1=\"" + px(left) + "\" y1=\"" + px(Y(r.value)) + "\" x2=\"" + px(right) + "\" y2=\"" + px(Y(r.value)) +
        "\" stroke=\"#888\" stroke-dasharray=\"3 3\"/>");
    text(left + 3, Y(r.value) - 3, r.label, 9);
  }
  for (std::size_t k = 0; k < c.series.size(); ++k)
    if (std::string band = band_element(c.series[k], k, f); !band.empty()) add(band);
  for (std::size_t k = 0; k < c.series.size(); ++k)
    if (std::string line = series_elements(c.series[k], k, c.series.size(), f); !line.empty()) add(line);
  add("</g>");
  if (c.legend) legend(c.series, left, bottom + 36, right - left);
}

std::string SvgDocument::str() const {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(width_) + "\" height=\"" + px(height_) + "\" viewBox=\"0 0 " +
         px(width_) + " " + px(height_) +
         "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n" + body_ + "</svg>\n";
}

}  // namespace voroswarm::report
