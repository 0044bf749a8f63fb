#pragma once
// The options every process of the distributed runtime shares: where its processes meet.
#include <CLI/CLI.hpp>

#include "voroswarm/net/dds.hpp"

namespace voroswarm::apps {

struct NetworkOptions {
  net::NetworkConfig network;
  std::string keystore;  ///< with DDS Security: the swarm keystore (voroswarm keys create)
  std::string enclave;   ///< the identity in it; empty: the process's own (uav<id>, world)

  /// The network with the enclave's security files when a keystore is given; throws
  /// ScenarioError naming what is missing.
  net::NetworkConfig resolved(const std::string& own_enclave) const;
};

/// --domain, --loopback, --tag, --max-participants, --keystore, --enclave.
void add_network_options(CLI::App& command, NetworkOptions& options);

/// The same options as arguments for a child process (without --enclave).
std::vector<std::string> network_arguments(const NetworkOptions& options);

}  // namespace voroswarm::apps
