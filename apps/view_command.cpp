// `voroswarm view RUN_DIR [--out PAGE]`: the replay page of a recorded run.
#include <iostream>
#include <memory>

#include "apps/commands.hpp"
#include "voroswarm/report/run_replay.hpp"

namespace voroswarm::apps {
namespace {

struct ViewOptions {
  std::string run_dir;
  std::string page;
  bool quiet = false;
};

}  // namespace

void register_view(CLI::App& app) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* c = app.add_subcommand("view", "Write the replay page of a recorded run (drones, cells, density, metrics over time)");
  c->add_option("run_dir", o->run_dir, "A run's output folder (voroswarm run --out)")->required();
  c->add_option("--out", o->page, "The page to write (default: RUN_DIR/run.html)");
  c->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  set_action(*c, [o] {
    const std::filesystem::path page = report::write_replay_page(o->run_dir, o->page);
    if (!o->quiet) std::cout << "wrote " << page.string() << " (open it in a browser)\n";
  });
}

}  // namespace voroswarm::apps
