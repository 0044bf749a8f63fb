// `voroswarm agent --id K [SCENARIO]`: one drone's software as its own process, over DDS.
#include <iostream>
#include <map>
#include <memory>

#include "apps/commands.hpp"
#include "apps/default_scenario.hpp"
#include "apps/interrupt.hpp"
#include "apps/network_options.hpp"
#include "voroswarm/net/agent_node.hpp"

namespace voroswarm::apps {
namespace {

struct AgentCommandOptions {
  std::string scenario_path;
  std::vector<std::string> overrides;
  net::AgentNodeOptions node;
  NetworkOptions network;
  bool quiet = false;
};

void agent_command(AgentCommandOptions& o) {
  const bool builtin = o.scenario_path.empty();
  const scenario::Scenario scenario = builtin ? scenario::parse_scenario(kDefaultRunScenarioYaml, "(built-in default scenario)", o.overrides)
                                              : scenario::load_scenario(o.scenario_path, o.overrides);
  o.node.network = o.network.resolved(net::drone_enclave(o.node.id));
  const InterruptGuard interrupt;
  o.node.stop = &interrupt.stop_requested();
  const net::AgentNodeResult r = net::run_agent_node(scenario, o.node);
  if (!o.quiet)
    std::cerr << "agent " << o.node.id << ": " << r.ticks << " ticks, " << r.beacons << " beacons, "
              << (r.ended_by_host ? "the run is over" : interrupt.signal_number() ? "stopped" : "the world fell silent")
              << (r.landed_on_host_loss ? "; landed when the world fell silent" : "")
              << (r.repeats > 0 ? "; " + std::to_string(r.repeats) + " inputs asked again by a resumed world" : "") << "\n";
  if (interrupt.signal_number()) throw Interrupted("agent " + std::to_string(o.node.id) + " stopped", interrupt.signal_number());
}

}  // namespace

void register_agent(CLI::App& app) {
  auto o = std::make_shared<AgentCommandOptions>();
  CLI::App* c = app.add_subcommand("agent", "Run one drone's software as its own process over DDS (with `voroswarm world`)");
  c->add_option("scenario", o->scenario_path, "Scenario YAML (default: the built-in thesis 3.2.2 field test)");
  c->add_option("--id", o->node.id, "The drone's id in the team")->required()->check(CLI::NonNegativeNumber);
  c->add_option("--set", o->overrides, "Override a scenario key, as for run (repeatable)");
  c->add_option("--idle-timeout", o->node.idle_timeout_s, "Stop after this long without input; longer than the world's --reply-timeout [s]")->capture_default_str()->check(CLI::PositiveNumber);
  c->add_option("--startup-timeout", o->node.startup_timeout_s, "Stop when the first input has not come after this long [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  const std::map<std::string, net::HostLoss> losses = {{"hold", net::HostLoss::hold}, {"land", net::HostLoss::land}};
  c->add_option("--on-world-loss", o->node.on_host_loss,
                "When the world falls silent mid-run: hold (wait, and carry on when it, or a world resumed from its journal, is back) "
                "or land (answer with a descent from then on)")
      ->transform(CLI::CheckedTransformer(losses, CLI::ignore_case))
      ->default_str("hold");
  c->add_option("--world-loss-after", o->node.host_loss_after_s,
                "With --on-world-loss land: this long without input is the world's loss; longer than the world's --reply-timeout [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_flag("--quiet,-q", o->quiet, "Print nothing on success");
  add_network_options(*c, o->network);
  set_action(*c, [o] { agent_command(*o); });
}

}  // namespace voroswarm::apps
