// Coverage kernels against CGAL's plain 2-D Delaunay triangulation of the same points.
//   BM_AgentCell      one agent: limited cell from its neighbours + 4-Gaussian mass and centroid
//   BM_CellMoments    the 4-Gaussian mass and centroid (and area moments) alone, on those cells
//   BM_TeamStep       every agent: own limited cell, centroid and command (the observer-side fast
//                     path; each cell is what the agent would compute from its neighbours), with the
//                     workspace kept across steps (/1) or built afresh (/0)
//   BM_TeamStepThreads  the same shared out over a pool of /threads threads (wall time)
//   BM_TeamStepMap    BM_TeamStep/n/1 on a coverage library's default map scaled to the square:
//                     32 Gaussians of σ uniform in [40, 50]·side/1024 (mixture_bench at 1024 m)
//   BM_CgalDelaunay   CGAL Delaunay_triangulation_2 (Epick), range insert with spatial sort
// n random agents in a square of side 10·√n m (one per 100 m²), r = 8 m: about 8 agents within
// 2r, 6 Voronoi neighbours. Run: build/release/bench/coverage_bench --benchmark_filter=...
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "voroswarm/coverage/agent_step.hpp"
#include "voroswarm/coverage/metrics.hpp"
#include "voroswarm/geometry/spatial_grid.hpp"
#include "voroswarm/geometry/team_cells.hpp"

