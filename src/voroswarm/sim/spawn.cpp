#include "voroswarm/sim/spawn.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "voroswarm/geometry/hilbert_curve.hpp"
#include "voroswarm/sim/random.hpp"

namespace voroswarm::sim {
namespace {

std::string shown(const Vec2& p) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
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

// The agents placed so far, bucketed in square cells at least the separation wide, so that a
// candidate is checked against the 3 × 3 cells around it rather than against every agent.
class PlacedGrid {
 public:
  PlacedGrid(const Vec2& lo, const Vec2& hi, double separation, std::int32_t count)
      : lo_(lo), separation_sq_(separation * separation) {
    const Vec2 size = (hi - lo).cwiseMax(Vec2::Constant(1e-300));
    // No finer than the separation; no more cells than about four per agent.
    cell_ = std::max({separation, std::sqrt(size.x() * size.y() / (4.0 * count)), 1e-300});
    nx_ = dimension(size.x()), ny_ = dimension(size.y());
    head_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
  }

  bool clear(const Vec2& q) const {
    if (separation_sq_ == 0.0) return true;
    const auto [ix, iy] = index(q);
    for (std::int64_t y = std::max<std::int64_t>(iy - 1, 0); y <= std::min(iy + 1, ny_ - 1); ++y)
      for (std::int64_t x = std::max<std::int64_t>(ix - 1, 0); x <= std::min(ix + 1, nx_ - 1); ++x)
        for (std::int32_t k = head_[static_cast<std::size_t>(y * nx_ + x)]; k >= 0; k = next_[k])
          if ((q - points_[k]).squaredNorm() < separation_sq_) return false;
    return true;
  }

  void add(const Vec2& q) {
    const auto [ix, iy] = index(q);
    std::int32_t& head = head_[static_cast<std::size_t>(iy * nx_ + ix)];
    next_.push_back(head);
    head = static_cast<std::int32_t>(points_.size());
    points_.push_back(q);
  }

 private:
  std::int64_t dimension(double length) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::ceil(length / cell_)), 1, 1 << 20);
  }
  std::pair<std::int64_t, std::int64_t> index(const Vec2& q) const {
    const auto along = [&](double d, std::int64_t n) {
      return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(std::clamp(d / cell_, 0.0, 1e18))), 0, n - 1);
    };
    return {along(q.x() - lo_.x(), nx_), along(q.y() - lo_.y(), ny_)};
  }

  Vec2 lo_;
  double separation_sq_, cell_ = 1.0;
  std::int64_t nx_ = 1, ny_ = 1;
  std::vector<std::int32_t> head_, next_;
  std::vector<Vec2> points_;
};

}  // namespace

std::vector<Vec2> initial_positions(const scenario::Scenario& s) {
  if (!s.team.positions_W.empty()) return s.team.positions_W;  // in Q and distinct: scenario::validate
  const geometry::ConvexPolygon& domain = s.coverage.domain;
  const Vec2 center = s.team.spawn_center_W.value_or(domain.centroid());  // in Q: scenario::validate
  const double radius = s.team.spawn_radius_m;
  RandomStream random(s.seed, RandomPurpose::spawn);
  // A disk much larger than Q is sampled through Q's box instead: uniform on disk ∩ Q either
  // way, but without drawing mostly outside Q.
  const Vec2& box_lo = domain.box_lo();
  const Vec2 box = domain.box_hi() - box_lo;
  const bool huge = std::numbers::pi * radius * radius > 16.0 * box.x() * box.y();
  const Vec2 lo = box_lo.cwiseMax(center - Vec2::Constant(radius)), hi = domain.box_hi().cwiseMin(center + Vec2::Constant(radius));
  PlacedGrid grid(lo, hi, s.team.spawn_min_separation_m, s.team.count);
  std::vector<Vec2> placed;
  placed.reserve(s.team.count);
  // Generous for any packing a disk can hold; a hopeless request fails in well under a second.
  const std::int64_t max_draws = 2000 + 200 * static_cast<std::int64_t>(s.team.count);
  for (std::int64_t draw = 0; static_cast<std::int32_t>(placed.size()) < s.team.count; ++draw) {
    if (draw == max_draws) {
      std::ostringstream out;
      out << scenario::blame(s, "team.spawn", {"team.spawn.min_separation", "team.spawn.radius", "team.count"})
          << "could place only " << placed.size() << " of " << s.team.count << " agents "
          << s.team.spawn_min_separation_m << " m apart in the disk of radius " << radius << " m around " << shown(center)
          << " inside the domain; enlarge team.spawn.radius or lower team.spawn.min_separation";
      throw scenario::ScenarioError(out.str());
    }
    const Vec2 q = huge ? in_box(random, box_lo, box) : in_disk(random, center, radius);
    if (!domain.contains(q) || (huge && (q - center).squaredNorm() > radius * radius)) continue;
    if (!grid.clear(q)) continue;
    grid.add(q);
    placed.push_back(q);
  }
  // A large team is numbered along a Hilbert curve: drones that hear each other get nearby
  // numbers, so that its state, far larger than a cache, is read in memory order as the radio and
  // the observer go through it in space. A small one fits in cache and keeps its draw order.
  if (placed.size() < kHilbertNumberedTeam) return placed;
  std::vector<Vec2> numbered(placed.size());
  const std::vector<std::uint32_t> order = geometry::hilbert_order(placed);
  for (std::size_t k = 0; k < order.size(); ++k) numbered[k] = placed[order[k]];
  return numbered;
}

}  // namespace voroswarm::sim
