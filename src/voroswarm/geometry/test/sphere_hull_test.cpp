// Spherical Voronoi cells against an independent construction: the Delaunay triangulation of
// points on a sphere is their 3-D convex hull (CGAL's convex_hull_3), and the Voronoi vertices
// are the outward normals of its facets. Each site's cell, clipped from bisectors alone, must have
// exactly the circumcentres of the facets around the site as its vertices, and the cells must
// cover the sphere (areas summing to 4π).
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <random>

#include "voroswarm/geometry/sphere/sphere_sweep.hpp"
#include "voroswarm/geometry/sphere/sphere_team_cells.hpp"
#include "voroswarm/geometry/sphere/spherical_cell.hpp"

namespace voroswarm::geometry::sphere {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

// For each site, the distinct circumcentres of the hull facets around it.
std::vector<std::vector<Vec3>> hull_voronoi_vertices(const std::vector<Vec3>& sites) {
  std::vector<Point> points;
  std::map<std::tuple<double, double, double>, std::size_t> index;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    points.emplace_back(sites[i].x(), sites[i].y(), sites[i].z());
    index[{sites[i].x(), sites[i].y(), sites[i].z()}] = i;
  }
  Mesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull);
  std::vector<std::vector<Vec3>> out(sites.size());
  for (const Mesh::Face_index f : hull.faces()) {
    std::vector<Vec3> corner;
    std::vector<std::size_t> ids;
    for (const Mesh::Vertex_index v : hull.vertices_around_face(hull.halfedge(f))) {
      const Point& p = hull.point(v);
      corner.emplace_back(p.x(), p.y(), p.z());
      ids.push_back(index.at({p.x(), p.y(), p.z()}));
    }
    const Vec3 centre = (corner[1] - corner[0]).cross(corner[2] - corner[0]).normalized();  // outward: faces are ccw
    for (const std::size_t i : ids) {
      bool known = false;
      for (const Vec3& c : out[i]) known = known || (c - centre).norm() < 1e-9;
      if (!known) out[i].push_back(centre);
    }
  }
  return out;
}

void expect_cells_match_the_hull(const std::vector<Vec3>& sites, const std::string& what) {
  const std::vector<std::vector<Vec3>> expected = hull_voronoi_vertices(sites);
  std::vector<Vec3> others, scratch;
  SphericalCell cell;
  double area = 0.0;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    others.clear();
    for (std::size_t j = 0; j < sites.size(); ++j)
      if (j != i) others.push_back(sites[j]);
    voronoi_cell(sites[i], others, nullptr, cell, scratch);
    area += cell.area();
    // Every circumcentre is a vertex of the cell, and every vertex of the cell is a circumcentre
    // or a point the clip put on an edge's middle (on the cell's boundary great circle).
    for (const Vec3& c : expected[i]) {
      double nearest = 10.0;
      for (const Vec3& v : cell.polygon.vertices) nearest = std::min(nearest, (v - c).norm());
      EXPECT_LT(nearest, 1e-9) << what << ": site " << i << " misses a Voronoi vertex";
    }
    for (const Vec3& v : cell.polygon.vertices) {  // a vertex is equidistant from the site and some other site, no closer one
      const double own = (v - sites[i]).norm();
      for (const Vec3& q : others) EXPECT_GE((v - q).norm(), own - 1e-9) << what << ": site " << i;
    }
  }
  EXPECT_NEAR(area, 4.0 * std::numbers::pi, 1e-10) << what;
}

std::vector<Vec3> random_sites(std::size_t n, std::uint64_t seed, bool one_hemisphere = false) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Vec3> out;
  while (out.size() < n) {
    Vec3 v(g(rng), g(rng), g(rng));
    if (one_hemisphere) v.z() = std::abs(v.z());
    if (v.norm() > 1e-3) out.push_back(v.normalized());
  }
  return out;
}

TEST(SphereHull, RandomSitesMatchTheConvexHull) {
  for (const std::size_t n : {4u, 5u, 10u, 100u, 1000u}) expect_cells_match_the_hull(random_sites(n, n), "random " + std::to_string(n));
  expect_cells_match_the_hull(random_sites(300, 7, true), "one hemisphere");
}

