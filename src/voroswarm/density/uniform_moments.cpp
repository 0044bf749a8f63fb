// Closed forms, summing signed pieces of the fan from the cell centre c (valid wherever c is):
//   straight piece a→b: triangle (c, a, b): A = ½ a×b, ∫q = A (a + b)/3, ∫|q|² = A (|a|² + |b|² + a·b)/6;
//   arc X→Y of angle Δ: sector: A = ½ r² Δ, ∫q = (r²/3)(Y_y − X_y, X_x − Y_x), ∫|q|² = r⁴ Δ / 4;
// with a, b, X, Y relative to c.
#include <numbers>

#include "voroswarm/density/moments.hpp"

namespace voroswarm::density {

CellMoments uniform_moments(const geometry::Cell& cell, double weight) {
  CellMoments m;
  // The fan may start anywhere for a cell without arcs: from a vertex when the centre is far
  // (moments_origin), where fans from the centre would cancel.
  m.origin_W = moments_origin(cell);
  if (cell.full_disk) {
    const double r2 = cell.radius_m * cell.radius_m;
    m.mass = weight * std::numbers::pi * r2;
    m.second = weight * 0.5 * std::numbers::pi * r2 * r2;
    return m;
  }
  if (cell.empty()) return m;
  for (std::size_t k = 0; k < cell.piece_count(); ++k) {
    const Vec2 a = cell.piece_start(k) - m.origin_W;
    const Vec2 b = cell.piece_end(k) - m.origin_W;
    if (cell.is_arc(k)) {
      const double r2 = cell.radius_m * cell.radius_m;
      const double sweep = geometry::arc_sweep(cell, k);
      m.mass += 0.5 * r2 * sweep;
      m.first += (r2 / 3.0) * Vec2(b.y() - a.y(), a.x() - b.x());
      m.second += 0.25 * r2 * r2 * sweep;
    } else {
      const double area = 0.5 * cross(a, b);
      m.mass += area;
      m.first += (area / 3.0) * (a + b);
      m.second += (area / 6.0) * (a.squaredNorm() + b.squaredNorm() + a.dot(b));
    }
  }
  m *= weight;
  return m;
}

}  // namespace voroswarm::density
