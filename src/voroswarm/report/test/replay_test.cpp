// The replay of a run folder against the run that wrote it, the moving density against its closed
// form, and the page's data guarded inside its script element.
#include "voroswarm/report/replay.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "voroswarm/report/run_folder.hpp"
#include "voroswarm/report/run_output.hpp"
#include "voroswarm/report/run_replay.hpp"

namespace voroswarm::report {
namespace {

namespace fs = std::filesystem;

struct RecordedRun {
  fs::path dir = fs::temp_directory_path() / ("voroswarm_replay_" + std::to_string(::getpid()));
  sim::RunResult result;

  explicit RecordedRun(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
    fs::remove_all(dir);
    const scenario::Scenario s = scenario::parse_scenario(yaml, "replay.yaml", overrides);
    prepare_run_folder(dir, scenario::to_yaml(s), false);
    OutputFile trajectories(dir / "trajectories.csv"), perception(dir / "perception.csv");
    sim::RunOptions options;
    options.trajectories_csv = &trajectories.stream();
    if (s.perception.enabled) options.perception_csv = &perception.stream();
    result = sim::run_scenario(s, options);
    trajectories.commit();
    if (s.perception.enabled) perception.commit();
    write_run_outputs(dir, s, result);
  }
  ~RecordedRun() { fs::remove_all(dir); }
};

constexpr const char* kCircling = R"(
name: circling
duration: 6
domain: {square: 100}
density:
  uniform: 0.01
  targets:
    - {circle: {center: [50, 50], radius: 30}, speed: 3, sigma: 10, weight: 1}
team: {count: 5, spawn: {radius: 20}}
)";

TEST(RunReplay, FramesAreTheRunsTrackAndTheCellsTileTheField) {
  const RecordedRun run(kCircling);
  const ReplayRun r = read_run_replay(run.dir);
  ASSERT_EQ(r.t.size(), run.result.command_t_s.size());
  ASSERT_EQ(r.drones(), 5u);
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    EXPECT_NEAR(r.t[k], run.result.command_t_s[k], 5e-4);
    double area = 0.0;
    for (std::size_t i = 0; i < r.drones(); ++i) {
      // trajectories.csv holds a tenth of a millimetre.
      EXPECT_NEAR(r.positions_W[k][i].x(), run.result.tracks_W[i][k].x(), 5e-5);
      EXPECT_NEAR(r.positions_W[k][i].y(), run.result.tracks_W[i][k].y(), 5e-5);
      const std::vector<Vec3>& ring = r.cells_W[k][i];
      for (std::size_t a = 0; a < ring.size(); ++a) {  // shoelace
        const Vec3& p = ring[a];
        const Vec3& q = ring[(a + 1) % ring.size()];
        area += 0.5 * (p.x() * q.y() - q.x() * p.y());
      }
    }
    EXPECT_NEAR(area, 100.0 * 100.0, 1e-6) << "frame " << k;  // unlimited range: the cells tile Q
  }
  ASSERT_EQ(r.metrics_t.size(), run.result.metrics.size());
  EXPECT_EQ(r.metrics[0].values.back(), run.result.metrics.back().H);
}

// A mission with a hemisphere phase is drawn as flown: each drone at its own altitude, the
// hemisphere's radius on the frames of its phase (and no planar cells there), and the observer's
// H and E_CVT on the hemisphere among the curves.
TEST(RunReplay, AHemisphereMissionIsDrawnAsFlown) {
  const RecordedRun run("duration: 20\ndomain: {square: 60}\nteam: {count: 4, spawn: {center: [30, 30], radius: 8}}\n"
                        "hemisphere: {start: 5, end: 15, center: [30, 30, 0], radius: 12, radius_changes: [[10, 9]]}\n");
  const ReplayRun r = read_run_replay(run.dir);
  ASSERT_TRUE(r.own_altitude);
  ASSERT_TRUE(r.hemisphere_centre_W.has_value());
  EXPECT_EQ(*r.hemisphere_centre_W, Vec3(30, 30, 0));
  double highest = 0.0;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    const double R = r.hemisphere_radius_m[k];
    if (r.t[k] < 5.0 || r.t[k] >= 15.0) {
      EXPECT_TRUE(std::isnan(R)) << r.t[k];
      continue;
    }
    EXPECT_EQ(R, r.t[k] < 10.0 ? 12.0 : 9.0) << r.t[k];
    for (std::size_t i = 0; i < r.drones(); ++i) {
      EXPECT_TRUE(r.cells_W[k][i].empty());
      highest = std::max(highest, r.positions_W[k][i].z());
    }
  }
  EXPECT_GT(highest, 10.5);  // off the 10 m plane, towards the sphere
  EXPECT_EQ(r.metrics[r.metrics.size() - 3].label, "H on the hemisphere [φ·m⁴] (eq. 5.4)");
}

