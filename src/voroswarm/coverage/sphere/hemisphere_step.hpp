#pragma once
// One drone's coverage step on a hemisphere around an object (thesis 5.2.3, Algorithm 2, fig.
// 5.9), from what it knows: its own position estimate and its neighbours', world frame. Each is
// seen as its direction from the object's centre o; the drone's cell is its spherical Voronoi
// cell among those directions within the upper hemisphere (geometry::sphere::voronoi_cell), Ĉ its
// projected centroid (eq. 5.6, or the vertex mean of eq. 5.7), and the command moves the drone
// along the surface towards R Ĉ and radially onto the sphere of radius R:
//   v = k (R θ t̂ + (R − ‖p − o‖) û),   û = (p − o)/‖p − o‖,  θ = ∠(û, Ĉ),  t̂ the tangent at û
// towards Ĉ, saturated at the speed cap: Lloyd's step of the plane (eq. 2.8) with the geodesic
// in place of the chord.
#include <limits>
#include <span>
#include <vector>

#include "voroswarm/coverage/sphere/sphere_coverage.hpp"

namespace voroswarm::coverage::sphere {

/// The hemisphere as every drone is told it, for one instant of the mission.
struct HemisphereProblem {
  Vec3 centre_W = Vec3::Zero();  ///< o, the object's centre, world frame (ENU) [m]
  double radius_m = 15.0;        ///< R [m]
  /// φ over directions from o (z up, x east); the uniform density when null.
  const density::sphere::SphericalDensity* density = nullptr;
  int subdivisions = 4;                          ///< Gaussian integration: 4^s triangles per fan triangle
  CentroidMethod method = CentroidMethod::exact;
  /// > 0: the hemisphere above this elevation only, a cap about z (geometry/sphere/spherical_cap) [rad]
  double min_elevation_rad = 0.0;
  /// < π/2: the drone senses only within this angle of its own direction, and its cell is the part
  /// within that cap (the sensing range R ρ along the sphere); not with a minimum elevation [rad]
  double sensing_angle_rad = std::numeric_limits<double>::infinity();
  double gain_per_s = 1.0;                       ///< k [1/s]
  double max_speed_m_s = 8.0;                    ///< the cap on ‖v‖ [m/s]
};

struct HemisphereCommand {
  Vec3 velocity_W = Vec3::Zero();  ///< v [m/s]
  Vec3 target_W = Vec3::Zero();    ///< o + R Ĉ [m]
  double mass = 0.0;               ///< ∫ φ dS over the cell on the unit sphere [φ·sr]
  /// false: no point of the hemisphere (above the minimum elevation) is nearer the drone than a
  /// neighbour (below the rim, under them), and it steers to the rim.
  bool has_cell = false;
};

/// The drone's reusable buffers.
struct HemisphereWorkspace {
  std::vector<Vec3> directions, scratch;
  geometry::sphere::SphericalCell cell;
  geometry::sphere::CappedPolygon part;  ///< the cell above the minimum elevation
};

/// û for a point: its direction from o, straight up for o itself.
Vec3 direction_from_centre(const Vec3& p_W, const Vec3& centre_W);

/// The step of a drone at p_W among neighbours at neighbours_W. A drone below the rim (the lowest
/// parallel) steers to the part of the hemisphere nearer it than its neighbours, or, where there
/// is none, to the nearest point of the rim.
HemisphereCommand hemisphere_step(const HemisphereProblem& problem, const Vec3& p_W, std::span<const Vec3> neighbours_W,
                                  HemisphereWorkspace& workspace);

}  // namespace voroswarm::coverage::sphere
