#pragma once
// Coverage control laws: velocity commands that drive an agent towards the centroid of its cell.
//   Lloyd (eq. 2.8):        u = k (C − p)
//   smooth gain (eq. 4.1):  k_s(e) = 1 / (1 + e^{e/s + s}) + 1 / (1 + e^{−(e/s − s)}),  e = ‖C − p‖
//   smooth law (eq. 4.2):   u = k · k_s(e) (C − p)
// Eq. (4.2) has no k: it is the smooth law at k = 1, the default. The gain is kept so that the two
// laws can be compared at one k.
// then saturation to the vehicle's speed cap (thesis 3.2.2, 3.4.1).
#include <limits>
#include <string_view>

#include "voroswarm/geometry/vec2.hpp"

namespace voroswarm::coverage {

enum class ControlLaw { lloyd, smooth };

/// Parses "lloyd" or "smooth"; throws std::invalid_argument naming the value otherwise.
ControlLaw parse_control_law(std::string_view name);
std::string_view to_string(ControlLaw law);

struct ControlLawParams {
  ControlLaw law = ControlLaw::lloyd;
  double gain = 1.0;                                          ///< k [1/s]
  double smoothness = 1.0;                                    ///< s of eq. (4.1) [√m]: transition near e = s²
  double max_speed = std::numeric_limits<double>::infinity(); ///< speed cap [m/s]

  /// Throws std::invalid_argument naming the field unless gain > 0, smoothness > 0, max_speed > 0.
  void validate() const;
};

/// k_s(e) of eq. (4.1); rises from 2 / (1 + e^s) at e = 0 to 1 for e ≫ s².
double smooth_gain(double distance_m, double smoothness);

/// u for an agent at p_W steering to target_W, saturated to params.max_speed [m/s].
Vec2 coverage_velocity(const Vec2& p_W, const Vec2& target_W, const ControlLawParams& params);

/// u scaled down, direction kept, so that ‖u‖ <= max_speed.
Vec2 saturate(const Vec2& u, double max_speed);

}  // namespace voroswarm::coverage
