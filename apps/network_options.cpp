#include "apps/network_options.hpp"

namespace voroswarm::apps {

void add_network_options(CLI::App& command, net::NetworkConfig& network) {
  command.add_option("--domain", network.domain_id, "DDS domain (as ROS_DOMAIN_ID)")->capture_default_str()->check(CLI::Range(0, 232));
  command.add_flag("--loopback", network.loopback, "This machine only: the loopback interface, no multicast, 127.0.0.1 as the peer");
  command.add_option("--tag", network.tag, "Only processes with the same tag see each other (one run among several on a network)");
  command.add_option("--max-participants", network.max_participants, "With --loopback: processes that may share this machine")
      ->capture_default_str()
      ->check(CLI::Range(1, 120));
}

std::vector<std::string> network_arguments(const net::NetworkConfig& network) {
  std::vector<std::string> out = {"--domain", std::to_string(network.domain_id), "--max-participants", std::to_string(network.max_participants)};
  if (network.loopback) out.push_back("--loopback");
  if (!network.tag.empty()) out.insert(out.end(), {"--tag", network.tag});
  return out;
}

}  // namespace voroswarm::apps
