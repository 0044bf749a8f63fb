#include "voroswarm/batch/hemisphere_study.hpp"

#include <gtest/gtest.h>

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
