#pragma once
// Angles for the whole library: the wrap to the principal interval (thesis 4.1.4), so that a
// difference of headings or bearings is the smallest signed turn.
#include <cmath>
#include <numbers>

namespace voroswarm {

/// The angle in (−π, π] equal to a modulo 2π.
inline double wrap_angle(double a_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double w = std::fmod(a_rad, kTwoPi);  // (−2π, 2π)
  if (w <= -std::numbers::pi) w += kTwoPi;
  if (w > std::numbers::pi) w -= kTwoPi;
  return w;
}

}  // namespace voroswarm
