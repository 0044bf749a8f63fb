#pragma once
// Densities on the unit sphere (thesis 5.2.3): a uniform level plus geodesic Gaussians
// φ(q) = w exp(−d(q, μ)² / 2σ²) around preferred viewing directions μ (eq. 5.8), d the geodesic
// distance; and their mass and first moment over a spherical cell. The uniform part is exact (the
// cell's area and ∫ q dS in closed form); a Gaussian is integrated by the thesis' scheme
// (eqs. 5.9–5.11): the cell fanned into triangles from its site, each split `subdivisions` times
// into four, every small triangle weighted by φ at its centre times its exact spherical area.
#include <numbers>
#include <vector>

#include "voroswarm/geometry/sphere/spherical_cap.hpp"
#include "voroswarm/geometry/sphere/spherical_polygon.hpp"

namespace voroswarm::density::sphere {

struct GeodesicGaussian {
  Vec3 mean = Vec3::UnitZ();  ///< μ, a unit vector
  double sigma_rad = 0.5;     ///< σ, as an angle [rad]
  double weight = 1.0;        ///< w

  double at(const Vec3& q) const;
};

struct SphericalDensity {
  double uniform_weight = 1.0;
  std::vector<GeodesicGaussian> gaussians;

  double at(const Vec3& q) const;

  /// Throws std::invalid_argument naming the first field out of range: weights finite and >= 0,
  /// means unit directions, spreads finite and > 0.
  void validate() const;
};

/// ∫ φ dS and ∫ φ q dS over a cell on the unit sphere.
struct SphericalMoments {
  double mass = 0.0;
  Vec3 first = Vec3::Zero();
};

/// The moments of `cell` (whose site `inside` lies in it) under φ; a Gaussian's part with
/// 4^subdivisions small triangles per triangle of the fan from cell.fan_centre(inside).
SphericalMoments cell_moments(const geometry::sphere::SphericalPolygon& cell, const Vec3& inside, const SphericalDensity& phi,
                              int subdivisions = 4);

/// The same over the part of a cell within a cap (geometry::sphere::CappedPolygon): the uniform
/// part exact, a Gaussian's by the same fan over the boundary with each arc of the cap's circle
/// sampled every max_step_rad (0.5° by default; the segments between samples and arc, left out,
/// are O(step³) each).
SphericalMoments capped_moments(const geometry::sphere::CappedPolygon& part, const SphericalDensity& phi, int subdivisions = 4,
                                double max_step_rad = std::numbers::pi / 360.0);

}  // namespace voroswarm::density::sphere
