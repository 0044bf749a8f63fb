#include "voroswarm/batch/sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "voroswarm/scenario/yaml_reader.hpp"
#include "voroswarm/report/run_folder.hpp"
#include "voroswarm/report/run_output.hpp"
#include "voroswarm/sim/spawn.hpp"

namespace voroswarm::batch {
namespace {

constexpr const char* kNotAKey = "not a scenario key (`voroswarm keys` lists them)";

std::string flow_text(const YAML::Node& n) {
  YAML::Emitter out;
  out << YAML::Flow << n;
  return out.c_str();
}

std::vector<std::uint64_t> read_seeds(const scenario::YamlReader& in, const YAML::Node& n) {
  std::vector<std::uint64_t> seeds;
  if (!n || n.IsNull()) return {1};
  const auto max = std::numeric_limits<std::int64_t>::max();
  if (n.IsScalar()) {
    const auto count = in.integer(n, "seeds", 1, 1'000'000);
    for (std::int64_t s = 1; s <= count; ++s) seeds.push_back(static_cast<std::uint64_t>(s));
    return seeds;
  }
  if (!n.IsSequence() || n.size() == 0) in.fail(n, "seeds", "expected a count or a non-empty list of seeds");
  for (std::size_t k = 0; k < n.size(); ++k)
    seeds.push_back(static_cast<std::uint64_t>(in.integer(n[k], "seeds[" + std::to_string(k) + "]", 0, max)));
  return seeds;
}

std::vector<std::string> overrides_of(const SweepPlan& plan, const SweepRun& run) {
  std::vector<std::string> sets = plan.fixed_overrides;
  for (std::size_t a = 0; a < plan.axes.size(); ++a) sets.push_back(plan.axes[a].key + "=" + run.values[a]);
  sets.push_back("seed=" + std::to_string(run.seed));
  return sets;
}

void read_plot(const scenario::YamlReader& in, const YAML::Node& root, SweepPlan& plan) {
  auto is_axis = [&](const std::string& key) { return plan.axis_index(key) < plan.axes.size(); };
  // Defaults: lines over the first axis, panels over the next two.
  if (!plan.axes.empty()) plan.line_key = plan.axes[0].key;
  for (std::size_t a = 1; a < plan.axes.size() && a < 3; ++a) plan.panel_keys.push_back(plan.axes[a].key);
  const YAML::Node plot = root["plot"];
  if (!plot || plot.IsNull()) return;
  in.only_keys(plot, "plot", {"lines", "panels", "metrics"});
  if (plot["lines"]) {
    plan.line_key = in.text(plot["lines"], "plot.lines");
    if (!is_axis(plan.line_key)) in.fail(plot["lines"], "plot.lines", "'" + plan.line_key + "' is not a key of the grid");
  }
  if (plot["panels"]) {
    const YAML::Node p = plot["panels"];
    if (!p.IsSequence() || p.size() > 2) in.fail(p, "plot.panels", "expected a list of at most two grid keys");
    plan.panel_keys.clear();
    for (std::size_t k = 0; k < p.size(); ++k) {
      plan.panel_keys.push_back(in.text(p[k], "plot.panels[" + std::to_string(k) + "]"));
      if (!is_axis(plan.panel_keys.back()))
        in.fail(p[k], "plot.panels", "'" + plan.panel_keys.back() + "' is not a key of the grid");
    }
  }
  if (plot["metrics"]) {
    const YAML::Node m = plot["metrics"];
    if (!m.IsSequence()) in.fail(m, "plot.metrics", "expected a list of H, A, E, cvt_error, sphere_H, sphere_cvt_error");
    plan.plot_metrics.clear();
    for (std::size_t k = 0; k < m.size(); ++k) {
      const std::string name = in.text(m[k], "plot.metrics");
      const bool known = name == "H" || name == "A" || name == "E" || name == "cvt_error" || name == "sphere_H" || name == "sphere_cvt_error";
      if (!known) in.fail(m[k], "plot.metrics", "expected H, A, E, cvt_error, sphere_H or sphere_cvt_error, got '" + name + "'");
      plan.plot_metrics.push_back(name);
    }
  }
}

}  // namespace

std::size_t SweepPlan::axis_index(const std::string& key) const {
  std::size_t a = 0;
  while (a < axes.size() && axes[a].key != key) ++a;
  return a;
}

std::size_t SweepPlan::point_count() const {
  std::size_t n = 1;
  for (const SweepAxis& a : axes) n *= a.values.size();
  return n;
}

SweepPlan load_sweep(const std::string& path) {
  const scenario::YamlReader in(path);
  const YAML::Node root = scenario::load_yaml(scenario::slurp(path), path);
  in.only_keys(root, "", {"scenario", "seeds", "set", "grid", "plot", "convergence"});
  SweepPlan plan;
  if (!root["scenario"]) in.fail(root, "scenario", "missing (the base scenario file)");
  const std::filesystem::path base = std::filesystem::path(path).parent_path() / in.text(root["scenario"], "scenario");
  plan.base_source = base.string();
  plan.base_yaml = scenario::slurp(plan.base_source);
  plan.seeds = read_seeds(in, root["seeds"]);
  if (const YAML::Node set = root["set"]; set && !set.IsNull()) {
    if (!set.IsMap()) in.fail(set, "set", "expected a mapping of key: value");
    for (const auto& kv : set) {
      const std::string key = kv.first.as<std::string>();
      if (!scenario::is_scenario_key(key)) in.fail(kv.first, "set." + key, kNotAKey);
      for (const std::string& earlier : plan.fixed_overrides)
        if (earlier.compare(0, key.size() + 1, key + "=") == 0) in.fail(kv.first, "set." + key, "given twice");
      plan.fixed_overrides.push_back(key + "=" + flow_text(kv.second));
    }
  }
  if (const YAML::Node grid = root["grid"]; grid && !grid.IsNull()) {
    if (!grid.IsMap()) in.fail(grid, "grid", "expected a mapping of key: [values]");
    for (const auto& kv : grid) {
      SweepAxis axis{kv.first.as<std::string>(), {}};
      if (axis.key == "seed")
        in.fail(kv.first, "grid.seed", "the seeds are not a grid key: give them as seeds (a count or a list)");
      if (!scenario::is_scenario_key(axis.key)) in.fail(kv.first, "grid." + axis.key, kNotAKey);
      for (const SweepAxis& other : plan.axes)
        if (other.key == axis.key) in.fail(kv.first, "grid." + axis.key, "given twice");
      if (!kv.second.IsSequence() || kv.second.size() == 0)
        in.fail(kv.second, "grid." + axis.key, "expected a non-empty list of values");
      for (const auto& v : kv.second) axis.values.push_back(flow_text(v));
      plan.axes.push_back(std::move(axis));
    }
  }
  read_plot(in, root, plan);
  if (const YAML::Node c = root["convergence"]; c && !c.IsNull()) {
    in.only_keys(c, "convergence", {"tolerance"});
    if (c["tolerance"]) plan.convergence_tolerance = in.probability(c["tolerance"], "convergence.tolerance");
  }
  // Every grid point must make a valid scenario that can place its team (checked with its
  // first seed); find out now, not after an hour of runs.
  for (std::size_t p = 0; p < plan.point_count(); ++p) {
    const SweepRun run = sweep_run(plan, p * plan.seeds.size());
    try {
      sim::initial_positions(sweep_scenario(plan, run));
    } catch (const scenario::ScenarioError& e) {
      throw scenario::ScenarioError(path + ": grid point " + std::to_string(p) + ": " + e.what());
    }
  }
  return plan;
}

SweepRun sweep_run(const SweepPlan& plan, std::size_t index) {
  if (index >= plan.run_count())
    throw scenario::ScenarioError("sweep: run index " + std::to_string(index) + " is out of range (the sweep has " +
                        std::to_string(plan.run_count()) + " runs, 0 to " + std::to_string(plan.run_count() - 1) + ")");
  SweepRun run;
  run.index = index;
  run.point = index / plan.seeds.size();
  run.seed = plan.seeds[index % plan.seeds.size()];
  run.values.resize(plan.axes.size());
  std::size_t rest = run.point;
  for (std::size_t a = plan.axes.size(); a-- > 0;) {
    run.values[a] = plan.axes[a].values[rest % plan.axes[a].values.size()];
    rest /= plan.axes[a].values.size();
  }
  return run;
}

scenario::Scenario sweep_scenario(const SweepPlan& plan, const SweepRun& run) {
  return scenario::parse_scenario(plan.base_yaml, plan.base_source, overrides_of(plan, run));
}

bool run_sweep_index(const SweepPlan& plan, std::size_t index, const std::filesystem::path& dir, const SweepRunOptions& o) {
  const scenario::Scenario scenario = sweep_scenario(plan, sweep_run(plan, index));
  sim::Simulation sim(scenario);
  const std::filesystem::path out = dir / "runs" / std::to_string(index);
  report::prepare_run_folder(out, scenario::to_yaml(scenario), o.overwrite);
  std::optional<report::OutputFile> trajectories;
  sim::RunOptions options;
  options.stop = o.stop;
  options.threads = o.threads_per_run;
  if (o.trajectories) options.trajectories_csv = &trajectories.emplace(out / "trajectories.csv").stream();
  const sim::RunResult result = sim::run_simulation(sim, options);
  if (trajectories) trajectories->commit();
  report::write_run_outputs(out, scenario, result, o.cells_figure);
  return !result.interrupted;
}

SweepParallelism sweep_parallelism(std::size_t runs, unsigned cores, unsigned jobs, std::size_t threads) {
  cores = std::max(1u, cores);
  SweepParallelism p;
  if (jobs == 0) {
    const std::size_t per_run = threads > 0 ? threads : 1;
    p.jobs = static_cast<unsigned>(std::clamp<std::size_t>(std::min<std::size_t>(runs, cores / per_run), 1, cores));
  } else {
    p.jobs = jobs;
  }
  p.threads_per_run = threads > 0 ? threads : std::max<std::size_t>(1, cores / std::min<std::size_t>(p.jobs, std::max<std::size_t>(runs, 1)));
  return p;
}

std::vector<std::string> foreign_run_folders(const SweepPlan& plan, const std::filesystem::path& dir) {
  std::vector<std::string> foreign;
  if (!std::filesystem::is_directory(dir / "runs")) return foreign;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "runs")) {
    const std::string name = entry.path().filename().string();
    const bool index = !name.empty() && name.size() < 12 && name.find_first_not_of("0123456789") == std::string::npos &&
                       (name == "0" || name[0] != '0') && std::stoull(name) < plan.run_count();
    if (!index) foreign.push_back(name);
  }
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

