#pragma once
// Mass, first moment and polar moment of a density over a cell (thesis eqs. 2.5, 2.7):
//   M = ∫ φ,   C = (1/M) ∫ q φ,   J_z = ∫ ‖q − z‖² φ.
// Uniform parts use closed forms for triangles and circular sectors; Gaussian parts reduce to line
// integrals along the boundary by Green's theorem (see gaussian_moments.cpp).
#include "voroswarm/density/density.hpp"
#include "voroswarm/geometry/cell.hpp"

namespace voroswarm::density {

/// Moments taken about a reference point o (the cell's centre), which keeps them well conditioned.
struct CellMoments {
  Vec2 origin_W = Vec2::Zero();  ///< o [m]
  double mass = 0.0;             ///< M = ∫ φ dq [φ·m²]
  Vec2 first = Vec2::Zero();     ///< ∫ (q − o) φ dq [φ·m³]
  double second = 0.0;           ///< ∫ ‖q − o‖² φ dq [φ·m⁴]

  CellMoments& operator+=(const CellMoments& other);  ///< both about the same origin
  CellMoments& operator*=(double weight);              ///< the moments of weight × φ

  /// C = o + first / M (eq. 2.7); meaningful only when mass > 0.
  Vec2 centroid_W() const { return origin_W + first / mass; }
  /// J_z = ∫ ‖q − z‖² φ (eq. 2.5), by the parallel-axis shift from o to z.
  double polar_moment_about(const Vec2& z_W) const;
  /// The same moments taken about z instead of o.
  void move_origin(const Vec2& z_W);
};

/// Where a cell's moments are taken: its centre, or for a cell without arcs whose centre is far
/// from it (more than 8 of its extents: an agent outside Q, beyond its own cell) its first
/// vertex, since fans from a far centre cancel (a 1e-9 m square seen from 1 m summed to 0).
Vec2 moments_origin(const geometry::Cell& cell);

/// φ ≡ weight over the cell, in closed form.
CellMoments uniform_moments(const geometry::Cell& cell, double weight = 1.0);
/// One Gaussian component over the cell (edges exact with erf and Owen's T, arcs by adaptive
/// Gauss–Kronrod). Without with_polar, `second` is left 0 (the control law needs only M and C).
CellMoments gaussian_moments(const geometry::Cell& cell, const Gaussian& gaussian, bool with_polar = true);
/// The whole density: uniform part plus every Gaussian. Gaussians that are smooth across the cell
/// (cells small against σ) share one Taylor expansion with proven bounds on its error (truncation
/// below 8e-11, rounding below 1e-11, relative: within 1e-10; internal/taylor_moments.hpp); the
/// rest take the exact kernel.
CellMoments cell_moments(const geometry::Cell& cell, const Density& density, bool with_polar = true);

struct DensityAndArea {
  CellMoments density;  ///< cell_moments(cell, density, with_polar)
  CellMoments area;     ///< uniform_moments(cell), to rounding (polar part only with_polar)
};
/// Both at once: the small-cell path gets the area moments for free.
DensityAndArea density_and_area_moments(const geometry::Cell& cell, const Density& density, bool with_polar);

}  // namespace voroswarm::density
