#include "voroswarm/sim/spawn.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <numbers>
#include <sstream>

#include "voroswarm/sim/random.hpp"

namespace voroswarm::sim {
namespace {

std::string shown(const Vec2& p) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

Vec2 area_centroid(const geometry::ConvexPolygon& q) {
  Vec2 sum = Vec2::Zero();
  double twice_area = 0.0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    const double w = cross(q.vertex(k), q.next_vertex(k));
    sum += w * (q.vertex(k) + q.next_vertex(k));
    twice_area += w;
  }
  return sum / (3.0 * twice_area);
}

std::vector<Vec2> checked_explicit(const scenario::Scenario& s) {
  const auto& p = s.team.positions_W;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!s.coverage.domain.contains(p[i]))
      throw scenario::ScenarioError("team.positions[" + std::to_string(i) + "]: " + shown(p[i]) + " lies outside the domain");
  // Coincident pairs are neighbours in lexicographic order: O(n log n) for large teams.
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  auto before = [&](std::size_t a, std::size_t b) {
    return p[a].x() != p[b].x() ? p[a].x() < p[b].x() : p[a].y() != p[b].y() ? p[a].y() < p[b].y() : a < b;
  };
  std::sort(order.begin(), order.end(), before);
  for (std::size_t k = 1; k < order.size(); ++k)
    if (p[order[k]] == p[order[k - 1]])
      throw scenario::ScenarioError("team.positions[" + std::to_string(order[k]) + "]: " + shown(p[order[k]]) +
                          " coincides with team.positions[" + std::to_string(order[k - 1]) + "]");
  return p;
}

}  // namespace

std::vector<Vec2> initial_positions(const scenario::Scenario& s) {
  if (!s.team.positions_W.empty()) return checked_explicit(s);
  const geometry::ConvexPolygon& domain = s.coverage.domain;
  const Vec2 center = s.team.spawn_center_W.value_or(area_centroid(domain));
  if (!domain.contains(center)) throw scenario::ScenarioError("team.spawn.center: " + shown(center) + " lies outside the domain");
  const double radius = s.team.spawn_radius_m, separation_sq = std::pow(s.team.spawn_min_separation_m, 2);
  RandomStream random(s.seed, RandomPurpose::spawn);
  std::vector<Vec2> placed;
  placed.reserve(s.team.count);
  // Generous for any packing a disk can hold; a hopeless request fails in well under a second.
  const std::int64_t max_draws = 2000 + 200 * static_cast<std::int64_t>(s.team.count);
  for (std::int64_t draw = 0; static_cast<std::int32_t>(placed.size()) < s.team.count; ++draw) {
    if (draw == max_draws) {
      std::ostringstream out;
      out << "team.spawn: could place only " << placed.size() << " of " << s.team.count << " agents "
          << s.team.spawn_min_separation_m << " m apart in the disk of radius " << radius << " m around " << shown(center)
          << " inside the domain; enlarge team.spawn.radius or lower team.spawn.min_separation";
      throw scenario::ScenarioError(out.str());
    }
    // Uniform in the disk: radius ∝ sqrt(u) gives equal density per area.
    const double rho = radius * std::sqrt(random.uniform()), angle = 2.0 * std::numbers::pi * random.uniform();
    const Vec2 q = center + rho * Vec2(std::cos(angle), std::sin(angle));
    if (!domain.contains(q)) continue;
    bool clear = true;
    for (const Vec2& other : placed) clear = clear && (q - other).squaredNorm() >= separation_sq;
    if (clear) placed.push_back(q);
  }
  return placed;
}

}  // namespace voroswarm::sim
