#include "voroswarm/report/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

void SvgDocument::chart(const Chart& c, double x, double y, double w, double h) {
  const double left = x + 62, right = x + w - 12, top = y + 24, bottom = y + h - 40;
  Range rx, ry;
  for (const Series& s : c.series) {
    for (double v : s.x) rx.add(v);
    for (double v : s.y) ry.add(v);
  }
  rx.settle(), ry.settle();
  const double pad = 0.04 * (ry.hi - ry.lo);  // keep curves off the frame
  ry.lo -= pad, ry.hi += pad;
  const auto X = [&](double v) { return left + (v - rx.lo) / (rx.hi - rx.lo) * (right - left); };
  const auto Y = [&](double v) { return bottom - (v - ry.lo) / (ry.hi - ry.lo) * (bottom - top); };
  text((left + right) / 2, y + 15, c.title, 13, "middle");
  add("<rect x=\"" + px(left) + "\" y=\"" + px(top) + "\" width=\"" + px(right - left) + "\" height=\"" + px(bottom - top) +
      "\" fill=\"none\" stroke=\"#444\"/>");
  for (double t : nice_ticks(rx.lo, rx.hi)) {
    add("<line x1=\"" + px(X(t)) + "\" y1=\"" + px(top) + "\" x2=\"" + px(X(t)) + "\" y2=\"" + px(bottom) +
        "\" stroke=\"#ddd\"/>");
    text(X(t), bottom + 14, tick_label(t), 10, "middle");
  }
  for (double t : nice_ticks(ry.lo, ry.hi)) {
    add("<line x1=\"" + px(left) + "\" y1=\"" + px(Y(t)) + "\" x2=\"" + px(right) + "\" y2=\"" + px(Y(t)) +
        "\" stroke=\"#ddd\"/>");
    text(left - 4, Y(t) + 3, tick_label(t), 10, "end");
  }
  text((left + right) / 2, bottom + 30, c.x_label, 11, "middle");
  add("<text x=\"" + px(x + 12) + "\" y=\"" + px((top + bottom) / 2) +
      "\" font-size=\"11\" text-anchor=\"middle\" transform=\"rotate(-90 " + px(x + 12) + " " + px((top + bottom) / 2) + ")\">" +
      escaped(c.y_label) + "</text>");
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const Series& s = c.series[k];
    const std::string& color = s.color.empty() ? palette_color(k) : s.color;
    std::string path;
    bool pen_down = false;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        pen_down = false;
        continue;
      }
      path += (pen_down ? " L" : " M") + px(X(s.x[i])) + " " + px(Y(s.y[i]));
      pen_down = true;
    }
    if (!path.empty()) add("<path d=\"" + path + "\" fill=\"none\" stroke=\"" + color + "\" stroke-width=\"1.5\"/>");
    if (!s.label.empty()) {
      // Legend in the lower right, where rising curves leave room.
      const double ly = bottom - 8 - 13 * static_cast<double>(c.series.size() - 1 - k);
      const double lx = right - 22 - 5.6 * static_cast<double>(s.label.size());
      add("<line x1=\"" + px(lx) + "\" y1=\"" + px(ly - 4) + "\" x2=\"" + px(lx + 14) + "\" y2=\"" + px(ly - 4) +
          "\" stroke=\"" + color + "\" stroke-width=\"2\"/>");
      text(lx + 18, ly, s.label, 10);
    }
  }
}

std::string SvgDocument::str() const {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(width_) + "\" height=\"" + px(height_) + "\" viewBox=\"0 0 " +
         px(width_) + " " + px(height_) +
         "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n" + body_ + "</svg>\n";
}

}  // namespace voroswarm::report