// Co-circular sites: four on each face circle of the cube, five around each icosahedron vertex.
TEST(SphereHull, CubeAndIcosahedronVerticesMatchTheConvexHull) {
  std::vector<Vec3> cube;
  for (int x : {-1, 1})
    for (int y : {-1, 1})
      for (int z : {-1, 1}) cube.push_back(Vec3(x, y, z).normalized());
  expect_cells_match_the_hull(cube, "cube");
  {  // each cube vertex's cell: the spherical triangle of its three face centres, 4π / 8
    std::vector<Vec3> others(cube.begin() + 1, cube.end()), scratch;
    SphericalCell corner;
    voronoi_cell(cube[0], others, nullptr, corner, scratch);
    EXPECT_EQ(corner.polygon.vertices.size(), 3u);
    EXPECT_NEAR(corner.area(), 4.0 * std::numbers::pi / 8.0, 1e-14);
  }
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> ico;
  for (int a : {-1, 1})
    for (int b : {-1, 1}) {
      ico.push_back(Vec3(0, a, b * phi).normalized());
      ico.push_back(Vec3(a, b * phi, 0).normalized());
      ico.push_back(Vec3(b * phi, 0, a).normalized());
    }
  expect_cells_match_the_hull(ico, "icosahedron");
  // Each icosahedron cell is a regular spherical pentagon of 4π / 12.
  std::vector<Vec3> others(ico.begin() + 1, ico.end()), scratch;
  SphericalCell cell;
  voronoi_cell(ico[0], others, nullptr, cell, scratch);
  EXPECT_EQ(cell.polygon.vertices.size(), 5u);
  EXPECT_NEAR(cell.area(), 4.0 * std::numbers::pi / 12.0, 1e-13);
}

// Near-duplicate sites (1e-7 rad apart) and a pair only: the cells still tile the sphere.
TEST(SphereHull, NearDuplicatesAndTwoSitesTileTheSphere) {
  std::vector<Vec3> sites = random_sites(50, 3);
  sites.push_back((sites[0] + Vec3(1e-7, 0, 0)).normalized());
  expect_cells_match_the_hull(sites, "near duplicates");
  std::vector<Vec3> scratch;
  SphericalCell a, b;
  const std::vector<Vec3> pair = random_sites(2, 9);
  voronoi_cell(pair[0], std::span<const Vec3>(&pair[1], 1), nullptr, a, scratch);
  voronoi_cell(pair[1], std::span<const Vec3>(&pair[0], 1), nullptr, b, scratch);
  EXPECT_NEAR(a.area(), 2.0 * std::numbers::pi, 1e-13);
  EXPECT_NEAR(b.area(), 2.0 * std::numbers::pi, 1e-13);
  SphericalCell alone;
  voronoi_cell(pair[0], {}, nullptr, alone, scratch);
  EXPECT_TRUE(alone.whole_sphere);
  EXPECT_NEAR(alone.area(), 4.0 * std::numbers::pi, 1e-15);
}

}  // namespace
}  // namespace voroswarm::geometry::sphere

namespace voroswarm::geometry::sphere {
namespace {

// The grid's cells are the brute force's: the same regions and, from four sites up, the same
// vertices, for random sites on the sphere, in one hemisphere with the hemisphere as domain, and
// co-circular sites.
TEST(SphereTeamCells, TheGridsCellsAreTheBruteForcesCells) {
  const SphericalPolygon up = SphericalPolygon::hemisphere(Vec3::UnitZ());
  std::vector<Vec3> cube;
  for (int x : {-1, 1})
    for (int y : {-1, 1})
      for (int z : {-1, 1}) cube.push_back(Vec3(x, y, z).normalized());
  struct Case {
    std::vector<Vec3> sites;
    const SphericalPolygon* domain;
  };
  const std::vector<Case> cases = {{random_sites(2000, 5), nullptr}, {random_sites(500, 6, true), &up}, {cube, nullptr},
                                   {random_sites(3, 7), nullptr}, {random_sites(1, 8), nullptr}};
  for (const Case& c : cases) {
    std::vector<SphericalCell> fast;
    build_sphere_cells(c.sites, c.domain, fast);
    std::vector<Vec3> others, scratch;
    SphericalCell slow;
    for (std::size_t i = 0; i < c.sites.size(); ++i) {
      others.clear();
      for (std::size_t j = 0; j < c.sites.size(); ++j)
        if (j != i) others.push_back(c.sites[j]);
      voronoi_cell(c.sites[i], others, c.domain, slow, scratch);
      ASSERT_EQ(fast[i].whole_sphere, slow.whole_sphere);
      // The same region: area and first moment (a lune's edge middles may sit elsewhere).
      EXPECT_NEAR(fast[i].area(), slow.area(), 1e-13) << c.sites.size() << " site " << i;
      EXPECT_LT((fast[i].polygon.first_moment() - slow.polygon.first_moment()).norm(), 1e-13) << c.sites.size() << " site " << i;
      if (c.sites.size() < 4) continue;
      ASSERT_EQ(fast[i].polygon.vertices.size(), slow.polygon.vertices.size()) << c.sites.size() << " site " << i;
      for (const Vec3& v : slow.polygon.vertices) {
        double nearest = 10.0;
        for (const Vec3& w : fast[i].polygon.vertices) nearest = std::min(nearest, (v - w).norm());
        EXPECT_LT(nearest, 1e-12) << c.sites.size() << " site " << i;
      }
    }
  }
}

}  // namespace
}  // namespace voroswarm::geometry::sphere

