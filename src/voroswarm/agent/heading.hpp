#pragma once
// Where a drone points its nose (thesis 4.1.4, "Camera pointing and yaw control"): as it started,
// at its cell's centroid, or at a fixed point.
#include <optional>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::agent {

enum class HeadingMode { keep, face_centroid, face_point };

struct HeadingConfig {
  HeadingMode mode = HeadingMode::keep;  ///< what the nose points at
  Vec2 point_W = Vec2::Zero();  ///< the point faced in HeadingMode::face_point, world frame [m]
  /// Closer than this to the point faced, the bearing is mostly position noise (about 1 m of GPS
  /// error in the field): the heading is held rather than spun after the noise [m].
  double min_distance_m = 2.0;

  /// Throws std::invalid_argument naming the field unless the point is finite and
  /// min_distance_m >= 0.
  void validate() const;
};

/// The yaw to turn to, about z from the world x axis [rad], for a drone at p_W whose coverage
/// target is target_W; empty when the heading should be held.
std::optional<double> heading_to_face(const HeadingConfig& config, const Vec2& p_W, const Vec2& target_W);

}  // namespace voroswarm::agent
