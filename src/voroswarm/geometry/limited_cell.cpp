#include "voroswarm/geometry/limited_cell.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "voroswarm/geometry/internal/cell_buffers.hpp"
#include "voroswarm/geometry/internal/small_sort.hpp"

namespace voroswarm::geometry {

CellWorkspace::CellWorkspace() : buffers_(std::make_unique<Buffers>()) {}
CellWorkspace::~CellWorkspace() = default;
CellWorkspace::CellWorkspace(CellWorkspace&&) noexcept = default;
CellWorkspace& CellWorkspace::operator=(CellWorkspace&&) noexcept = default;
CellWorkspace::CellWorkspace(const CellWorkspace&) : CellWorkspace() {}
CellWorkspace& CellWorkspace::operator=(const CellWorkspace&) { return *this; }

double geometric_tolerance(const ConvexPolygon& domain, const Vec2& p_W) {
  return 1e-12 * (domain.extent() + (p_W - domain.vertex(0)).norm());
}

void build_cell(const ConvexPolygon& domain, std::int32_t self_id, const Vec2& p_W,
                std::span<const NeighbourPosition> neighbours, double range_m, CellWorkspace& workspace,
                Cell& cell) {
  const double reach_sq = std::isfinite(range_m) ? 4.0 * range_m * range_m : std::numeric_limits<double>::infinity();

  auto& order = workspace.buffers().by_distance;
  order.clear();
  double farthest_sq = 0.0;
  for (std::uint32_t k = 0; k < neighbours.size(); ++k) {
    if (neighbours[k].id == self_id) continue;
    const double d_sq = (neighbours[k].p_W - p_W).squaredNorm();
    if (d_sq < reach_sq) {
      order.emplace_back(d_sq, k);
      farthest_sq = std::max(farthest_sq, d_sq);
    }
  }
  const std::size_t count = order.size();
  // Nearest first in (distance², index) order. Only the few inside the security radius are ever
  // used, so past a few neighbours those nearer than the distance that holds about
  // kNearestSortedFirst of them, were they spread evenly over the disk of the farthest, are sorted
  // first; the rest only when the cut radius reaches past them, which keeps a view of every agent
  // in a large team cheap.
  const auto nearer_first = [](const std::pair<double, std::uint32_t>& a, const std::pair<double, std::uint32_t>& b) {
    return a.first < b.first || (a.first == b.first && a.second < b.second);
  };
  const double first_sq = internal::kNearestSortedFirst * farthest_sq / static_cast<double>(std::max<std::size_t>(count, 1));
  std::size_t sorted = count;
  if (count > internal::kSmallSortNetworkMax)
    sorted = internal::stable_partition_without_branches(order, count, [first_sq](const auto& n) { return n.first < first_sq; });
  internal::sort_small(std::span(order).first(sorted), nearer_first);

  auto& polygon = workspace.buffers().polygon;
  polygon.reset(domain, p_W, geometric_tolerance(domain, p_W));
  double cut_sq = polygon.cut_radius_sq(reach_sq);
  std::size_t size = count;
  for (std::size_t i = 0; i < size; ++i) {
    if (i == sorted) {  // the rest that may lie within the cut radius
      const std::size_t kept = internal::keep_without_branches(order, sorted, size, [cut_sq](const auto& n) { return n.first < cut_sq; });
      std::sort(order.begin() + static_cast<std::ptrdiff_t>(sorted), order.begin() + static_cast<std::ptrdiff_t>(kept), nearer_first);
      size = sorted = kept;
      if (i == size) break;
    }
    const auto [d_sq, k] = order[i];
    if (d_sq >= cut_sq) break;  // security radius: no farther bisector reaches the polygon
    if (!polygon.clip_bisector(self_id, p_W, neighbours[k].id, neighbours[k].p_W)) break;
    cut_sq = polygon.cut_radius_sq(reach_sq);
  }
  polygon.write_cell(p_W, range_m, cell);
}

double arc_sweep(const Cell& cell, std::size_t k) {
  const Vec2 from = cell.piece_start(k) - cell.center_W;
  const Vec2 to = cell.piece_end(k) - cell.center_W;
  const double angle = std::atan2(cross(from, to), from.dot(to));
  return angle >= 0.0 ? angle : angle + 2.0 * std::numbers::pi;
}

std::vector<Vec2> outline(const Cell& cell, double max_step_rad) {
  std::vector<Vec2> points;
  auto arc = [&](const Vec2& from, double sweep) {
    const double a0 = std::atan2(from.y() - cell.center_W.y(), from.x() - cell.center_W.x());
    const int steps = std::max(1, static_cast<int>(std::ceil(sweep / max_step_rad)));
    for (int s = 0; s < steps; ++s) {
      const double a = a0 + sweep * s / steps;
      points.push_back(cell.center_W + cell.radius_m * Vec2(std::cos(a), std::sin(a)));
    }
  };
  if (cell.full_disk) {
    arc(cell.center_W + Vec2(cell.radius_m, 0.0), 2.0 * std::numbers::pi);
    return points;
  }
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    if (cell.is_arc(k))
      arc(cell.piece_start(k), arc_sweep(cell, k));
    else
      points.push_back(cell.piece_start(k));
  }
  return points;
}

bool cell_contains(const Cell& cell, const Vec2& q_W) {
  if (cell.full_disk) return (q_W - cell.center_W).norm() <= cell.radius_m;
  if (cell.empty()) return false;
  bool arcs = false;
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    if (cell.is_arc(k)) {
      arcs = true;
    } else if (cross(cell.piece_end(k) - cell.piece_start(k), q_W - cell.piece_start(k)) < 0.0) {
      return false;
    }
  }
  return !arcs || (q_W - cell.center_W).norm() <= cell.radius_m;
}

}  // namespace voroswarm::geometry
