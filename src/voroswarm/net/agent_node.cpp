#include "voroswarm/net/agent_node.hpp"

#include <chrono>
#include <memory>
#include <optional>

#include "voroswarm/net/internal/steady_clock.hpp"
#include "voroswarm/net/messages.hpp"

namespace voroswarm::net {
namespace {

using internal::Clock;
using internal::seconds_since;

// What an input carries, into the drone's software, in the simulator's order: the beacons heard,
// the ground station's updates (one that is no density counted and passed over), and the
// measurement with the obstacles its sensors report and the boxes its camera's detector found.
void take_input(const voroswarm_msgs_msg_dds__AgentInput_& in, double now_s, double time_step_s, agent::Agent& agent,
                std::vector<agent::Obstacle>& seen, std::vector<perception::Detection>& boxes, AgentNodeResult& result) {
  for (std::uint32_t k = 0; k < in.beacons._length; ++k) {
    const voroswarm_msgs_msg_dds__Beacon_& b = in.beacons._buffer[k];
    agent.receive(from_message(b, static_cast<double>(b.step) * time_step_s));
  }
  for (std::uint32_t k = 0; k < in.density_updates._length; ++k) {
    const voroswarm_msgs_msg_dds__DensityUpdate_& u = in.density_updates._buffer[k];
    try {
      agent.update_belief(agent::DensityBelief{from_message(u), u.stamp});
    } catch (const std::invalid_argument&) {  // not a density: the belief stands
      ++result.bad_updates;
    }
  }
  if (!in.has_measurement) return;
  agent.measure(from_message(in.measurement, now_s));
  seen.clear();
  for (std::uint32_t k = 0; k < in.obstacles._length; ++k) seen.push_back(from_message(in.obstacles._buffer[k]));
  agent.see_obstacles(seen);
  boxes.clear();
  for (std::uint32_t k = 0; k < in.detections._length; ++k) boxes.push_back(from_message(in.detections._buffer[k]));
  agent.see(boxes);  // with perception, every image: the tracker counts those without a box too
}

}  // namespace

std::vector<agent::AgentId> drone_ids(const scenario::Scenario& s) {
  std::vector<agent::AgentId> ids;
  for (agent::AgentId id = 0; id < s.team.count; ++id) ids.push_back(id);
  for (const scenario::TeamEvent& e : s.events)  // ids after the team's, as the simulation gives them
    if (e.kind == scenario::TeamEvent::Kind::join) ids.push_back(static_cast<agent::AgentId>(ids.size()));
  return ids;
}

AgentNodeResult run_agent_node(const scenario::Scenario& s, const AgentNodeOptions& o) {
  scenario::validate(s);
  const std::vector<agent::AgentId> ids = drone_ids(s);
  if (o.id < 0 || o.id >= static_cast<agent::AgentId>(ids.size()))
    throw scenario::ScenarioError("--id: expected a drone of the team, 0 to " + std::to_string(s.team.count - 1) +
                                  (ids.size() > static_cast<std::size_t>(s.team.count)
                                       ? ", or one that joins (events), to " + std::to_string(ids.size() - 1)
                                       : std::string()) +
                                  ", got " + std::to_string(o.id));
  if (o.on_host_loss == HostLoss::land && !(o.host_loss_after_s > 0.0 && o.host_loss_after_s < o.idle_timeout_s))
    throw scenario::ScenarioError("--world-loss-after: expected more than 0 s and less than --idle-timeout (" + std::to_string(o.idle_timeout_s) +
                                  " s), got " + std::to_string(o.host_loss_after_s) + " s");
  // Briefed as the simulator briefs its drones: the team before take-off with the mission's
  // density; a drone that joins when it joins (its first input), with the density of then.
  const agent::AgentConfig config = scenario::agent_config(s);
  const density::TimeVaryingDensity field = s.coverage.field();
  const auto briefing = std::make_shared<const density::Density>(field.at(0.0));
  const bool joins = o.id >= s.team.count;
  std::optional<agent::Agent> mind;
  auto brief = [&](double now_s) {
    if (!joins) return void(mind.emplace(o.id, config, agent::DensityBelief{briefing, 0.0}));
    const auto now = field.is_static() ? briefing : std::make_shared<const density::Density>(field.at(now_s));
    mind.emplace(o.id, config, agent::DensityBelief{now, now_s});
  };
  if (!joins) brief(0.0);
  const Participant participant(o.network);
  const Reader input(participant, voroswarm_msgs_msg_dds__AgentInput__desc, topic(o.id, "input"));
  const Writer beacons(participant, voroswarm_msgs_msg_dds__Beacon__desc, topic(o.id, "beacon"));
  const Writer set_points(participant, voroswarm_msgs_msg_dds__SetPoint__desc, topic(o.id, "set_point"));
  // The drone's own pose estimate as every ROS 2 tool reads one (sensor-data QoS).
  const Writer pose(participant, geometry_msgs_msg_dds__PoseStamped__desc, topic(o.id, "pose"), Reliability::best_effort);
  WaitSet wake(participant);
  wake.attach(input);

  AgentNodeResult result;
  auto last_input = Clock::now();
  bool running = true;
  // A drone that has not measured itself yet (started, or restarted, mid-run) has nothing to say.
  bool measured = false;
  bool landing = false;  // the host was lost and o.on_host_loss is land: descending, still beaconing
  std::uint64_t last_step = 0;
  // A host's inputs come in a strict order: at each step the measurement (request none), then the
  // beacon request, then the set-point request. An input not past the last one taken is a resumed
  // host asking again; the last answers are kept to give again.
  auto order = [](std::uint64_t step, Request r) { return step * 4 + static_cast<std::uint64_t>(r) + 1; };
  std::uint64_t last_order = 0, beacon_order = 0, set_point_order = 0;
  voroswarm_msgs_msg_dds__Beacon_ last_beacon{};
  voroswarm_msgs_msg_dds__SetPoint_ last_set_point{};
  std::vector<agent::Obstacle> seen;         // the obstacles of the last measurement
  std::vector<perception::Detection> boxes;  // and the boxes in its image
  auto handle = [&](const void* sample, std::int64_t) {
    const auto& in = *static_cast<const voroswarm_msgs_msg_dds__AgentInput_*>(sample);
    ++result.inputs;
    if (in.request > static_cast<std::uint8_t>(Request::end)) return void(++result.bad_inputs);  // no request of ours
    const auto request = static_cast<Request>(in.request);
    if (request == Request::end) {
      running = false, result.ended_by_host = true;
      return;
    }
    // Times as the simulator computes them: step × dt, exactly.
    const double now_s = static_cast<double>(in.step) * s.time_step_s;
    if (in.step < last_step || !mind) {  // the host's clock went back (a new world, a new mission), or the drone joins
      if (in.step < last_step) ++result.restarts;
      brief(now_s);
      measured = landing = false;
      last_order = beacon_order = set_point_order = 0;
    }
    last_step = in.step;
    const std::uint64_t at = order(in.step, request);
    if (at <= last_order) {
      ++result.repeats;
      if (at == beacon_order) beacons.write(&last_beacon);
      if (at == set_point_order) set_points.write(&last_set_point);
      return;
    }
    last_order = at;
    agent::Agent& agent = *mind;
    take_input(in, now_s, s.time_step_s, agent, seen, boxes, result);
    if (in.has_measurement) {
      measured = true;
      geometry_msgs_msg_dds__PoseStamped_ out{};
      stamp(out.header, now_s);
      out.pose = in.measurement;
      pose.write(&out);
    }
    if (!measured && (request == Request::beacon || request == Request::set_point)) return;
    switch (request) {
      case Request::beacon: {
        to_message(agent.beacon(now_s), in.step, last_beacon);
        beacons.write(&last_beacon);
        beacon_order = last_order;
        ++result.beacons;
        break;
      }
      case Request::set_point: {
        to_message(landing ? agent.land() : agent.tick(now_s), in.step, now_s, last_set_point);
        set_points.write(&last_set_point);
        set_point_order = last_order;
        ++result.ticks;
        break;
      }
      case Request::end:
      case Request::none:
        break;
    }
  };
  while (running) {
    if (o.stop && o.stop->load()) break;
    if (wake.wait(0.2) && input.take(handle) > 0) last_input = Clock::now();
    const double silent_s = seconds_since(last_input);
    if (o.on_host_loss == HostLoss::land && result.inputs > 0 && !landing && silent_s > o.host_loss_after_s)
      landing = result.landed_on_host_loss = true;
    if (silent_s > (result.inputs > 0 ? o.idle_timeout_s : o.startup_timeout_s)) break;
  }
  return result;
}

}  // namespace voroswarm::net
