// `voroswarm run [SCENARIO] [--out DIR] [--set key=value ...]`: one simulated mission, its
// metrics, trajectories, summary and pictures. `voroswarm world` is the same run with each
// drone's software in its own process (`voroswarm agent`), reached over DDS.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string_view>

#include "apps/commands.hpp"
#include "apps/default_scenario.hpp"
#include "apps/interrupt.hpp"
#include "apps/network_options.hpp"
#include "apps/progress.hpp"
#include "voroswarm/net/agent_node.hpp"
#include "voroswarm/net/dds_crew.hpp"
#include "voroswarm/report/mcap_output.hpp"
#include "voroswarm/report/replay.hpp"
#include "voroswarm/report/run_folder.hpp"
#include "voroswarm/report/run_replay.hpp"
#include "voroswarm/report/run_output.hpp"
#include "voroswarm/sim/journaled_crew.hpp"
#include "voroswarm/sim/run.hpp"

namespace voroswarm::apps {
namespace {

struct RunCommandOptions {
  std::string scenario_path;
  std::string out_dir = "voroswarm-run";
  std::vector<std::string> overrides;
  bool no_trajectories = false;
  bool commands = false;
  bool cells = false;
  bool mcap = false;
  bool html = false;
  bool overwrite = false;
  bool quiet = false;
  std::size_t threads = 0;
  bool world = false;  ///< the drones' software elsewhere, over DDS
  bool resume = false;  ///< the world: replay the journal a world that stopped left in out_dir, then go on
  net::CrewOptions crew;
  NetworkOptions network;
};

// How the drones answered: misses as a warning; latencies unless quiet.
void report_crew(const net::CrewStats& c, bool quiet) {
  if (c.missed > 0)
    std::cerr << "warning: world: " << c.missed << " of " << c.requests << " requests to the drones went unanswered in time "
              << "(those drones held still); " << c.rejoins << " rejoins\n";
  if (quiet) return;
  std::cerr << "world: " << c.requests << " requests, " << c.missed << " unanswered; beacon latency median "
            << shown(c.beacon_latency.quantile(0.5)) << " ms, 99th percentile " << shown(c.beacon_latency.quantile(0.99))
            << " ms; set-point round trip median " << shown(c.set_point_round_trip.quantile(0.5)) << " ms, 99th percentile "
            << shown(c.set_point_round_trip.quantile(0.99)) << " ms\n";
}

constexpr std::string_view kJournal = "world.journal";

// The drones of the simulation, in their own processes: waits until each has shown up.
std::unique_ptr<net::DdsCrew> remote_crew(const sim::Simulation& sim, const RunCommandOptions& o) {
  net::CrewOptions crew_options = o.crew;
  crew_options.network = o.network.resolved(net::kWorldEnclave);
  const std::vector<agent::AgentId> ids = net::drone_ids(sim.scenario());  // the team, and those that join
  if (!o.quiet)
    std::cerr << "world: waiting for " << ids.size() << " drones on DDS domain " << o.network.network.domain_id
              << (o.network.keystore.empty() ? "" : ", with DDS Security") << "\n";
  try {
    return std::make_unique<net::DdsCrew>(ids, sim.scenario().time_step_s, crew_options);
  } catch (const std::invalid_argument& e) {
    throw scenario::ScenarioError(e.what());
  }
}

void run_command(const RunCommandOptions& o) {
  const bool builtin = o.scenario_path.empty();
  const scenario::Scenario scenario =
      builtin ? scenario::parse_scenario(kDefaultRunScenarioYaml, "(built-in default scenario)", o.overrides)
              : scenario::load_scenario(o.scenario_path, o.overrides);
  for (const std::string& w : scenario::scenario_warnings(scenario))
    std::cerr << "warning: " << (builtin ? "(built-in default scenario)" : o.scenario_path) << ": " << w << "\n";
  if (o.html && o.no_trajectories) throw scenario::ScenarioError("--html replays trajectories.csv: drop --no-trajectories");
  if (o.html) report::require_replay_viewer();  // before the run, not after
  sim::Simulation sim(scenario);  // a team that cannot be placed fails here, before anything is written
  const std::string yaml = scenario::to_yaml(scenario);
  const std::filesystem::path dir(o.out_dir);
  // Every answer the drones give goes to the journal before the world acts on it, so that a world
  // started again with --resume rebuilds this one's state and goes on. Resuming, the journal (of
  // this scenario, else refused) is read before anything in the folder is touched.
  std::optional<sim::Journal> journal;
  auto open_journal = [&] {
    try {
      journal.emplace(dir / kJournal, yaml, net::drone_ids(scenario).size(), o.resume);
    } catch (const std::runtime_error& e) {
      throw scenario::ScenarioError((o.resume ? "--resume: " : "") + std::string(e.what()));
    }
  };
  if (o.resume) open_journal();
  const std::unique_ptr<net::DdsCrew> crew = o.world ? remote_crew(sim, o) : nullptr;
  report::prepare_run_folder(dir, yaml, o.overwrite || o.resume, o.resume ? std::span(&kJournal, 1) : std::span<const std::string_view>());
  std::optional<sim::JournaledCrew> journaled;
  if (crew) {
    if (!journal) open_journal();
    if (o.resume && !o.quiet) std::cerr << "world: resuming: replaying " << journal->read_back().size() << " answer rounds\n";
    sim.set_remote_crew(&journaled.emplace(*crew, *journal));
  }
  std::optional<report::OutputFile> trajectories, commands, cells, perception;
  sim::RunOptions options;
  options.threads = o.threads;
  auto open = [&](bool wanted, std::optional<report::OutputFile>& file, const char* name, std::ostream*& into) {
    if (!wanted) return;
    into = &file.emplace(dir / name).stream();
  };
  open(!o.no_trajectories, trajectories, "trajectories.csv", options.trajectories_csv);
  open(o.commands, commands, "commands.csv", options.commands_csv);
  open(o.cells, cells, "cells.csv", options.cells_csv);
  open(sim::records_perception(sim), perception, "perception.csv", options.perception_csv);
  const InterruptGuard interrupt;
  options.stop = &interrupt.stop_requested();
  const sim::RunResult result = [&] {
    Progress progress("s simulated", o.quiet);
    const auto start = std::chrono::steady_clock::now();
    options.progress = [&](double t_s, double total_s) {
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress.update(t_s, total_s, "real-time factor " + shown(t_s / wall_s) + "x");
    };
    return run_simulation(sim, options);
  }();
  for (auto* file : {&trajectories, &commands, &cells, &perception})
    if (*file) (*file)->commit();
  report::write_run_outputs(dir, scenario, result);
  if (o.mcap) {
    report::OutputFile file(dir / "run.mcap");
    report::write_run_mcap(file.stream(), scenario, result);
    file.commit();
  }
  if (o.html) report::write_replay_page(dir);
  warn_crashes(result.crashes);
  if (result.failed()) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", result.simulated_s);
    throw RunFailed("every drone crashed by t = " + std::string(t) + " s; " + dir.string() +
                    "/ holds the run up to there (summary.json: \"status\": \"failed\")");
  }
  if (result.interrupted) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", result.simulated_s);
    throw Interrupted("interrupted at t = " + std::string(t) + " s; " + dir.string() +
                          "/ holds the run up to there (summary.json: \"status\": \"interrupted\")",
                      interrupt.signal_number());
  }
  if (journal) std::filesystem::remove(journal->path());  // complete: nothing to resume
  if (crew) report_crew(crew->stats(), o.quiet);
  if (!o.quiet) {
    const sim::MetricsSample& last = result.metrics.back();
    std::string files;
    for (const std::string_view f : report::run_file_names())
      if (std::filesystem::exists(dir / f)) files += (files.empty() ? "" : ", ") + std::string(f);
    std::cout << (builtin ? "built-in default (thesis 3.2.2 field test)" : o.scenario_path) << ": " << result.initial_W.size()
              << " agents, " << shown(result.simulated_s) << " s simulated in " << shown(result.wall_s)
              << " s (real-time factor " << shown(result.real_time_factor()) << ")\n"
              << "final H = " << shown(last.H) << ", A = " << shown(last.A) << ", E = " << (last.E ? shown(*last.E) : "n/a")
              << ", cvt_error = " << shown(last.cvt_error_m) << " m\n"
              << "wrote " << dir.string() << "/{" << files << "}\n";
  }
}

