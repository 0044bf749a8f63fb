#pragma once
// Sub-commands of the `voroswarm` command line; each registers its options on the app.
#include <CLI/CLI.hpp>

#include <functional>

namespace voroswarm::apps {

/// Exit status for bad input (files, values), as for a usage error.
inline constexpr int kExitBadInput = 2;

/// Makes `body` the command's action. A ScenarioError (bad input) prints "error: ..." and exits
/// with kExitBadInput; any other exception prints "<failure_prefix>: ..." and exits with 1.
void set_action(CLI::App& command, std::function<void()> body, const char* failure_prefix = "error");

void register_eval(CLI::App& app);
void register_run(CLI::App& app);
void register_sweep(CLI::App& app);
void register_keys(CLI::App& app);

}  // namespace voroswarm::apps
