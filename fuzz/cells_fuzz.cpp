// Cell construction and moments on fuzzed teams: convex domains of 3 to 12 vertices at scales
// 1e-9 to 1e9 m, agents anywhere (inside, coincident, on vertices and edges, outside), any
// range, densities with elongated Gaussians. Properties: every vertex and moment finite, masses
// not negative beyond rounding, and with an unlimited range the areas sum to |Q|.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "fuzz/fuzz_input.hpp"
#include "voroswarm/density/moments.hpp"
#include "voroswarm/geometry/team_cells.hpp"

namespace {

using voroswarm::Vec2;
using voroswarm::fuzz::broken;
using voroswarm::fuzz::Input;

voroswarm::geometry::ConvexPolygon fuzzed_domain(Input& in, double scale) {
  const int n = 3 + in.byte() % 10;
  std::vector<double> angles;
  for (int k = 0; k < n; ++k) angles.push_back(in.in(0.0, 2.0 * std::numbers::pi));
  std::sort(angles.begin(), angles.end());
  angles.erase(std::unique(angles.begin(), angles.end(), [](double a, double b) { return b - a < 1e-3; }), angles.end());
  if (angles.size() < 3) angles = {0.0, 2.1, 4.2};
  const double aspect = in.in(0.05, 1.0);
  std::vector<Vec2> vertices;
  for (double a : angles) vertices.push_back(scale * Vec2(std::cos(a), aspect * std::sin(a)));
  return voroswarm::geometry::ConvexPolygon::from_vertices(vertices);
}

voroswarm::density::Density fuzzed_density(Input& in, double scale) {
  voroswarm::density::Density d;
  d.uniform_weight = in.byte() % 2 ? in.decade(-3, 3) : 0.0;
  const int gaussians = in.byte() % 4;
  for (int k = 0; k < gaussians; ++k) {
    const double s1 = in.decade(-3, 1) * scale, s2 = in.decade(-3, 1) * scale, rho = in.in(-0.999, 0.999);
    Eigen::Matrix2d cov;
    cov << s1 * s1, rho * s1 * s2, rho * s1 * s2, s2 * s2;
    d.gaussians.push_back(voroswarm::density::Gaussian::with_covariance(scale * Vec2(in.in(-1.5, 1.5), in.in(-1.5, 1.5)), cov,
                                                                       in.decade(-3, 3)));
  }
  if (d.gaussians.empty() && d.uniform_weight == 0.0) d.uniform_weight = 1.0;
  return d;
}

std::vector<Vec2> fuzzed_team(Input& in, const voroswarm::geometry::ConvexPolygon& q, double scale) {
  const int n = 1 + in.byte() % 24;
  std::vector<Vec2> team;
  for (int i = 0; i < n; ++i) {
    const int kind = in.byte() % 8;
    const Vec2& v = q.vertex(static_cast<std::size_t>(in.byte()) % q.size());
    if (kind == 0 && !team.empty()) team.push_back(team[static_cast<std::size_t>(in.byte()) % team.size()]);  // coincident
    else if (kind == 1) team.push_back(v);                                                                     // on a vertex
    else if (kind == 2) team.push_back(0.5 * (v + q.next_vertex(static_cast<std::size_t>(in.byte()) % q.size())));  // near an edge
    else team.push_back(scale * Vec2(in.in(-1.6, 1.6), in.in(-1.6, 1.6)));
  }
  return team;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  const double scale = in.decade(-9, 9);
  std::optional<voroswarm::geometry::ConvexPolygon> domain;
  try {
    domain = fuzzed_domain(in, scale);
  } catch (const std::invalid_argument&) {
    return 0;  // a degenerate polygon is refused by its constructor, as it should be
  }
  const voroswarm::geometry::ConvexPolygon& q = *domain;
  const voroswarm::density::Density phi = fuzzed_density(in, scale);
  const std::vector<Vec2> team = fuzzed_team(in, q, scale);
  const double range = in.byte() % 3 == 0 ? voroswarm::geometry::kUnlimitedRange : in.decade(-4, 1) * scale;
  std::vector<voroswarm::geometry::Cell> cells;
  voroswarm::geometry::build_team_cells(q, team, range, cells);
  double area = 0.0;
  for (const voroswarm::geometry::Cell& cell : cells) {
    for (const Vec2& v : cell.vertices_W)
      if (!v.allFinite()) broken("a cell vertex is not finite");
    const voroswarm::density::CellMoments a = voroswarm::density::uniform_moments(cell);
    const voroswarm::density::CellMoments m = voroswarm::density::cell_moments(cell, phi, true);
    if (!(std::isfinite(a.mass) && a.first.allFinite() && std::isfinite(m.mass) && m.first.allFinite() && std::isfinite(m.second)))
      broken("a moment is not finite");
    if (a.mass < -1e-9 * q.area()) broken("a cell has negative area");
    area += a.mass;
  }
  // The areas' rounding: a few ulps of the coordinates' magnitude times the perimeter, per cell
  // (a needle of Q far from the origin has an area far below that product).
  double reach = 0.0, perimeter = 0.0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    reach = std::max(reach, q.vertex(k).cwiseAbs().maxCoeff());
    perimeter += (q.vertex((k + 1) % q.size()) - q.vertex(k)).norm();
  }
  const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * reach * perimeter * static_cast<double>(std::max<std::size_t>(1, team.size()));
  if (!std::isfinite(range) && std::abs(area - q.area()) > 1e-9 * q.area() + rounding) {
    std::fprintf(stderr, "scale %g n %zu area %.17g of %.17g\n", scale, team.size(), area, q.area());
    for (std::size_t i = 0; i < team.size(); ++i) std::fprintf(stderr, "  p %.17g %.17g area %.6g verts %zu\n", team[i].x(), team[i].y(), voroswarm::density::uniform_moments(cells[i]).mass, cells[i].vertices_W.size());
    for (std::size_t k = 0; k < q.size(); ++k) std::fprintf(stderr, "  q %.17g %.17g\n", q.vertex(k).x(), q.vertex(k).y());
    broken("the unlimited cells do not tile Q");
  }
  return 0;
}
