// The distributed runtime in one process: messages that carry every value bit for bit, DDS on the
// loopback interface, and a run whose drones answer over DDS from their own threads equal to the
// simulator's run with the drones inside it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <random>
#include <thread>

#include "voroswarm/net/agent_node.hpp"
#include "voroswarm/net/dds_crew.hpp"
#include "voroswarm/net/latency_histogram.hpp"
#include "voroswarm/net/messages.hpp"
#include "voroswarm/sim/simulation.hpp"

namespace voroswarm::net {
namespace {

// A tag of this test process's own: parallel test runs on the machine do not see each other.
NetworkConfig loopback(const std::string& name) {
  NetworkConfig c;
  c.loopback = true;
  c.tag = "net-test-" + name + "-" + std::to_string(::getpid());
  c.max_participants = 40;
  return c;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Against the exact nearest-rank quantiles of the sorted values: log-normal latencies around
// 2 ms with a long tail, and values beyond both ends of the bins.
TEST(LatencyHistogram, QuantilesWithinHalfAPerCentOfTheSortedValues) {
  LatencyHistogram h;
  EXPECT_EQ(h.quantile(0.5), 0.0);
  std::mt19937_64 rng(5);
  std::lognormal_distribution<double> latency(std::log(2.0), 0.8);
  std::vector<double> values;
  for (int k = 0; k < 100'000; ++k) values.push_back(latency(rng));
  values.push_back(1e-5);  // below the lowest bin
  values.push_back(3e5);   // above the highest
  for (const double v : values) h.add(v);
  std::sort(values.begin(), values.end());
  EXPECT_EQ(h.count(), values.size());
  for (const double q : {0.0, 0.01, 0.5, 0.9, 0.99, 0.999, 1.0}) {
    const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(q * static_cast<double>(values.size()))));
    const double exact = values[rank - 1];
    EXPECT_NEAR(h.quantile(q), exact, 0.005 * exact) << q;
  }
  EXPECT_EQ(h.min_ms(), 1e-5);
  EXPECT_EQ(h.max_ms(), 3e5);
  LatencyHistogram one;
  one.add(7.25);
  EXPECT_EQ(one.quantile(0.5), 7.25);
  EXPECT_EQ(one.mean_ms(), 7.25);
}

TEST(Messages, CarryEveryValueBitForBit) {
  agent::Beacon b;
  b.sender_id = 7, b.p_W = Vec2(1.0 / 3.0, -2e-300), b.v_W = Vec2(0.1, std::nextafter(1.0, 2.0));
  b.psi_W = Vec2(5.5, -6.25), b.psi_stamp_s = agent::kNoPsiNews, b.seen_from_W = Vec3(1, 2, 3);
  b.seen_azimuth_rad = -3.0, b.seen_elevation_rad = 0.7, b.seen_s = 12.3, b.altitude_m = 17.0 / 3.0;
  voroswarm_msgs_msg_dds__Beacon_ m{};
  to_message(b, 1234, m);
  EXPECT_EQ(m.step, 1234u);
  const agent::Beacon back = from_message(m, 12.34);
  EXPECT_EQ(back.sender_id, 7);
  for (const auto& [x, y] : {std::pair{b.p_W.x(), back.p_W.x()}, {b.p_W.y(), back.p_W.y()}, {b.v_W.y(), back.v_W.y()},
                             {b.psi_stamp_s, back.psi_stamp_s}, {b.seen_s, back.seen_s}, {b.seen_azimuth_rad, back.seen_azimuth_rad},
                             {b.altitude_m, back.altitude_m}})
    EXPECT_TRUE(same_bits(x, y)) << x << " " << y;
  EXPECT_EQ(back.sent_s, 12.34);

  agent::Measurement meas{3.0, Vec2(0.1, 0.2), 9.99, Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5)};
  geometry_msgs_msg_dds__Pose_ pose{};
  to_message(meas, pose);
  const agent::Measurement mb = from_message(pose, 3.0);
  EXPECT_EQ(mb.p_W, meas.p_W);
  EXPECT_EQ(mb.altitude_m, 9.99);
  EXPECT_EQ(mb.q_WB.coeffs(), meas.q_WB.coeffs());

