#include "voroswarm/coverage/control_law.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace voroswarm::coverage {

ControlLaw parse_control_law(std::string_view name) {
  if (name == "lloyd") return ControlLaw::lloyd;
  if (name == "smooth") return ControlLaw::smooth;
  throw std::invalid_argument("control law '" + std::string(name) + "': expected 'lloyd' or 'smooth'");
}

std::string_view to_string(ControlLaw law) { return law == ControlLaw::lloyd ? "lloyd" : "smooth"; }

void ControlLawParams::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0)) throw std::invalid_argument(std::string(name) + " must be > 0, got " + std::to_string(v));
  };
  positive(gain, "gain");
  positive(smoothness, "smoothness");
  positive(max_speed, "max_speed");
}

double smooth_gain(double distance_m, double smoothness) {
  // 1 / (1 + e^x) never overflows into NaN: e^x = inf gives exactly 0.
  const double s = smoothness;
  return 1.0 / (1.0 + std::exp(distance_m / s + s)) + 1.0 / (1.0 + std::exp(-(distance_m / s - s)));
}

Vec2 saturate(const Vec2& u, double max_speed) {
  const double speed = u.norm();
  return speed > max_speed ? Vec2(u * (max_speed / speed)) : u;
}

Vec2 coverage_velocity(const Vec2& p_W, const Vec2& target_W, const ControlLawParams& params) {
  const Vec2 error = target_W - p_W;
  double gain = params.gain;
  if (params.law == ControlLaw::smooth) gain *= smooth_gain(error.norm(), params.smoothness);
  return saturate(gain * error, params.max_speed);
}

}  // namespace voroswarm::coverage
