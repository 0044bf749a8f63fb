#include "voroswarm/density/moments.hpp"

#include "voroswarm/density/internal/gaussian_moments.hpp"
#include "voroswarm/density/internal/taylor_moments.hpp"

namespace voroswarm::density {

CellMoments& CellMoments::operator+=(const CellMoments& other) {
  mass += other.mass;
  first += other.first;
  second += other.second;
  return *this;
}

CellMoments& CellMoments::operator*=(double weight) {
  mass *= weight;
  first *= weight;
  second *= weight;
  return *this;
}

double CellMoments::polar_moment_about(const Vec2& z_W) const {
  const Vec2 shift = z_W - origin_W;
  return second - 2.0 * shift.dot(first) + shift.squaredNorm() * mass;
}

CellMoments cell_moments(const geometry::Cell& cell, const Density& density, bool with_polar) {
  return density_and_area_moments(cell, density, with_polar).density;
}

DensityAndArea density_and_area_moments(const geometry::Cell& cell, const Density& density, bool with_polar) {
  if (density.gaussians.empty() || cell.empty()) {
    DensityAndArea out{.density = {}, .area = uniform_moments(cell)};
    out.density = out.area;
    out.density *= density.uniform_weight;
    return out;
  }
  const double reach_m = internal::cell_reach(cell);
  // Components smooth across the cell by one shared expansion, the rest by the exact kernel.
  const internal::TaylorMixture taylor(cell, reach_m, density, with_polar);
  DensityAndArea out;
  out.area = taylor.area_known() ? taylor.area_moments() : uniform_moments(cell);
  if (!with_polar) out.area.second = 0.0;
  CellMoments uniform = out.area;
  uniform *= density.uniform_weight;
  out.density = taylor.moments();
  out.density += uniform;
  for (std::size_t k = 0; k < density.gaussians.size(); ++k)
    if (!taylor.covers(k)) out.density += internal::gaussian_moments(cell, reach_m, density.gaussians[k], with_polar);
  return out;
}

}  // namespace voroswarm::density
