#include "voroswarm/batch/sweep.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <sstream>

namespace voroswarm::batch {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("voroswarm_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path write(const std::string& file, const std::string& text) const {
    std::ofstream(path / file) << text;
    return path / file;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kBase = R"(
duration: 4
domain: {square: 40}
sensing: {range: 10}
team: {count: 6, spawn: {radius: 4, min_separation: 0.5}}
noise: {position: 0.5}
radio: {loss: 0.1}
)";

const char* kSweep = R"(
scenario: base.yaml
seeds: [3, 8]
set: {metrics_rate: 5}
grid:
  team.count: [4, 6]
  sensing.range: [10, 20, 30]
)";

TEST(Sweep, ExpandsTheGridLastKeyFastestAndSeedsInnermost) {
  TempDir dir("expand");
  dir.write("base.yaml", kBase);
  const SweepPlan plan = load_sweep(dir.write("sweep.yaml", kSweep).string());
  ASSERT_EQ(plan.run_count(), 12u);
  const SweepRun r = sweep_run(plan, 7);  // point 3 = (count 6, range 10), second seed
  EXPECT_EQ(r.point, 3u);
  EXPECT_EQ(r.seed, 8u);
  EXPECT_EQ(r.values, (std::vector<std::string>{"6", "10"}));
  const scenario::Scenario s = sweep_scenario(plan, r);
  EXPECT_EQ(s.team.count, 6);
  EXPECT_EQ(s.coverage.range_m, 10.0);
  EXPECT_EQ(s.metrics_rate_hz, 5.0);
  EXPECT_EQ(s.seed, 8u);
  EXPECT_EQ(plan.line_key, "team.count");
  EXPECT_EQ(plan.panel_keys, (std::vector<std::string>{"sensing.range"}));
  EXPECT_THROW(sweep_run(plan, 12), scenario::ScenarioError);
}

