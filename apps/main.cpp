// voroswarm: decentralized Voronoi coverage control for drone swarms.
#include <CLI/CLI.hpp>

#include <iostream>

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
