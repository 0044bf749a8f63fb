// A run's steady state allocates nothing: once a team has settled, a simulation step (sensing,
// radio with loss and latency, every agent's tick, flight) and an observer sample reuse the
// buffers they grew at the start. Counted by replacing operator new for this test binary.
#include <gtest/gtest.h>

#include "voroswarm/vehicle/test/counting_allocator.hpp"


#include "voroswarm/coverage/metrics.hpp"
#include "voroswarm/sim/simulation.hpp"


namespace voroswarm::sim {
namespace {

const char* kSettlingTeam = R"(
seed: 3
duration: 200
domain: {square: 50}
density: {gaussians: [{mean: [35, 35], sigma: 6}, {mean: [12, 20], covariance: [[9, 2], [2, 16]], weight: 0.5}], uniform: 0.05}
sensing: {range: 12}
team: {count: 24}
controller: {gain: 1, max_speed: 2}
radio: {range: 30, loss: 0.2, latency: 0.05}
noise: {position: 0.5}
)";

TEST(SteadyState, AStepAndAnObserverSampleAllocateNothing) {
  const scenario::Scenario s = scenario::parse_scenario(kSettlingTeam, "steady.yaml");
  Simulation sim(s);
  coverage::CoverageObserver observer(s.coverage.domain, s.coverage.density, s.coverage.range_m);
  for (int k = 0; k < 12000; ++k) sim.step();  // 120 s: settled
  observer.evaluate(sim.true_positions_W());
  const long before = voroswarm::testing::g_allocations.load();
  long in_observer = 0;
  for (int k = 0; k < 3000; ++k) {  // 30 s more, an observer sample every 10 steps
    sim.step();
    if (k % 10 == 0) {
      const long at = voroswarm::testing::g_allocations.load();
      observer.evaluate(sim.true_positions_W());
      in_observer += voroswarm::testing::g_allocations.load() - at;
    }
  }
  EXPECT_EQ(in_observer, 0);
  EXPECT_EQ(voroswarm::testing::g_allocations.load() - before - in_observer, 0);
}

}  // namespace
}  // namespace voroswarm::sim
