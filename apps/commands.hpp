#pragma once
// Sub-commands of the `voroswarm` command line; each registers its options on the app.
#include <CLI/CLI.hpp>

#include <functional>
#include <span>
#include <stdexcept>
#include <string>

#include "voroswarm/sim/simulation.hpp"

namespace voroswarm::apps {

/// Exit status for bad input (files, values), as for a usage error.
inline constexpr int kExitBadInput = 2;
/// Exit status for a run that could not go on (every vehicle crashed).
inline constexpr int kExitRunFailed = 3;

/// A run that stopped because nothing was left to simulate; its outputs say so.
class RunFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Prints "warning: drone ID crashed at t = T s: REASON" for each crash (the first ten, then a count).
/// `where` prefixes each line (e.g. a sweep's run folder).
void warn_crashes(std::span<const sim::Crash> crashes, const std::string& where = "");

/// Makes `body` the command's action. A ScenarioError (bad input) prints "error: ..." and exits
/// with kExitBadInput; any other exception prints "<failure_prefix>: ..." and exits with 1.
void set_action(CLI::App& command, std::function<void()> body, const char* failure_prefix = "error");

/// `--threads N`: threads for one run's per-agent work, 0 (the default) for every core. The
/// outputs are the same bytes for any N.
void add_threads_option(CLI::App& command, std::size_t& threads);

void register_eval(CLI::App& app);
void register_run(CLI::App& app);
void register_sweep(CLI::App& app);
void register_keys(CLI::App& app);
void register_hemisphere(CLI::App& app);
void register_view(CLI::App& app);
void register_world(CLI::App& app);
void register_agent(CLI::App& app);
void register_launch(CLI::App& app);
void register_px4_bridge(CLI::App& app);


}  // namespace voroswarm::apps
