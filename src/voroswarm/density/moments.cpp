#include "voroswarm/density/moments.hpp"

#include "voroswarm/density/internal/gaussian_moments.hpp"
#include "voroswarm/density/internal/taylor_moments.hpp"

namespace voroswarm {

CellMoments& CellMoments::operator+=(const CellMoments& other) {
  mass += other.mass;
  first += other.first;
  second += other.second;
  return *this;
}

double CellMoments::polar_moment_about(const Vec2& z_W) const {
  const Vec2 shift = z_W - origin_W;
  return second - 2.0 * shift.dot(first) + shift.squaredNorm() * mass;
}

CellMoments cell_moments(const Cell& cell, const Density& density, bool with_polar) {
  return cell_moments(cell, density, with_polar, uniform_moments(cell));
}

CellMoments cell_moments(const Cell& cell, const Density& density, bool with_polar, const CellMoments& area) {
  CellMoments total = area;  // uniform part: w_0 times the area moments
  total.mass *= density.uniform_weight;
  total.first *= density.uniform_weight;
  total.second *= density.uniform_weight;
  if (density.gaussians.empty() || cell.empty()) return total;
  const double reach_m = internal::cell_reach(cell);
  // Components smooth across the cell by one shared expansion, the rest by the exact kernel.
  const internal::TaylorMixture taylor(cell, reach_m, area.mass, density, with_polar);
  total += taylor.moments();
  for (std::size_t k = 0; k < density.gaussians.size(); ++k)
    if (!taylor.covers(k)) total += internal::gaussian_moments(cell, reach_m, density.gaussians[k], with_polar);
  return total;
}

}  // namespace voroswarm
