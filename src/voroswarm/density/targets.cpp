#include "voroswarm/density/targets.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace voroswarm::density {
namespace {

// The point at arc length s along the polyline (clamped to its ends).
Vec2 along(const std::vector<Vec2>& points, double s) {
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const double length = (points[k + 1] - points[k]).norm();
    if (s <= length) return length > 0.0 ? Vec2(points[k] + (s / length) * (points[k + 1] - points[k])) : points[k];
    s -= length;
  }
  return points.back();
}

double polyline_length(const std::vector<Vec2>& points) {
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) total += (points[k + 1] - points[k]).norm();
  return total;
}

}  // namespace

double Schedule::at(double t_s) const {
  if (knots.empty()) return 0.0;
  if (t_s <= knots.front().first) return knots.front().second;
  for (std::size_t k = 1; k < knots.size(); ++k)
    if (t_s < knots[k].first) {
      const auto& [t0, v0] = knots[k - 1];
      const auto& [t1, v1] = knots[k];
      return v0 + (v1 - v0) * (t_s - t0) / (t1 - t0);
    }
  return knots.back().second;
}

Eigen::Matrix2d MovingTarget::covariance_at(double t_s) const {
  if (sigma_schedule.knots.empty()) return covariance_m2;
  const double sigma = sigma_schedule.at(t_s);
  return sigma * sigma * Eigen::Matrix2d::Identity();
}

Vec2 TargetPath::position(double tau_s, double t_s) const {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  tau_s = std::max(tau_s, 0.0);
  switch (kind) {
    case Kind::fixed: {
      Vec2 at = points.front();
      for (const Jump& j : jumps)
        if (j.t_s <= t_s) at = j.to_W;
      return at;
    }
    case Kind::waypoints: {
      const double length = polyline_length(points), s = speed_m_s * tau_s;
      if (!loop) return along(points, s);
      // Back to the first point from the last, then round again.
      const Vec2 &last = points.back(), &first = points.front();
      const double closing = (first - last).norm(), round = length + closing;
      if (!(round > 0.0)) return first;
      const double on_round = std::fmod(s, round);
      if (on_round <= length) return along(points, on_round);
      return last + ((on_round - length) / closing) * (first - last);
    }
    case Kind::line: {
      const double length = (points[1] - points[0]).norm();
      if (length == 0.0) return points[0];
      const double s = std::fmod(speed_m_s * tau_s, 2.0 * length);  // out and back
      const double from_start = s <= length ? s : 2.0 * length - s;
      return points[0] + (from_start / length) * (points[1] - points[0]);
    }
    case Kind::circle: {
      const double turned = radius_m > 0.0 ? speed_m_s * tau_s / radius_m : 0.0;
      const double angle = phase_rad + (clockwise ? -turned : turned);
      return center_W + radius_m * Vec2(std::cos(angle), std::sin(angle));
    }
    case Kind::lissajous:
      return center_W + Vec2(amplitude_m.x() * std::sin(kTwoPi * frequency_hz.x() * tau_s + phase_rad),
                             amplitude_m.y() * std::sin(kTwoPi * frequency_hz.y() * tau_s));
  }
  return points.empty() ? center_W : points.front();
}

void TimeVaryingDensity::at(double t_s, Density& out) const {
  out.uniform_weight = fixed.uniform_weight;
  out.gaussians.assign(fixed.gaussians.begin(), fixed.gaussians.end());
  for (const MovingTarget& target : targets)
    if (target.present(t_s))
      out.gaussians.push_back(Gaussian::with_covariance(target.mean_W(t_s), target.covariance_at(t_s), target.weight_at(t_s)));
}

Density TimeVaryingDensity::at(double t_s) const {
  Density out;
  at(t_s, out);
  return out;
}

std::optional<Vec2> TimeVaryingDensity::target_centroid_W(double t_s) const {
  Vec2 sum = Vec2::Zero();
  double weight = 0.0;
  for (const MovingTarget& target : targets)
    if (target.present(t_s)) sum += target.weight_at(t_s) * target.mean_W(t_s), weight += target.weight_at(t_s);
  if (!(weight > 0.0)) return std::nullopt;
  return Vec2(sum / weight);
}

TimeVaryingDensity TimeVaryingDensity::without_detectable() const {
  TimeVaryingDensity out{fixed, {}};
  for (const MovingTarget& t : targets)
    if (!t.detectable) out.targets.push_back(t);
  return out;
}

}  // namespace voroswarm::density
