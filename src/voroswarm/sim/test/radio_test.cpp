#include "voroswarm/sim/radio.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace voroswarm::sim {
namespace {

// Antennas at p[k] with ids[k]; by default the ids are not the indices (the radio must not care).
struct Net {
  std::vector<Vec2> p;
  std::vector<std::uint8_t> alive;
  std::vector<agent::AgentId> ids;
  std::map<agent::AgentId, agent::Inbox> inboxes;

  static agent::AgentId default_id(std::size_t k) { return static_cast<agent::AgentId>(1000 - 3 * k); }
  explicit Net(std::vector<Vec2> positions) : p(std::move(positions)), alive(p.size(), 1) {
    for (std::size_t k = 0; k < p.size(); ++k) ids.push_back(default_id(k));
  }

  void send_all(Radio& radio, double t) {
    radio.place_antennas(ids, p, alive);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (alive[i]) radio.send(agent::Beacon{.sender_id = ids[i], .sent_s = t, .p_W = p[i]});
    deliver(radio, t);
  }
  void deliver(Radio& radio, double t) {
    radio.deliver(t, [&](agent::AgentId receiver, std::span<const agent::Beacon* const> beacons) {
      for (const agent::Beacon* b : beacons) inboxes[receiver].receive(*b);
    });
  }
  /// Indices of the antennas agent i has heard, in increasing order.
  std::vector<std::size_t> heard(std::size_t i, double oldest) {
    agent::Inbox& inbox = inboxes[ids[i]];
    inbox.refresh(oldest);
    std::vector<std::size_t> heard;
    for (const agent::NeighbourReport& b : inbox.neighbours())
      heard.push_back(static_cast<std::size_t>(std::find(ids.begin(), ids.end(), b.sender_id) - ids.begin()));
    std::sort(heard.begin(), heard.end());
    return heard;
  }
};

TEST(Radio, ReachesExactlyTheAgentsStrictlyWithinRangeAndDoesNotRelay) {
  // A line 0 — 1 — 2 — 3 with 10 m spacing, and a range of 10 m: 10 m is not strictly within.
  Net net({{0, 0}, {9.999, 0}, {19.998, 0}, {30, 0}});
  Radio radio(scenario::RadioConfig{.range_m = 10.0}, 1);
  net.send_all(radio, 0.0);
  EXPECT_EQ(net.heard(0, 0), (std::vector<std::size_t>{1}));
  EXPECT_EQ(net.heard(1, 0), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(net.heard(2, 0), (std::vector<std::size_t>{1}));  // 3 is 10.002 m away; 0 only via 1: no relay
  EXPECT_TRUE(net.heard(3, 0).empty());
}

TEST(Radio, BruteForceAgreesOnARandomTeam) {
  std::vector<Vec2> p;
  for (int k = 0; k < 300; ++k) p.emplace_back(std::fmod(k * 37.1, 100.0), std::fmod(k * 61.7, 97.0));
  Net net(p);
  net.alive[5] = 0;
  const double range = 12.5;
  Radio radio(scenario::RadioConfig{.range_m = range}, 1);
  net.send_all(radio, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::vector<std::size_t> expected;
    for (std::size_t j = 0; j < p.size(); ++j)
      if (j != i && net.alive[i] && net.alive[j] && (p[j] - p[i]).norm() < range) expected.push_back(j);
    EXPECT_EQ(net.heard(i, 0), expected) << "agent " << i;
  }
}

// Consecutive slots within range of each other (a lattice row by row) are visited in slot order,
// a scrambled team in the grid's order: each drone hears the same, lost links included.
TEST(Radio, ReceiversHearTheSameInEitherVisitingOrder) {
  std::vector<Vec2> lattice;
  for (int row = 0; row < 20; ++row)
    for (int column = 0; column < 20; ++column) lattice.emplace_back(2.0 * column, 2.0 * row);
  std::vector<std::size_t> scrambled(lattice.size());
  for (std::size_t k = 0; k < scrambled.size(); ++k) scrambled[k] = (k * 151) % lattice.size();  // 151 is prime to 400
  Net in_rows(lattice), shuffled({});
  for (std::size_t k = 0; k < lattice.size(); ++k) in_rows.ids[k] = static_cast<agent::AgentId>(k);
  for (const std::size_t k : scrambled) shuffled.p.push_back(lattice[k]), shuffled.ids.push_back(in_rows.ids[k]);
  shuffled.alive.assign(lattice.size(), 1);
  // The premise: consecutive slots 3.7 m apart on average in rows (within the 5 m range), far
  // apart scrambled.
  auto mean_step = [](const std::vector<Vec2>& p) {
    double sum = 0.0;
    for (std::size_t k = 1; k < p.size(); ++k) sum += (p[k] - p[k - 1]).norm();
    return sum / static_cast<double>(p.size() - 1);
  };
  ASSERT_LT(mean_step(in_rows.p), 5.0);
  ASSERT_GT(mean_step(shuffled.p), 5.0);
  auto heard_ids = [](Net& net, std::size_t i) {
    std::vector<agent::AgentId> ids;
    for (const std::size_t j : net.heard(i, 0)) ids.push_back(net.ids[j]);
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  // Without loss both orders reach exactly the drones strictly within range.
  Radio lossless_a(scenario::RadioConfig{.range_m = 5.0}, 4), lossless_b(scenario::RadioConfig{.range_m = 5.0}, 4);
  in_rows.send_all(lossless_a, 0.0);
  shuffled.send_all(lossless_b, 0.0);
  for (std::size_t k = 0; k < scrambled.size(); ++k) {
    std::vector<agent::AgentId> expected;
    for (std::size_t j = 0; j < lattice.size(); ++j)
      if (j != scrambled[k] && (lattice[j] - lattice[scrambled[k]]).norm() < 5.0) expected.push_back(in_rows.ids[j]);
    EXPECT_EQ(heard_ids(in_rows, scrambled[k]), expected) << "in rows, agent " << shuffled.ids[k];
    EXPECT_EQ(heard_ids(shuffled, k), expected) << "scrambled, agent " << shuffled.ids[k];
  }
  const scenario::RadioConfig config{.range_m = 5.0, .loss = 0.3};
  Radio radio_a(config, 4), radio_b(config, 4);
  in_rows.inboxes.clear();
  shuffled.inboxes.clear();
  in_rows.send_all(radio_a, 1.0);
  shuffled.send_all(radio_b, 1.0);
  std::size_t links = 0;
  for (std::size_t k = 0; k < scrambled.size(); ++k) {
    const std::vector<agent::AgentId> a = heard_ids(in_rows, scrambled[k]), b = heard_ids(shuffled, k);
    EXPECT_EQ(a, b) << "agent " << shuffled.ids[k];
    links += a.size();
  }
  EXPECT_EQ(radio_a.stats().delivered, links);
  std::size_t in_range = 0;  // the links without loss
  for (const Vec2& p : lattice)
    for (const Vec2& q : lattice) in_range += p != q && (p - q).norm() < 5.0;
  EXPECT_NEAR(static_cast<double>(links), 0.7 * static_cast<double>(in_range), 0.05 * static_cast<double>(in_range));
}

TEST(Radio, LossDropsTheConfiguredFractionOfLinks) {
  std::vector<Vec2> p;
  for (int k = 0; k < 40; ++k) p.emplace_back(k, 0);
  Net net(p);
  Radio radio(scenario::RadioConfig{.loss = 0.3}, 11);
  const int rounds = 50;
  for (int r = 0; r < rounds; ++r) net.send_all(radio, r);
  const double links = rounds * 40.0 * 39.0, delivered = static_cast<double>(radio.stats().delivered);
  // Binomial(links, 0.7): within 5 standard deviations.
  EXPECT_NEAR(delivered / links, 0.7, 5 * std::sqrt(0.21 / links));
  Radio silent(scenario::RadioConfig{.loss = 1.0}, 11);
  Net quiet(p);
  quiet.send_all(silent, 0.0);
  EXPECT_EQ(silent.stats().delivered, 0u);
  EXPECT_EQ(silent.stats().sent, 40u);
  EXPECT_TRUE(quiet.heard(0, 0).empty());
}

TEST(Radio, LatencyDelaysDelivery) {
  Net net({{0, 0}, {1, 0}});
  Radio radio(scenario::RadioConfig{.latency_s = 0.25}, 1);
  net.send_all(radio, 1.0);
  net.deliver(radio, 1.2);
  EXPECT_TRUE(net.heard(0, 0).empty());
  net.deliver(radio, 1.25);
  ASSERT_EQ(net.heard(0, 0).size(), 1u);
  EXPECT_EQ(net.inboxes[net.ids[0]].neighbours()[0].sent_s, 1.0);  // the stamp is the send time
}

}  // namespace
}  // namespace voroswarm::sim