  agent::SetPoint sp;
  sp.phase = agent::MissionPhase::coverage, sp.velocity_W = Vec3(0.3, -0.4, 0.01), sp.altitude_m = 10.0;
  voroswarm_msgs_msg_dds__SetPoint_ s{};
  to_message(sp, 9, 0.9, s);
  EXPECT_TRUE(from_message(s).velocity_W == sp.velocity_W);
  EXPECT_FALSE(from_message(s).yaw_W_rad.has_value());
  sp.yaw_W_rad = -1.25;
  to_message(sp, 9, 0.9, s);
  EXPECT_EQ(*from_message(s).yaw_W_rad, -1.25);
  EXPECT_EQ(from_message(s).phase, agent::MissionPhase::coverage);
  sp.phase = agent::MissionPhase::hemisphere;
  to_message(sp, 10, 1.0, s);
  EXPECT_EQ(from_message(s).phase, agent::MissionPhase::hemisphere);

  const agent::Obstacle obstacle{.center_W = Vec2(1.0 / 3.0, -7.5), .radius_m = std::nextafter(2.0, 3.0)};
  voroswarm_msgs_msg_dds__Obstacle_ o{};
  to_message(obstacle, o);
  EXPECT_EQ(o.center.z, 0.0);
  EXPECT_EQ(from_message(o).center_W, obstacle.center_W);
  EXPECT_TRUE(same_bits(from_message(o).radius_m, obstacle.radius_m));