namespace voroswarm::geometry::sphere {
namespace {

// Nineteen sites on a great circle, three of them within 0.09 rad of each other, and two off
// it (a robustness run's input): the cell of the middle one of the three is a thin lune whose
// corners, the circle's poles, lie within rounding of the bisectors of the sites on the circle;
// one of those bisectors only touches the cell there, and a clip that bridged from where the
// boundary "left" to where it came back at the same corner kept a vertex far outside. The grid's
// cells against the convex hull.
TEST(SphereTeamCells, ABisectorThatOnlyTouchesALunesCornersLeavesItWhole) {
  const std::vector<Vec3> sites = {
      {-0.31398113194013938, 0.58744554495657753, -0.74587102135440186},
      {-0.55036595532134436, -0.51214296612051358, 0.65939889101855986},
      {-0.48331620505190054, 0.54271040781169444, -0.68692856920286383},
      {-0.18914163971371911, 0.60683814786625545, -0.77199281241515361},
      {-0.50301492059163722, 0.53592584613031014, -0.67805565930216993},
      {0.42414281103290552, 0.55642635716286681, -0.71448763803411375},
      {0.68322014139824261, 0.44682148371856401, -0.57754722757130983},
      {-0.99736130516076316, 0.049961343120820234, -0.052671540338049383},
      {0.98192598343393078, 0.11140800564262046, -0.15300202396060586},
      {0.99231508607984964, -0.08156799079182879, 0.093045326677511961},
      {0.90556947423452361, -0.26655954396996417, 0.32998475245552389},
      {-0.62087340910811228, -0.48028886521983838, 0.61954726680723138},
      {-0.99749457887527515, 0.048812480423041871, -0.051204559068384004},
      {0.18914163971371928, -0.60683814786625545, 0.7719928124151535},
      {-0.12354742714693484, -0.61156434191767395, 0.78148902035804391},
      {-0.19042061852111597, 0.60669250353895898, -0.77179284409203097},
      {-0.99928303826111509, 0.028354584655808868, -0.02508838322075374},
      {0.43112125645335508, -0.55899439476749124, 0.70827941439279918},
      {-0.98192598343393078, -0.11140800564262052, 0.15300202396060592},
      {-0.99231508607984964, 0.081567990791828707, -0.093045326677511878},
      {0.74735008061276698, -0.14202681069387488, -0.64907337185576874}};
  std::vector<SphericalCell> cells;
  build_sphere_cells(sites, nullptr, cells);
  const std::vector<std::vector<Vec3>> expected = hull_voronoi_vertices(sites);
  double area = 0.0;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    area += cells[i].area();
    for (const Vec3& c : expected[i]) {
      double nearest = 10.0;
      for (const Vec3& v : cells[i].polygon.vertices) nearest = std::min(nearest, (v - c).norm());
      EXPECT_LT(nearest, 1e-9) << "site " << i << " misses a Voronoi vertex";
    }
    for (const Vec3& v : cells[i].polygon.vertices)
      for (const Vec3& q : sites) EXPECT_GE((v - q).norm(), (v - sites[i]).norm() - 1e-9) << "site " << i;
  }
  EXPECT_NEAR(area, 4.0 * std::numbers::pi, 1e-10);
}

std::vector<Vec3> platonic_vertices(bool icosahedron) {
  std::vector<Vec3> out;
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  for (int a : {-1, 1})
    for (int b : {-1, 1}) {
      if (icosahedron) {
        out.push_back(Vec3(0, a, b * phi).normalized());
        out.push_back(Vec3(a, b * phi, 0).normalized());
        out.push_back(Vec3(b * phi, 0, a).normalized());
      } else {
        out.push_back(Vec3(a, b, 1).normalized());
        out.push_back(Vec3(a, b, -1).normalized());
      }
    }
  return out;
}

// In general position the sweep's Delaunay triangles are the hull's facets, one for one, each
// counter-clockwise about its circumcentre, whose circle holds no other site.
TEST(SphereSweep, TrianglesAreTheConvexHullsFacets) {
  for (const std::size_t n : {3u, 4u, 7u, 50u, 2000u}) {
    const std::vector<Vec3> sites = random_sites(n, 100 + n);
    std::vector<std::array<std::int32_t, 3>> triangles;
    sweep_delaunay(sites, triangles);
    ASSERT_EQ(triangles.size(), 2 * n - 4) << n;
    std::vector<Vec3> sweep_centres, hull_centres;
    for (const auto& t : triangles) {
      const Vec3 &a = sites[static_cast<std::size_t>(t[0])], &b = sites[static_cast<std::size_t>(t[1])], &c = sites[static_cast<std::size_t>(t[2])];
      const Vec3 centre = (b - a).cross(c - a).normalized();
      for (const Vec3& q : sites) EXPECT_LE(centre.dot(q), centre.dot(a) + 1e-14) << n << ": a site inside a triangle's circle";
      sweep_centres.push_back(centre);
    }
    if (n < 4) continue;  // three sites span no solid hull
    for (const std::vector<Vec3>& around : hull_voronoi_vertices(sites)) hull_centres.insert(hull_centres.end(), around.begin(), around.end());
    for (const Vec3& c : sweep_centres) {  // every sweep circumcentre is a hull facet's
      double nearest = 10.0;
      for (const Vec3& h : hull_centres) nearest = std::min(nearest, (h - c).norm());
      EXPECT_LT(nearest, 1e-12) << n;
    }
  }
}

// The sweep's cells are the clipped cells: the same area, first moment and vertices, for random
// sites, one hemisphere, the co-circular cube and icosahedron, sites on one great circle, a
// near-duplicate pair, and one to four sites. The two take the bisector of p and q differently
// (the sweep of the directions, the clip of the vectors: normal p − q), a tilt of up to ε over
// |p − q| between them, which a cell's perimeter (up to 2π) turns into area.
TEST(SphereSweep, CellsAreTheClippedCells) {
  std::vector<Vec3> near_pair = random_sites(40, 11);
  near_pair.push_back((near_pair[0] + Vec3(1e-7, 0, 0)).normalized());
  std::vector<Vec3> great_circle;
  for (int k = 0; k < 9; ++k) great_circle.emplace_back(std::cos(0.7 * k * k), std::sin(0.7 * k * k), 0.0);
  const std::vector<std::vector<Vec3>> cases = {random_sites(3000, 12),      random_sites(400, 13, true), platonic_vertices(false),
                                                platonic_vertices(true),     great_circle,                near_pair,
                                                random_sites(1, 14),         random_sites(2, 15),         random_sites(3, 16),
                                                random_sites(4, 17)};
  for (const std::vector<Vec3>& sites : cases) {
    std::vector<SphericalCell> swept, clipped;
    sweep_sphere_cells(sites, swept);
    build_sphere_cells(sites, nullptr, clipped);
    double closest = 2.0;
    for (std::size_t i = 0; i < sites.size(); ++i)
      for (std::size_t j = 0; j < i; ++j) closest = std::min(closest, (sites[i] - sites[j]).norm());
    const double tolerance = 1e-12 + 2.0 * std::numbers::pi * std::numeric_limits<double>::epsilon() / closest;
    double area = 0.0;
    for (std::size_t i = 0; i < sites.size(); ++i) {
      ASSERT_EQ(swept[i].whole_sphere, clipped[i].whole_sphere) << sites.size() << " site " << i;
      area += swept[i].area();
      EXPECT_NEAR(swept[i].area(), clipped[i].area(), tolerance) << sites.size() << " site " << i;
      EXPECT_LT((swept[i].polygon.first_moment() - clipped[i].polygon.first_moment()).norm(), tolerance) << sites.size() << " site " << i;
      for (const Vec3& v : clipped[i].polygon.vertices) {  // a lune's edge middles excepted: they may sit elsewhere on the edge
        const double own = (v - sites[i]).norm();
        int equidistant = 0;
        for (const Vec3& q : sites) equidistant += std::abs((v - q).norm() - own) < 1e-9;
        if (equidistant < 3) continue;
        double nearest = 10.0;
        for (const Vec3& w : swept[i].polygon.vertices) nearest = std::min(nearest, (v - w).norm());
        EXPECT_LT(nearest, 1e-8) << sites.size() << " site " << i;
      }
    }
    EXPECT_NEAR(area, 4.0 * std::numbers::pi, 1e-10) << sites.size();
  }
}

// Exact duplicates: the later copy has no region of its own.
TEST(SphereSweep, ADuplicateSiteGetsAnEmptyCell) {
  std::vector<Vec3> sites = random_sites(20, 18);
  sites.push_back(sites[5]);
  std::vector<SphericalCell> cells;
  sweep_sphere_cells(sites, cells);
  EXPECT_TRUE(cells.back().polygon.empty());
  EXPECT_FALSE(cells.back().whole_sphere);
  double area = 0.0;
  for (const SphericalCell& c : cells) area += c.polygon.empty() && !c.whole_sphere ? 0.0 : c.area();
  EXPECT_NEAR(area, 4.0 * std::numbers::pi, 1e-11);
}

}  // namespace
}  // namespace voroswarm::geometry::sphere

