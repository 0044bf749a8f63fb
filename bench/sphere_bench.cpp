// Spherical Voronoi cells of n uniform random sites on the whole sphere: by the sweep (the
// Delaunay triangles alone, with their dual vertices, and the cells); every site's cell by
// bisector clipping, from its nearby sites (build_sphere_cells) and, for small n, against all the
// others (O(n²)); against CGAL's Delaunay triangulation on the sphere plus one pass over its faces
// for the dual (Voronoi) vertices. Run: taskset -c 1 build/release/bench/sphere_bench
#include <benchmark/benchmark.h>

#include <CGAL/Delaunay_triangulation_on_sphere_2.h>
#include <CGAL/Delaunay_triangulation_on_sphere_traits_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <random>
#include <vector>

#include "voroswarm/geometry/sphere/sphere_sweep.hpp"
#include "voroswarm/geometry/sphere/sphere_team_cells.hpp"
#include "voroswarm/geometry/sphere/spherical_cell.hpp"

namespace voroswarm {
namespace {

std::vector<Vec3> random_sites(std::size_t n) {
  std::mt19937_64 rng(n);
  std::normal_distribution<double> g;
  std::vector<Vec3> out;
  while (out.size() < n) {
    const Vec3 v(g(rng), g(rng), g(rng));
    if (v.norm() > 1e-3) out.push_back(v.normalized());
  }
  return out;
}

void BM_ClippedCells(benchmark::State& state) {
  const std::vector<Vec3> sites = random_sites(static_cast<std::size_t>(state.range(0)));
  std::vector<Vec3> others, scratch;
  geometry::sphere::SphericalCell cell;
  for (auto _ : state) {
    std::size_t vertices = 0;
    for (std::size_t i = 0; i < sites.size(); ++i) {
      others.assign(sites.begin(), sites.end());
      others.erase(others.begin() + static_cast<std::ptrdiff_t>(i));
      geometry::sphere::voronoi_cell(sites[i], others, nullptr, cell, scratch);
      vertices += cell.polygon.vertices.size();
    }
    benchmark::DoNotOptimize(vertices);
  }
}

void BM_GridCells(benchmark::State& state) {
  const std::vector<Vec3> sites = random_sites(static_cast<std::size_t>(state.range(0)));
  std::vector<geometry::sphere::SphericalCell> cells;
  for (auto _ : state) {
    geometry::sphere::build_sphere_cells(sites, nullptr, cells);
    benchmark::DoNotOptimize(cells.data());
  }
}

void BM_SweepCells(benchmark::State& state) {
  const std::vector<Vec3> sites = random_sites(static_cast<std::size_t>(state.range(0)));
  std::vector<geometry::sphere::SphericalCell> cells;
  for (auto _ : state) {
    geometry::sphere::sweep_sphere_cells(sites, cells);
    benchmark::DoNotOptimize(cells.data());
  }
}

void BM_SweepDelaunay(benchmark::State& state) {
  const std::vector<Vec3> sites = random_sites(static_cast<std::size_t>(state.range(0)));
  std::vector<std::array<std::int32_t, 3>> triangles;
  for (auto _ : state) {
    geometry::sphere::sweep_delaunay(sites, triangles);
    double sum = 0.0;  // the dual vertices, as for CGAL below
    for (const auto& t : triangles) sum += (sites[t[1]] - sites[t[0]]).cross(sites[t[2]] - sites[t[0]]).normalized().x();
    benchmark::DoNotOptimize(sum);
  }
}

void BM_CgalDelaunayOnSphere(benchmark::State& state) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Traits = CGAL::Delaunay_triangulation_on_sphere_traits_2<Kernel>;
  using Dtos = CGAL::Delaunay_triangulation_on_sphere_2<Traits>;
  std::vector<Traits::Point_on_sphere_2> points;
  for (const Vec3& s : random_sites(static_cast<std::size_t>(state.range(0)))) points.emplace_back(s.x(), s.y(), s.z());
  for (auto _ : state) {
    Dtos dt(points.begin(), points.end());
    double sum = 0.0;
    for (auto f = dt.all_faces_begin(); f != dt.all_faces_end(); ++f) sum += dt.dual_on_sphere(f).x();
    benchmark::DoNotOptimize(sum);
  }
}

BENCHMARK(BM_ClippedCells)->Arg(1000)->Arg(3000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridCells)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweepCells)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SweepDelaunay)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CgalDelaunayOnSphere)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace voroswarm

BENCHMARK_MAIN();