TEST(Sweep, TablesAreTheSameBytesForAnyNumberOfThreadsOrRunByIndex) {
  TempDir dir("threads");
  dir.write("base.yaml", kBase);
  const SweepPlan plan = load_sweep(dir.write("sweep.yaml", kSweep).string());
  auto tables = [&](const fs::path& out) { return slurp(out / "runs.csv") + slurp(out / "points.csv") + slurp(out / "H.svg"); };
  run_sweep(plan, dir.path / "one", 1);
  collect_sweep(plan, dir.path / "one");
  run_sweep(plan, dir.path / "three", 3);
  collect_sweep(plan, dir.path / "three");
  EXPECT_EQ(tables(dir.path / "one"), tables(dir.path / "three"));
  // A job array: each index alone, in any order, then collect.
  const fs::path array = dir.path / "array";
  EXPECT_THROW(collect_sweep(plan, array), scenario::ScenarioError);
  for (std::size_t k = plan.run_count(); k-- > 0;) run_sweep_index(plan, k, array);
  collect_sweep(plan, array);
  EXPECT_EQ(tables(dir.path / "one"), tables(array));
  const std::string runs = slurp(array / "runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 13);  // header + 12 runs
  EXPECT_TRUE(fs::exists(array / "runs/0/metrics.svg"));
  EXPECT_FALSE(fs::exists(array / "runs/0/cells.svg"));  // drawn only when asked
}

TEST(Sweep, MissingAndIncompleteRunsAreLeftOutAndNamed) {
  TempDir dir("missing");
  dir.write("base.yaml", kBase);
  const SweepPlan plan = load_sweep(dir.write("sweep.yaml", kSweep).string());
  run_sweep_index(plan, 4, dir.path);
  run_sweep_index(plan, 7, dir.path);
  const std::atomic<bool> stop{true};
  EXPECT_FALSE(run_sweep_index(plan, 9, dir.path, SweepRunOptions{false, false, false, &stop}));  // interrupted at once
  EXPECT_NE(slurp(dir.path / "runs/9/summary.json").find("\"status\": \"interrupted\""), std::string::npos);
  fs::create_directories(dir.path / "runs/12");  // not an index of this 12-run sweep
  const CollectReport found = collect_sweep(plan, dir.path);
  EXPECT_EQ(found.collected, 2u);
  EXPECT_EQ(found.missing, (std::vector<std::size_t>{0, 1, 2, 3, 5, 6, 8, 10, 11}));
  EXPECT_EQ(found.incomplete, (std::vector<std::size_t>{9}));
  EXPECT_EQ(found.foreign, (std::vector<std::string>{"12"}));
  const std::string runs = slurp(dir.path / "runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 3);  // header + runs 4 and 7
  TempDir empty("none");
  EXPECT_THROW(collect_sweep(plan, empty.path), scenario::ScenarioError);
}

TEST(Sweep, AFolderOfAnotherSweepIsRefusedUnlessOverwritten) {
  TempDir dir("another");
  dir.write("base.yaml", kBase);
  const SweepPlan plan = load_sweep(dir.write("sweep.yaml", kSweep).string());
  const SweepPlan other = load_sweep(dir.write("other.yaml", "scenario: base.yaml\nseeds: 2\ngrid: {sensing.range: [3, 4]}\n").string());
  ASSERT_EQ(other.run_count(), 4u);
  run_sweep(other, dir.path / "out", 2);
  // Run 3 of `other` is not run 3 of `plan`: collecting would label it with the wrong parameters.
  try {
    collect_sweep(plan, dir.path / "out");
    FAIL() << "collect took another sweep's runs";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("holds a run of another scenario than run 0 of this sweep"), std::string::npos) << e.what();
  }
  EXPECT_THROW(run_sweep_index(plan, 3, dir.path / "out"), scenario::ScenarioError);
  EXPECT_TRUE(run_sweep_index(plan, 3, dir.path / "out", SweepRunOptions{false, true, false, nullptr}));
  // The other way round: `plan` has 12 runs, `other` 4, so runs/4 … runs/11 are not `other`'s.
  run_sweep(plan, dir.path / "big", 2);
  EXPECT_THROW(run_sweep(other, dir.path / "big", 2), scenario::ScenarioError);
  EXPECT_EQ(run_sweep(other, dir.path / "big", 2, SweepRunOptions{false, true, false, nullptr}), 4u);
  EXPECT_FALSE(fs::exists(dir.path / "big/runs/4"));
  EXPECT_EQ(collect_sweep(other, dir.path / "big").collected, 4u);
}

TEST(Sweep, BadGridValuesFailAtLoadNamingThePoint) {
  TempDir dir("bad");
  dir.write("base.yaml", kBase);
  try {
    load_sweep(dir.write("sweep.yaml", "scenario: base.yaml\ngrid:\n  sensing.range: [10, -1]\n").string());
    FAIL() << "load should refuse";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("grid point 1: --set sensing.range=-1: sensing.range: expected a number > 0"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(load_sweep(dir.write("s2.yaml", "scenario: base.yaml\ngrid: {team.count: [2]}\nplot: {lines: seed}\n").string()),
               scenario::ScenarioError);
  EXPECT_THROW(load_sweep(dir.write("s3.yaml", "scenario: nothere.yaml\n").string()), scenario::ScenarioError);
}

TEST(Sweep, AMisspelledKeyInSetOrGridIsAnErrorNamingIt) {
  TempDir dir("misspelled");
  dir.write("base.yaml", kBase);
  auto error = [&](const std::string& sweep) {
    try {
      load_sweep(dir.write("sweep.yaml", "scenario: base.yaml\n" + sweep).string());
    } catch (const scenario::ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("set: {radio.rnage: 3}\n"),
            (dir.path / "sweep.yaml").string() + ":2: set.radio.rnage: not a scenario key (`voroswarm keys` lists them)");
  EXPECT_EQ(error("grid:\n  sensing.rang: [10, 20]\n"),
            (dir.path / "sweep.yaml").string() + ":3: grid.sensing.rang: not a scenario key (`voroswarm keys` lists them)");
  // A section set as a mapping is checked key by key when the grid points are parsed.
  EXPECT_NE(error("set: {radio: {rnage: 3}}\n").find("radio.rnage: unknown key"), std::string::npos);
  EXPECT_EQ(error("set: {radio: {range: 3}}\ngrid: {sensing.range: [10]}\n"), "");
  // A key twice, or the seed as a grid key, would make columns that mean nothing.
  EXPECT_EQ(error("grid:\n  sensing.range: [10]\n  sensing.range: [20]\n"),
            (dir.path / "sweep.yaml").string() + ":4: grid.sensing.range: given twice");
  EXPECT_EQ(error("set: {radio.range: 3, radio.range: 4}\n"), (dir.path / "sweep.yaml").string() + ":2: set.radio.range: given twice");
  EXPECT_NE(error("grid: {seed: [1, 2]}\n").find("grid.seed: the seeds are not a grid key"), std::string::npos);
}

TEST(RunStats, ConvergenceTimeAndMeansFromAKnownCurve) {
  // H(t) = −(5 − t)² until t = 5, then 0; samples every 0.1 s to t = 10. H_end = 0 and the band
  // is 0.05 · 25 = 1.25, entered for good when (5 − t)² ≤ 1.25, i.e. t ≥ 5 − √1.25 = 3.882.
  std::vector<sim::MetricsSample> m;
  for (int k = 0; k <= 100; ++k) {
    sim::MetricsSample s;
    s.t_s = 0.1 * k;
    s.H = s.t_s < 5 ? -std::pow(5 - s.t_s, 2) : 0.0;
    s.A = 0.5;
    m.push_back(s);
  }
  const RunStats st = run_stats(m, 0.05);
  EXPECT_NEAR(st.convergence_time_s, 3.9, 1e-12);
  EXPECT_DOUBLE_EQ(st.mean_A, 0.5);
  EXPECT_TRUE(std::isnan(st.mean_E));  // unlimited range: E undefined
  double sum = 0;
  for (const auto& s : m) sum += s.H;
  EXPECT_NEAR(st.mean_H, sum / 101, 1e-12);
}

}  // namespace
}  // namespace voroswarm::batch

namespace voroswarm::batch {
namespace {

TEST(SweepParallelism, RunsFirstThenThreadsWithinTheCores) {
  auto share = [](std::size_t runs, unsigned cores, unsigned jobs, std::size_t threads) {
    const SweepParallelism p = sweep_parallelism(runs, cores, jobs, threads);
    return std::pair<unsigned, std::size_t>(p.jobs, p.threads_per_run);
  };
  using P = std::pair<unsigned, std::size_t>;
  EXPECT_EQ(share(100, 8, 0, 0), P(8, 1));   // many runs: one core each
  EXPECT_EQ(share(2, 8, 0, 0), P(2, 4));     // few runs: the cores they leave go to threads
  EXPECT_EQ(share(3, 8, 0, 0), P(3, 2));     // 3 × 2 <= 8
  EXPECT_EQ(share(1, 64, 0, 0), P(1, 64));   // one run: every core
  EXPECT_EQ(share(100, 8, 0, 4), P(2, 4));   // threads given: runs fill the rest
  EXPECT_EQ(share(100, 8, 3, 0), P(3, 2));   // runs given: threads fill the rest
  EXPECT_EQ(share(100, 8, 5, 5), P(5, 5));   // both given: as asked
  EXPECT_EQ(share(100, 2, 0, 8), P(1, 8));   // more threads than cores: one run at a time
  EXPECT_EQ(share(0, 0, 0, 0), P(1, 1));     // nothing known: one of each
}

}  // namespace
}  // namespace voroswarm::batch