std::size_t run_sweep(const SweepPlan& plan, const std::filesystem::path& dir, unsigned jobs, const SweepRunOptions& o,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
  const std::vector<std::string> foreign = foreign_run_folders(plan, dir);
  if (!foreign.empty() && !o.overwrite)
    throw scenario::ScenarioError((dir / "runs").string() + ": holds '" + foreign.front() + "'" +
                                  (foreign.size() > 1 ? " and " + std::to_string(foreign.size() - 1) + " more" : "") +
                                  ", which this sweep's " + std::to_string(plan.run_count()) +
                                  " runs do not write (another sweep's?); pass --overwrite to remove them, or choose another --out");
  for (const std::string& name : foreign) std::filesystem::remove_all(dir / "runs" / name);
  std::atomic<std::size_t> next{0}, done{0}, completed{0};
  std::mutex report;
  std::exception_ptr failure;
  auto stopped = [&] { return o.stop && o.stop->load(std::memory_order_relaxed); };
  auto worker = [&] {
    for (std::size_t k; !stopped() && (k = next++) < plan.run_count();) {
      try {
        if (run_sweep_index(plan, k, dir, o)) ++completed;
      } catch (...) {
        const std::lock_guard lock(report);
        if (!failure) failure = std::current_exception();
        next = plan.run_count();  // stop handing out runs
      }
      const std::size_t finished = ++done;
      if (progress) {
        const std::lock_guard lock(report);
        progress(finished, plan.run_count());
      }
    }
  };
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < std::max(1u, jobs); ++t) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  return completed;
}

RunStats run_stats(const std::vector<sim::MetricsSample>& m, double tolerance) {
  RunStats s;
  if (m.empty()) return s;
  s.final_sample = m.back();
  for (const sim::MetricsSample& x : m) {
    s.mean_H += x.H, s.mean_A += x.A, s.mean_E += x.E.value_or(std::nan("")), s.mean_cvt_error_m += x.cvt_error_m;
  }
  const auto n = static_cast<double>(m.size());
  s.mean_H /= n, s.mean_A /= n, s.mean_E /= n, s.mean_cvt_error_m /= n;
  const std::size_t tail = std::max<std::size_t>(1, m.size() / 10);
  double h_end = 0.0;
  for (std::size_t k = m.size() - tail; k < m.size(); ++k) h_end += m[k].H / static_cast<double>(tail);
  const double band = tolerance * std::abs(h_end - m.front().H);
  std::size_t settled = m.size() - 1;
  while (settled > 0 && std::abs(m[settled - 1].H - h_end) <= band) --settled;
  s.convergence_time_s = m[settled].t_s - m.front().t_s;
  return s;
}

}  // namespace voroswarm::batch
