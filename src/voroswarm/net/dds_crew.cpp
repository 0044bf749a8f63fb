#include "voroswarm/net/dds_crew.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "voroswarm/net/internal/steady_clock.hpp"
#include "voroswarm/net/messages.hpp"

namespace voroswarm::net {
namespace {

using internal::Clock;
using internal::seconds;
using internal::seconds_from_now;
using internal::seconds_until;

}  // namespace

struct DdsCrew::Drone {
  agent::AgentId id;
  Writer input;
  Reader beacon, set_point;
  // Since the last input: the beacons heard (with the step each was sent at) and the measurement.
  std::vector<voroswarm_msgs_msg_dds__Beacon_> heard;
  bool measured = false;
  agent::Measurement measurement;
  std::vector<voroswarm_msgs_msg_dds__Obstacle_> obstacles;    // reported with the measurement
  std::vector<voroswarm_msgs_msg_dds__Detection_> detections;  // found in the image taken with it
  // The ground station's updates heard since the last input, and their components.
  std::vector<voroswarm_msgs_msg_dds__DensityUpdate_> updates;
  std::vector<std::vector<voroswarm_msgs_msg_dds__Gaussian_>> update_gaussians;
  bool responsive = true;
  bool late = false;  // it answered an earlier request after its time
  std::int64_t asked_ns = 0;  // when the last input went out
  // The answer to the current request, when it came.
  std::optional<agent::Beacon> beacon_answer;
  std::optional<agent::SetPoint> set_point_answer;

  Drone(const Participant& p, agent::AgentId drone)
      : id(drone),
        input(p, voroswarm_msgs_msg_dds__AgentInput__desc, topic(drone, "input")),
        beacon(p, voroswarm_msgs_msg_dds__Beacon__desc, topic(drone, "beacon")),
        set_point(p, voroswarm_msgs_msg_dds__SetPoint__desc, topic(drone, "set_point")) {}

