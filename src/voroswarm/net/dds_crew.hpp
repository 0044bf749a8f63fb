#pragma once
// The world's side of the distributed runtime: every drone's software in its own process, reached
// over DDS. Each step the world sends a drone what it measured and heard (rt/uav<id>/input) and,
// when due, asks for its beacon (rt/uav<id>/beacon) or its set-point (rt/uav<id>/set_point), and
// waits for the answers: in lockstep, so that the run is the simulator's run, bit for bit, while
// every drone answers. A drone that does not answer in time is flown on hold (zero velocity) and
// sends no beacon; it is waited for only briefly from then on, and is back when it answers again
// (a restarted process rejoins with a fresh mind).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "voroswarm/net/dds.hpp"
#include "voroswarm/net/latency_histogram.hpp"
#include "voroswarm/sim/remote_crew.hpp"

namespace voroswarm::net {

struct CrewOptions {
  NetworkConfig network;
  double reply_timeout_s = 2.0;     ///< how long a drone that answers may take [s, wall]
  double rejoin_wait_s = 0.02;      ///< how long one that did not is waited for [s, wall]
  double startup_timeout_s = 60.0;  ///< how long the drones have to show up [s, wall]
  /// Simulated seconds per wall-clock second at most (1: real time, as in the field); 0: as
  /// fast as the drones answer.
  double pace = 0.0;
  void validate() const;
};

/// What the crew saw over a run.
struct CrewStats {
  std::uint64_t requests = 0;   ///< beacons and set-points asked for
  std::uint64_t missed = 0;     ///< of them, not answered in time
  std::uint64_t rejoins = 0;    ///< drones that answered again after missing
  /// Each beacon's way from its drone's writer to the world's reader, and each set-point's from
  /// the world's request to the answer read (the drone's tick included) [ms, wall].
  LatencyHistogram beacon_latency, set_point_round_trip;
};

class DdsCrew final : public sim::RemoteCrew {
 public:
  /// Endpoints for the drones `ids` of a world stepping time_step_s [s]; waits until every one
  /// has shown up, else throws std::runtime_error naming those missing.
  DdsCrew(std::span<const agent::AgentId> ids, double time_step_s, const CrewOptions& options);
  /// Tells every drone the run is over.
  ~DdsCrew() override;
  DdsCrew(const DdsCrew&) = delete;
  DdsCrew& operator=(const DdsCrew&) = delete;

  void measure(std::size_t slot, const agent::Measurement& measurement) override;
  void see_obstacles(std::size_t slot, std::span<const agent::Obstacle> obstacles) override;
  void update_belief(std::size_t slot, const agent::DensityBelief& belief) override;
  void see(std::size_t slot, std::span<const perception::Detection> detections) override;
  void sensed(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission) override;
  void receive(std::size_t slot, const agent::Beacon& beacon) override;
  void beacons(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission,
               std::vector<std::optional<agent::Beacon>>& out) override;
  void tick(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission,
            std::vector<std::optional<agent::SetPoint>>& out) override;

  const CrewStats& stats() const { return stats_; }

 private:
  struct Drone;
  enum class Want { beacon, set_point };
  void send(std::size_t slot, std::int64_t step, double now_s, std::uint8_t request);
  /// The slots served: the drones that joined so far (the simulation's slots, of which `by_slot`
  /// has one each), not those still to join.
  std::size_t joined(std::span<const std::uint8_t> by_slot) const { return std::min(drones_.size(), by_slot.size()); }
  /// Asks the drones in the mission for `want` at `step` and collects the answers.
  void ask(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission, Want want);
  /// Waits for the answers to `want` at `step` from the slots asked; marks those that missed.
  void collect(std::int64_t step, Want want, std::span<const std::uint8_t> asked);

  CrewOptions options_;
  double time_step_s_;
  Participant participant_;
  WaitSet replies_;
  std::vector<std::unique_ptr<Drone>> drones_;
  CrewStats stats_;
  std::chrono::steady_clock::time_point started_;  // wall clock at step 0, for the pace
  bool paced_ = false;                               // started_ is set
};

}  // namespace voroswarm::net
