#include "voroswarm/sim/hemisphere_observer.hpp"

#include <cmath>

#include "voroswarm/coverage/sphere/hemisphere_step.hpp"

namespace voroswarm::sim {

std::optional<HemisphereMetrics> HemisphereObserver::sample(const Simulation& sim) {
  if (sim.mission().phase_at(sim.time_s()) != agent::MissionPhase::hemisphere) return std::nullopt;
  const agent::HemisphereConfig& h = sim.agent_config().hemisphere;
  sites_.clear();
  for (std::size_t i = 0; i < sim.size(); ++i)
    if (sim.in_mission()[i]) sites_.push_back(coverage::sphere::direction_from_centre(sim.vehicle_state(i).p_W, h.centre_W));
  if (sites_.empty()) return std::nullopt;
  coverage::sphere::SphereCoverageProblem problem{&upper_, &h.density, h.subdivisions};
  if (h.min_elevation_rad > 0.0) problem.cap = geometry::sphere::SphericalCap{Vec3::UnitZ(), std::sin(h.min_elevation_rad)};
  coverage::sphere::evaluate(sites_, problem, coverage_);
  const double r = h.radius_at(sim.time_s());
  return HemisphereMetrics{coverage_.H * r * r * r * r, coverage_.cvt_error * r};
}

}  // namespace voroswarm::sim