  const perception::Detection box{.centre_px = Vec2(320.25, 1.0 / 7.0), .size_px = Vec2(12.0, 0.1), .score = 0.9, .t_s = 4.2};
  voroswarm_msgs_msg_dds__Detection_ d{};
  to_message(box, d);
  const perception::Detection box_back = from_message(d);
  EXPECT_EQ(box_back.centre_px, box.centre_px);
  EXPECT_EQ(box_back.size_px, box.size_px);
  EXPECT_EQ(box_back.score, 0.9);
  EXPECT_EQ(box_back.t_s, 4.2);
}

// A density update: the components rebuilt from what was sent evaluate to the same bits as the
// originals (an isotropic one and one with a covariance), and one that is no Gaussian is refused.
TEST(Messages, ADensityUpdateCarriesItsComponentsBitForBit) {
  density::Density phi;
  phi.uniform_weight = 0.125;
  phi.gaussians = {density::Gaussian::isotropic(Vec2(1.0 / 3.0, 7.0), 4.1, 2.5),
                   density::Gaussian::with_covariance(Vec2(-5, 2), (Eigen::Matrix2d() << 30, 5, 5, 20.0 / 3.0).finished(), 0.7)};
  voroswarm_msgs_msg_dds__DensityUpdate_ m{};
  std::vector<voroswarm_msgs_msg_dds__Gaussian_> components;
  to_message(phi, 12.5, m, components);
  m.gaussians._buffer = components.data();
  m.gaussians._length = m.gaussians._maximum = static_cast<std::uint32_t>(components.size());
  const density::Density back = from_message(m);
  EXPECT_EQ(m.stamp, 12.5);
  EXPECT_EQ(back.uniform_weight, 0.125);
  ASSERT_EQ(back.gaussians.size(), 2u);
  for (const Vec2& q : {Vec2(0, 0), Vec2(3.3, 6.1), Vec2(-4, 1.5)}) EXPECT_TRUE(same_bits(back(q), phi(q))) << q.transpose();
  components[1].covariance_xx = -1.0;
  EXPECT_THROW(from_message(m), std::invalid_argument);
}

TEST(Messages, HeaderStampsCarryIntoTheNextSecond) {
  std_msgs_msg_dds__Header_ h{};
  stamp(h, 12.9999999999);
  EXPECT_EQ(h.stamp.sec, 13);
  EXPECT_EQ(h.stamp.nanosec, 0u);
  stamp(h, 0.25);
  EXPECT_EQ(h.stamp.sec, 0);
  EXPECT_EQ(h.stamp.nanosec, 250000000u);
  EXPECT_STREQ(h.frame_id, "world");
  EXPECT_EQ(topic(3, "beacon"), "rt/uav3/beacon");
}

TEST(NetworkConfig, LoopbackAndTagInCyclonesTerms) {
  NetworkConfig c = loopback("xml");
  const std::string xml = c.cyclone_xml();
  for (const char* part : {"<NetworkInterface name=\"lo\"/>", "<AllowMulticast>false</AllowMulticast>", "<Peer address=\"127.0.0.1\"/>",
                           "<MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>", "<Tag>net-test-xml-"})
    EXPECT_NE(xml.find(part), std::string::npos) << part;
  c.tag = "a b";
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.tag = "";
  c.domain_id = 300;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(Dds, ABeaconWrittenIsTheBeaconRead) {
  const Participant p(loopback("pubsub"));
  const Writer w(p, voroswarm_msgs_msg_dds__Beacon__desc, "rt/uav1/beacon");
  const Reader r(p, voroswarm_msgs_msg_dds__Beacon__desc, "rt/uav1/beacon");
  WaitSet ws(p);
  ws.attach(r);
  for (int k = 0; k < 200 && (w.matched() == 0 || r.matched() == 0); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  agent::Beacon b;
  b.sender_id = 1, b.p_W = Vec2(4, 5);
  voroswarm_msgs_msg_dds__Beacon_ m{};
  to_message(b, 42, m);
  w.write(&m);
  ASSERT_TRUE(ws.wait(5.0));
  std::vector<agent::Beacon> got;
  r.take([&](const void* s, std::int64_t) { got.push_back(from_message(*static_cast<const voroswarm_msgs_msg_dds__Beacon_*>(s), 4.2)); });
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].p_W, Vec2(4, 5));
}

// What the runtime relies on when discovery is one-sided: a reader that matches its writer only
// after the writer wrote still gets the sample (transient local), in order.
TEST(Dds, AReaderThatMatchesLateStillGetsWhatWasWritten) {
  const Participant p(loopback("late"));
  const Writer w(p, voroswarm_msgs_msg_dds__Beacon__desc, "rt/uav2/beacon");
  voroswarm_msgs_msg_dds__Beacon_ m{};
  for (std::uint64_t step = 1; step <= 3; ++step) {
    agent::Beacon b;
    b.sender_id = 2, b.p_W = Vec2(static_cast<double>(step), 0.0);
    to_message(b, step, m);
    w.write(&m);
  }
  const Reader r(p, voroswarm_msgs_msg_dds__Beacon__desc, "rt/uav2/beacon");
  std::vector<std::uint64_t> steps;
  for (int k = 0; k < 500 && steps.size() < 3; ++k) {
    r.take([&](const void* s, std::int64_t) { steps.push_back(static_cast<const voroswarm_msgs_msg_dds__Beacon_*>(s)->step); });
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(steps, (std::vector<std::uint64_t>{1, 2, 3}));
}

constexpr const char* kTeam = R"(
duration: 6
domain: {square: 60}
density: {gaussians: [{mean: [40, 40], sigma: 8, weight: 1}]}
sensing: {range: 20}
team: {count: 5, spawn: {radius: 15}}
radio: {range: 40, loss: 0.2, latency: 0.05}
noise: {position: 0.5}
controller: {max_speed: 3}
)";

// kTeam with its density line replaced by `density` (the YAML of that key and any after it).
scenario::Scenario team_with_density(const std::string& density, const std::string& more = "") {
  std::string yaml = kTeam;
  const std::string line = "density: {gaussians: [{mean: [40, 40], sigma: 8, weight: 1}]}";
  yaml.replace(yaml.find(line), line.size(), density);
  return scenario::parse_scenario(yaml + more, "team.yaml");
}

// The scenario flown by drones that answer over DDS from threads of their own, against the
// simulator with the drones inside it: the same vehicle states, bit for bit.
void expect_the_simulators_run_over_dds(const scenario::Scenario& s, const std::string& name) {
  sim::Simulation inside(s);
  while (!inside.finished()) inside.step();

  const NetworkConfig network = loopback(name);
  std::atomic<bool> stop{false};
  std::vector<std::thread> drones;
  const std::vector<agent::AgentId> ids = drone_ids(s);
  std::vector<AgentNodeResult> results(ids.size());
  for (const agent::AgentId id : ids)
    drones.emplace_back([&, id] {
      AgentNodeOptions o;
      o.id = id, o.network = network, o.stop = &stop, o.idle_timeout_s = 20.0;
      results[static_cast<std::size_t>(id)] = run_agent_node(s, o);
    });
  {
    sim::Simulation outside(s);
    CrewOptions o;
    o.network = network, o.startup_timeout_s = 20.0;
    DdsCrew crew(ids, s.time_step_s, o);
    outside.set_remote_crew(&crew);
    while (!outside.finished()) outside.step();
    EXPECT_EQ(crew.stats().missed, 0u);
    ASSERT_EQ(outside.size(), ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
      EXPECT_TRUE(outside.vehicle_state(i).p_W == inside.vehicle_state(i).p_W) << name << ": drone " << i;  // bit for bit
      EXPECT_GT((outside.vehicle_state(i).p_W.head<2>() - outside.start_positions_W()[i]).norm(), 0.5) << "drone " << i << " never moved";
    }
  }  // the crew ends the run
  for (std::thread& t : drones) t.join();
  for (std::size_t i = 0; i < results.size(); ++i) {
    EXPECT_TRUE(results[i].ended_by_host);
    if (s.events.empty()) {
      EXPECT_EQ(results[i].ticks, 60u);  // 6 s at 10 Hz
    }
  }
}

TEST(DistributedRun, DronesOverDdsFlyTheSimulatorsRunBitForBit) {
  expect_the_simulators_run_over_dds(scenario::parse_scenario(kTeam, "team.yaml"), "run");
}

// Two obstacles in the drones' way, which their safety filters keep clear of: what each drone's
// sensors report travels with its measurement, and the run is still the simulator's. Without
// the reports the filters would not know the obstacles, and the drones would fly another run.
TEST(DistributedRun, ObstaclesReportedOverDdsAreTheSimulatorsToo) {
  const scenario::Scenario s = scenario::parse_scenario(
      std::string(kTeam) + "obstacles: [{center: [33, 33], radius: 3}, {center: [24, 40], radius: 2}]\nsafety: {enabled: true}\n", "team.yaml");
  expect_the_simulators_run_over_dds(s, "obstacles");
  scenario::Scenario blind = s;
  blind.obstacles.clear();
  sim::Simulation with(s), without(blind);
  while (!with.finished()) with.step(), without.step();
  bool differs = false;
  for (std::size_t i = 0; i < 5; ++i) differs |= with.vehicle_state(i).p_W != without.vehicle_state(i).p_W;
  EXPECT_TRUE(differs) << "the obstacles change nothing: the test cannot tell";
}

// A target moving across the field, its density sent by the ground station at 2 Hz with latency
// and loss: the updates travel to each drone in its input, and the run is the simulator's.
TEST(DistributedRun, TheGroundStationsUpdatesOverDdsAreTheSimulatorsToo) {
  const scenario::Scenario s = team_with_density(
      "density: {gaussians: [{mean: [40, 40], sigma: 8, weight: 1}], targets: [{line: [[10, 50], [50, 10]], speed: 4, "
      "covariance: [[30, 5], [5, 20]], weight: 2}]}\nuplink: {rate: 2, latency: 0.1, loss: 0.2}");
  expect_the_simulators_run_over_dds(s, "uplink");
  sim::Simulation inside(s);
  while (!inside.finished()) inside.step();
  EXPECT_GT(inside.uplink_delivered(), 20u);
}

// Two drones join mid-run, one while a target moves (its briefing the density of then), and a
// drone fails: the joiners' processes, waiting from the start, are met when they join, and the
// run is the simulator's.
TEST(DistributedRun, DronesThatJoinMidRunOverDdsAreTheSimulatorsToo) {
  const scenario::Scenario s = team_with_density(
      "density: {gaussians: [{mean: [40, 40], sigma: 8, weight: 1}], targets: [{circle: {center: [30, 30], radius: 10}, speed: 3, "
      "sigma: 6, weight: 2}]}",
      "events: [{t: 1.5, join: [20, 20]}, {t: 3, fail: 1}, {t: 3.2, join: [45, 15]}]\n");
  EXPECT_EQ(drone_ids(s), (std::vector<agent::AgentId>{0, 1, 2, 3, 4, 5, 6}));
  expect_the_simulators_run_over_dds(s, "join");
}

// Cameras that see a target: each drone's boxes travel with its measurement, its sightings in its
// beacons, and the triangulated estimates, hence the run, are the simulator's.
TEST(DistributedRun, PerceptionOverDdsIsTheSimulatorsToo) {
  const scenario::Scenario s = team_with_density("density: {uniform: 0.2, targets: [{at: [30, 30], sigma: 4, weight: 3, detectable: true}]}",
                                                 "perception: {enabled: true}\n");
  expect_the_simulators_run_over_dds(s, "perception");
  sim::Simulation inside(s);
  std::size_t sighted = 0;
  while (!inside.finished()) {
    inside.step();
    for (std::size_t i = 0; i < inside.size(); ++i) sighted += inside.agent(i).tracker().sighting().has_value();
  }
  EXPECT_GT(sighted, 20u) << "no drone saw the target: the test cannot tell";
}

}  // namespace
}  // namespace voroswarm::net
