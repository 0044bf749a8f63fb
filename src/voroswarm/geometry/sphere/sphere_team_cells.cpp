#include "voroswarm/geometry/sphere/sphere_team_cells.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <utility>

#include "voroswarm/geometry/internal/clip_polygon.hpp"

namespace voroswarm::geometry::sphere {
namespace {

// Sites bucketed by a g × g × g grid over [−1, 1]³ (counting sort: bucket b's sites are
// order[start[b] .. start[b + 1])), their positions copied in that order so that a query reads
// memory in sequence rather than all over the input.
struct CubeGrid {
  int g = 1;
  std::vector<std::uint32_t> start, order;
  std::vector<Vec3> points;  // points[at] = sites[order[at]]

  int coordinate(double x) const { return std::clamp(static_cast<int>((x + 1.0) * 0.5 * g), 0, g - 1); }
  std::size_t bucket(int i, int j, int k) const { return (static_cast<std::size_t>(i) * g + j) * g + k; }

  void build(std::span<const Vec3> sites) {
    // Buckets about as wide as the first query radius (three sites' spacing): a query visits
    // about 27 of them.
    g = std::clamp(static_cast<int>(0.19 * std::sqrt(static_cast<double>(sites.size()))), 1, 1024);
    start.assign(static_cast<std::size_t>(g) * g * g + 1, 0);
    std::vector<std::size_t> of(sites.size());
    for (std::size_t s = 0; s < sites.size(); ++s) {
      of[s] = bucket(coordinate(sites[s].x()), coordinate(sites[s].y()), coordinate(sites[s].z()));
      ++start[of[s] + 1];
    }
    for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
    order.resize(sites.size());
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::size_t s = 0; s < sites.size(); ++s) order[next[of[s]]++] = static_cast<std::uint32_t>(s);
    points.resize(sites.size());
    for (std::size_t at = 0; at < order.size(); ++at) points[at] = sites[order[at]];
  }

  // Every site (index, position) in the buckets that the box p ± radius touches.
  template <class Visit>
  void for_each_near(const Vec3& p, double radius, Visit&& visit) const {
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) lo[a] = coordinate(p[a] - radius), hi[a] = coordinate(p[a] + radius);
    for (int i = lo[0]; i <= hi[0]; ++i)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int k = lo[2]; k <= hi[2]; ++k) {
          const std::size_t b = bucket(i, j, k);
          for (std::uint32_t at = start[b]; at < start[b + 1]; ++at) visit(order[at], points[at]);
        }
  }
};

constexpr double kPlaneTolerance = 1e-14;  // as clip()'s on the sphere, in the tangent plane's units
constexpr double kMaxTangentReachSq = 1.0;  // r² of a vertex 45° from the site

// Largest chord from the site to a point of its cell. With every vertex within 90° of the site,
// p · x is a positive, hence concave, piece of a cosine along each edge, so the farthest point is a
// vertex; otherwise an edge may pass the point of its great circle farthest from the site.
double reach(const SphericalCell& cell) {
  if (cell.whole_sphere) return 2.0;
  const Vec3& p = cell.site;
  const std::vector<Vec3>& v = cell.polygon.vertices;
  double farthest_sq = 0.0, least_dot = 1.0;
  for (const Vec3& a : v) farthest_sq = std::max(farthest_sq, (a - p).squaredNorm()), least_dot = std::min(least_dot, p.dot(a));
  double farthest = std::sqrt(farthest_sq);
  if (least_dot > 0.0) return farthest;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec3 &a = v[k], &b = v[k + 1 == v.size() ? 0 : k + 1];
    const Vec3 normal = a.cross(b);
    const Vec3 away = -(p - p.dot(normal) / normal.squaredNorm() * normal);  // towards the circle's farthest point
    if (away.squaredNorm() > 0.0 && a.cross(away).dot(normal) > 0.0 && away.cross(b).dot(normal) > 0.0)
      farthest = std::max(farthest, (away.normalized() - p).norm());
  }
  return farthest;
}