namespace voroswarm {
namespace {

constexpr double kRange_m = 8.0;

struct World {
  geometry::ConvexPolygon domain;
  density::Density density;
  std::vector<Vec2> positions;
  coverage::CoverageProblem problem() const { return {&domain, &density, kRange_m, {}}; }
};

World make_world(std::size_t n, bool map = false) {
  const double side = 10.0 * std::sqrt(static_cast<double>(n));
  World w{geometry::ConvexPolygon::rectangle(0, 0, side, side), {}, {}};
  w.density.uniform_weight = 0.0;
  if (map) {
    std::mt19937_64 map_rng(2024);
    std::uniform_real_distribution<double> in_map(0.0, side), sigma(40.0, 50.0);
    for (int k = 0; k < 32; ++k) {
      const Vec2 mean(in_map(map_rng), in_map(map_rng));
      w.density.gaussians.push_back(density::Gaussian::isotropic(mean, sigma(map_rng) * side / 1024.0, 1.0));
    }
  } else {
    const double sigma = side / 8.0;
    for (const Vec2& mean : {Vec2(0.25, 0.25), Vec2(0.75, 0.3), Vec2(0.5, 0.75), Vec2(0.2, 0.7)})
      w.density.gaussians.push_back(density::Gaussian::isotropic(side * mean, sigma, 1.0));
  }
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, side);
  w.positions.resize(n);
  for (Vec2& p : w.positions) p = {u(rng), u(rng)};
  return w;
}

// Each agent's LocalView: every agent within 2r, as a perfect radio of that range would deliver
// (for the first 4096 agents, spread over the whole square).
std::vector<coverage::LocalView> local_views(const World& w) {
  const geometry::SpatialGrid grid(w.positions, 2.0 * kRange_m);
  std::vector<coverage::LocalView> views(std::min<std::size_t>(w.positions.size(), 4096));
  for (std::size_t i = 0; i < views.size(); ++i) {
    views[i].self_id = static_cast<std::int32_t>(i);
    views[i].p_W = w.positions[i];
    for (std::int64_t ring = 0; ring <= 1; ++ring)
      grid.for_each_in_ring(grid.column_of(w.positions[i]), grid.row_of(w.positions[i]), ring,
                            [&](std::uint32_t j, const Vec2& q) {
                              if (j != i && (q - w.positions[i]).norm() < 2 * kRange_m)
                                views[i].neighbours.push_back({static_cast<std::int32_t>(j), q});
                            });
  }
  return views;
}

void BM_AgentCell(benchmark::State& state) {
  const World w = make_world(static_cast<std::size_t>(state.range(0)));
  const coverage::CoverageProblem problem = w.problem();
  const std::vector<coverage::LocalView> views = local_views(w);
  geometry::CellWorkspace workspace;
  geometry::Cell cell;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(coverage::agent_step(problem, views[k], workspace, cell));
    k = k + 1 == views.size() ? 0 : k + 1;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_CellMoments(benchmark::State& state) {
  const World w = make_world(static_cast<std::size_t>(state.range(0)));
  const std::vector<coverage::LocalView> views = local_views(w);
  std::vector<geometry::Cell> cells(views.size());
  geometry::CellWorkspace workspace;
  for (std::size_t k = 0; k < views.size(); ++k)
    geometry::build_cell(w.domain, views[k].self_id, views[k].p_W, views[k].neighbours, kRange_m, workspace, cells[k]);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(density::density_and_area_moments(cells[k], w.density, false));
    k = k + 1 == cells.size() ? 0 : k + 1;
  }
  state.SetItemsProcessed(state.iterations());
}

void team_step(benchmark::State& state, bool map) {
  const World w = make_world(static_cast<std::size_t>(state.range(0)), map);
  const coverage::CoverageProblem problem = w.problem();
  std::vector<Vec2> velocity(w.positions.size());
  geometry::TeamCellsWorkspace workspace;  // kept across steps, as a control loop keeps it
  for (auto _ : state) {
    // The cell carries p_i (its centre): agents come in spatial order, so reading w.positions[i]
    // would be a cache miss per agent.
    geometry::TeamCellsWorkspace fresh;
    fill_from_team_cells(
        w.domain, w.positions, kRange_m, state.range(1) != 0 ? workspace : fresh, std::span<Vec2>(velocity),
        [&](const geometry::Cell& cell, Vec2& v) { v = command_for_cell(problem, cell.center_W, cell).velocity_W; });
    benchmark::DoNotOptimize(velocity.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_TeamStep(benchmark::State& state) { team_step(state, false); }
void BM_TeamStepMap(benchmark::State& state) { team_step(state, true); }

// The batch call of the Python bindings (voroswarm.cell_moments): every agent's limited cell
// summarized (area, mass, centroid), the workspace built afresh as each Python call builds it.
void BM_SummarizeTeamCells(benchmark::State& state) {
  const World w = make_world(static_cast<std::size_t>(state.range(0)));
  std::vector<coverage::AgentCellSummary> out(w.positions.size());
  for (auto _ : state) {
    geometry::TeamCellsWorkspace workspace;
    coverage::summarize_team_cells(w.domain, w.density, w.positions, kRange_m, workspace, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_TeamStepThreads(benchmark::State& state) {
  const World w = make_world(static_cast<std::size_t>(state.range(0)));
  const coverage::CoverageProblem problem = w.problem();
  std::vector<Vec2> velocity(w.positions.size());
  geometry::TeamCellsWorkspace workspace;
  parallel::ThreadPool pool(static_cast<std::size_t>(state.range(1)));
  for (auto _ : state) {
    fill_from_team_cells(
        w.domain, w.positions, kRange_m, workspace, std::span<Vec2>(velocity),
        [&](const geometry::Cell& cell, Vec2& v) { v = command_for_cell(problem, cell.center_W, cell).velocity_W; }, &pool);
    benchmark::DoNotOptimize(velocity.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_CgalDelaunay(benchmark::State& state) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const World w = make_world(static_cast<std::size_t>(state.range(0)));
  std::vector<Kernel::Point_2> points;
  for (const Vec2& p : w.positions) points.emplace_back(p.x(), p.y());
  for (auto _ : state) {
    CGAL::Delaunay_triangulation_2<Kernel> dt(points.begin(), points.end());
    benchmark::DoNotOptimize(dt.number_of_faces());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

BENCHMARK(BM_AgentCell)->Arg(100)->Arg(10'000)->Arg(1'000'000);
BENCHMARK(BM_CellMoments)->Arg(100)->Arg(10'000)->Arg(1'000'000);
// On a shared machine the fastest of several repetitions is the steadiest figure for the ratio
// (run with --benchmark_repetitions=N): "min" is reported beside mean and median.
double fastest(const std::vector<double>& times) { return *std::min_element(times.begin(), times.end()); }

// Second argument: 1 keeps the workspace across steps (what a control loop does), 0 builds it
// afresh every step (the one-shot call).
BENCHMARK(BM_TeamStep)->ArgsProduct({{100, 1'000, 10'000, 100'000, 1'000'000}, {1}})->Args({1'000'000, 0})
    ->Unit(benchmark::kMillisecond)->ComputeStatistics("min", fastest);
BENCHMARK(BM_TeamStepMap)->ArgsProduct({{10'000, 1'000'000}, {1}})->Unit(benchmark::kMillisecond)->ComputeStatistics("min", fastest);
BENCHMARK(BM_SummarizeTeamCells)->Arg(100'000)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", fastest);
BENCHMARK(BM_TeamStepThreads)->ArgsProduct({{1'000'000}, {1, 2}})->ArgNames({"n", "threads"})->UseRealTime()
    ->Unit(benchmark::kMillisecond)->ComputeStatistics("min", fastest);
BENCHMARK(BM_CgalDelaunay)->RangeMultiplier(10)->Range(100, 1'000'000)->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", fastest);

}  // namespace
}  // namespace voroswarm

BENCHMARK_MAIN();
