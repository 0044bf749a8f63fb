#pragma once
// The options every process of the distributed runtime shares: where its processes meet.
#include <CLI/CLI.hpp>

#include "voroswarm/net/dds.hpp"

namespace voroswarm::apps {

/// --domain, --loopback, --tag, --max-participants.
void add_network_options(CLI::App& command, net::NetworkConfig& network);

/// The same options as arguments for a child process.
std::vector<std::string> network_arguments(const net::NetworkConfig& network);

}  // namespace voroswarm::apps
