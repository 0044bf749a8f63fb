#include "voroswarm/density/moments.hpp"

#include <algorithm>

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

namespace {

// A cell without arcs far from its centre: the agent is outside Q, beyond its own cell. The fans
// from the centre then cancel (a 1e-9 m square seen from 1 m away summed to 0, or to 1e4 times
// its area); a vertex of the cell is as valid an origin and keeps them exact. The centre matters
// for arcs only.
bool far_from_its_centre(const geometry::Cell& cell) {
  if (cell.full_disk || cell.vertices_W.empty()) return false;
  for (std::size_t k = 0; k < cell.piece_count(); ++k)
    if (cell.is_arc(k)) return false;
  const Vec2& v0 = cell.vertices_W[0];
  double extent_sq = 0.0;
  for (const Vec2& v : cell.vertices_W) extent_sq = std::max(extent_sq, (v - v0).squaredNorm());
  return (cell.center_W - v0).squaredNorm() > 64.0 * extent_sq;
}

}  // namespace

DensityAndArea density_and_area_moments(const geometry::Cell& cell, const Density& density, bool with_polar) {
  if (far_from_its_centre(cell)) {
    geometry::Cell near = cell;
    near.center_W = cell.vertices_W[0];
    return density_and_area_moments(near, density, with_polar);
  }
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
