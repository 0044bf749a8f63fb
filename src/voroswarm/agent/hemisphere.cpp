#include "voroswarm/agent/hemisphere.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "voroswarm/agent/internal/prefixed.hpp"
#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::agent {

double HemisphereConfig::radius_at(double t_s) const {
  double r = radius_m;
  for (const RadiusChange& c : radius_changes)
    if (c.t_s <= t_s) r = c.radius_m;
  return r;
}

void HemisphereConfig::validate() const {
  auto positive = [](double v, const std::string& field) {
    if (!(std::isfinite(v) && v > 0.0)) throw std::invalid_argument(field + ": expected a finite number > 0, got " + format_number(v));
  };
  if (!centre_W.allFinite()) throw std::invalid_argument("centre: expected finite coordinates");
  positive(radius_m, "radius");
  for (std::size_t k = 0; k < radius_changes.size(); ++k) {
    const std::string at = "radius_changes[" + std::to_string(k) + "]";
    positive(radius_changes[k].radius_m, at + ".radius");
    if (!std::isfinite(radius_changes[k].t_s) || (k > 0 && !(radius_changes[k].t_s > radius_changes[k - 1].t_s)))
      throw std::invalid_argument(at + ".t: expected a finite time after the change before, got " + format_number(radius_changes[k].t_s));
  }
  if (!(min_elevation_rad >= 0.0 && min_elevation_rad < 0.5 * std::numbers::pi))
    throw std::invalid_argument("min_elevation: expected an angle in [0, 1.5708), got " + format_number(min_elevation_rad));
  if (!(sensing_range_m > 0.0)) throw std::invalid_argument("sensing_range: expected a number > 0, got " + format_number(sensing_range_m));
  if (std::isfinite(sensing_range_m)) {
    if (min_elevation_rad > 0.0)
      throw std::invalid_argument("sensing_range: a cell limited both by a sensing range and by min_elevation (" +
                                  format_number(min_elevation_rad) + ") is not built; leave one of them out");
    double smallest_m = radius_m;
    for (const RadiusChange& c : radius_changes) smallest_m = std::min(smallest_m, c.radius_m);
    if (!(sensing_range_m < 0.5 * std::numbers::pi * smallest_m))
      throw std::invalid_argument("sensing_range: expected less than a quarter of the great circle at the smallest radius, " +
                                  format_number(0.5 * std::numbers::pi * smallest_m) + " m, got " + format_number(sensing_range_m) +
                                  " (.inf: unlimited)");
  }
  internal::prefixed("density.", [&] { density.validate(); });
  if (!(subdivisions >= 0 && subdivisions <= 8))
    throw std::invalid_argument("subdivisions: expected an integer from 0 to 8, got " + std::to_string(subdivisions));
}

}  // namespace voroswarm::agent
