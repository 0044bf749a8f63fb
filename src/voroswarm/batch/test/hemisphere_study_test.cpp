#include "voroswarm/batch/hemisphere_study.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <map>
#include <sstream>
#include <stdexcept>

namespace voroswarm::batch {
namespace {

// Every sample is there once, the same for a second run, and at the end the intrinsic method is
// centroidal on the sphere where the projection's fixed point is not (thesis 5.3.3.3).
TEST(HemisphereStudy, RunsEverySampleAndTheIntrinsicMethodEndsCentroidal) {
  HemisphereStudy study;
  study.drones = {6, 9};
  study.seeds = 3;
  study.iterations = 40;
  const std::vector<HemisphereSample> a = run_hemisphere_study(study), b = run_hemisphere_study(study);
  ASSERT_EQ(a.size(), 2u * 2u * 3u * 41u);
  std::ostringstream ca, cb;
  write_hemisphere_csv(ca, a);
  write_hemisphere_csv(cb, b);
  EXPECT_EQ(ca.str(), cb.str());
  std::map<std::pair<std::string, int>, double> final_error;
  for (const HemisphereSample& s : a)
    if (s.iteration == study.iterations) final_error[{s.method, s.drones}] += s.cvt_error_m / study.seeds;
  for (const int n : study.drones) {
    EXPECT_LT((final_error[{"intrinsic", n}]), 0.05) << n;  // [m], on R = 15 m
    EXPECT_GT((final_error[{"projection", n}]), 1.0) << n;
  }
}

// The replay's frames: the sites on the sphere of radius R, every point of a cell's outline no
// farther (in angle) from its own site than from any other (brute force), and its metrics those
// of the study's first seed.
TEST(HemisphereStudy, ReplaysShowTheSitesAndTheirVoronoiCells) {
  HemisphereStudy study;
  study.drones = {7};
  study.seeds = 1;
  study.iterations = 4;
  const std::vector<report::ReplayRun> runs = hemisphere_replays(study);
  ASSERT_EQ(runs.size(), 2u);  // intrinsic, projection
  const std::vector<HemisphereSample> samples = run_hemisphere_study(study);
  for (std::size_t m = 0; m < runs.size(); ++m) {
    const report::ReplayRun& r = runs[m];
    ASSERT_EQ(r.t.size(), 5u);
    for (std::size_t k = 0; k < r.t.size(); ++k) {
      EXPECT_EQ(r.metrics[0].values[k], samples[m * 5 + k].H);
      const std::vector<Vec3>& sites = r.positions_W[k];
      for (std::size_t i = 0; i < sites.size(); ++i) {
        EXPECT_NEAR(sites[i].norm(), study.radius_m, 1e-9);
        EXPECT_GE(r.cells_W[k][i].size(), 3u);
        for (const Vec3& q : r.cells_W[k][i]) {
          EXPECT_NEAR(q.norm(), study.radius_m, 1e-9);
          EXPECT_GE(q.z(), -1e-9);  // on the upper hemisphere
          const double own = std::acos(std::clamp(q.dot(sites[i]) / (study.radius_m * study.radius_m), -1.0, 1.0));
          for (const Vec3& other : sites)
            EXPECT_LE(own, std::acos(std::clamp(q.dot(other) / (study.radius_m * study.radius_m), -1.0, 1.0)) + 1e-7);
        }
      }
    }
  }
}

TEST(HemisphereStudy, RefusesValuesOutOfRangeNamingThem) {
  HemisphereStudy study;
  study.reference_lat_rad = 2.0;
  EXPECT_THROW(
      {
        try {
          study.validate();
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("reference_lat"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  study = HemisphereStudy{};
  study.drones = {0};
  EXPECT_THROW(study.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace voroswarm::batch
