#pragma once
// What one agent has heard: the newest beacon of each neighbour, sorted by sender id. Beacons may
// arrive in any order and at any time; they are folded in at the agent's next control tick.
#include <span>
#include <vector>

#include "voroswarm/agent/beacon.hpp"

namespace voroswarm::agent {

class Inbox {
 public:
  void receive(const Beacon& beacon) { arrived_.push_back(beacon); }

  /// Folds in what arrived since the last call and forgets neighbours last heard before
  /// oldest_sent_s. Allocates only while the buffers grow to their working size.
  void refresh(double oldest_sent_s);

  /// The neighbours as of the last refresh().
  std::span<const Beacon> neighbours() const { return latest_; }

 private:
  void fold_in_arrived();
  void merge_fresh(std::size_t fresh);  // the first `fresh` of arrived_: senders not yet held

  std::vector<Beacon> latest_, arrived_;
};

}  // namespace voroswarm::agent
