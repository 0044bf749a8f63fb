#pragma once
// How beacons move between agents, whatever carries them: the simulator's radio model, or a
// middleware between processes. An agent never sees its transport; the program that hosts the
// agent sends the agent's beacon and hands it what the transport delivers.
#include <cstdint>
#include <functional>
#include <span>

#include "voroswarm/agent/beacon.hpp"

namespace voroswarm::agent {

struct TransportStats {
  std::uint64_t sent = 0;       ///< beacons handed to send()
  std::uint64_t delivered = 0;  ///< beacons handed to a receiver (one beacon reaches many)
};

class Transport {
 public:
  /// Called with beacons that reach one receiver, in the order they fell due: a receiver's
  /// beacons of one delivery may come in one call or in several.
  using Receiver = std::function<void(AgentId receiver_id, std::span<const Beacon* const> beacons)>;

  virtual ~Transport() = default;

  /// Takes the beacon its sender wants sent now (at beacon.sent_s).
  virtual void send(const Beacon& beacon) = 0;

  /// Hands every beacon due by now_s to receive(), each receiver's in the order they fell due.
  virtual void deliver(double now_s, const Receiver& receive) = 0;

  virtual TransportStats stats() const = 0;
};

}  // namespace voroswarm::agent
