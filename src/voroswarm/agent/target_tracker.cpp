#include "voroswarm/agent/target_tracker.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "voroswarm/agent/internal/prefixed.hpp"
#include "voroswarm/geometry/number_text.hpp"

namespace voroswarm::agent {

using internal::prefixed;

namespace {

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

}  // namespace

void PerceptionConfig::validate() const {
  prefixed("camera.", [&] { camera.validate(); });
  prefixed("mount.", [&] { mount.validate(); });
  prefixed("triangulation.", [&] { triangulation.validate(); });
  prefixed("density.", [&] { density.validate(); });
  if (!(min_score >= 0.0 && min_score <= 1.0)) throw std::invalid_argument("min_score: expected a number in [0, 1], got " + format_number(min_score));
  if (!std::isfinite(from_s)) throw std::invalid_argument("from: expected a finite time, got " + format_number(from_s));
  if (!(gate_rad > 0.0 && gate_rad <= std::numbers::pi)) throw std::invalid_argument("gate: expected an angle in (0, pi], got " + format_number(gate_rad));
  if (!(height_tolerance_m > 0.0))
    throw std::invalid_argument("height_tolerance: expected a number > 0, got " + format_number(height_tolerance_m));
}

void TargetTracker::see(const PerceptionConfig& config, std::span<const perception::Detection> detections,
                        const perception::CameraPose& pose_WC) {
  const perception::Detection* chosen = nullptr;
  double best = -1.0;
  const bool gated = estimate_ && !detections.empty() && detections.front().t_s - estimate_->t_s <= config.density.fade_time_s;
  for (const perception::Detection& d : detections) {
    if (!(d.score >= config.min_score)) continue;
    // Gated, nearer the predicted line of sight is better; otherwise a higher score.
    double goodness = d.score;
    if (gated) {
      const perception::Observation z = perception::observe(d, config.camera, pose_WC);
      const double off = angle_between(perception::direction_of(z.bearing), estimate_W_ - pose_WC.p_WC);
      if (off > config.gate_rad) continue;
      goodness = config.gate_rad - off;
    }
    if (goodness > best) best = goodness, chosen = &d;
  }
  if (chosen != nullptr) sighting_ = perception::observe(*chosen, config.camera, pose_WC);
}

void TargetTracker::update(const PerceptionConfig& config, const geometry::ConvexPolygon& domain, std::span<const SharedSighting> heard,
                           double now_s) {
  views_.clear();
  if (sighting_) views_.push_back(*sighting_);
  for (const SharedSighting& s : heard) views_.push_back(s.seen);
  last_ = triangulator_.solve(views_, now_s, config.triangulation);
  // A majority of the views must agree: two false sightings can meet anywhere, a majority of them cannot.
  if (!last_.has_estimate() || last_.inliers < 2 || 2 * last_.inliers <= last_.views) return;
  if (!(std::abs(last_.x_W.z()) <= config.height_tolerance_m) || !domain.contains(last_.x_W.head<2>())) return;
  estimate_ = perception::to_estimate(last_);
  estimate_W_ = last_.x_W;
}

bool TargetTracker::cover(const PerceptionConfig& config, const density::Density& operator_density, double now_s) {
  if (!estimate_ || now_s < config.from_s) return false;
  density_ = perception::estimate_density(operator_density, *estimate_, now_s, config.density);
  return true;
}

}  // namespace voroswarm::agent
