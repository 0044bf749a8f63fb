#pragma once
// What one agent has heard: the newest report of each neighbour, sorted by sender id, and, from
// cluster mates and other clusters, the newest news of a virtual agent each sender carried.
// Beacons may arrive in any order and at any time: a known sender's newer beacon replaces its
// record as it arrives, a new sender is taken in at the next refresh (each control tick). The
// news and the neighbours' sightings of the target are kept apart, only from senders that carry
// any, so that a drone outside any cluster and without perception holds 32 bytes a neighbour,
// not the whole beacon.
#include <cmath>
#include <span>

#include "voroswarm/agent/beacon.hpp"
#include "voroswarm/agent/internal/latest_by_sender.hpp"
#include "voroswarm/perception/observation.hpp"

namespace voroswarm::agent {

/// What a drone keeps of a neighbour's beacon: who, where (and how high), and when. Half a cache
/// line: a round's arrivals write, and each tick reads, every neighbour's record.
struct NeighbourReport {
  AgentId sender_id = 0;
  /// [m]; a float, in the padding after the id (2 µm at 30 m), so that a record stays 32 bytes.
  float altitude_m = 0.0f;
  double sent_s = 0.0;      ///< [s]; before the position, whose 16-byte alignment would pad it to 48
  Vec2 p_W = Vec2::Zero();  ///< [m]
};
static_assert(sizeof(NeighbourReport) == 32);

/// A beacon's news of its sender's virtual agent (thesis 4.2.5).
struct VirtualAgentNews {
  AgentId sender_id = 0;
  double sent_s = 0.0;         ///< when the beacon was sent [s]
  Vec2 psi_W = Vec2::Zero();   ///< [m]
  double psi_stamp_s = 0.0;    ///< when the cluster's leader set it [s]
};

/// A beacon's sighting of the target (eq. 4.5).
struct SharedSighting {
  AgentId sender_id = 0;
  double sent_s = 0.0;             ///< when the beacon was sent [s]
  perception::Observation seen;    ///< the sender's observation, with its capture time
};

class Inbox {
 public:
  void receive(const Beacon& b) {
    reports_.receive(NeighbourReport{b.sender_id, static_cast<float>(b.altitude_m), b.sent_s, b.p_W});
    if (std::isfinite(b.psi_stamp_s)) news_.receive(VirtualAgentNews{b.sender_id, b.sent_s, b.psi_W, b.psi_stamp_s});
    if (keeps_sightings_ && std::isfinite(b.seen_s))
      sightings_.receive(SharedSighting{b.sender_id, b.sent_s,
                                        perception::Observation{b.seen_from_W, {b.seen_azimuth_rad, b.seen_elevation_rad}, b.seen_s}});
  }

  /// Whether sightings are kept (by default they are): a drone without perception has no use for
  /// them, and reading a beacon's sighting fields costs a cache line per beacon.
  void keep_sightings(bool keep) { keeps_sightings_ = keep; }

  /// Takes in the senders heard for the first time since the last call and forgets senders last
  /// heard before oldest_sent_s. Allocates only while the buffers grow to their working size.
  void refresh(double oldest_sent_s) {
    reports_.refresh(oldest_sent_s);
    news_.refresh(oldest_sent_s);
    sightings_.refresh(oldest_sent_s);
  }

  /// The neighbours held: those of the last refresh(), each with its newest beacon since.
  std::span<const NeighbourReport> neighbours() const { return reports_.latest(); }
  /// The news of virtual agents in the newest beacon of each sender that carried any (a sender's
  /// news only grows fresher, so this is the news in its newest beacon).
  std::span<const VirtualAgentNews> news() const { return news_.latest(); }
  /// The sighting in the newest beacon of each sender that carried one.
  std::span<const SharedSighting> sightings() const { return sightings_.latest(); }

 private:
  internal::LatestBySender<NeighbourReport> reports_;
  internal::LatestBySender<VirtualAgentNews> news_;
  internal::LatestBySender<SharedSighting> sightings_;
  bool keeps_sightings_ = true;
};

}  // namespace voroswarm::agent
