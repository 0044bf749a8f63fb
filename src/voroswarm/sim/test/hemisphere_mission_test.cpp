// The hemisphere phase of a mission (thesis 5.3.2): the drones fly from planar coverage onto the
// hemisphere around an object, converge there to a centroidal tessellation by the observer's
// measure, follow a change of radius, face the object, and return to the plane.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "voroswarm/coverage/sphere/sphere_coverage.hpp"
#include "voroswarm/scenario/yaml_reader.hpp"
#include "voroswarm/sim/run.hpp"
#include "voroswarm/sim/simulation.hpp"

namespace voroswarm::sim {
namespace {

scenario::Scenario example(std::vector<std::string> sets) {
  const std::string path = VOROSWARM_SOURCE_DIR "/examples/hemisphere/uniform.yaml";
  sets.insert(sets.begin(), "vehicle.model=single_integrator");
  return scenario::parse_scenario(scenario::slurp(path), path, sets);
}

double distance_to_centre(const Simulation& sim, std::size_t i) { return (sim.vehicle_state(i).p_W - Vec3(30, 30, 0)).norm(); }

// Late in the phase every drone is on the sphere, facing the object, and the observer finds the
// team centroidal; after the radius change, on the new sphere; back in the plane, at the altitude.
TEST(HemisphereMission, TheTeamSettlesOnTheHemisphereFollowsItsRadiusAndReturns) {
  Simulation sim(example({"vehicle.takeoff=true", "hemisphere.radius_changes=[[100, 10]]"}));
  while (sim.time_s() < 99.95) sim.step();
  EXPECT_EQ(sim.mission().phase_at(sim.time_s()), agent::MissionPhase::hemisphere);
  std::vector<Vec3> directions;
  for (std::size_t i = 0; i < sim.size(); ++i) {
    EXPECT_NEAR(distance_to_centre(sim, i), 15.0, 0.01) << i;
    const Vec3& p = sim.vehicle_state(i).p_W;
    directions.push_back((p - Vec3(30, 30, 0)).normalized());
    // Facing the centre as of its last tick (settled: within 1e-6 rad of now), unless within the
    // heading's 2 m of straight above it.
    const std::optional<double> yaw = sim.set_point(i).yaw_W_rad;
    if (std::hypot(30 - p.x(), 30 - p.y()) < 2.0) {
      EXPECT_FALSE(yaw.has_value()) << i;
      continue;
    }
    ASSERT_TRUE(yaw.has_value()) << i;
    EXPECT_NEAR(std::remainder(*yaw - std::atan2(30 - p.y(), 30 - p.x()), 2 * std::numbers::pi), 0.0, 1e-6) << i;
  }
  // The observer's E_CVT, recomputed here from the whole team's cells (a second construction).
  const geometry::sphere::SphericalPolygon up = geometry::sphere::SphericalPolygon::hemisphere(Vec3::UnitZ());
  const density::sphere::SphericalDensity uniform;
  coverage::sphere::SphereCoverage c;
  coverage::sphere::evaluate(directions, {&up, &uniform}, c);
  EXPECT_LT(15.0 * c.cvt_error, 0.05);
  while (sim.time_s() < 149.95) sim.step();
  for (std::size_t i = 0; i < sim.size(); ++i) EXPECT_NEAR(distance_to_centre(sim, i), 10.0, 0.01) << i;
  while (sim.time_s() < 169.95) sim.step();
  EXPECT_EQ(sim.mission().phase_at(sim.time_s()), agent::MissionPhase::coverage);
  for (std::size_t i = 0; i < sim.size(); ++i) EXPECT_NEAR(sim.vehicle_state(i).p_W.z(), 8.0, 0.05) << i;
}

// H of six drones' centroidal tessellation of the hemisphere by the discrete Lloyd iteration
// (Algorithm 2) from a fixed start, at R = 15 m: a second algorithm for the flown end state.
double discrete_lloyd_H() {
  std::vector<Vec3> sites;
  for (int i = 0; i < 6; ++i) sites.push_back(Vec3(std::cos(1.1 * i), std::sin(1.1 * i), 0.2 + 0.1 * i).normalized());
  const geometry::sphere::SphericalPolygon up = geometry::sphere::SphericalPolygon::hemisphere(Vec3::UnitZ());
  const density::sphere::SphericalDensity uniform;
  coverage::sphere::SphereCoverage c;
  for (int k = 0; k < 300; ++k) {
    coverage::sphere::evaluate(sites, {&up, &uniform}, c);
    sites = coverage::sphere::lloyd_step(sites, c);
  }
  return c.H * std::pow(15.0, 4);
}

// metrics.csv's hemisphere columns: empty outside the phase; within it, E_CVT falls to about zero
// and H, on the drones' true positions, rises to that of the discrete iteration's end state.
TEST(HemisphereMission, TheObserverMeasuresTheHemisphereOnlyInItsPhase) {
  const RunResult r = run_scenario(example({"vehicle.takeoff=false", "duration=150"}));
  std::optional<double> first_H, last_H, last_cvt;
  for (const MetricsSample& m : r.metrics) {
    const bool on = m.t_s >= 30.0 - 1e-9 && m.t_s < 150.0 - 1e-9;
    EXPECT_EQ(m.sphere_H.has_value(), on) << m.t_s;
    if (!m.sphere_H) continue;
    if (!first_H) first_H = m.sphere_H;
    last_H = m.sphere_H, last_cvt = m.sphere_cvt_error_m;
  }
  ASSERT_TRUE(last_H && first_H);
  EXPECT_GT(*last_H, *first_H);
  EXPECT_LT(*last_cvt, 0.05);
  EXPECT_NEAR(*last_H / discrete_lloyd_H(), 1.0, 1e-4);
}

// Above a minimum elevation of 0.4 rad the team settles on the cap: every drone at or above it
// (within the flight's transient) and the observer's E_CVT, on the cap's cells, about zero.
TEST(HemisphereMission, AMinimumElevationKeepsTheTeamAboveIt) {
  const RunResult r = run_scenario(example({"vehicle.takeoff=false", "duration=150", "hemisphere.min_elevation=0.4"}));
  const MetricsSample* last = nullptr;
  for (const MetricsSample& m : r.metrics)
    if (m.sphere_cvt_error_m) last = &m;
  ASSERT_NE(last, nullptr);
  EXPECT_LT(*last->sphere_cvt_error_m, 0.05);
  Simulation sim(example({"vehicle.takeoff=false", "hemisphere.min_elevation=0.4"}));
  while (sim.time_s() < 149.95) sim.step();
  for (std::size_t i = 0; i < sim.size(); ++i) {
    const Vec3 d = sim.vehicle_state(i).p_W - Vec3(30, 30, 0);
    EXPECT_GE(std::asin(d.z() / d.norm()), 0.4 + 0.05) << i;  // the parts' centroids lie above their lower edge
  }
}

}  // namespace
}  // namespace voroswarm::sim
