#include "voroswarm/report/svg.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace voroswarm::report {
namespace {

// Every value of attribute `name` in the document, in order.
std::vector<std::string> attribute_values(const std::string& svg, const std::string& name) {
  std::vector<std::string> out;
  const std::string key = " " + name + "=\"";
  for (std::size_t at = svg.find(key); at != std::string::npos; at = svg.find(key, at + 1)) {
    const std::size_t start = at + key.size();
    out.push_back(svg.substr(start, svg.find('"', start) - start));
  }
  return out;
}

Series line(const std::string& label, double slope) {
  Series s;
  s.label = label;
  for (int k = 0; k <= 10; ++k) s.x.push_back(k), s.y.push_back(slope * k);
  return s;
}

TEST(Svg, TicksAreRoundStepsCoveringTheRange) {
  EXPECT_EQ(nice_ticks(0.0, 1.0, 5), (std::vector<double>{0.0, 0.2, 0.4, 0.6000000000000001, 0.8, 1.0}));
  EXPECT_EQ(nice_ticks(-3.0, 12.0, 3), (std::vector<double>{0.0, 5.0, 10.0}));
}

TEST(Svg, AFixedYRangeMapsItsEndsOntoTheFrame) {
  Chart c;
  c.series.push_back(line("", 1.0));
  c.y_range = std::pair{0.0, 20.0};
  SvgDocument doc(400, 300);
  doc.chart(c, 0, 0, 400, 300);
  // Plot box: x from 62 to 400 − 14, y from 24 to 300 − 40; (0, 0) is its lower left corner, and
  // (10, 10) half-way up at the right edge.
  EXPECT_NE(doc.str().find("d=\" M62.0 260.0"), std::string::npos) << doc.str();
  EXPECT_NE(doc.str().find("L386.0 142.0\""), std::string::npos);
}

TEST(Svg, SeveralSeriesDifferInDashAndTheLegendStaysBelowThePlot) {
  Chart c;
  for (int k = 0; k < 4; ++k) c.series.push_back(line("series number " + std::to_string(k), 1.0));  // all on one line
  SvgDocument doc(400, 300);
  doc.chart(c, 0, 0, 400, 300);
  const std::string svg = doc.str();
  const std::vector<std::string> dashes = attribute_values(svg, "stroke-dasharray");
  // The first series is solid, the other three each have a pattern of their own (line and legend).
  EXPECT_EQ(dashes.size(), 6u);
  EXPECT_EQ(std::set<std::string>(dashes.begin(), dashes.end()).size(), 3u);
  // The frame's lower edge, then every legend label below it.
  const std::size_t frame = svg.find("fill=\"none\" stroke=\"#444\"");
  ASSERT_NE(frame, std::string::npos);
  const std::size_t rect = svg.rfind("<rect", frame);
  const double frame_bottom = std::stod(attribute_values(svg.substr(rect), "y")[0]) +
                              std::stod(attribute_values(svg.substr(rect), "height")[0]);
  int labels = 0;
  for (std::size_t at = svg.find(">series number"); at != std::string::npos; at = svg.find(">series number", at + 1)) {
    const std::size_t tag = svg.rfind("<text", at);
    EXPECT_GT(std::stod(attribute_values(svg.substr(tag, at - tag), "y")[0]), frame_bottom + 30);
    ++labels;
  }
  EXPECT_EQ(labels, 4);
}

TEST(Svg, ABandIsShadedBetweenItsEdges) {
  Chart c;
  Series s = line("", 1.0);
  for (double y : s.y) s.band_lo.push_back(y - 1), s.band_hi.push_back(y + 1);
  c.series.push_back(s);
  SvgDocument doc(400, 300);
  doc.chart(c, 0, 0, 400, 300);
  EXPECT_NE(doc.str().find("fill-opacity=\"0.15\""), std::string::npos);
  // The fitted range holds the band: y from −1 to 11, padded by 4 %.
  const auto [lo, hi] = fitted_y_range(c);
  EXPECT_DOUBLE_EQ(lo, -1.0 - 0.04 * 12.0);
  EXPECT_DOUBLE_EQ(hi, 11.0 + 0.04 * 12.0);
}

}  // namespace
}  // namespace voroswarm::report
