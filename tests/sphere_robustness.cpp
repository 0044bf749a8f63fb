// A seeded robustness run of the spherical cells (geometry::sphere::build_sphere_cells, or the sweep) over
// random and degenerate site sets: uniform, all in one hemisphere, the vertices of the Platonic
// solids (co-circular), latitude rings and a great circle (many co-circular), near-duplicates
// 1e-12 … 1e-6 apart, tight clusters, and one to four sites; each set turned by a random rotation.
// Every set is checked against facts the construction does not use: the cells tile the sphere
// (areas sum to 4π), every vertex is a unit vector no nearer another site than its own and on the
// boundary with at least one other, and random points lie in the cell of their nearest site; each
// to within what the rounding of a bisector allows (64 ε over the distance of its two sites).
//   build/release/tests/sphere_robustness [--inputs N] [--seed S] [--max-sites M] [--construction sweep|clip]
//                                         [--input K (only input K, its sites printed)]
// prints a line per kind and exits 1 on any failure (naming the seed and the input).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "voroswarm/geometry/sphere/sphere_sweep.hpp"
#include "voroswarm/geometry/sphere/sphere_team_cells.hpp"

namespace voroswarm::geometry::sphere {
namespace {

enum Kind { kUniform, kHemisphere, kPlatonic, kRings, kGreatCircle, kNearDuplicates, kClusters, kFew, kKinds };
constexpr const char* kKindNames[kKinds] = {"uniform",        "one hemisphere", "platonic solids", "latitude rings",
                                            "a great circle", "near-duplicates", "clusters",       "one to four sites"};

Vec3 random_direction(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  for (;;) {
    const Vec3 v(g(rng), g(rng), g(rng));
    if (v.norm() > 1e-3) return v.normalized();
  }
}

std::vector<Vec3> platonic(int which) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v;
  auto signs = [&](double a, double b, double c) {  // every sign choice of (a, b, c), without repeats
    for (double sa : {-1.0, 1.0})
      for (double sb : {-1.0, 1.0})
        for (double sc : {-1.0, 1.0}) {
          const Vec3 p(sa * a, sb * b, sc * c);
          if (std::none_of(v.begin(), v.end(), [&](const Vec3& q) { return (q - p.normalized()).norm() < 1e-12; }))
            v.push_back(p.normalized());
        }
  };
  switch (which) {
    case 0: v = {Vec3(1, 1, 1).normalized(), Vec3(1, -1, -1).normalized(), Vec3(-1, 1, -1).normalized(), Vec3(-1, -1, 1).normalized()}; break;
    case 1: v = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()}; break;
    case 2: signs(1, 1, 1); break;
    case 3: signs(0, 1, phi), signs(1, phi, 0), signs(phi, 0, 1); break;
    default: signs(1, 1, 1), signs(0, 1 / phi, phi), signs(1 / phi, phi, 0), signs(phi, 0, 1 / phi); break;
  }
  return v;
}

std::vector<Vec3> make_sites(Kind kind, std::size_t max_sites, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto some = [&](double lo) { return static_cast<std::size_t>(std::exp(std::log(lo) + unit(rng) * (std::log(static_cast<double>(max_sites)) - std::log(lo)))); };
  std::vector<Vec3> s;
  switch (kind) {
    case kUniform: for (std::size_t n = some(1), k = 0; k < n; ++k) s.push_back(random_direction(rng)); break;
    case kHemisphere:
      for (std::size_t n = some(1), k = 0; k < n; ++k) {
        const Vec3 v = random_direction(rng);
        s.push_back(v.z() < 0.0 ? Vec3(v.x(), v.y(), -v.z()) : v);
      }
      break;
    case kPlatonic: s = platonic(static_cast<int>(rng() % 5)); break;
    case kRings: {
      const int rings = 1 + static_cast<int>(rng() % 6), per_ring = 3 + static_cast<int>(rng() % 12);
      for (int r = 0; r < rings; ++r) {
        const double z = -0.9 + 1.8 * (r + 0.5) / rings, rho = std::sqrt(1.0 - z * z);
        for (int k = 0; k < per_ring; ++k) {
          const double a = 2.0 * std::numbers::pi * k / per_ring;
          s.emplace_back(rho * std::cos(a), rho * std::sin(a), z);
        }
      }
      if (rng() % 2) s.push_back(Vec3::UnitZ());
      if (rng() % 2) s.push_back(-Vec3::UnitZ());
      break;
    }
    case kGreatCircle: {
      const int n = 2 + static_cast<int>(rng() % 30);
      for (int k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * (rng() % 2 ? k / static_cast<double>(n) : unit(rng));
        s.emplace_back(std::cos(a), std::sin(a), 0.0);
      }
      for (int extra = static_cast<int>(rng() % 3); extra > 0; --extra) s.push_back(random_direction(rng));
      break;
    }
    case kNearDuplicates:
      for (std::size_t n = some(2), k = 0; k < n; ++k) {
        const Vec3 p = random_direction(rng);
        s.push_back(p);
        if (k % 2 == 0) s.push_back((p + std::pow(10.0, -12.0 + 6.0 * unit(rng)) * random_direction(rng).cross(p).normalized()).normalized());
      }
      break;
    case kClusters:
      for (int c = 1 + static_cast<int>(rng() % 4); c > 0; --c) {
        const Vec3 centre = random_direction(rng);
        const double spread = std::pow(10.0, -6.0 + 5.0 * unit(rng));
        for (std::size_t n = some(2), k = 0; k < n; ++k) s.push_back((centre + spread * random_direction(rng)).normalized());
      }
      break;
    default: for (std::size_t n = 1 + rng() % 4, k = 0; k < n; ++k) s.push_back(random_direction(rng)); break;
  }
  // A random rotation, so that nothing lines up with the grid or the axes.
  const Vec3 a = random_direction(rng), b = a.cross(random_direction(rng)).normalized();
  Eigen::Matrix3d R;
  R << a, b, a.cross(b);
  for (Vec3& v : s) v = (R * v).normalized();
  return s;
}

