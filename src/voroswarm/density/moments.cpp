#include "voroswarm/density/moments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

Vec2 moments_origin(const geometry::Cell& cell) {
  if (cell.full_disk || cell.vertices_W.empty()) return cell.center_W;
  for (std::size_t k = 0; k < cell.piece_count(); ++k)
    if (cell.is_arc(k)) return cell.center_W;
  const Vec2& v0 = cell.vertices_W[0];
  // One vertex's distance from v0 bounds the extent from below: it settles the usual case (the
  // agent in or next to its cell) without a pass over the vertices.
  const double distance_sq = (cell.center_W - v0).squaredNorm();
  if (distance_sq <= 64.0 * (cell.vertices_W[cell.vertices_W.size() / 2] - v0).squaredNorm()) return cell.center_W;
  double extent_sq = 0.0;
  for (const Vec2& v : cell.vertices_W) extent_sq = std::max(extent_sq, (v - v0).squaredNorm());
  return distance_sq > 64.0 * extent_sq ? v0 : cell.center_W;
}

double CellMoments::polar_moment_about(const Vec2& z_W) const {
  const Vec2 shift = z_W - origin_W;
  return second - 2.0 * shift.dot(first) + shift.squaredNorm() * mass;
}

void CellMoments::move_origin(const Vec2& z_W) {
  const Vec2 shift = z_W - origin_W;  // ∫(q − z) = ∫(q − o) − s M,  ∫|q − z|² = ∫|q − o|² − 2 s·∫(q − o) + |s|² M
  second += -2.0 * shift.dot(first) + shift.squaredNorm() * mass;
  first -= shift * mass;
  origin_W = z_W;
}

CellMoments cell_moments(const geometry::Cell& cell, const Density& density, bool with_polar) {
  return density_and_area_moments(cell, density, with_polar).density;
}

namespace {

// Bounds, in logarithms and without an exponential, on each component over the cell (|δ| <= R
// about the centre c, so |u − u_c| <= R/σ_min):
//   log φ_k <= log w_k − ½ max(0, |u_c| − R/σ_min)²,   log φ_k >= log w_k − ½ (|u_c| + R/σ_min)².
// A component whose upper bound lies below kLogNegligibleShare + log(K) under the mixture's lower
// bound (the largest component lower bound, or w₀) is below 1e-15 of φ at every point of the
// cell, so below 1e-15 of each moment (centroid: within 1e-15 of the reach): it is skipped.
constexpr double kLogNegligibleShare = -34.538776394910684;  // log 1e-15

class NegligibleComponents {
 public:
  NegligibleComponents(const geometry::Cell& cell, double reach_m, const Density& density)
      : centre_W_(cell.center_W), reach_m_(reach_m) {
    double log_floor = density.uniform_weight > 0.0 ? std::log(density.uniform_weight) : -std::numeric_limits<double>::infinity();
    for (const Gaussian& g : density.gaussians) {
      const double farthest = centre_u(g) + reach_m_ / g.sigma_min();
      log_floor = std::max(log_floor, g.log_weight() - 0.5 * farthest * farthest);
    }
    const auto count = static_cast<double>(std::max<std::size_t>(density.gaussians.size(), 1));
    threshold_ = log_floor + kLogNegligibleShare - std::log(count);
  }

  bool skipped(const Gaussian& g) const {
    const double clearance = std::max(0.0, centre_u(g) - reach_m_ / g.sigma_min());
    return g.log_weight() - 0.5 * clearance * clearance < threshold_;
  }

 private:
  double centre_u(const Gaussian& g) const { return (g.cholesky_inverse() * (centre_W_ - g.mean_W())).norm(); }

  Vec2 centre_W_;
  double reach_m_;
  double threshold_ = -std::numeric_limits<double>::infinity();
};

}  // namespace

DensityAndArea density_and_area_moments(const geometry::Cell& cell, const Density& density, bool with_polar) {
  if (moments_origin(cell) != cell.center_W) {  // the other paths fan from the centre: give them a near one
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
  if (taylor.covers_all(density.gaussians.size())) return out;
  const NegligibleComponents negligible(cell, reach_m, density);
  for (std::size_t k = 0; k < density.gaussians.size(); ++k)
    if (!taylor.covers(k) && !negligible.skipped(density.gaussians[k]))
      out.density += internal::gaussian_moments(cell, reach_m, density.gaussians[k], with_polar);
  return out;
}

}  // namespace voroswarm::density
