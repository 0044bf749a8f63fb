// The safety filter's solve per drone per tick (thesis 4.2.4.1): a drone with k neighbours at
// random between 2.5 and 8 m (many of their constraints binding), a nominal command of 3 m/s in a
// random direction, 0.05 m position noise, beacons 0.05 s old, D_s = 2 m, γ = 5. Each iteration
// is one tick on a fresh random configuration, warm-started from the previous tick as in a run;
// the counters give the median, the 99.9th and 99.99th percentiles and the worst tick over the
// iterations (the worst is at the mercy of the machine: one interrupt in a tick is 100 µs here),
// and worst_config_us, the costliest configuration's fastest solve over its many repeats: the
// solver's own worst case with the machine's interruptions taken out.
// The cluster variant adds a member's formation terms (two mates: link range 10 m, CLF with its
// slack, a third variable) and two obstacles, the full problem of thesis eq. 4.21.
// Run: taskset -c 1 build/release/bench/safety_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "voroswarm/agent/safety_filter.hpp"

namespace voroswarm {
namespace {

void run_filter(benchmark::State& state, bool in_cluster) {
  const auto k = static_cast<std::size_t>(state.range(0));
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> radius(2.5, 8.0), angle(0.0, 2.0 * std::numbers::pi);
  constexpr std::size_t kConfigurations = 256;
  std::vector<coverage::LocalView> views(kConfigurations);
  std::vector<Vec2> nominal(kConfigurations);
  for (std::size_t c = 0; c < kConfigurations; ++c) {
    views[c].p_W = Vec2::Zero();
    for (std::size_t j = 0; j < k; ++j) {
      const double r = radius(rng), a = angle(rng);
      views[c].neighbours.push_back({static_cast<std::int32_t>(j + 1), Vec2(r * std::cos(a), r * std::sin(a))});
      views[c].neighbour_stamps_s.push_back(-0.05);
    }
    const double a = angle(rng);
    nominal[c] = 3.0 * Vec2(std::cos(a), std::sin(a));
  }
  agent::SafetyConfig config;
  config.enabled = true;
  agent::SafetyFilter filter;
  const std::vector<agent::MateTerm> mates = {{0, 8.66}, {1, 8.66}};  // the first two neighbours
  const std::vector<agent::Obstacle> rocks = {{Vec2(3.0, 1.0), 1.0}, {Vec2(-2.0, 4.0), 0.5}};
  const agent::FormationTerms terms = in_cluster ? agent::FormationTerms{mates, 10.0, 0.1, 1.0} : agent::FormationTerms{};
  const std::span<const agent::Obstacle> obstacles = in_cluster ? std::span<const agent::Obstacle>(rocks) : std::span<const agent::Obstacle>();
  std::vector<double> tick_us, best_us(kConfigurations, std::numeric_limits<double>::infinity());
  tick_us.reserve(1 << 20);
  std::size_t c = 0, active = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const agent::SafetyOutcome& out = filter.filter(config, nominal[c], views[c], obstacles, 0.0, 3.0, 0.1, 0.05, terms);
    benchmark::DoNotOptimize(out.velocity_W.data());
    tick_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    best_us[c] = std::min(best_us[c], tick_us.back());
    active += static_cast<std::size_t>(out.active);
    c = c + 1 == kConfigurations ? 0 : c + 1;
  }
  std::sort(tick_us.begin(), tick_us.end());
  state.counters["median_us"] = tick_us[tick_us.size() / 2];
  state.counters["p999_us"] = tick_us[tick_us.size() * 999 / 1000];
  state.counters["p9999_us"] = tick_us[tick_us.size() * 9999 / 10000];
  state.counters["worst_us"] = tick_us.back();
  state.counters["worst_config_us"] = *std::max_element(best_us.begin(), best_us.end());
  state.counters["active"] = static_cast<double>(active) / static_cast<double>(tick_us.size());
}

void BM_SafetyFilter(benchmark::State& state) { run_filter(state, false); }
void BM_SafetyFilterInCluster(benchmark::State& state) { run_filter(state, true); }

BENCHMARK(BM_SafetyFilter)->Arg(6)->Arg(30);
BENCHMARK(BM_SafetyFilterInCluster)->Arg(6)->Arg(30);

}  // namespace
}  // namespace voroswarm

BENCHMARK_MAIN();