// Coincident sites (closer than kCoincidentChord) share a region: the check keeps the first.
std::string check(const std::vector<Vec3>& sites, bool sweep, std::mt19937_64& rng) {
  std::vector<SphericalCell> cells;
  if (sweep) sweep_sphere_cells(sites, cells);
  else build_sphere_cells(sites, nullptr, cells);
  if (cells.size() != sites.size()) return "one cell per site";
  double area = 0.0;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const SphericalCell& c = cells[i];
    const double a = c.area();
    if (!std::isfinite(a) || a < -1e-15) return "cell " + std::to_string(i) + ": area " + std::to_string(a);
    area += a;
    for (const Vec3& v : c.polygon.vertices) {
      if (!v.allFinite() || std::abs(v.norm() - 1.0) > 1e-12) return "cell " + std::to_string(i) + ": a vertex off the sphere";
      // A bisector's normal p − q carries rounding of about ε / |p − q| in direction: so much
      // may a vertex stray towards the other site.
      const double own = (v - sites[i]).norm();
      double nearest_other = 4.0, slack = 0.0;
      for (std::size_t j = 0; j < sites.size(); ++j) {
        const double apart = (sites[j] - sites[i]).norm();
        if (j == i || apart < kCoincidentChord) continue;
        const double d = (v - sites[j]).norm();
        if (d < nearest_other) nearest_other = d, slack = 1e-9 + 64.0 * std::numeric_limits<double>::epsilon() / apart;
      }
      if (own > nearest_other + slack) return "cell " + std::to_string(i) + ": a vertex nearer another site by " + std::to_string(own - nearest_other);
      if (nearest_other > own + 1e-7) return "cell " + std::to_string(i) + ": a vertex inside the region";
    }
  }
  if (std::abs(area - 4.0 * std::numbers::pi) > 1e-9 * (1.0 + static_cast<double>(sites.size()))) return "areas sum to " + std::to_string(area);
  auto in_cell = [&](const Vec3& q, std::size_t i) {
    const SphericalCell& c = cells[i];
    const std::vector<Vec3>& v = c.polygon.vertices;
    for (std::size_t e = 0; e < v.size(); ++e)
      if (q.dot(v[e].cross(v[e + 1 == v.size() ? 0 : e + 1])) < -1e-9) return false;
    return c.whole_sphere || !v.empty();
  };
  for (int k = 0; k < 20; ++k) {  // a random point is in its nearest site's cell, or one as near within the rounding
    const Vec3 q = random_direction(rng);
    std::size_t best = 0;
    for (std::size_t j = 1; j < sites.size(); ++j)
      if ((q - sites[j]).norm() < (q - sites[best]).norm()) best = j;
    if (in_cell(q, best)) continue;
    bool found = false;
    for (std::size_t j = 0; j < sites.size() && !found; ++j) {
      const double apart = (sites[j] - sites[best]).norm();
      const double slack = 1e-9 + 64.0 * std::numeric_limits<double>::epsilon() / std::max(apart, kCoincidentChord);
      found = j != best && (q - sites[j]).norm() <= (q - sites[best]).norm() + slack && in_cell(q, j);
    }
    if (!found) return "a point outside its nearest site's cell";
  }
  return {};
}

}  // namespace
}  // namespace voroswarm::geometry::sphere

int main(int argc, char** argv) {
  using namespace voroswarm::geometry::sphere;
  long inputs = 100'000, seed = 1, only = -1;
  std::size_t max_sites = 300;
  bool sweep = false;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string_view key = argv[a];
    if (key == "--construction") {
      if (std::string_view(argv[a + 1]) != "sweep" && std::string_view(argv[a + 1]) != "clip")
        return std::fprintf(stderr, "sphere_robustness: --construction: expected sweep or clip, got %s\n", argv[a + 1]), 2;
      sweep = std::string_view(argv[a + 1]) == "sweep";
      continue;
    }
    const long value = std::strtol(argv[a + 1], nullptr, 10);
    if (key == "--inputs") inputs = value;
    else if (key == "--seed") seed = value;
    else if (key == "--input") only = value;
    else if (key == "--max-sites") max_sites = static_cast<std::size_t>(std::max(4L, value));
    else return std::fprintf(stderr, "sphere_robustness: unknown option %s\n", argv[a]), 2;
  }
  long done[kKinds] = {}, failed[kKinds] = {};
  for (long k = only < 0 ? 0 : only; k < (only < 0 ? inputs : only + 1); ++k) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 1'000'003u + static_cast<std::uint64_t>(k));
    const auto kind = static_cast<Kind>(k % kKinds);
    const std::vector<voroswarm::Vec3> sites = make_sites(kind, max_sites, rng);
    if (only >= 0)
      for (const voroswarm::Vec3& v : sites) std::printf("site %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
    const std::string problem = check(sites, sweep, rng);
    ++done[kind];
    if (!problem.empty()) {
      ++failed[kind];
      if (failed[kind] <= 3) std::fprintf(stderr, "seed %ld input %ld (%s, %zu sites): %s\n", seed, k, kKindNames[kind], sites.size(), problem.c_str());
    }
  }
  long total_failed = 0;
  for (int k = 0; k < kKinds; ++k) {
    std::printf("%-18s %8ld inputs %6ld failures\n", kKindNames[k], done[k], failed[k]);
    total_failed += failed[k];
  }
  std::printf("%ld inputs, %ld failures\n", inputs, total_failed);
  return total_failed == 0 ? 0 : 1;
}
