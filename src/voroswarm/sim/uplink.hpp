#pragma once
// The operator's ground station (thesis 4.1.2): it sees the true density and, at its rate, sends
// every drone in range a snapshot of it. An update reaches each listening drone strictly within
// range of the station at delivery time, latency after it was sent, unless it is lost to that
// drone (a draw keyed by the update and the drone, nothing else).
#include <cstdint>
#include <functional>
#include <memory>
#include <span>

#include "voroswarm/agent/agent.hpp"
#include "voroswarm/scenario/scenario.hpp"
#include "voroswarm/sim/internal/fifo.hpp"

namespace voroswarm::sim {

class Uplink {
 public:
  Uplink(const scenario::UplinkConfig& config, const Vec2& station_W, std::uint64_t seed);

  /// Queues the density of now_s for delivery at now_s + latency.
  void send(double now_s, density::Density truth);

  /// Hands every update due by now_s to receive(slot, belief) for each slot k with listening[k],
  /// ids[k] its drone and p_true_W[k] its true position.
  void deliver(double now_s, std::span<const agent::AgentId> ids, std::span<const Vec2> p_true_W,
               std::span<const std::uint8_t> listening, const std::function<void(std::size_t, const agent::DensityBelief&)>& receive);

  std::uint64_t sent() const { return sent_; }
  std::uint64_t delivered() const { return delivered_; }

 private:
  struct Update {
    double due_s;
    std::uint64_t number;
    agent::DensityBelief belief;
  };
  scenario::UplinkConfig config_;
  Vec2 station_W_;
  std::uint64_t seed_;
  std::uint64_t sent_ = 0, delivered_ = 0;
  internal::Fifo<Update> in_flight_;
};

}  // namespace voroswarm::sim
