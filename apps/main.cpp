// voroswarm: decentralized Voronoi coverage control for drone swarms.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "apps/commands.hpp"
#include "voroswarm/report/run_output.hpp"

int main(int argc, char** argv) {
  CLI::App app{"voroswarm: decentralized Voronoi coverage control for drone swarms"};
  app.set_version_flag("--version", std::string("voroswarm ") + voroswarm::report::version());
  app.require_subcommand(1);
  voroswarm::apps::register_eval(app);
  voroswarm::apps::register_run(app);
  voroswarm::apps::register_sweep(app);
  voroswarm::apps::register_keys(app);
  voroswarm::apps::register_hemisphere(app);
  voroswarm::apps::register_view(app);
  voroswarm::apps::register_world(app);
  voroswarm::apps::register_agent(app);
  voroswarm::apps::register_launch(app);
  voroswarm::apps::register_px4_bridge(app);
  // A first word that is no command would otherwise read as "A subcommand is required".
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const CLI::App* command : app.get_subcommands({})) {
      known += (known.empty() ? "" : ", ") + command->get_name();
      found = found || command->get_name() == argv[1];
    }
    if (!found) {
      std::cerr << "error: unknown command '" << argv[1] << "' (expected one of: " << known << ")\n";
      return voroswarm::apps::kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // the command already reported what went wrong
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return voroswarm::apps::kExitBadInput;
  }
  return 0;
}
