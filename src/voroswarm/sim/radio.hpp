#pragma once
// Single-hop broadcast radio between agents (thesis 3.2.2). A beacon reaches every other live
// agent strictly within radio range of the sender at send time, except those it is lost to, and
// arrives a fixed latency later. Nothing is relayed. Delivery is decided on true positions (the
// physics of the link); the beacon itself carries only what the sender knows.
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "voroswarm/geometry/vec2.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm {

struct Beacon {
  std::int32_t sender_id = 0;
  Vec2 p_W = Vec2::Zero();  ///< the sender's own position estimate [m]
  Vec2 v_W = Vec2::Zero();  ///< the sender's velocity [m/s]
  double sent_s = 0.0;      ///< send time [s]
};

/// What one agent has heard: the newest beacon of each neighbour, sorted by sender id.
class Inbox {
 public:
  void receive(const Beacon& beacon) { arrived_.push_back(beacon); }

  /// Folds in what arrived since the last call and forgets neighbours last heard before
  /// oldest_sent_s. Allocates only while the buffers grow to their working size.
  void refresh(double oldest_sent_s);

  /// The neighbours as of the last refresh().
  std::span<const Beacon> neighbours() const { return latest_; }

 private:
  std::vector<Beacon> latest_, arrived_, merged_;
};

class Radio {
 public:
  Radio(const RadioConfig& config, std::uint64_t seed);

  /// Sends beacons[k] from agent beacons[k].sender_id, which is its index into positions and
  /// inboxes. p_true_W are the true positions at send time; dead agents neither send nor hear.
  void broadcast(std::span<const Beacon> beacons, std::span<const Vec2> p_true_W, std::span<const std::uint8_t> alive,
                 std::span<Inbox> inboxes);

  /// Hands over every beacon due by now_s.
  void deliver(double now_s, std::span<Inbox> inboxes);

  std::uint64_t sent() const { return sent_; }
  std::uint64_t delivered() const { return delivered_; }

 private:
  struct InFlight {
    double due_s;
    std::uint32_t receiver;
    Beacon beacon;
  };
  void hand_over(std::uint32_t receiver, const Beacon& beacon, std::span<Inbox> inboxes);
  void send_to_all(const Beacon& beacon, std::span<const std::uint8_t> alive, std::span<Inbox> inboxes);

  RadioConfig config_;
  std::uint64_t seed_;
  std::uint64_t round_ = 0;
  std::uint64_t sent_ = 0, delivered_ = 0;
  std::deque<InFlight> in_flight_;  // due times grow with push order: latency is constant
};

}  // namespace voroswarm
