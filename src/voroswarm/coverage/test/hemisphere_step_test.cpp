#include "voroswarm/coverage/sphere/hemisphere_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace voroswarm::coverage::sphere {
namespace {

constexpr double kPi = std::numbers::pi;

Vec3 at(const Vec3& centre, double radius, double elevation, double azimuth) {
  return centre + radius * Vec3(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
}

// k drones on the parallel tan e* = 2 / (k sin(π/k)) of the hemisphere sit on the centroids of
// their lunes (the closed form of sphere_coverage_test): each, knowing the others, holds still.
TEST(HemisphereStep, DronesOnTheCentroidalParallelHoldStill) {
  const Vec3 o(40.0, -12.0, 3.0);
  for (const int k : {3, 6, 9, 12}) {
    const double e = std::atan(2.0 / (k * std::sin(kPi / k)));
    std::vector<Vec3> team;
    for (int i = 0; i < k; ++i) team.push_back(at(o, 15.0, e, 2.0 * kPi * i / k + 0.4));
    HemisphereWorkspace ws;
    for (int i = 0; i < k; ++i) {
      std::vector<Vec3> others = team;
      others.erase(others.begin() + i);
      const HemisphereCommand c = hemisphere_step(HemisphereProblem{o, 15.0}, team[static_cast<std::size_t>(i)], others, ws);
      EXPECT_LT(c.velocity_W.norm(), 1e-9) << k << " drones, drone " << i;
      EXPECT_LT((c.target_W - team[static_cast<std::size_t>(i)]).norm(), 1e-9);
      EXPECT_NEAR(c.mass, 2.0 * kPi / k, 1e-12);
      EXPECT_TRUE(c.has_cell);
    }
  }
}

// Above a minimum elevation e₀ each lune's part has the first moment
// (2 sin(π/k) ((π/2 − e₀)/2 − sin 2e₀ / 4), 0, (π/k) cos² e₀) in its own frame (the closed form of
// spherical_cap_test): drones at that direction's elevation hold still, and the whole team's
// evaluation agrees, with H = −k (2M − 2|F|), M = (2π/k)(1 − sin e₀).
TEST(HemisphereStep, AboveAMinimumElevationTheCentroidalParallelRises) {
  for (const int k : {4, 6, 9})
    for (const double e0 : {0.2, 0.5}) {
      const double w = kPi / k;
      const double fx = 2 * std::sin(w) * ((kPi / 2 - e0) / 2 - std::sin(2 * e0) / 4), fz = w * std::cos(e0) * std::cos(e0);
      const double e = std::atan2(fz, fx);
      std::vector<Vec3> team;
      for (int i = 0; i < k; ++i) team.push_back(at(Vec3::Zero(), 1.0, e, 2.0 * w * i));
      HemisphereProblem problem{Vec3::Zero(), 1.0};
      problem.min_elevation_rad = e0;
      HemisphereWorkspace ws;
      std::vector<Vec3> others(team.begin() + 1, team.end());
      const HemisphereCommand c = hemisphere_step(problem, team[0], others, ws);
      EXPECT_LT(c.velocity_W.norm(), 1e-12) << k << " " << e0;
      EXPECT_NEAR(c.mass, 2 * w * (1 - std::sin(e0)), 1e-13);
      const geometry::sphere::SphericalPolygon up = geometry::sphere::SphericalPolygon::hemisphere(Vec3::UnitZ());
      const density::sphere::SphericalDensity uniform;
      SphereCoverageProblem team_problem{&up, &uniform};
      team_problem.cap = geometry::sphere::SphericalCap{Vec3::UnitZ(), std::sin(e0)};
      SphereCoverage all;
      evaluate(team, team_problem, all);
      EXPECT_LT(all.cvt_error, 1e-12);
      EXPECT_NEAR(all.H, -k * (2 * 2 * w * (1 - std::sin(e0)) - 2 * std::hypot(fx, fz)), 1e-12);
    }
}

// Below the minimum elevation, a drone with no part above it steers up to the lowest parallel.
TEST(HemisphereStep, ADroneWithNothingAboveTheMinimumElevationSteersUpToIt) {
  HemisphereProblem problem{Vec3::Zero(), 10.0};
  problem.min_elevation_rad = 0.3;
  std::vector<Vec3> around{Vec3(0, 0, 10)};
  for (int i = 0; i < 36; ++i) around.push_back(at(Vec3::Zero(), 10.0, 0.35, 2.0 * kPi * i / 36 + 0.01));
  HemisphereWorkspace ws;
  const HemisphereCommand c = hemisphere_step(problem, at(Vec3::Zero(), 10.0, 0.05, 0.7), around, ws);
  EXPECT_FALSE(c.has_cell);
  EXPECT_LT((c.target_W - at(Vec3::Zero(), 10.0, 0.3, 0.7)).norm(), 1e-12);
  EXPECT_GT(c.velocity_W.z(), 0.0);
}

// Alone, a drone's cell is the whole hemisphere, whose area centroid is its pole: the command is
// k (R θ t̂ + (R − ρ) û) with θ = 90° − e and t̂ the upward tangent, capped.
TEST(HemisphereStep, ALoneDroneSteersToThePoleAlongTheSurfaceAndOntoTheSphere) {
  const Vec3 o(1.0, 2.0, 0.5);
  const double e = 0.3, az = 1.1, rho = 18.0, R = 15.0, k = 0.4;
  const Vec3 p = at(o, rho, e, az);
  const Vec3 u = (p - o) / rho, up_tangent(-std::sin(e) * std::cos(az), -std::sin(e) * std::sin(az), std::cos(e));
  const Vec3 expected = k * (R * (kPi / 2 - e) * up_tangent + (R - rho) * u);
  HemisphereWorkspace ws;
  HemisphereProblem problem{o, R};
  problem.gain_per_s = k;
  problem.max_speed_m_s = 100.0;
  const HemisphereCommand c = hemisphere_step(problem, p, {}, ws);
  EXPECT_LT((c.velocity_W - expected).norm(), 1e-12 * expected.norm());
  EXPECT_LT((c.target_W - (o + R * Vec3::UnitZ())).norm(), 1e-12);
  EXPECT_NEAR(c.mass, 2.0 * kPi, 1e-12);
  problem.max_speed_m_s = 1.5;
  const HemisphereCommand capped = hemisphere_step(problem, p, {}, ws);
  EXPECT_NEAR(capped.velocity_W.norm(), 1.5, 1e-12);
  EXPECT_LT((capped.velocity_W.normalized() - expected.normalized()).norm(), 1e-12);
}

// Below the rim a drone steers to its part of the hemisphere; under neighbours that leave it
// none, to the rim straight above it. At the centre it is seen as straight up.
TEST(HemisphereStep, ADroneBelowTheRimSteersUpToItsPartOrToTheRim) {
  const Vec3 o = Vec3::Zero();
  HemisphereWorkspace ws;
  const Vec3 low(6.0, 8.0, -3.0);
  const HemisphereCommand part = hemisphere_step(HemisphereProblem{o, 10.0}, low, std::vector<Vec3>{Vec3(0, 0, 10)}, ws);
  EXPECT_TRUE(part.has_cell);
  EXPECT_GT(part.target_W.z(), 0.0);
  EXPECT_GT(part.velocity_W.z(), 0.0);
  std::vector<Vec3> around{Vec3(0, 0, 10)};  // the pole and 36 drones on the rim
  for (int i = 0; i < 36; ++i) around.push_back(at(o, 10.0, 0.0, 2.0 * kPi * i / 36 + 0.01));
  const HemisphereCommand none = hemisphere_step(HemisphereProblem{o, 10.0}, low, around, ws);
  EXPECT_FALSE(none.has_cell);
  EXPECT_LT((none.target_W - Vec3(6.0, 8.0, 0.0)).norm(), 1e-12);
  EXPECT_GT(none.velocity_W.z(), 0.0);
  const HemisphereCommand centre = hemisphere_step(HemisphereProblem{o, 10.0}, o, {}, ws);
  EXPECT_TRUE(centre.velocity_W.allFinite());
  EXPECT_NEAR(centre.velocity_W.z(), 8.0, 1e-12);  // capped at the default 8 m/s
}

// The projected centroid of φ over the upper hemisphere (above an elevation) by the midpoint rule
// on a grid of elevation and azimuth (dS = cos e de dλ): a second, independent integration.
Vec3 brute_force_centroid(const density::sphere::SphericalDensity& phi, double from_elevation = 0.0) {
  const int ne = 600, na = 2400;
  Vec3 first = Vec3::Zero();
  for (int i = 0; i < ne; ++i) {
    const double e = from_elevation + (i + 0.5) * (kPi / 2 - from_elevation) / ne;
    for (int j = 0; j < na; ++j) {
      const Vec3 q = at(Vec3::Zero(), 1.0, e, (j + 0.5) * 2.0 * kPi / na);
      first += phi.at(q) * std::cos(e) * q;
    }
  }
  return first.normalized();
}

// Under a geodesic Gaussian and no uniform part, a lone drone's target is the Gaussian's
// centroid over the hemisphere: its mean for the zenith (symmetry), and for a mean low in the
// sky the centroid a grid integration finds, pulled up from the mean (the rim cuts the rest).
TEST(HemisphereStep, AGaussianPullsTheTargetToItsCentroidOverTheHemisphere) {
  density::sphere::SphericalDensity phi;
  phi.uniform_weight = 0.0;
  phi.gaussians.push_back({Vec3::UnitZ(), 0.3, 1.0});
  HemisphereProblem problem{Vec3::Zero(), 1.0, &phi, 5};
  HemisphereWorkspace ws;
  const HemisphereCommand zenith = hemisphere_step(problem, Vec3(0.5, 0.1, 0.8), {}, ws);
  EXPECT_LT((zenith.target_W - Vec3::UnitZ()).norm(), 1e-9);
  const double e = 0.2;
  phi.gaussians[0].mean = Vec3(std::cos(e), 0.0, std::sin(e));
  const HemisphereCommand low = hemisphere_step(problem, Vec3(0.0, 0.7, 0.7), {}, ws);
  const Vec3 expected = brute_force_centroid(phi);
  EXPECT_LT(geometry::sphere::geodesic_distance(low.target_W, expected), 2e-4);
  EXPECT_GT(std::asin(expected.z()), e + 0.05);
  problem.min_elevation_rad = 0.3;  // the mean below the lowest parallel: the cap's boundary sampled
  const HemisphereCommand capped = hemisphere_step(problem, Vec3(0.0, 0.7, 0.7), {}, ws);
  EXPECT_LT(geometry::sphere::geodesic_distance(capped.target_W, brute_force_centroid(phi, 0.3)), 2e-4);
}

// A lone drone whose sensing cap lies above the rim senses the whole cap: its centroid is the
// drone's own direction, and it holds still (as a lone planar agent with a limited range does).
// Lower, the rim cuts the cap and the drone rises; the cap's mass is 2π(1 − cos ρ).
TEST(HemisphereStep, ALoneDroneSensingACapAboveTheRimHoldsStill) {
  HemisphereProblem problem{Vec3(5, 5, 0), 12.0};
  problem.sensing_angle_rad = 0.4;
  HemisphereWorkspace ws;
  for (const double e : {0.4, 0.9, kPi / 2}) {
    const HemisphereCommand c = hemisphere_step(problem, at(problem.centre_W, 12.0, e, 1.1), {}, ws);
    EXPECT_LT(c.velocity_W.norm(), 1e-12) << e;
    EXPECT_NEAR(c.mass, 2 * kPi * (1 - std::cos(0.4)), 1e-13);
  }
  const Vec3 low = at(problem.centre_W, 12.0, 0.2, 1.1);
  const HemisphereCommand rising = hemisphere_step(problem, low, {}, ws);
  EXPECT_GT(rising.velocity_W.z(), 0.0);
  EXPECT_LT(rising.mass, 2 * kPi * (1 - std::cos(0.4)));
}

// The centroid of each drone's part of its cell within its sensing cap, against a grid over the
// hemisphere that gives each point to the nearest drone when within ρ of it.
TEST(HemisphereStep, EachDronesCellWithinItsSensingCapAsAGridFindsIt) {
  const std::vector<Vec3> team = {at(Vec3::Zero(), 1, 1.2, 0.3), at(Vec3::Zero(), 1, 0.5, 0.1), at(Vec3::Zero(), 1, 0.3, 1.9),
                                  at(Vec3::Zero(), 1, 0.7, 3.5), at(Vec3::Zero(), 1, 0.15, 4.6), at(Vec3::Zero(), 1, 0.9, 5.5)};
  const double rho = 0.55;
  std::vector<Vec3> first(team.size(), Vec3::Zero());
  std::vector<double> mass(team.size(), 0.0);
  const int n = 1200;  // cells of the (elevation, azimuth) grid, weighted by cos e
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < 2 * n; ++j) {
      const double e = (i + 0.5) * (kPi / 2) / n, az = (j + 0.5) * kPi / n;
      const Vec3 q = at(Vec3::Zero(), 1, e, az);
      std::size_t best = 0;
      for (std::size_t k = 1; k < team.size(); ++k)
        if (q.dot(team[k]) > q.dot(team[best])) best = k;
      if (q.dot(team[best]) < std::cos(rho)) continue;
      const double w = std::cos(e) * (kPi / 2 / n) * (kPi / n);
      first[best] += w * q, mass[best] += w;
    }
  HemisphereProblem problem{Vec3::Zero(), 1.0};
  problem.sensing_angle_rad = rho;
  HemisphereWorkspace ws;
  for (std::size_t k = 0; k < team.size(); ++k) {
    std::vector<Vec3> others = team;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(k));
    const HemisphereCommand c = hemisphere_step(problem, team[k], others, ws);
    EXPECT_NEAR(c.mass, mass[k], 2e-4) << "drone " << k;
    EXPECT_LT(geometry::sphere::geodesic_distance(c.target_W, first[k].normalized()), 1e-4) << "drone " << k;
  }
  // A cap that holds the drone's whole cell changes nothing.
  problem.sensing_angle_rad = 1.5;
  HemisphereProblem unlimited{Vec3::Zero(), 1.0};
  std::vector<Vec3> others(team.begin() + 1, team.end());
  const HemisphereCommand wide = hemisphere_step(problem, team[0], others, ws);
  const HemisphereCommand whole = hemisphere_step(unlimited, team[0], others, ws);
  EXPECT_LT((wide.velocity_W - whole.velocity_W).norm(), 1e-12);
  EXPECT_NEAR(wide.mass, whole.mass, 1e-13);
}

}  // namespace
}  // namespace voroswarm::coverage::sphere