TEST(RunReplay, TheDensityMovesAsTheTargetsPath) {
  const RecordedRun run(kCircling);
  const ReplayRun r = read_run_replay(run.dir);
  ASSERT_EQ(r.plane_densities.size(), r.t.size());
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    const density::Density& d = r.plane_densities[r.density_of_frame[k]];
    ASSERT_EQ(d.gaussians.size(), 1u);
    const double angle = 3.0 * r.t[k] / 30.0;  // s = v t along a circle of 30 m from angle 0
    EXPECT_NEAR(d.gaussians[0].mean_W().x(), 50.0 + 30.0 * std::cos(angle), 1e-9);
    EXPECT_NEAR(d.gaussians[0].mean_W().y(), 50.0 + 30.0 * std::sin(angle), 1e-9);
    EXPECT_NEAR(d.gaussians[0].sigma_max(), 10.0, 1e-12);
    EXPECT_EQ(d.uniform_weight, 0.01);
  }
}

// The target and the drones' estimates as the run recorded them in memory (RunResult), from
// perception.csv.
TEST(RunReplay, WithPerceptionTheTargetAndTheEstimatesAreTheRuns) {
  std::ifstream in(std::string(VOROSWARM_SOURCE_DIR) + "/examples/perception/moving_vehicle.yaml");
  const std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const RecordedRun run(yaml, {"duration=70", "perception.from=0"});
  const ReplayRun r = read_run_replay(run.dir);
  ASSERT_EQ(r.target_W.size(), r.t.size());
  std::size_t estimates = 0, matched = 0;
  for (std::size_t j = 0; j < run.result.perception_t_s.size(); ++j) {
    std::size_t k = 0;  // the frame of the run's sample j
    while (k < r.t.size() && std::abs(r.t[k] - run.result.perception_t_s[j]) > 1e-6) ++k;
    ASSERT_LT(k, r.t.size()) << "no frame at t = " << run.result.perception_t_s[j];
    ++matched;
    EXPECT_EQ(r.target_W[k].allFinite(), run.result.target_W[j].allFinite()) << k;
    if (run.result.target_W[j].allFinite()) {
      EXPECT_NEAR((r.target_W[k] - run.result.target_W[j]).norm(), 0.0, 1e-4);
    }
    for (std::size_t i = 0; i < r.drones(); ++i) {
      const sim::PerceptionSample& e = run.result.estimates[j][i];
      ASSERT_EQ(std::isfinite(r.estimates_W[k][i].x()), std::isfinite(e.x_m)) << k << " " << i;
      if (!std::isfinite(e.x_m)) continue;
      ++estimates;
      EXPECT_NEAR(r.estimates_W[k][i].x(), e.x_m, 1e-3);  // the run keeps floats
      EXPECT_NEAR(r.estimates_W[k][i].z(), e.spread_m, 1e-3);
    }
  }
  EXPECT_GE(matched, 690u);
  EXPECT_GT(estimates, 100u) << "the drones never estimated the vehicle";
}

