#pragma once
// One drone's software as its own process (thesis 3.2.2: every drone runs its own controller):
// the same agent::Agent as in the simulator, fed by the AgentInput messages its host (the world
// process, or a flight stack's bridge) sends on rt/uav<id>/input, answering with its beacon on
// rt/uav<id>/beacon and its set-point on rt/uav<id>/set_point; its pose estimate goes out as a
// geometry_msgs/PoseStamped on rt/uav<id>/pose for ROS 2 tools.
#include <atomic>
#include <cstdint>

#include "voroswarm/net/dds.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::net {

struct AgentNodeOptions {
  agent::AgentId id = 0;
  NetworkConfig network;
  /// Without input for this long the host is gone, and the node stops [s].
  double idle_timeout_s = 30.0;
  /// How long the host has to send its first input (a world may start after its agents) [s].
  double startup_timeout_s = 120.0;
  /// Set from a signal handler to stop at the next wake-up.
  const std::atomic<bool>* stop = nullptr;
};

struct AgentNodeResult {
  std::uint64_t inputs = 0, ticks = 0, beacons = 0;
  std::uint64_t restarts = 0;  ///< hosts that started over (their clock went back): each met with a fresh briefing
  bool ended_by_host = false;  ///< the host said the run is over (else: idle or stopped)
};

/// Throws ScenarioError naming the key of what the distributed runtime does not carry yet:
/// perception, obstacles, the ground station's updates (targets), drones joining mid-run.
void require_distributable(const scenario::Scenario& scenario);

/// Runs drone `id` of the scenario, briefed as the simulator briefs it, until its host ends the
/// run, falls silent for idle_timeout_s, or `stop` is set. A host that restarts (its steps start
/// over, e.g. a world process started again) gets the drone anew, briefed as before take-off. Throws ScenarioError for an id the
/// scenario has no drone for and DdsError when the middleware fails.
AgentNodeResult run_agent_node(const scenario::Scenario& scenario, const AgentNodeOptions& options);

}  // namespace voroswarm::net
