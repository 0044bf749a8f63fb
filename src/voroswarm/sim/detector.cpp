#include "voroswarm/sim/detector.hpp"

#include <algorithm>
#include <cmath>

namespace voroswarm::sim {

Detector::Detector(const scenario::PerceptionSetup& setup) : config_(setup.detector), camera_(setup.camera()) {
  mount_.tilt_down_rad = setup.tilt_rad;
}

double Detector::probability(double range_m, double off_axis) const {
  if (!(range_m <= config_.max_range_m)) return 0.0;
  const double r = range_m / config_.half_range_m;
  return config_.probability / (1.0 + r * r) * (1.0 - (1.0 - config_.edge_factor) * std::clamp(off_axis, 0.0, 1.0));
}

void Detector::detect(const vehicle::VehicleState& truth, std::span<const Vec3> targets_W, double t_s, RandomStream& rng,
                      std::vector<perception::Detection>& boxes) const {
  boxes.clear();
  const perception::CameraPose pose = perception::camera_pose(mount_, truth.p_W, truth.q_WB);
  const Vec2 centre(camera_.cx_px, camera_.cy_px);
  const double half_diagonal = 0.5 * std::hypot(camera_.width_px, camera_.height_px);
  for (const Vec3& target_W : targets_W) {
    const Vec3 point_C = pose.R_WC.transpose() * (target_W - pose.p_WC);
    const std::optional<Vec2> pixel = camera_.project(point_C);
    const double draw = rng.uniform();  // one draw per target, seen or not: the stream's use is fixed
    const Vec2 noise = config_.pixel_sigma_px * rng.normal2();
    if (!pixel) continue;
    const double range_m = point_C.norm();
    const double p = probability(range_m, (*pixel - centre).norm() / half_diagonal);
    if (!(draw < p)) continue;
    const double size_px = camera_.fx_px * config_.target_size_m / range_m;
    const Vec2 noisy = (*pixel + noise).cwiseMax(Vec2::Zero()).cwiseMin(Vec2(camera_.width_px, camera_.height_px));
    boxes.push_back(perception::Detection{noisy, Vec2(size_px, size_px), 0.6 + 0.4 * (1.0 - draw / p), t_s});
  }
  if (rng.uniform() < config_.false_rate) {
    const Vec2 at(rng.uniform() * camera_.width_px, rng.uniform() * camera_.height_px);
    boxes.push_back(perception::Detection{at, Vec2(20.0, 20.0), 0.5 + 0.4 * rng.uniform(), t_s});
  }
}

}  // namespace voroswarm::sim
