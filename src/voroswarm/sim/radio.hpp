#pragma once
// The simulator's transports: links that depend on where the antennas truly are.
//
// Radio: single-hop broadcast (thesis 3.2.2). A beacon reaches every other live antenna strictly
// within radio range of the sender at send time, except those it is lost to, and arrives a fixed
// latency later. Nothing is relayed. Delivery is decided on true positions (the physics of the
// link); the beacon itself carries only what the sender knows.
#include <cstdint>
#include <span>
#include <vector>

#include "voroswarm/agent/transport.hpp"
#include "voroswarm/geometry/spatial_grid.hpp"
#include "voroswarm/parallel/thread_pool.hpp"
#include "voroswarm/scenario/scenario.hpp"
#include "voroswarm/sim/internal/fifo.hpp"

namespace voroswarm::sim {

/// A transport of the simulated world: before each round of sends the world tells it where every
/// antenna is.
class SimulatedTransport : public agent::Transport {
 public:
  /// The antennas for the sends that follow: ids[k] truly at p_true_W[k]; those with alive[k] = 0
  /// neither send nor hear. The three spans have equal length; ids are unique and non-negative.
  virtual void place_antennas(std::span<const agent::AgentId> ids, std::span<const Vec2> p_true_W,
                              std::span<const std::uint8_t> alive) = 0;

  /// Threads deliver() may share its receivers out over (none: this thread alone). Each receiver's
  /// beacons still come in the order they fell due; receive() then runs on several threads at
  /// once, never at once for one receiver.
  virtual void share_delivery(parallel::ThreadPool* pool) { (void)pool; }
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
  void share_delivery(parallel::ThreadPool* pool) override { pool_ = pool; }

 private:
  // Where the antennas were for one round of sends; kept while a beacon of it is on its way, so
  // that who hears a beacon is decided on the positions at send time.
  struct Round {
    std::uint64_t number = 0;
    std::vector<agent::AgentId> ids;
    std::vector<Vec2> p_true_W;
    std::vector<std::uint8_t> alive;
    geometry::SpatialGrid grid;  // of p_true_W, for a finite range
    std::int64_t rings = 0;
    bool in_slot_order = false;  // deliver() visits receivers in slot order: consecutive slots are near
  };
  // One beacon on its way to everyone who will hear it: memory grows with the beacons sent, not
  // with the links.
  // The beacon first, on a cache line of its own start: the part every receiver reads is then
  // one line.
  struct alignas(64) InFlight {
    agent::Beacon beacon;
    double due_s;
    std::uint32_t sender_slot;  // in its round
    std::uint64_t round;        // rounds_[round − rounds_.front().number]
  };
  // Calls hear(slot) for each other live antenna of the round in range of antenna `at`, in a fixed
  // order; scratch: the calling worker's. The range is symmetric: these are the receivers of a
  // sender and the senders a receiver can hear. The loss draws are made by the caller.
  template <class Hear>
  void for_each_in_range(const Round& round, std::uint32_t at, std::vector<std::uint32_t>& scratch, Hear&& hear) const;
  Round& fresh_round();

  scenario::RadioConfig config_;
  std::uint64_t seed_;
  agent::TransportStats stats_;
  internal::Fifo<Round> rounds_;           // the newest at the back; older ones while in use
  std::vector<Round> spare_;               // rounds done with, kept for their storage
  std::vector<std::int32_t> slot_of_id_;   // of the newest round; −1: no antenna with that id
  internal::Fifo<InFlight> in_flight_;     // due times grow with push order: latency is constant
  std::vector<std::int32_t> first_from_, next_from_;  // deliver(): the due beacons of each sender slot
  std::vector<std::vector<std::uint32_t>> scratch_;    // deliver(): per worker, the senders in range
  std::vector<std::vector<const agent::Beacon*>> heard_;  // deliver(): per worker, one receiver's beacons
  parallel::ThreadPool* pool_ = nullptr;
};

}  // namespace voroswarm::sim