  bool present() const { return input.matched() > 0 && beacon.matched() > 0 && set_point.matched() > 0; }
};

void CrewOptions::validate() const {
  network.validate();
  for (const auto& [name, v] : {std::pair{"reply_timeout", reply_timeout_s}, {"rejoin_wait", rejoin_wait_s}, {"startup_timeout", startup_timeout_s},
                                {"pace", pace}})
    if (!(v >= 0.0 && std::isfinite(v))) throw std::invalid_argument(std::string(name) + ": expected a finite time >= 0 s, got " + std::to_string(v));
}

DdsCrew::DdsCrew(std::span<const agent::AgentId> ids, double time_step_s, const CrewOptions& options)
    : options_((options.validate(), options)), time_step_s_(time_step_s), participant_(options.network), replies_(participant_) {
  for (const agent::AgentId id : ids) {
    drones_.push_back(std::make_unique<Drone>(participant_, id));
    replies_.attach(drones_.back()->beacon);
    replies_.attach(drones_.back()->set_point);
  }
  const Clock::time_point deadline = seconds_from_now(options_.startup_timeout_s);
  while (true) {
    std::string missing;
    for (const auto& d : drones_)
      if (!d->present()) missing += (missing.empty() ? "" : ", ") + std::to_string(d->id);
    if (missing.empty()) break;
    if (seconds_until(deadline) <= 0.0)
      throw std::runtime_error("drones " + missing + " did not show up within " + std::to_string(options_.startup_timeout_s) +
                               " s (is each `voroswarm agent --id K` running, with the same --domain and --tag?)");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

DdsCrew::~DdsCrew() {
  for (std::size_t slot = 0; slot < drones_.size(); ++slot) {
    try {
      send(slot, 0, 0.0, static_cast<std::uint8_t>(Request::end));
    } catch (const std::exception&) {  // the run's result stands; a drone left over times out
    }
  }
}

void DdsCrew::measure(std::size_t slot, const agent::Measurement& m) {
  drones_[slot]->measurement = m;
  drones_[slot]->measured = true;
}

void DdsCrew::see_obstacles(std::size_t slot, std::span<const agent::Obstacle> obstacles) {
  std::vector<voroswarm_msgs_msg_dds__Obstacle_>& out = drones_[slot]->obstacles;
  out.clear();
  out.resize(obstacles.size());
  for (std::size_t k = 0; k < obstacles.size(); ++k) to_message(obstacles[k], out[k]);
}

void DdsCrew::see(std::size_t slot, std::span<const perception::Detection> detections) {
  std::vector<voroswarm_msgs_msg_dds__Detection_>& out = drones_[slot]->detections;
  out.clear();
  out.resize(detections.size());
  for (std::size_t k = 0; k < detections.size(); ++k) to_message(detections[k], out[k]);
}

void DdsCrew::update_belief(std::size_t slot, const agent::DensityBelief& belief) {
  Drone& d = *drones_[slot];
  const std::size_t k = d.updates.size();
  d.updates.push_back({});
  d.update_gaussians.resize(k + 1);
  to_message(belief.density(), belief.stamp_s, d.updates[k], d.update_gaussians[k]);
}

void DdsCrew::receive(std::size_t slot, const agent::Beacon& beacon) {
  voroswarm_msgs_msg_dds__Beacon_ b{};
  // Sent at a step of the world's clock: its index carries the stamp exactly.
  to_message(beacon, static_cast<std::uint64_t>(std::llround(beacon.sent_s / time_step_s_)), b);
  drones_[slot]->heard.push_back(b);
}

void DdsCrew::send(std::size_t slot, std::int64_t step, double now_s, std::uint8_t request) {
  Drone& d = *drones_[slot];
  voroswarm_msgs_msg_dds__AgentInput_ in{};
  stamp(in.header, now_s);
  in.step = static_cast<std::uint64_t>(step);
  in.beacons._buffer = d.heard.data();
  in.beacons._length = in.beacons._maximum = static_cast<std::uint32_t>(d.heard.size());
  in.beacons._release = false;
  in.has_measurement = d.measured;
  if (d.measured) to_message(d.measurement, in.measurement);
  if (d.measured) {
    in.obstacles._buffer = d.obstacles.data();
    in.obstacles._length = in.obstacles._maximum = static_cast<std::uint32_t>(d.obstacles.size());
    in.detections._buffer = d.detections.data();
    in.detections._length = in.detections._maximum = static_cast<std::uint32_t>(d.detections.size());
  }
  in.obstacles._release = in.detections._release = false;
  for (std::size_t k = 0; k < d.updates.size(); ++k) {  // the components' storage is final now
    d.updates[k].gaussians._buffer = d.update_gaussians[k].data();
    d.updates[k].gaussians._length = d.updates[k].gaussians._maximum = static_cast<std::uint32_t>(d.update_gaussians[k].size());
    d.updates[k].gaussians._release = false;
  }
  in.density_updates._buffer = d.updates.data();
  in.density_updates._length = in.density_updates._maximum = static_cast<std::uint32_t>(d.updates.size());
  in.density_updates._release = false;
  in.request = request;
  d.asked_ns = wall_clock_ns();
  d.input.write(&in);
  d.heard.clear();
  d.measured = false;
  d.obstacles.clear();
  d.detections.clear();
  d.updates.clear();
  d.update_gaussians.clear();
}

void DdsCrew::sensed(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission) {
  if (options_.pace > 0.0) {  // no faster than the pace: the drones live in wall-clock time
    if (!paced_) {  // the first step this crew serves: step 0, or where a resumed world goes on
      started_ = Clock::now() - seconds(now_s / options_.pace);
      paced_ = true;
    }
    std::this_thread::sleep_until(started_ + seconds(now_s / options_.pace));
  }
  for (std::size_t slot = 0; slot < joined(in_mission); ++slot)
    if (in_mission[slot] && drones_[slot]->measured) send(slot, step, now_s, static_cast<std::uint8_t>(Request::none));
}

void DdsCrew::collect(std::int64_t step, Want want, std::span<const std::uint8_t> asked) {
  const auto at = static_cast<std::uint64_t>(step);
  // Both readers every time: a late answer to an earlier request (a drone back from a stall) is
  // taken and dropped, so that it does not keep waking the wait set.
  auto take = [&](Drone& d) {
    d.beacon.take([&](const void* sample, std::int64_t written_ns) {
      const auto& b = *static_cast<const voroswarm_msgs_msg_dds__Beacon_*>(sample);
      if (want != Want::beacon || b.step != at) return void(d.late = true);
      d.beacon_answer = from_message(b, 0.0);
      stats_.beacon_latency.add(1e-6 * static_cast<double>(wall_clock_ns() - written_ns));
    });
    d.set_point.take([&](const void* sample, std::int64_t) {
      const auto& sp = *static_cast<const voroswarm_msgs_msg_dds__SetPoint_*>(sample);
      if (want != Want::set_point || sp.step != at) return void(d.late = true);
      d.set_point_answer = from_message(sp);
      stats_.set_point_round_trip.add(1e-6 * static_cast<double>(wall_clock_ns() - d.asked_ns));
    });
    return want == Want::beacon ? d.beacon_answer.has_value() : d.set_point_answer.has_value();
  };
  const Clock::time_point deadline = seconds_from_now(options_.reply_timeout_s), brief = seconds_from_now(options_.rejoin_wait_s);
  while (true) {
    bool waiting_responsive = false, waiting_any = false;
    for (std::size_t slot = 0; slot < joined(asked); ++slot) {
      if (!asked[slot] || take(*drones_[slot])) continue;
      waiting_any = true;
      waiting_responsive |= drones_[slot]->responsive;
    }
    const double left = waiting_responsive ? seconds_until(deadline) : seconds_until(brief);
    if (!waiting_any || left <= 0.0) break;
    replies_.wait(left);
  }
  for (std::size_t slot = 0; slot < joined(asked); ++slot) {
    if (!asked[slot]) continue;
    Drone& d = *drones_[slot];
    const bool answered = want == Want::beacon ? d.beacon_answer.has_value() : d.set_point_answer.has_value();
    ++stats_.requests;
    if (!answered) ++stats_.missed;
    if (answered && !d.responsive) ++stats_.rejoins;
    // A late answer to an earlier request: alive but slow (a loaded machine), so waited for in full
    // again; a drone that says nothing is waited for only briefly.
    d.responsive = answered || d.late;
    d.late = false;
  }
}

void DdsCrew::ask(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission, Want want) {
  for (std::size_t slot = 0; slot < joined(in_mission); ++slot) {
    if (!in_mission[slot]) continue;
    drones_[slot]->beacon_answer.reset(), drones_[slot]->set_point_answer.reset();
    send(slot, step, now_s, static_cast<std::uint8_t>(want == Want::beacon ? Request::beacon : Request::set_point));
  }
  collect(step, want, in_mission);
}

void DdsCrew::beacons(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission,
                      std::vector<std::optional<agent::Beacon>>& out) {
  ask(step, now_s, in_mission, Want::beacon);
  out.assign(drones_.size(), std::nullopt);
  for (std::size_t slot = 0; slot < joined(in_mission); ++slot)
    if (in_mission[slot] && drones_[slot]->beacon_answer) {
      out[slot] = *drones_[slot]->beacon_answer;
      out[slot]->sent_s = now_s;
    }
}

void DdsCrew::tick(std::int64_t step, double now_s, std::span<const std::uint8_t> in_mission,
                   std::vector<std::optional<agent::SetPoint>>& out) {
  ask(step, now_s, in_mission, Want::set_point);
  out.assign(drones_.size(), std::nullopt);
  for (std::size_t slot = 0; slot < joined(in_mission); ++slot)
    if (in_mission[slot]) out[slot] = drones_[slot]->set_point_answer;
}

}  // namespace voroswarm::net
