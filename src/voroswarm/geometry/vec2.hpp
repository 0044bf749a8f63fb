#pragma once
// Vectors for the whole library: Eigen's fixed-size 2- and 3-vectors, plus the two planar
// products Eigen leaves out.
#include <Eigen/Core>

namespace voroswarm {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// z-component of the 3-D cross product of (a, 0) and (b, 0): twice the signed triangle area.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// a rotated by +90 degrees.
inline Vec2 perp(const Vec2& a) { return {-a.y(), a.x()}; }

}  // namespace voroswarm
