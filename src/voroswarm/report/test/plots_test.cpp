#include "voroswarm/report/plots.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "voroswarm/sim/run.hpp"

namespace voroswarm::report {
namespace {

struct Rect {
  double x, y, w, h;
  std::string fill;
};

std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = tag.find(key);
  if (at == std::string::npos) return "";
  const std::size_t start = at + key.size();
  return tag.substr(start, tag.find('"', start) - start);
}

// The filled rectangles of a picture (heat map and colour bar; not outlines or clip boxes).
std::vector<Rect> rects(const std::string& svg) {
  std::vector<Rect> out;
  for (std::size_t at = svg.find("<rect "); at != std::string::npos; at = svg.find("<rect ", at + 1)) {
    const std::string tag = svg.substr(at, svg.find('>', at) - at);
    const std::string fill = attribute(tag, "fill");
    if (fill.size() != 7 || fill[0] != '#' || tag.find("stroke") != std::string::npos) continue;
    out.push_back(Rect{std::stod(attribute(tag, "x")), std::stod(attribute(tag, "y")), std::stod(attribute(tag, "width")),
                       std::stod(attribute(tag, "height")), fill});
  }
  return out;
}

// One Gaussian off centre on a 50 m square: the heat map's darkest band (the colour bar's top
// swatch) surrounds the mean, mapped by the picture's frame x → 60 + 12.8 x, y → 34 + 12.8 (50 − y).
TEST(CellsFigure, TheDensityPeakIsDrawnWhereTheGaussianIs) {
  const scenario::Scenario s = scenario::parse_scenario(R"(
duration: 1
domain: {square: 50}
sensing: {range: 10}
team: {count: 3, spawn: {center: [10, 10], radius: 5}}
density: {uniform: 0, gaussians: [{mean: [30, 20], sigma: 4, weight: 1}]}
)", "heat.yaml");
  const sim::RunResult r = sim::run_scenario(s);
  const std::string svg = cells_svg(s, r, "t");
  const std::vector<Rect> all = rects(svg);
  ASSERT_GT(all.size(), 20u);
  // The colour bar is drawn after the map: its last swatch is the top, the highest φ.
  const std::string darkest = all.back().fill;
  double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9;
  int found = 0;
  for (std::size_t k = 0; k + 14 < all.size(); ++k) {
    if (all[k].fill != darkest) continue;
    ++found;
    x_lo = std::min(x_lo, all[k].x), x_hi = std::max(x_hi, all[k].x + all[k].w);
    y_lo = std::min(y_lo, all[k].y), y_hi = std::max(y_hi, all[k].y + all[k].h);
  }
  ASSERT_GT(found, 0);
  // The top band is φ > 13/14 of the peak: within σ √(2 ln(14/13)) ≈ 1.5 m of the mean.
  const double cx = 60 + 12.8 * 30, cy = 34 + 12.8 * (50 - 20), reach = 12.8 * 1.6 + 8;
  EXPECT_NEAR((x_lo + x_hi) / 2, cx, 8.0);
  EXPECT_NEAR((y_lo + y_hi) / 2, cy, 8.0);
  EXPECT_LT(x_hi - x_lo, 2 * reach);
  EXPECT_LT(y_hi - y_lo, 2 * reach);
  EXPECT_NE(svg.find(">start<"), std::string::npos);
  EXPECT_NE(svg.find(">x [m]<"), std::string::npos);
}

TEST(CellsFigure, AUniformDensityDrawsNoHeatMap) {
  const scenario::Scenario s = scenario::parse_scenario(R"(
duration: 1
domain: {square: 50}
sensing: {range: 10}
team: {count: 3, spawn: {center: [10, 10], radius: 5}}
)", "flat.yaml");
  const std::string svg = cells_svg(s, sim::run_scenario(s), "t");
  EXPECT_TRUE(rects(svg).empty());
  EXPECT_EQ(svg.find(">φ<"), std::string::npos);
}

// The flight figure's data: one state per vehicle per log sample, the altitude and rotor thrust
// of the vehicle itself, landed at the end with idle rotors.
TEST(FlightFigure, RecordsEachQuadrotorsAltitudeTiltAndThrust) {
  const scenario::Scenario s = scenario::parse_scenario(R"(
duration: 30
domain: {square: 40}
sensing: {range: 20}
team: {count: 2, spawn: {radius: 4, min_separation: 1}}
controller: {max_speed: 2}
vehicle: {model: quadrotor, altitude: 5, climb_rate: 1}
)", "flight.yaml");
  const sim::RunResult r = sim::run_scenario(s);
  ASSERT_EQ(r.flight.size(), r.flight_t_s.size());
  ASSERT_EQ(r.flight.size(), r.tracks_W.front().size());
  const sim::FlightState& mid = r.flight[r.flight.size() / 2][1];
  EXPECT_NEAR(mid.altitude_m, 5.0f, 0.2f);
  EXPECT_NEAR(mid.mean_thrust_N, 1.5f * 9.81f / 4.0f, 0.3f);  // about hover
  EXPECT_LE(mid.min_thrust_N, mid.mean_thrust_N);
  EXPECT_GE(mid.max_thrust_N, mid.mean_thrust_N);
  EXPECT_EQ(r.flight.back()[0].altitude_m, 0.0f);
  EXPECT_EQ(r.flight.back()[0].max_thrust_N, 0.0f);
  EXPECT_LT(r.flight.back()[0].tilt_deg, 5.0f);
  const std::string svg = flight_svg(s, r, "t");
  for (const char* part : {">Altitude<", ">drone 1<", ">hover<", ">rotor limit<", ">landing<"})
    EXPECT_NE(svg.find(part), std::string::npos) << part;
}

}  // namespace
}  // namespace voroswarm::report
