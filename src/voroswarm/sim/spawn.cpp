#include "voroswarm/sim/spawn.hpp"

#include <algorithm>
#include <cmath>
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

// Uniform in the disk: radius ∝ sqrt(u) gives equal density per area.
Vec2 in_disk(RandomStream& random, const Vec2& center, double radius) {
  const double rho = radius * std::sqrt(random.uniform()), angle = 2.0 * std::numbers::pi * random.uniform();
  return center + rho * Vec2(std::cos(angle), std::sin(angle));
}

Vec2 in_box(RandomStream& random, const Vec2& lo, const Vec2& size) {
  const double x = random.uniform();  // one draw per statement: the order is fixed
  const double y = random.uniform();
  return lo + Vec2(x * size.x(), y * size.y());
}

}  // namespace

std::vector<Vec2> initial_positions(const scenario::Scenario& s) {
  if (!s.team.positions_W.empty()) return s.team.positions_W;  // in Q and distinct: scenario::validate
  const geometry::ConvexPolygon& domain = s.coverage.domain;
  const Vec2 center = s.team.spawn_center_W.value_or(area_centroid(domain));  // in Q: scenario::validate
  const double radius = s.team.spawn_radius_m, separation_sq = std::pow(s.team.spawn_min_separation_m, 2);
  RandomStream random(s.seed, RandomPurpose::spawn);
  // A disk much larger than Q is sampled through Q's box instead: uniform on disk ∩ Q either
  // way, but without drawing mostly outside Q.
  const Vec2& box_lo = domain.box_lo();
  const Vec2 box = domain.box_hi() - box_lo;
  const bool huge = std::numbers::pi * radius * radius > 16.0 * box.x() * box.y();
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
    const Vec2 q = huge ? in_box(random, box_lo, box) : in_disk(random, center, radius);
    if (!domain.contains(q) || (huge && (q - center).squaredNorm() > radius * radius)) continue;
    bool clear = true;
    for (const Vec2& other : placed) clear = clear && (q - other).squaredNorm() >= separation_sq;
    if (clear) placed.push_back(q);
  }
  return placed;
}

}  // namespace voroswarm::sim
