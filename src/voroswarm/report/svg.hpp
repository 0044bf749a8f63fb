#pragma once
// A very small SVG writer for the run and sweep pictures: a document, and line charts with
// labelled axes drawn into a box of it. Pictures depend only on the data (no time stamps), so
// the same run gives the same bytes.
#include <string>
#include <vector>

namespace voroswarm::report {

struct Series {
  std::string label;
  std::vector<double> x, y;  ///< non-finite y values break the line
  std::string color;         ///< empty: the palette colour of the series' index
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
};

/// Distinct, colour-blind-friendly colours (Okabe–Ito), cycling.
const std::string& palette_color(std::size_t k);

/// Round tick positions covering [lo, hi] with about `target` steps of 1, 2 or 5 × 10^k.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

class SvgDocument {
 public:
  SvgDocument(double width_px, double height_px) : width_(width_px), height_(height_px) {}

  void add(const std::string& element) { body_ += element + "\n"; }
  void text(double x, double y, const std::string& s, double size_px = 12, const char* anchor = "start");
  /// A chart with axes, ticks, a legend and its series inside the box (x, y, w, h) [px].
  void chart(const Chart& c, double x, double y, double w, double h);
  std::string str() const;

 private:
  double width_, height_;
  std::string body_;
};

/// At most about max_points evenly spaced indices of 0..n−1, always with the first and the last:
/// a panel cannot show more, and the files stay small.
std::vector<std::size_t> thinned_indices(std::size_t n, std::size_t max_points);

/// Number text short enough for a tick label.
std::string tick_label(double v);

/// XML-escaped text.
std::string escaped(const std::string& s);

}  // namespace voroswarm::report