// The options run and world share.
void add_run_options(CLI::App& c, RunCommandOptions& o) {
  c.add_option("scenario", o.scenario_path, "Scenario YAML (default: the built-in thesis 3.2.2 field test)");
  c.add_option("--out", o.out_dir, "Output directory")->capture_default_str();
  c.add_option("--set", o.overrides, "Override a scenario key, e.g. --set controller.gain=2 (repeatable)");
  c.add_flag("--no-trajectories", o.no_trajectories, "Do not write trajectories.csv");
  c.add_flag("--mcap", o.mcap,
             "Also write run.mcap for Foxglove: the drones and their cells on /scene (foxglove.SceneUpdate), the metrics on /metrics");
  c.add_flag("--html", o.html,
             "Also write run.html, a replay viewer: drones, cells and the density over time, the metrics linked to the time cursor");
  c.add_flag("--overwrite", o.overwrite, "Replace an earlier run of another scenario in the output directory");
  c.add_flag("--quiet,-q", o.quiet, "Print nothing on success");
  add_threads_option(c, o.threads);
}

}  // namespace

void register_run(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* run = app.add_subcommand("run", "Simulate one mission and write its metrics, trajectories, summary and plots");
  add_run_options(*run, *o);
  run->add_flag("--commands", o->commands,
                "Also write commands.csv: each agent's set-point, target and view size at the log rate");
  run->add_flag("--cells", o->cells, "Also write cells.csv: the cell each agent built, piece by piece, at the log rate");
  set_action(*run, [o] { run_command(*o); });
}

void register_world(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  o->world = true;
  o->out_dir = "voroswarm-world";
  CLI::App* c = app.add_subcommand("world", "The physics, sensors and radio of a run whose drones run as `voroswarm agent` processes over DDS");
  add_run_options(*c, *o);
  add_network_options(*c, o->network);
  c->add_option("--reply-timeout", o->crew.reply_timeout_s, "How long a drone may take to answer before it is flown on hold [s]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  c->add_option("--startup-timeout", o->crew.startup_timeout_s, "How long the drones have to show up [s]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  c->add_flag("--resume", o->resume,
              "Go on with the run in --out that a world left when it stopped (killed, crashed, interrupted): its journal of the "
              "drones' answers is replayed, then the drones, still waiting, carry on; the outputs are those of a run that never stopped")
      ->excludes("--overwrite");
  c->add_option("--pace", o->crew.pace, "Simulated seconds per wall-clock second at most (1: real time); 0: as fast as the drones answer")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  set_action(*c, [o] { run_command(*o); });
}

}  // namespace voroswarm::apps
