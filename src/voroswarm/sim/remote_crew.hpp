#pragma once
// The drones' software running elsewhere (each in its own process, say) while this simulation
// keeps the world: the simulation hands the crew each drone's inputs in the order the agents in
// the simulation would take them, and takes back its beacons and set-points. With a crew that
// answers every request, a run is the same as with the agents in the simulation, bit for bit.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "voroswarm/agent/agent.hpp"

namespace voroswarm::sim {

class RemoteCrew {
 public:
  virtual ~RemoteCrew() = default;
  /// Slot's drone measured itself at this step (from several threads, never two for one slot).
  virtual void measure(std::size_t slot, const agent::Measurement& measurement) = 0;
  /// With obstacles in the world: the ones slot's sensors report with that measurement (the same
  /// threads; the span lives until the call returns).
  virtual void see_obstacles(std::size_t slot, std::span<const agent::Obstacle> obstacles) = 0;
  /// Every measurement of the step is in: what each drone measured and heard since its last
  /// input goes to it now, before anything it hears later.
  virtual void sensed(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission) = 0;
  /// With perception: the boxes slot's detector found in the image taken with that measurement
  /// (the same threads; the span lives until the call returns).
  virtual void see(std::size_t slot, std::span<const perception::Detection> detections) = 0;
  /// Slot's drone heard the ground station's density update (from this thread, in order).
  virtual void update_belief(std::size_t slot, const agent::DensityBelief& belief) = 0;
  /// Slot's drone heard a beacon (from several threads, never two for one slot).
  virtual void receive(std::size_t slot, const agent::Beacon& beacon) = 0;
  /// The beacons of the drones in the mission, by slot; empty for one that did not answer.
  virtual void beacons(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission,
                       std::vector<std::optional<agent::Beacon>>& out) = 0;
  /// One control tick of the drones in the mission: their set-points, by slot; empty for one
  /// that did not answer.
  virtual void tick(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission,
                    std::vector<std::optional<agent::SetPoint>>& out) = 0;
};

}  // namespace voroswarm::sim
