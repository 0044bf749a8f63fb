// Simulator throughput.
//   BM_Simulation/n    the world alone: n single-integrator agents, integration 100 Hz, controller
//                      and beacons 10 Hz, position noise 1 m, radio range 2r; one simulated second
//                      per iteration. Counter sim_s_per_s = real-time factor.
//   BM_RunScenario/n   the same through run_scenario: plus the observer (H, A, E, E_CVT at 1 Hz).
//   BM_QuadrotorSimulation/n  the same world with quadrotors: physics (RK4) 500 Hz, geometric
//                      controller 100 Hz, coverage 10 Hz; one simulated second per iteration.
//   BM_DecentralizedStep/n  the step a peer library reports: on a 1024 × 1024 m square with a
//                      4-Gaussian mixture, every one of n agents builds its own unlimited Voronoi
//                      cell from the positions of all the others, integrates it and sets its command.
// n agents start uniformly spread, one per 100 m², r = 8 m, 4 Gaussians of σ = side/8.
// Run: build/release/bench/sim_bench
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "voroswarm/coverage/agent_step.hpp"
#include "voroswarm/sim/run.hpp"
#include "voroswarm/sim/simulation.hpp"

namespace voroswarm {
namespace {

density::Density four_gaussians(double side) {
  density::Density d;
  d.uniform_weight = 0.0;
  for (const Vec2& mean : {Vec2(0.25, 0.25), Vec2(0.75, 0.3), Vec2(0.5, 0.75), Vec2(0.2, 0.7)})
    d.gaussians.push_back(density::Gaussian::isotropic(side * mean, side / 8.0, 1.0));
  return d;
}

std::vector<Vec2> uniform_positions(std::size_t n, double side) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, side);
  std::vector<Vec2> p(n);
  for (Vec2& q : p) q = {u(rng), u(rng)};
  return p;
}

scenario::Scenario bench_scenario(std::size_t n, double duration_s) {
  const double side = 10.0 * std::sqrt(static_cast<double>(n)), range = 8.0;
  scenario::Scenario s(
      scenario::CoverageScenario{geometry::ConvexPolygon::rectangle(0, 0, side, side), four_gaussians(side), range, {}});
  s.duration_s = duration_s;
  s.time_step_s = 0.01;
  s.metrics_rate_hz = 1.0;
  s.team.positions_W = uniform_positions(n, side);
  s.team.count = static_cast<std::int32_t>(n);
  s.controller.law.max_speed = 2.0;
  s.radio.range_m = 2 * range;
  s.noise.position_m = 1.0;
  return s;
}

void BM_Simulation(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  sim::Simulation sim(bench_scenario(n, 1e9));
  for (int k = 0; k < 100; ++k) sim.step();  // warm-up: buffers reach their working size
  for (auto _ : state)
    for (int k = 0; k < 100; ++k) sim.step();
  state.counters["sim_s_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["agent_ticks_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * 10 * state.range(0)), benchmark::Counter::kIsRate);
}

void BM_QuadrotorSimulation(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  scenario::Scenario s = bench_scenario(n, 1e9);
  s.time_step_s = 0.002;
  s.vehicle.model = scenario::VehicleModel::quadrotor;
  s.vehicle.takeoff = false;  // measure the coverage phase
  sim::Simulation sim(s);
  for (int k = 0; k < 500; ++k) sim.step();  // warm-up
  for (auto _ : state)
    for (int k = 0; k < 500; ++k) sim.step();
  state.counters["sim_s_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RunScenario(benchmark::State& state) {
  const scenario::Scenario s = bench_scenario(static_cast<std::size_t>(state.range(0)), 5.0);
  for (auto _ : state) benchmark::DoNotOptimize(sim::run_scenario(s));
  state.counters["sim_s_per_s"] = benchmark::Counter(5.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_DecentralizedStep(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const double side = 1024.0;
  const geometry::ConvexPolygon domain = geometry::ConvexPolygon::rectangle(0, 0, side, side);
  const density::Density density = four_gaussians(side);
  const coverage::CoverageProblem problem{&domain, &density, geometry::kUnlimitedRange, {}};
  const std::vector<Vec2> p = uniform_positions(n, side);
  std::vector<coverage::LocalView> views(n);
  for (std::size_t i = 0; i < n; ++i) {
    views[i].self_id = static_cast<std::int32_t>(i);
    views[i].p_W = p[i];
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) views[i].neighbours.push_back({static_cast<std::int32_t>(j), p[j]});
  }
  geometry::CellWorkspace workspace;
  geometry::Cell cell;
  std::vector<Vec2> velocity(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) velocity[i] = coverage::agent_step(problem, views[i], workspace, cell).velocity_W;
    benchmark::DoNotOptimize(velocity.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

BENCHMARK(BM_Simulation)->Arg(64)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QuadrotorSimulation)->Arg(16)->Arg(200)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RunScenario)->Arg(64)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DecentralizedStep)->Arg(32)->Arg(128)->Arg(512)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace voroswarm

BENCHMARK_MAIN();
