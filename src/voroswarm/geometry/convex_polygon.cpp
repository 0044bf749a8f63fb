#include "voroswarm/geometry/convex_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::geometry {
namespace {

std::string describe(std::size_t index, const Vec2& v) {
  std::ostringstream out;
  out << "vertex " << index << " (" << v.x() << ", " << v.y() << ")";
  return out.str();
}

[[noreturn]] void reject(const std::string& why) {
  throw std::invalid_argument("domain polygon: " + why);
}

}  // namespace

ConvexPolygon ConvexPolygon::from_vertices(std::span<const Vec2> vertices_W) {
  double scale = 0.0;
  for (std::size_t k = 0; k < vertices_W.size(); ++k) {
    const Vec2& v = vertices_W[k];
    if (!std::isfinite(v.x()) || !std::isfinite(v.y())) reject(describe(k, v) + " is not finite");
    scale = std::max(scale, v.cwiseAbs().maxCoeff());
  }
  const double tol = 1e-12 * std::max(scale, 1.0);

  // Drop repeated vertices (including a closing copy of the first).
  std::vector<Vec2> distinct;
  std::vector<std::size_t> source;  // input index of each kept vertex, for messages
  for (std::size_t k = 0; k < vertices_W.size(); ++k) {
    if (!distinct.empty() && (vertices_W[k] - distinct.back()).norm() <= tol) continue;
    distinct.push_back(vertices_W[k]);
    source.push_back(k);
  }
  while (distinct.size() > 1 && (distinct.front() - distinct.back()).norm() <= tol) {
    distinct.pop_back();
    source.pop_back();
  }
  if (distinct.size() < 3) reject("needs at least 3 distinct vertices, got " + std::to_string(distinct.size()));
  double twice_area = 0.0;
  for (std::size_t k = 0; k < distinct.size(); ++k)
    twice_area += cross(distinct[k], distinct[(k + 1) % distinct.size()]);
  if (std::abs(twice_area) <= tol * scale) reject("all vertices are collinear (zero area)");

  // Drop collinear middle vertices, then every remaining turn must have the same sign.
  std::vector<Vec2> kept;
  std::vector<std::size_t> kept_source;
  const std::size_t n = distinct.size();
  double turn_sign = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& prev = distinct[(k + n - 1) % n];
    const Vec2& here = distinct[k];
    const Vec2& next = distinct[(k + 1) % n];
    const Vec2 a = here - prev;
    const Vec2 b = next - here;
    const double turn = cross(a, b);
    if (std::abs(turn) <= tol * (a.norm() + b.norm())) {
      if (a.dot(b) < 0.0) reject(describe(source[k], here) + " folds the boundary back on itself");
      continue;
    }
    if (turn_sign == 0.0) turn_sign = turn > 0.0 ? 1.0 : -1.0;
    if (turn * turn_sign < 0.0) reject(describe(source[k], here) + " makes a reflex turn; the domain must be convex");
    kept.push_back(here);
    kept_source.push_back(source[k]);
  }
  if (kept.size() < 3) reject("all vertices are collinear");

  // Same-sign turns summing to more than one revolution means a self-intersecting star.
  double total_turn = 0.0;
  const std::size_t m = kept.size();
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2 a = kept[k] - kept[(k + m - 1) % m];
    const Vec2 b = kept[(k + 1) % m] - kept[k];
    total_turn += std::atan2(cross(a, b), a.dot(b));
  }
  if (std::abs(std::abs(total_turn) - 2.0 * std::numbers::pi) > 1e-6)
    reject("the boundary winds " + format_number(std::abs(total_turn) / (2.0 * std::numbers::pi)) +
           " times around its interior; it must be simple");

  if (turn_sign < 0.0) std::reverse(kept.begin(), kept.end());
  return ConvexPolygon(std::move(kept));
}

ConvexPolygon ConvexPolygon::rectangle(double x0, double y0, double x1, double y1) {
  const Vec2 corners[] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return from_vertices(corners);
}

ConvexPolygon::ConvexPolygon(std::vector<Vec2> ccw_vertices_W) : vertices_W_(std::move(ccw_vertices_W)) {
  Vec2 mean = Vec2::Zero();
  for (std::size_t k = 0; k < size(); ++k) {
    area_m2_ += 0.5 * cross(vertex(k), next_vertex(k));
    mean += vertex(k);
    shortest_edge_sq_m2_ = std::min(shortest_edge_sq_m2_, (next_vertex(k) - vertex(k)).squaredNorm());
  }
  mean /= static_cast<double>(size());
  for (const Vec2& v : vertices_W_) extent_m_ = std::max(extent_m_, (v - mean).norm());
  box_lo_W_ = box_hi_W_ = vertices_W_[0];
  for (const Vec2& v : vertices_W_) box_lo_W_ = box_lo_W_.cwiseMin(v), box_hi_W_ = box_hi_W_.cwiseMax(v);
}

Vec2 ConvexPolygon::centroid() const {
  Vec2 sum = Vec2::Zero();
  double twice_area = 0.0;
  for (std::size_t k = 0; k < size(); ++k) {
    const double w = cross(vertex(k), next_vertex(k));
    sum += w * (vertex(k) + next_vertex(k));
    twice_area += w;
  }
  return sum / (3.0 * twice_area);
}

double ConvexPolygon::signed_distance(const Vec2& q_W) const {
  double inside = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < size(); ++k) {
    const Vec2 edge = next_vertex(k) - vertex(k);
    inside = std::min(inside, cross(edge, q_W - vertex(k)) / edge.norm());
  }
  return inside;
}

}  // namespace voroswarm::geometry
