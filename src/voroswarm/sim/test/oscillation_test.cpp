// Thesis 3.4.1: with few drones in a large area and a large range, the cells are large, their
// centroids far away, and a large Lloyd gain asks for more acceleration than a quadrotor has:
// the team oscillates around the centroidal configuration instead of settling. A speed cap, or
// the smooth gain of eq. (4.1), removes the oscillation. Measured on the metric curves: the CVT
// error over the last 40 s of a 100 s run. Where the oscillation starts depends on the lag of
// the flight stack; with this one's reference governor (no overshoot of its own) a Lloyd gain
// of 2 still settles and 4 swings through the whole area.
#include <gtest/gtest.h>

#include "voroswarm/sim/run.hpp"
#include "voroswarm/sim/test/csv_rows.hpp"

namespace voroswarm::sim {
namespace {

const char* kFewDronesLargeArea = R"(
seed: 1
duration: 100
metrics_rate: 2
domain: {square: 200}
sensing: {range: 500}
team: {count: 3, spawn: {center: [100, 100], radius: 5}}
controller: {law: lloyd, gain: 4.0}
vehicle: {model: quadrotor, altitude: 10, heading: {mode: keep}}
)";

struct Late {
  double mean_cvt_error_m = 0, top_speed_m_s = 0;
};

Late late_behaviour(std::vector<std::string> sets) {
  std::ostringstream trajectories;
  const RunResult r = run_scenario(scenario::parse_scenario(kFewDronesLargeArea, "oscillation.yaml", sets),
                                   RunOptions{.trajectories_csv = &trajectories});
  Late late;
  int n = 0;
  for (const MetricsSample& m : r.metrics)
    if (m.t_s >= 60 && m.t_s < 100) late.mean_cvt_error_m += m.cvt_error_m, ++n;
  late.mean_cvt_error_m /= n;
  for (const std::vector<double>& f : testing::numeric_rows(trajectories.str()))
    if (f[0] >= 60) late.top_speed_m_s = std::max(late.top_speed_m_s, std::hypot(f[5], f[6]));
  return late;
}

TEST(Oscillation, LargeLloydGainOscillatesAndACapOrTheSmoothGainRemovesIt) {
  const Late lloyd = late_behaviour({});
  const Late capped = late_behaviour({"vehicle.max_speed=3"});
  const Late smooth = late_behaviour({"controller.law=smooth", "controller.smoothness=4"});
  // Uncapped: still swinging through the area long after it should have settled.
  EXPECT_GT(lloyd.mean_cvt_error_m, 10.0);
  EXPECT_GT(lloyd.top_speed_m_s, 8.0);
  // Either remedy settles it, by well over an order of magnitude.
  EXPECT_LT(capped.mean_cvt_error_m, 0.1);
  EXPECT_LT(smooth.mean_cvt_error_m, 1.0);
  EXPECT_LT(smooth.top_speed_m_s, 2.0);
}

}  // namespace
}  // namespace voroswarm::sim
