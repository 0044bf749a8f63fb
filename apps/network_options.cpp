#include "apps/network_options.hpp"

#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::apps {

net::NetworkConfig NetworkOptions::resolved(const std::string& own_enclave) const {
  net::NetworkConfig out = network;
  if (keystore.empty()) return out;
  out.enclave = enclave.empty() ? own_enclave : enclave;
  try {
    out.security = net::SecurityFiles::of(keystore, out.enclave);
  } catch (const std::runtime_error& e) {
    throw scenario::ScenarioError(std::string("--keystore: ") + e.what());
  }
  return out;
}

void add_network_options(CLI::App& command, NetworkOptions& options) {
  net::NetworkConfig& network = options.network;
  command.add_option("--keystore", options.keystore, "DDS Security: the swarm keystore (voroswarm keys create); without: no security");
  command.add_option("--enclave", options.enclave, "The identity in the keystore (default: the process's own, uav<id> or world)");
  command.add_option("--domain", network.domain_id, "DDS domain (as ROS_DOMAIN_ID)")->capture_default_str()->check(CLI::Range(0, 230));
  command.add_flag("--loopback", network.loopback, "This machine only: the loopback interface, no multicast, 127.0.0.1 as the peer");
  command.add_option("--tag", network.tag, "Only processes with the same tag see each other (one run among several on a network)");
  command.add_option("--max-participants", network.max_participants, "With --loopback: processes that may share this machine")
      ->capture_default_str()
      ->check(CLI::Range(1, 120));
}

std::vector<std::string> network_arguments(const NetworkOptions& options) {
  const net::NetworkConfig& network = options.network;
  std::vector<std::string> out = {"--domain", std::to_string(network.domain_id), "--max-participants", std::to_string(network.max_participants)};
  if (network.loopback) out.push_back("--loopback");
  if (!network.tag.empty()) out.insert(out.end(), {"--tag", network.tag});
  if (!options.keystore.empty()) out.insert(out.end(), {"--keystore", options.keystore});
  return out;
}

}  // namespace voroswarm::apps
