// The workload of a coverage library's default map: CoverageControl's (KumarRobotics) 1024 × 1024 m
// world with 32 isotropic Gaussians, σ uniform in [40, 50] m, means uniform in the map; n agents
// uniform in it, sensing range r = 128 m, radio range 128 m.
//   BM_MapDecentralizedStep  every agent's step from what its radio gives it: the limited cell
//                            from the neighbours within 128 m, its mixture moments, its command
//   BM_MapObserver           the observer's H, A, E and E_CVT of the same team
// Run: build/release/bench/mixture_bench  (one core: taskset -c 1 ...)
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "voroswarm/coverage/agent_step.hpp"
#include "voroswarm/coverage/metrics.hpp"
#include "voroswarm/geometry/spatial_grid.hpp"

namespace voroswarm {
namespace {

constexpr double kSide_m = 1024.0, kRange_m = 128.0, kRadio_m = 128.0;

struct Map {
  geometry::ConvexPolygon domain = geometry::ConvexPolygon::rectangle(0, 0, kSide_m, kSide_m);
  density::Density density{0.0, {}};
  std::vector<Vec2> positions;
};

Map make_map(std::size_t n) {
  Map m;
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> in_map(0.0, kSide_m), sigma(40.0, 50.0);
  for (int k = 0; k < 32; ++k) {
    const Vec2 mean(in_map(rng), in_map(rng));
    m.density.gaussians.push_back(density::Gaussian::isotropic(mean, sigma(rng), 1.0));
  }
  m.positions.resize(n);
  for (Vec2& p : m.positions) p = {in_map(rng), in_map(rng)};
  return m;
}

// What a perfect radio of range 128 m delivers to each agent.
std::vector<coverage::LocalView> radio_views(const Map& m) {
  const geometry::SpatialGrid grid(m.positions, kRadio_m);
  std::vector<coverage::LocalView> views(m.positions.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    views[i].self_id = static_cast<std::int32_t>(i);
    views[i].p_W = m.positions[i];
    grid.for_each_in_ring(grid.column_of(m.positions[i]), grid.row_of(m.positions[i]), 0, [&](std::uint32_t j, const Vec2& q) {
      if (j != i && (q - m.positions[i]).norm() < kRadio_m) views[i].neighbours.push_back({static_cast<std::int32_t>(j), q});
    });
    grid.for_each_in_ring(grid.column_of(m.positions[i]), grid.row_of(m.positions[i]), 1, [&](std::uint32_t j, const Vec2& q) {
      if (j != i && (q - m.positions[i]).norm() < kRadio_m) views[i].neighbours.push_back({static_cast<std::int32_t>(j), q});
    });
  }
  return views;
}

void BM_MapDecentralizedStep(benchmark::State& state) {
  const Map m = make_map(static_cast<std::size_t>(state.range(0)));
  const coverage::CoverageProblem problem{&m.domain, &m.density, kRange_m, {}};
  const std::vector<coverage::LocalView> views = radio_views(m);
  std::vector<geometry::CellWorkspace> workspaces(views.size());  // each agent keeps its own
  geometry::Cell cell;
  for (auto _ : state)
    for (std::size_t i = 0; i < views.size(); ++i) benchmark::DoNotOptimize(coverage::agent_step(problem, views[i], workspaces[i], cell));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_MapObserver(benchmark::State& state) {
  const Map m = make_map(static_cast<std::size_t>(state.range(0)));
  coverage::CoverageObserver observer(m.domain, m.density, kRange_m);
  for (auto _ : state) benchmark::DoNotOptimize(observer.evaluate(m.positions).H);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

BENCHMARK(BM_MapDecentralizedStep)->Arg(32)->Arg(128)->Arg(512)->Arg(2048)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapObserver)->Arg(32)->Arg(128)->Arg(512)->Arg(2048)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace voroswarm

BENCHMARK_MAIN();