TEST(RunReplay, LongRunsKeepEveryKthSampleAndTheLast) {
  const RecordedRun run(kCircling);
  RunReplayOptions options;
  options.max_frames = 7;
  options.max_cells = 4;  // fewer than the team: no cells
  const ReplayRun r = read_run_replay(run.dir, options);
  ASSERT_LE(r.t.size(), 7u);
  EXPECT_EQ(r.t.front(), 0.0);
  EXPECT_NEAR(r.t.back(), 6.0, 1e-9);
  EXPECT_TRUE(r.cells_W.empty());
  EXPECT_NEAR(r.t[1] - r.t[0], 0.9, 1e-9);  // 61 samples in at most 7 frames: every ⌈61 / 7⌉ = 9th
}

TEST(RunReplay, MissingOrBrokenFilesAreNamed) {
  auto error = [](const fs::path& dir) {
    try {
      read_run_replay(dir);
    } catch (const scenario::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(error("/nonexistent/run").find("/nonexistent/run: not a run folder"), std::string::npos);
  const RecordedRun run(kCircling);
  std::ofstream(run.dir / "trajectories.csv") << "t,id,x,y,z,vx,vy,vz\n0.000,0,1,2,0,0,0,0\n0.100,0,1,2\n";
  EXPECT_NE(error(run.dir).find("trajectories.csv:3: expected t,id,x,y,z"), std::string::npos);
  std::ofstream(run.dir / "trajectories.csv") << "t,id,x,y,z,vx,vy,vz\n0.100,0,1,2,0,0,0,0\n0.000,0,1,2,0,0,0,0\n";
  EXPECT_NE(error(run.dir).find("trajectories.csv:3: time 0.000 goes backwards"), std::string::npos);
  fs::remove(run.dir / "trajectories.csv");
  EXPECT_NE(error(run.dir).find("--no-trajectories"), std::string::npos);
}

ReplayRun two_frames() {
  ReplayRun r;
  r.name = "a </script> name";
  r.domain_W = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
  r.t = {0.0, 1.0};
  r.positions_W = {{Vec3(0.2, 0.2, 0)}, {Vec3::Constant(std::nan(""))}};
  r.plane_densities = {density::Density::uniform()};
  r.density_of_frame = {0, 0};
  return r;
}

TEST(Replay, ThePageKeepsItsDataInsideTheScriptElement) {
  try {
    require_replay_viewer();
  } catch (const std::runtime_error&) {
    GTEST_SKIP() << "built without the viewer's npm packages";
  }
  const std::string page = replay_html({two_frames()}, "title <b>");
  EXPECT_NE(page.find("<title>title &lt;b&gt;</title>"), std::string::npos);
  const std::size_t open = page.find("<script id=\"voroswarm-replay\" type=\"application/json\">");
  ASSERT_NE(open, std::string::npos);
  const std::size_t begin = page.find('\n', open) + 1, end = page.find("</script>", begin);
  const nlohmann::json data = nlohmann::json::parse(page.substr(begin, end - begin));  // ends where the JSON does
  EXPECT_EQ(data["runs"][0]["name"], "a </script> name");
  EXPECT_EQ(data["runs"][0]["positions"][1][0], nullptr);  // not in the world: null, not NaN
  EXPECT_EQ(data["runs"][0]["positions"][0][0], 0.2);
}

TEST(Replay, RunsThatDoNotFitAreRefusedByField) {
  auto error = [](const ReplayRun& r) {
    try {
      r.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(error(two_frames()), "(no error)");
  ReplayRun r = two_frames();
  r.t = {1.0, 1.0};
  EXPECT_NE(error(r).find("t: expected increasing times"), std::string::npos);
  r = two_frames();
  r.positions_W[1].push_back(Vec3::Zero());
  EXPECT_NE(error(r).find("positions_W: expected one position per drone"), std::string::npos);
  r = two_frames();
  r.density_of_frame[1] = 1;
  EXPECT_NE(error(r).find("density_of_frame: index past the densities"), std::string::npos);
  r = two_frames();
  r.metrics = {{"H", {1.0}}};
  EXPECT_NE(error(r).find("metrics: 'H' has not one value per sample"), std::string::npos);
}

}  // namespace
}  // namespace voroswarm::report
