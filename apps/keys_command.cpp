// `voroswarm keys`: every scenario key with its unit, default and meaning (docs/scenario.md).
// `voroswarm keys create KEYSTORE --drones N`: the swarm's DDS Security keystore (docs/runtime.md).
#include <iostream>
#include <memory>

#include "apps/commands.hpp"
#include "voroswarm/net/security.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::apps {

struct KeystoreOptions {
  std::string dir;
  int drones = 0, days = 3650;
  bool quiet = false;
};

void register_keys(CLI::App& app) {
  CLI::App* keys = app.add_subcommand("keys", "Print the reference of every scenario key (Markdown); `keys create`: a swarm keystore");
  auto o = std::make_shared<KeystoreOptions>();
  CLI::App* create = keys->add_subcommand("create", "Create the swarm's DDS Security keystore: a CA, one identity per drone and the world, "
                                                    "governance and permissions (SROS2's layout)");
  create->add_option("keystore", o->dir, "The keystore folder (new or empty)")->required();
  create->add_option("--drones", o->drones, "Team size: identities uav0 … uav(N-1)")->required()->check(CLI::Range(1, 10000));
  create->add_option("--days", o->days, "Validity of the certificates and permissions [days]")->capture_default_str()->check(CLI::Range(1, 36500));
  create->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  set_action(*create, [o] {
    try {
      net::create_keystore(o->dir, o->drones, o->days);
    } catch (const std::runtime_error& e) {
      throw scenario::ScenarioError(e.what());
    }
    if (!o->quiet) std::cout << "wrote the keystore " << o->dir << " for drones 0 to " << o->drones - 1 << " and the world\n";
  });
  set_action(*keys, [keys] {
    if (!keys->got_subcommand("create")) std::cout << scenario::scenario_reference_markdown();
  });
}

}  // namespace voroswarm::apps
