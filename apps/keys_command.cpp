// `voroswarm keys`: every scenario key with its unit, default and meaning (docs/scenario.md).
#include <iostream>

#include "apps/commands.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::apps {

void register_keys(CLI::App& app) {
  CLI::App* keys = app.add_subcommand("keys", "Print the reference of every scenario key (Markdown)");
  set_action(*keys, [] { std::cout << scenario::scenario_reference_markdown(); });
}

}  // namespace voroswarm::apps
