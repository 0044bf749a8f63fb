// `voroswarm run [SCENARIO] [--out DIR] [--set key=value ...]`: one simulated mission, its
// metrics, trajectories, summary and pictures.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "apps/commands.hpp"
#include "apps/default_scenario.hpp"
#include "apps/interrupt.hpp"
#include "voroswarm/report/run_folder.hpp"
#include "voroswarm/report/run_output.hpp"
#include "voroswarm/sim/run.hpp"

namespace voroswarm::apps {
namespace {

struct RunCommandOptions {
  std::string scenario_path;
  std::string out_dir = "voroswarm-run";
  std::vector<std::string> overrides;
  bool trajectories = true;
  bool commands = false;
  bool cells = false;
  bool overwrite = false;
  bool quiet = false;
};

void show_progress(double t_s, double total_s) {
  std::fprintf(stderr, "\r  simulated %7.1f / %.1f s  [%3.0f%%]", t_s, total_s, 100.0 * t_s / total_s);
  std::fflush(stderr);
}

void run_command(const RunCommandOptions& o) {
  const bool builtin = o.scenario_path.empty();
  const scenario::Scenario scenario =
      builtin ? scenario::parse_scenario(kDefaultRunScenarioYaml, "(built-in default scenario)", o.overrides)
              : scenario::load_scenario(o.scenario_path, o.overrides);
  sim::Simulation sim(scenario);  // a team that cannot be placed fails here, before anything is written
  const std::filesystem::path dir(o.out_dir);
  report::prepare_run_folder(dir, scenario::to_yaml(scenario), o.overwrite);
  std::optional<report::OutputFile> trajectories, commands, cells;
  sim::RunOptions options;
  auto open = [&](bool wanted, std::optional<report::OutputFile>& file, const char* name, std::ostream*& into) {
    if (!wanted) return;
    into = &file.emplace(dir / name).stream();
  };
  open(o.trajectories, trajectories, "trajectories.csv", options.trajectories_csv);
  open(o.commands, commands, "commands.csv", options.commands_csv);
  open(o.cells, cells, "cells.csv", options.cells_csv);
  const bool tty = isatty(STDERR_FILENO) != 0;
  if (!o.quiet && tty) options.progress = show_progress;
  const InterruptGuard interrupt;
  options.stop = &interrupt.stop_requested();
  const sim::RunResult result = run_simulation(sim, options);
  if (options.progress) std::fprintf(stderr, "\n");
  for (auto* file : {&trajectories, &commands, &cells})
    if (*file) (*file)->commit();
  report::write_run_outputs(dir, scenario, result);
  if (result.interrupted) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", result.simulated_s);
    throw Interrupted("interrupted at t = " + std::string(t) + " s; " + dir.string() +
                          "/ holds the run up to there (summary.json: \"status\": \"interrupted\")",
                      interrupt.signal_number());
  }
  if (!o.quiet) {
    const sim::MetricsSample& last = result.metrics.back();
    std::cout << (builtin ? "built-in default (thesis 3.2.2 field test)" : o.scenario_path) << ": " << result.initial_W.size()
              << " agents, " << result.simulated_s << " s simulated in " << result.wall_s << " s (real-time factor "
              << result.real_time_factor() << ")\n"
              << "final H = " << last.H << ", A = " << last.A << ", E = " << (last.E ? scenario::format_number(*last.E) : "n/a")
              << ", cvt_error = " << last.cvt_error_m << " m\n"
              << "wrote " << dir.string() << "/{scenario.yaml, metrics.csv, "
              << (o.trajectories ? "trajectories.csv, " : "") << (o.commands ? "commands.csv, " : "")
              << (o.cells ? "cells.csv, " : "") << "summary.json, metrics.svg, cells.svg}\n";
  }
}

}  // namespace

void register_run(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* run = app.add_subcommand("run", "Simulate one mission and write its metrics, trajectories, summary and plots");
  run->add_option("scenario", o->scenario_path, "Scenario YAML (default: the built-in thesis 3.2.2 field test)");
  run->add_option("--out", o->out_dir, "Output directory")->capture_default_str();
  run->add_option("--set", o->overrides, "Override a scenario key, e.g. --set controller.gain=2 (repeatable)");
  run->add_flag("!--no-trajectories", o->trajectories, "Do not write trajectories.csv");
  run->add_flag("--commands", o->commands,
                "Also write commands.csv: each agent's set-point, target and view size at the log rate");
  run->add_flag("--cells", o->cells, "Also write cells.csv: the cell each agent built, piece by piece, at the log rate");
  run->add_flag("--overwrite", o->overwrite, "Replace an earlier run of another scenario in the output directory");
  run->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  set_action(*run, [o] { run_command(*o); });
}

}  // namespace voroswarm::apps
