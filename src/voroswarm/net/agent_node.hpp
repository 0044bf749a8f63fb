#pragma once
// One drone's software as its own process (thesis 3.2.2: every drone runs its own controller):
// the same agent::Agent as in the simulator, fed by the AgentInput messages its host (the world
// process, or a flight stack's bridge) sends on rt/uav<id>/input, answering with its beacon on
// rt/uav<id>/beacon and its set-point on rt/uav<id>/set_point; its pose estimate goes out as a
// geometry_msgs/PoseStamped on rt/uav<id>/pose for ROS 2 tools.
#include <atomic>
#include <cstdint>
#include <vector>

#include "voroswarm/net/dds.hpp"
#include "voroswarm/scenario/scenario.hpp"

namespace voroswarm::net {

/// What a drone does when its host falls silent mid-run (a world process that died): hold (wait,
/// and carry on where it was when the host, or one resumed from its journal, speaks again) or
/// land (from then on it answers with a descent to the ground; its beacons still say where it is).
enum class HostLoss { hold, land };

struct AgentNodeOptions {
  agent::AgentId id = 0;
  NetworkConfig network;
  HostLoss on_host_loss = HostLoss::hold;
  /// With HostLoss::land: silence for this long is the host's loss [s]. Longer than the host's
  /// own waits for other drones (the world's --reply-timeout).
  double host_loss_after_s = 5.0;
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
  std::uint64_t bad_updates = 0;  ///< density updates that were no density (a component not a Gaussian), ignored
  std::uint64_t bad_inputs = 0;   ///< inputs with a request the runtime does not know, ignored
  std::uint64_t repeats = 0;   ///< inputs asked again by a resumed host: what was taken not taken twice, answers given again
  bool landed_on_host_loss = false;  ///< with HostLoss::land: the host fell silent and the drone went down
  bool ended_by_host = false;  ///< the host said the run is over (else: idle or stopped)
};

/// The ids of the scenario's drones in the simulation's slot order: the team's, then those that
/// join mid-run (events), each of which runs as its own process from the start.
std::vector<agent::AgentId> drone_ids(const scenario::Scenario& scenario);

/// Runs drone `id` of the scenario, briefed as the simulator briefs it, until its host ends the
/// run, falls silent for idle_timeout_s, or `stop` is set. A host that restarts (its steps start
/// over, e.g. a world process started again) gets the drone anew, briefed as before take-off. A
/// host that resumes (a world replaying its journal) may ask again what the one that died asked
/// last: the input is not taken twice, and the answer already given is given again. Throws
/// ScenarioError for an id the scenario has no drone for and DdsError when the middleware fails.
AgentNodeResult run_agent_node(const scenario::Scenario& scenario, const AgentNodeOptions& options);

}  // namespace voroswarm::net
