#include "voroswarm/agent/heading.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::agent {

void HeadingConfig::validate() const {
  if (!point_W.allFinite()) throw std::invalid_argument("point: expected finite coordinates");
  if (!(min_distance_m >= 0.0 && std::isfinite(min_distance_m)))
    throw std::invalid_argument("min_distance: expected a finite number >= 0, got " + format_number(min_distance_m));
}

std::optional<double> heading_to_face(const HeadingConfig& config, const Vec2& p_W, const Vec2& target_W) {
  if (config.mode == HeadingMode::keep) return std::nullopt;
  const Vec2 towards = (config.mode == HeadingMode::face_point ? config.point_W : target_W) - p_W;
  if (!(towards.norm() >= config.min_distance_m) || towards.isZero()) return std::nullopt;
  return std::atan2(towards.y(), towards.x());
}

}  // namespace voroswarm::agent
