// A run's steady state allocates nothing: once a team has settled, a simulation step (sensing,
// radio with loss and latency, every agent's tick, flight) and an observer sample reuse the
// buffers they grew at the start. Counted by replacing operator new for this test binary.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "voroswarm/vehicle/test/counting_allocator.hpp"


#include "voroswarm/coverage/metrics.hpp"
#include "voroswarm/geometry/team_cells.hpp"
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

namespace voroswarm::sim {
namespace {

// The pool's path allocates nothing of its own: handing out chunks, and the team's cells and the
// observer's sample shared out over two threads, once their buffers have grown on a first pass
// over the same 729 positions (which worker takes which chunk is chance; after a pass each worker
// has the room the largest cell needed).
TEST(SteadyState, ThePoolsPathAllocatesNothing) {
  parallel::ThreadPool pool(2);
  std::vector<double> out(10'000);
  auto fill = [&] {
    pool.for_each_chunk(out.size(), 64, [&](std::size_t from, std::size_t to, std::size_t) {
      for (std::size_t i = from; i < to; ++i) out[i] = std::sqrt(static_cast<double>(i));
    });
  };
  fill();
  long before = voroswarm::testing::g_allocations.load();
  for (int k = 0; k < 1000; ++k) fill();
  EXPECT_EQ(voroswarm::testing::g_allocations.load() - before, 0);

  std::vector<Vec2> team;
  for (int i = 0; i < 27; ++i)
    for (int j = 0; j < 27; ++j)
      team.emplace_back(10 * i + 5 + 0.9 * std::sin(1.7 * i + 3.1 * j), 10 * j + 5 + 0.9 * std::cos(2.3 * i + 0.7 * j));
  const auto square = geometry::ConvexPolygon::rectangle(0, 0, 270, 270);
  const density::Density density{0.1, {density::Gaussian::isotropic({150, 120}, 40, 1)}};
  coverage::CoverageObserver observer(square, density, 12.0);
  geometry::TeamCellsWorkspace workspace;
  std::vector<geometry::Cell> cells;
  observer.evaluate(team, &pool);
  geometry::build_team_cells(square, team, 12.0, workspace, cells, &pool);
  before = voroswarm::testing::g_allocations.load();
  for (int k = 0; k < 200; ++k) {
    observer.evaluate(team, &pool);
    geometry::build_team_cells(square, team, 12.0, workspace, cells, &pool);
  }
  EXPECT_EQ(voroswarm::testing::g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace voroswarm::sim
