#pragma once
// Batch sweeps (thesis 3.2.1): a grid of scenario overrides × seeds, expanded into runs that are
// numbered, so that they can run in parallel here or one per job of a cluster job array, and
// then be collected into one table and the thesis-style plots. A sweep file reads:
//   scenario: base.yaml            # relative to the sweep file
//   seeds: 10                      # seeds 1..10, or a list [3, 7]
//   set: {duration: 120}           # optional overrides for every run
//   grid:                          # the last key varies fastest; seeds vary fastest of all
//     team.count: [8, 32, 64]
//     domain.square: [50, 100, 200]
//   plot: {lines: team.count, panels: [domain.square, sensing.range], metrics: [H, A, E]}
//   convergence: {tolerance: 0.05}
// Run k lives in DIR/runs/<k>/; every table is a function of the runs' metrics only, so it is
// byte-identical whatever the number of threads or machines.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "voroswarm/sim/run.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::batch {

struct SweepAxis {
  std::string key;                  ///< dotted scenario key
  std::vector<std::string> values;  ///< YAML text of each value
};

struct SweepPlan {
  std::string base_yaml, base_source;        ///< the base scenario's text and where it came from
  std::vector<std::string> fixed_overrides;  ///< "key=value"
  std::vector<SweepAxis> axes;               ///< the grid; the last axis varies fastest
  std::vector<std::uint64_t> seeds;          ///< run with every grid point
  std::string line_key;                      ///< plot: one line per value of this axis
  std::vector<std::string> panel_keys;       ///< plot: panels per value of these (rows, columns)
  /// One figure each: H, A, E, cvt_error, and for a hemisphere phase sphere_H, sphere_cvt_error.
  std::vector<std::string> plot_metrics = {"H", "A", "E"};
  double convergence_tolerance = 0.05;       ///< share of H's rise that counts as settled (run_stats)

  std::size_t point_count() const;
  std::size_t run_count() const { return point_count() * seeds.size(); }
  /// Index of the axis with this key, or axes.size() when there is none.
  std::size_t axis_index(const std::string& key) const;
};

struct SweepRun {
  std::size_t index = 0, point = 0;  ///< run number, and the grid point it belongs to
  std::uint64_t seed = 1;
  std::vector<std::string> values;  ///< per axis
};

/// Reads a sweep file; throws ScenarioError naming file, line and key. Every grid point's
/// scenario is parsed and its team placed (with the point's first seed) here, so a bad grid
/// fails before any run starts.
SweepPlan load_sweep(const std::string& path);

SweepRun sweep_run(const SweepPlan& plan, std::size_t index);
scenario::Scenario sweep_scenario(const SweepPlan& plan, const SweepRun& run);

/// How runs go into a sweep folder.
struct SweepRunOptions {
  bool trajectories = false;  ///< also write each run's trajectories.csv
  bool overwrite = false;     ///< replace runs of other scenarios (and, for run_sweep, runs of no index)
  bool cells_figure = false;  ///< also draw each run's cells.svg
  const std::atomic<bool>* stop = nullptr;  ///< when true, runs stop (marked interrupted), no new one starts
  std::size_t threads_per_run = 1;  ///< threads for each run's per-agent work (sim::RunOptions::threads)
};

/// Parallel runs and threads per run for a sweep of `runs` runs on `cores` cores, either given (> 0)
/// or chosen (0): runs × threads stay within the cores, and the runs come first (they share no
/// serial part); threads take the cores that runs cannot fill.
struct SweepParallelism {
  unsigned jobs = 1;
  std::size_t threads_per_run = 1;
};
SweepParallelism sweep_parallelism(std::size_t runs, unsigned cores, unsigned jobs, std::size_t threads);

/// Runs index `index` into dir/runs/<index>/ (metrics.csv, summary.json, scenario.yaml, ...), a
/// run folder (report/run_folder.hpp): an earlier run of another scenario there is refused unless
/// overwrite. Returns false when the run was interrupted.
bool run_sweep_index(const SweepPlan& plan, std::size_t index, const std::filesystem::path& dir,
                     const SweepRunOptions& options = {});

/// Runs every index on `jobs` threads; progress(done, total) after each run. A folder in dir/runs
/// that is no run index of this sweep is refused unless overwrite, which removes it. Returns the
/// number of runs that completed.
std::size_t run_sweep(const SweepPlan& plan, const std::filesystem::path& dir, unsigned jobs, const SweepRunOptions& options = {},
                      const std::function<void(std::size_t, std::size_t)>& progress = nullptr);

/// Final and time-averaged metrics of one run, and when H settled.
struct RunStats {
  sim::MetricsSample final_sample;  ///< the last sample of the run
  double mean_H = 0, mean_A = 0, mean_E = 0, mean_cvt_error_m = 0;  ///< averages over the samples
  /// First time after which H stays within tolerance × |H_end − H(0)| of H_end, where H_end is
  /// the mean over the last 10 % of the run (robust to position noise) [s].
  double convergence_time_s = 0;
};
RunStats run_stats(const std::vector<sim::MetricsSample>& metrics, double tolerance);

/// The entries of dir/runs that are no run index of the plan, sorted.
std::vector<std::string> foreign_run_folders(const SweepPlan& plan, const std::filesystem::path& dir);

/// One grid point's results, as points.csv gives them.
struct PointSummary {
  std::vector<std::string> values;  ///< per axis (YAML text)
  std::size_t runs = 0;             ///< complete runs collected
  double final_H = 0, final_A = 0, final_E = 0;  ///< means over those runs; NaN without runs (E: or range)
};

/// What collect_sweep found.
struct CollectReport {
  std::size_t collected = 0;               ///< complete runs in the tables
  std::vector<std::size_t> missing;        ///< run indices with no folder: never run
  std::vector<std::size_t> incomplete;     ///< interrupted, or not finished (no summary.json)
  std::vector<std::string> foreign;        ///< folders in dir/runs that are no run index of the sweep
  std::vector<PointSummary> points;        ///< per grid point
};

/// Reads every complete run's metrics from dir/runs/ and writes dir/runs.csv (a row per run),
/// dir/points.csv (mean and spread over seeds per grid point) and dir/<metric>.svg; missing and
/// incomplete runs are left out and named in the report. Throws ScenarioError naming the run when
/// a run folder holds a run of another scenario than its grid point's, and when no run is complete.
CollectReport collect_sweep(const SweepPlan& plan, const std::filesystem::path& dir);

}  // namespace voroswarm::batch
