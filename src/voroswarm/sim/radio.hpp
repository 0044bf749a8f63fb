#pragma once
// The simulator's transports: links that depend on where the antennas truly are.
//
// Radio: single-hop broadcast (thesis 3.2.2). A beacon reaches every other live antenna strictly
// within radio range of the sender at send time, except those it is lost to, and arrives a fixed
// latency later. Nothing is relayed. Delivery is decided on true positions (the physics of the
// link); the beacon itself carries only what the sender knows.
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "voroswarm/agent/transport.hpp"
#include "voroswarm/geometry/spatial_grid.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::sim {

/// A transport of the simulated world: before each round of sends the world tells it where every
/// antenna is.
class SimulatedTransport : public agent::Transport {
 public:
  /// The antennas for the sends that follow: ids[k] truly at p_true_W[k]; those with alive[k] = 0
  /// neither send nor hear. The three spans have equal length; ids are unique and non-negative.
  virtual void place_antennas(std::span<const agent::AgentId> ids, std::span<const Vec2> p_true_W,
                              std::span<const std::uint8_t> alive) = 0;
};

class Radio final : public SimulatedTransport {
 public:
  /// Validates the configuration; throws scenario::ScenarioError naming the key.
  Radio(const scenario::RadioConfig& config, std::uint64_t seed);

  void place_antennas(std::span<const agent::AgentId> ids, std::span<const Vec2> p_true_W,
                      std::span<const std::uint8_t> alive) override;
  /// A sender not placed, or not alive, reaches no one.
  void send(const agent::Beacon& beacon) override;
  void deliver(double now_s, const Receiver& receive) override;
  agent::TransportStats stats() const override { return stats_; }

 private:
  // One beacon on its way to one receiver; the beacon itself is stored once, in sent_.
  struct InFlight {
    double due_s;
    agent::AgentId receiver;
    std::uint64_t beacon;  // sent_[beacon - first_sent_]
  };
  void hand_over(std::uint32_t receiver_slot, const agent::Beacon& beacon, std::uint64_t number);

  scenario::RadioConfig config_;
  std::uint64_t seed_;
  std::uint64_t round_ = 0;  // beacon rounds so far: one per place_antennas()
  agent::TransportStats stats_;
  std::vector<agent::AgentId> ids_;
  std::vector<Vec2> p_true_W_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::int32_t> slot_of_id_;  // −1: no antenna with that id
  geometry::SpatialGrid grid_;                      // of p_true_W_, for a finite range
  std::int64_t rings_ = 0;
  std::deque<InFlight> in_flight_;        // due times grow with push order: latency is constant
  std::deque<agent::Beacon> sent_;         // beacons some receiver still waits for
  std::uint64_t first_sent_ = 0;           // number of the beacon at sent_.front()
};

}  // namespace voroswarm::sim
