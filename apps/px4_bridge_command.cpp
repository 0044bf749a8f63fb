// `voroswarm px4-bridge --id K`: drone K's set-points to PX4's offboard interface over the
// uXRCE-DDS agent (net/px4_bridge.hpp).
#include <iostream>
#include <memory>

#include "apps/commands.hpp"
#include "apps/interrupt.hpp"
#include "apps/network_options.hpp"
#include "voroswarm/net/px4_bridge.hpp"

namespace voroswarm::apps {
namespace {

struct Px4BridgeCommandOptions {
  net::Px4BridgeOptions bridge;
  NetworkOptions network;
  bool quiet = false;
};

void px4_bridge_command(Px4BridgeCommandOptions& o) {
  if (!o.network.keystore.empty())
    throw scenario::ScenarioError("--keystore: PX4's uXRCE-DDS agent does not run DDS Security; bridge an open domain");
  o.bridge.network = o.network.network;
  const InterruptGuard interrupt;
  o.bridge.stop = &interrupt.stop_requested();
  net::Px4BridgeResult r;
  try {
    r = net::run_px4_bridge(o.bridge);
  } catch (const std::invalid_argument& e) {
    throw scenario::ScenarioError(e.what());
  }
  if (!o.quiet)
    std::cerr << "px4-bridge " << o.bridge.id << ": " << r.set_points << " set-points, " << r.sent << " sent to PX4"
              << (interrupt.signal_number() ? ", stopped" : ", the drone fell silent") << "\n";
  if (interrupt.signal_number()) throw Interrupted("px4-bridge stopped", interrupt.signal_number());
}

}  // namespace

void register_px4_bridge(CLI::App& app) {
  auto o = std::make_shared<Px4BridgeCommandOptions>();
  CLI::App* c = app.add_subcommand("px4-bridge", "Send one drone's set-points to PX4 (offboard velocity control over the uXRCE-DDS agent)");
  c->add_option("--id", o->bridge.id, "The drone whose set-points go to PX4")->required()->check(CLI::NonNegativeNumber);
  c->add_option("--px4-namespace", o->bridge.px4_namespace, "PX4's uXRCE-DDS namespace (uxrce_dds_ns), e.g. px4_1; empty: none");
  c->add_option("--rate", o->bridge.rate_hz, "How often a set-point goes again while the drone's keep coming [Hz], 2 or more")
      ->capture_default_str();
  c->add_option("--set-point-timeout", o->bridge.set_point_timeout_s, "A set-point older than this is not sent again [s]")->capture_default_str();
  c->add_option("--idle-timeout", o->bridge.idle_timeout_s, "Stop after this long without a set-point [s]")->capture_default_str();
  c->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  add_network_options(*c, o->network);
  set_action(*c, [o] { px4_bridge_command(*o); });
}

}  // namespace voroswarm::apps
