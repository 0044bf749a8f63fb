#pragma once
// A very small SVG writer for the run and sweep pictures: a document, and line charts with
// labelled axes drawn into a box of it. Pictures depend only on the data (no time stamps), so
// the same run gives the same bytes.
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace voroswarm::report {

struct Series {
  std::string label;
  std::vector<double> x, y;  ///< non-finite y values break the line
  std::string color;         ///< empty: the palette colour of the series' index
  /// A shaded band from band_lo to band_hi at each x (e.g. mean ± std), when both are given;
  /// a series may be a band alone (no y).
  std::vector<double> band_lo, band_hi;
};

/// A labelled horizontal or vertical reference line (a limit, a phase change).
struct RuleLine {
  double value = 0.0;
  std::string label;
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  /// Fixed y extent, e.g. one scale shared by a row of panels; else fitted to the data.
  std::optional<std::pair<double, double>> y_range;
  std::vector<RuleLine> x_rules, y_rules;  ///< vertical lines at x = value, horizontal at y = value
  /// The series' labels under the axes, never over the curves; off when a figure shows one
  /// legend for all its panels.
  bool legend = true;
};

/// Distinct, colour-blind-friendly colours (Okabe–Ito), cycling.
const std::string& palette_color(std::size_t k);

/// Round tick positions covering [lo, hi] with about `target` steps of 1, 2 or 5 × 10^k.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

/// The y extent a chart fits to its series (bands included) and rules, padded off the frame.
std::pair<double, double> fitted_y_range(const Chart& c);

class SvgDocument {
 public:
  SvgDocument(double width_px, double height_px) : width_(width_px), height_(height_px) {}

  void add(const std::string& element) { body_ += element + "\n"; }
  void text(double x, double y, const std::string& s, double size_px = 12, const char* anchor = "start");
  /// A chart with axes, ticks, its legend and its series inside the box (x, y, w, h) [px]. With
  /// two series or more, each gets its own dash pattern and markers besides its colour, so that
  /// curves lying on each other stay apart.
  void chart(const Chart& c, double x, double y, double w, double h);
  /// The legend of `series` (as a chart draws them) in rows from (x, y) within `width` [px];
  /// returns the height used.
  double legend(const std::vector<Series>& series, double x, double y, double width);
  std::string str() const;

 private:
  double width_, height_;
  std::string body_;
  int charts_ = 0;  // for the charts' clip-path ids
};

/// At most about max_points evenly spaced indices of 0..n−1, always with the first and the last:
/// a panel cannot show more, and the files stay small.
std::vector<std::size_t> thinned_indices(std::size_t n, std::size_t max_points);

/// A drone's value at a sample (sample index, drone index); NaN where the drone is not there.
using TeamValue = std::function<double(std::size_t sample, std::size_t drone)>;

/// The series of a team's curve over the samples at times t_s[k]: one line per drone ("drone i")
/// for up to max_lines drones, else the team's mean with a band from the least lo(k, i) to the
/// most hi(k, i) (lo and hi default to value).
std::vector<Series> team_series(const std::vector<double>& t_s, const std::vector<std::size_t>& samples, std::size_t drones,
                                std::size_t max_lines, const TeamValue& value, const TeamValue& lo = {}, const TeamValue& hi = {});

/// Number text short enough for a tick label.
std::string tick_label(double v);

/// XML-escaped text.
std::string escaped(const std::string& s);

/// Height [px] the legend of these series takes in a box `width` px wide.
double legend_height(const std::vector<Series>& series, double width);

}  // namespace voroswarm::report