namespace voroswarm::geometry::sphere {
namespace {

// Clusters of 150 sites 10⁻⁶ … 10⁻³ across, about three points: the sweep's triangles are still
// 2n − 4 with circles that hold no other site (beyond the rounding of the circles' centres),
// and its cells tile the sphere, with the clipped cells' areas. The sites' rounding off the sphere
// makes breakpoints and event times disagree by ε over a cluster's size here. The sweep takes the
// sites as directions, the clipped cells' bisectors the vectors as given (normal p − q), which
// tilts a bisector by up to ε over the sites' spacing: a cell reaching from the cluster across
// the sphere (its perimeter up to 2π) may differ in area by that much.
TEST(SphereSweep, TightClustersKeepTheirTriangles) {
  std::mt19937_64 rng(77);
  std::normal_distribution<double> g;
  for (const double spread : {1e-6, 1e-5, 1e-4, 1e-3}) {
    std::vector<Vec3> sites;
    for (int c = 0; c < 3; ++c) {
      const Vec3 centre = Vec3(g(rng), g(rng), g(rng)).normalized();
      for (int k = 0; k < 150; ++k) sites.push_back((centre + spread * Vec3(g(rng), g(rng), g(rng))).normalized());
    }
    std::vector<std::array<std::int32_t, 3>> triangles;
    sweep_delaunay(sites, triangles);
    ASSERT_EQ(triangles.size(), 2 * sites.size() - 4) << spread;
    std::size_t inside = 0;
    for (const auto& t : triangles) {
      const Vec3 &a = sites[static_cast<std::size_t>(t[0])], &b = sites[static_cast<std::size_t>(t[1])], &c = sites[static_cast<std::size_t>(t[2])];
      const Vec3 centre = (b - a).cross(c - a).normalized();
      // The centre's own rounding: ε over the triangle's shortest side, in direction.
      const double tilt = 64.0 * std::numeric_limits<double>::epsilon() / std::min({(b - a).norm(), (c - b).norm(), (a - c).norm()});
      for (const Vec3& q : sites) inside += centre.dot(q - a) > tilt * (q - a).norm();
    }
    EXPECT_EQ(inside, 0u) << spread;
    std::vector<SphericalCell> swept, clipped;
    sweep_sphere_cells(sites, swept);
    build_sphere_cells(sites, nullptr, clipped);
    double area = 0.0;
    const double tilt = 2.0 * std::numbers::pi * std::numeric_limits<double>::epsilon() / spread;
    for (std::size_t i = 0; i < sites.size(); ++i) {
      area += swept[i].area();
      EXPECT_NEAR(swept[i].area(), clipped[i].area(), 1e-12 + tilt) << spread << " site " << i;
    }
    EXPECT_NEAR(area, 4.0 * std::numbers::pi, 1e-12) << spread;
  }
}

}  // namespace
}  // namespace voroswarm::geometry::sphere
