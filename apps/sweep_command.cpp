// `voroswarm sweep SWEEP.yaml`: a grid of overrides × seeds, run in parallel (or one index at a
// time, e.g. from a cluster job array), collected into tables and plots.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <set>
#include <thread>
#include <vector>

#include "apps/commands.hpp"
#include "apps/interrupt.hpp"
#include "apps/progress.hpp"
#include "voroswarm/batch/sweep.hpp"

namespace voroswarm::apps {
namespace {

struct SweepOptions {
  std::string sweep_path;
  std::string out_dir = "voroswarm-sweep";
  unsigned jobs = 0;
  std::size_t threads = 0;
  std::optional<std::size_t> index;
  bool collect_only = false;
  bool list = false;
  bool trajectories = false;
  bool overwrite = false;
  bool cells_figure = false;
  bool quiet = false;
};

// "3, 7, 12 and 2 more"
std::string listed(const std::vector<std::size_t>& runs) {
  std::string text;
  for (std::size_t k = 0; k < runs.size() && k < 10; ++k) text += (k ? ", " : "") + std::to_string(runs[k]);
  if (runs.size() > 10) text += " and " + std::to_string(runs.size() - 10) + " more";
  return text;
}

// The grid points' final metrics, averaged over their seeds, as a table on stdout.
void print_points(const batch::SweepPlan& plan, const batch::CollectReport& found) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header;
  for (const batch::SweepAxis& a : plan.axes) header.push_back(a.key);
  for (const char* h : {"runs", "final H", "final A", "final E"}) header.push_back(h);
  rows.push_back(header);
  for (const batch::PointSummary& p : found.points) {
    std::vector<std::string> row = p.values;
    row.push_back(std::to_string(p.runs));
    for (const double v : {p.final_H, p.final_A, p.final_E}) row.push_back(std::isnan(v) ? "-" : shown(v));
    rows.push_back(row);
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) line += (c ? "  " : "") + std::string(width[c] - row[c].size(), ' ') + row[c];
    std::cout << line << "\n";
  }
}

void list_runs(const batch::SweepPlan& plan) {
  std::cout << plan.run_count() << " runs (" << plan.point_count() << " grid points x " << plan.seeds.size() << " seeds)\n";
  for (std::size_t k = 0; k < plan.run_count(); ++k) {
    const batch::SweepRun run = sweep_run(plan, k);
    std::cout << k << ":";
    for (std::size_t a = 0; a < plan.axes.size(); ++a) std::cout << " " << plan.axes[a].key << "=" << run.values[a];
    std::cout << " seed=" << run.seed << "\n";
  }
}

// The scenario warnings of every grid point, each text once, with the first point it holds for.
void warn_grid_points(const batch::SweepPlan& plan) {
  std::set<std::string> said;
  for (std::size_t p = 0; p < plan.point_count(); ++p) {
    const batch::SweepRun run = sweep_run(plan, p * plan.seeds.size());
    for (const std::string& w : scenario::scenario_warnings(batch::sweep_scenario(plan, run))) {
      if (!said.insert(w).second) continue;
      std::cerr << "warning: " << plan.base_source << ", grid point " << p << ":";
      for (std::size_t a = 0; a < plan.axes.size(); ++a) std::cerr << " " << plan.axes[a].key << "=" << run.values[a];
      std::cerr << ": " << w << "\n";
    }
  }
}

void sweep_command(const SweepOptions& o) {
  const batch::SweepPlan plan = batch::load_sweep(o.sweep_path);
  if (o.list) {
    list_runs(plan);
    return;
  }
  warn_grid_points(plan);
  const InterruptGuard interrupt;
  batch::SweepRunOptions options{o.trajectories, o.overwrite, o.cells_figure, &interrupt.stop_requested()};
  options.threads_per_run = o.threads;  // one run alone (--index): every core unless told
  auto interrupted = [&](const std::string& what) {
    return Interrupted("interrupted: " + what + "; interrupted runs say so in their summary.json, and --collect leaves them out",
                       interrupt.signal_number());
  };
  if (o.index) {
    if (!batch::run_sweep_index(plan, *o.index, o.out_dir, options)) throw interrupted("run " + std::to_string(*o.index));
    return;
  }
  if (!o.collect_only) {
    const batch::SweepParallelism share =
        batch::sweep_parallelism(plan.run_count(), std::thread::hardware_concurrency(), o.jobs, o.threads);
    const unsigned jobs = share.jobs;
    options.threads_per_run = share.threads_per_run;
    std::size_t completed = 0;
    {
      Progress progress("runs", o.quiet);
      completed = batch::run_sweep(plan, o.out_dir, jobs, options, [&](std::size_t done, std::size_t total) {
        progress.update(static_cast<double>(done), static_cast<double>(total), std::to_string(jobs) + " at a time");
      });
    }
    if (interrupt.stop_requested())
      throw interrupted(std::to_string(completed) + " of " + std::to_string(plan.run_count()) + " runs complete");
  }
  const batch::CollectReport found = batch::collect_sweep(plan, o.out_dir);
  if (!found.missing.empty()) std::cerr << "collect: left out " << found.missing.size() << " runs never run: " << listed(found.missing) << "\n";
  if (!found.incomplete.empty())
    std::cerr << "collect: left out " << found.incomplete.size() << " runs that did not complete (interrupted, or every drone crashed): "
              << listed(found.incomplete) << "\n";
  if (!found.foreign.empty())
    std::cerr << "collect: ignored " << found.foreign.size() << " folders in " << o.out_dir << "/runs that are no run of this sweep\n";
  if (!o.quiet) print_points(plan, found);
  if (!o.quiet)
    std::cout << found.collected << " of " << plan.run_count() << " runs collected; wrote " << o.out_dir
              << "/{runs.csv, points.csv, " << [&] {
                   std::string svgs;
                   for (const std::string& m : plan.plot_metrics) svgs += m + ".svg, ";
                   return svgs;
                 }() << "runs/<index>/}\n";
}

}  // namespace

void register_sweep(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* sweep = app.add_subcommand("sweep", "Run a grid of scenario overrides x seeds and tabulate and plot the results");
  sweep->add_option("sweep", o->sweep_path, "Sweep YAML (scenario, seeds, set, grid, plot)")->required();
  sweep->add_option("--out", o->out_dir, "Output directory")->capture_default_str();
  sweep->add_option("--jobs,-j", o->jobs, "Parallel runs (default: as many as the cores and runs allow)");
  sweep->add_option("--threads", o->threads, "Threads per run (default: the cores the parallel runs leave)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1024}));
  sweep->add_option("--index", o->index, "Run only this run index into OUT/runs/<index>/ (for job arrays)")
      ->check(CLI::Validator(
          [](std::string& v) { return !v.empty() && v[0] == '-' ? "expected a run index, 0 or more, got " + v : std::string(); },
          "INDEX"));
  sweep->add_flag("--collect", o->collect_only, "Only collect OUT/runs/*/ into tables and plots");
  sweep->add_flag("--list", o->list, "List the runs and their parameters, run nothing");
  sweep->add_flag("--trajectories", o->trajectories, "Also write each run's trajectories.csv");
  sweep->add_flag("--cells-svg", o->cells_figure, "Also draw each run's final cells and trajectories (cells.svg)");
  sweep->add_flag("--overwrite", o->overwrite, "Replace runs of other scenarios, and folders of another sweep, in the output directory");
  sweep->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  set_action(*sweep, [o] { sweep_command(*o); });
}

}  // namespace voroswarm::apps
