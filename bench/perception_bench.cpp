// Triangulation of one target from n drones' bearings (thesis 4.6): the start search, Ceres'
// Levenberg–Marquardt with the Cauchy loss, and the covariance. Six drones at 15 m on a 45 m ring
// around the target, 0.005 rad of angle noise; with a false detection among them in the
// `/outlier` variant. Each iteration solves one fresh draw of the noise (64 draws cycled).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "voroswarm/perception/triangulation.hpp"

namespace voroswarm::perception {
namespace {

std::vector<std::vector<Observation>> noisy_view_sets(int n, bool outlier) {
  const Vec3 target(5.0, 8.0, 0.0);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<std::vector<Observation>> sets(64);
  for (auto& views : sets) {
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      const Vec3 p(target.x() + 45.0 * std::cos(a), target.y() + 45.0 * std::sin(a), 15.0);
      const Vec3 aim = outlier && i == 0 ? Vec3(target.x() + 30.0, target.y(), 0.0) : target;
      Bearing b = bearing_of(aim - p);
      b.azimuth_rad += noise(rng);
      b.elevation_rad += noise(rng);
      views.push_back(Observation{p, b, 0.0});
    }
  }
  return sets;
}

void BM_Triangulate(benchmark::State& state) {
  const auto sets = noisy_view_sets(static_cast<int>(state.range(0)), state.range(1) != 0);
  Triangulator triangulator;
  const TriangulationConfig config;
  std::size_t k = 0;
  for (auto _ : state) {
    const Triangulation t = triangulator.solve(sets[k++ % sets.size()], 0.0, config);
    benchmark::DoNotOptimize(t.x_W);
  }
}
BENCHMARK(BM_Triangulate)->ArgNames({"views", "outlier"})->Args({2, 0})->Args({3, 0})->Args({6, 0})->Args({6, 1})->Args({12, 0})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace voroswarm::perception

BENCHMARK_MAIN();
