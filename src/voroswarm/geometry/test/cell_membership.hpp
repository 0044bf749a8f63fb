#pragma once
// Test oracle: is q in V_i ∩ Q ∩ B(p_i, r) by the definition (compared with cell_contains).
#include <cmath>
#include <optional>
#include <span>

#include "voroswarm/geometry/cell.hpp"
#include "voroswarm/geometry/convex_polygon.hpp"

namespace voroswarm::geometry::testing {

/// Membership by definition (2.1 with the range); nullopt when q is within `margin` of a
/// boundary, where the two answers may honestly differ.
inline std::optional<bool> inside_by_definition(const ConvexPolygon& domain, std::span<const Vec2> team, std::size_t i,
                                                double range, const Vec2& q, double margin) {
  const double to_domain = domain.signed_distance(q);
  if (std::abs(to_domain) < margin) return std::nullopt;
  bool inside = to_domain > 0.0;
  const double own = (q - team[i]).norm();
  if (std::isfinite(range)) {
    if (std::abs(own - range) < margin) return std::nullopt;
    inside = inside && own < range;
  }
  for (std::size_t j = 0; j < team.size(); ++j) {
    if (j == i) continue;
    const double other = (q - team[j]).norm();
    if (std::abs(other - own) < margin) return std::nullopt;
    inside = inside && own < other;
  }
  return inside;
}

}  // namespace voroswarm::geometry::testing