// The cell of sites[i] clipped by `near` (every site within chord `radius`, sorted) until the next
// is farther than twice the cell's reach: it cannot cut, nor can any after it. True when the cell
// is final: its twice reach within `radius`, so that no site left out can cut it.
bool clip_nearest_first(std::span<const Vec3> sites, std::size_t i, const std::vector<std::pair<double, std::uint32_t>>& near,
                        double radius, const SphericalPolygon* domain, SphericalCell& cell, std::vector<Vec3>& scratch) {
  const Vec3& p = sites[i];
  cell.site = p;
  cell.whole_sphere = false;
  std::size_t first = 0;
  while (first < near.size() && near[first].first < kCoincidentChord) ++first;  // at the site: no bisector
  if (radius < 1.0) {
    // A small start: the spherical square around p whose sides pass 0.55 radius (chord) from it.
    // Should it cut the cell, the cut leaves a point that far, so the cell will not pass as final.
    const double t = std::tan(2.0 * std::asin(0.275 * radius));
    const Vec3 e1 = p.cross(std::abs(p.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).normalized(), e2 = p.cross(e1);
    const Vec3 sides[4] = {t * p - e1, t * p - e2, t * p + e1, t * p + e2};  // inward normals
    if (domain) {
      cell.polygon = *domain;
      for (const Vec3& n : sides) clip(cell.polygon, n, scratch);
    } else {
      cell.polygon.vertices = {(p + t * (e1 + e2)).normalized(), (p + t * (e2 - e1)).normalized(), (p - t * (e1 + e2)).normalized(),
                               (p + t * (e1 - e2)).normalized()};
    }
  } else if (domain) {
    cell.polygon = *domain;
  } else if (first == near.size()) {
    cell.polygon.vertices.clear();
    cell.whole_sphere = true;
    return false;
  } else {
    cell.polygon = SphericalPolygon::hemisphere(p - sites[near[first++].second]);
  }
  double twice_reach = 2.0 * reach(cell);
  for (std::size_t k = first; k < near.size() && near[k].first <= twice_reach && !cell.polygon.empty(); ++k) {
    clip(cell.polygon, p - sites[near[k].second], scratch);
    twice_reach = 2.0 * reach(cell);
  }
  drop_straight_vertices(cell.polygon);
  return cell.polygon.empty() || twice_reach <= radius;
}

// The cell of sites[i] in the gnomonic projection about it, the usual case: x = (p + u e1 + v e2)
// / ‖·‖ maps great circles to straight lines, so each bisector {x : (p − q) · x >= 0} becomes the
// half-plane (p − q)·p + u (p − q)·e1 + v (p − q)·e2 >= 0 and the cell is the planar cell's image,
// clipped by the planar kernel (no normalisation per vertex, no trigonometry). The chord from p to
// the point at (u, v) grows with r² = u² + v²: √(2 − 2/√(1 + r²)). Returns false when the cell
// reaches 45° from its site, where the projection stretches: the caller clips on the sphere then.
bool clip_in_tangent_plane(std::span<const Vec3> sites, std::size_t i, const std::vector<std::pair<double, std::uint32_t>>& near,
                           double radius, internal::ClipPolygon& plane, SphericalCell& cell, bool& final) {
  const Vec3& p = sites[i];
  const Vec3 e1 = p.cross(std::abs(p.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).normalized(), e2 = p.cross(e1);
  auto chord_of = [](double r_sq) {  // 2 − 2/√(1 + r²) without cancelling for small r
    const double s = std::sqrt(1.0 + r_sq);
    return std::sqrt(2.0 * r_sq / (s * (1.0 + s)));
  };
  // The start: the square whose sides pass 0.55 radius (chord) from p, as on the sphere.
  plane.reset_square(std::tan(2.0 * std::asin(0.275 * radius)), kPlaneTolerance);
  for (const auto& [chord, s] : near) {
    if (chord < kCoincidentChord) continue;  // at the site: no bisector
    if (chord > 2.0 * chord_of(plane.max_distance_sq())) break;
    const Vec3 n = p - sites[s];
    plane.clip_half_plane({-n.dot(e1), -n.dot(e2)}, n.dot(p), geometry::kDomainEdge);
  }
  if (plane.max_distance_sq() > kMaxTangentReachSq) return false;
  final = 2.0 * chord_of(plane.max_distance_sq()) <= radius;
  cell.site = p;
  cell.whole_sphere = false;
  cell.polygon.vertices.clear();
  for (const Vec2& w : plane.vertices()) cell.polygon.vertices.push_back((p + w.x() * e1 + w.y() * e2).normalized());
  return true;
}

}  // namespace

void build_sphere_cells(std::span<const Vec3> sites, const SphericalPolygon* domain, std::vector<SphericalCell>& cells) {
  const std::size_t n = sites.size();
  cells.resize(n);
  CubeGrid grid;
  grid.build(sites);
  std::vector<std::pair<double, std::uint32_t>> near;
  std::vector<Vec3> scratch;
  internal::ClipPolygon plane;
  // About three sites' spacing to start with: the area per site is 4π / n.
  const double first_radius = std::min(2.0, 3.0 * std::sqrt(4.0 * std::numbers::pi / static_cast<double>(std::max<std::size_t>(1, n))));
  for (const std::uint32_t i : grid.order) {  // bucket by bucket: neighbours stay in cache
    for (double radius = first_radius;; radius = std::min(2.0, 2.0 * radius)) {
      near.clear();
      // The box's corners hold three times the ball's sites: keep the ball, and at a chord of 2
      // every site (an antipode may round to just beyond it).
      const double radius_sq = radius >= 2.0 ? std::numeric_limits<double>::infinity() : radius * radius;
      grid.for_each_near(sites[i], radius, [&](std::uint32_t s, const Vec3& q) {
        const double d2 = (q - sites[i]).squaredNorm();
        if (s != i && d2 <= radius_sq) near.emplace_back(std::sqrt(d2), s);
      });
      std::sort(near.begin(), near.end());
      bool final = false;
      if (!domain && radius < 1.0 && clip_in_tangent_plane(sites, i, near, radius, plane, cells[i], final)) {
        if (final) break;
        continue;
      }
      if (clip_nearest_first(sites, i, near, radius, domain, cells[i], scratch) || radius >= 2.0) break;
    }
  }
}

}  // namespace voroswarm::geometry::sphere
