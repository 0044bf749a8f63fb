#include "voroswarm/agent/inbox.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>

namespace voroswarm::agent {
namespace {

TEST(Inbox, KeepsTheNewestBeaconPerSenderAndForgetsStaleOnes) {
  Inbox inbox;
  inbox.receive(Beacon{.sender_id = 4, .sent_s = 0.0, .p_W = Vec2(1, 1)});
  inbox.receive(Beacon{.sender_id = 2, .sent_s = 0.5, .p_W = Vec2(2, 2)});
  inbox.receive(Beacon{.sender_id = 4, .sent_s = 0.7, .p_W = Vec2(3, 3)});
  inbox.refresh(0.0);
  ASSERT_EQ(inbox.neighbours().size(), 2u);
  EXPECT_EQ(inbox.neighbours()[0].sender_id, 2);
  EXPECT_EQ(inbox.neighbours()[1].p_W, Vec2(3, 3));
  inbox.receive(Beacon{.sender_id = 4, .sent_s = 0.6, .p_W = Vec2(9, 9)});  // late arrival of an older beacon: ignored
  inbox.refresh(0.6);                          // sender 2 was last heard at 0.5: forgotten
  ASSERT_EQ(inbox.neighbours().size(), 1u);
  EXPECT_EQ(inbox.neighbours()[0].p_W, Vec2(3, 3));
  inbox.refresh(2.0);
  EXPECT_TRUE(inbox.neighbours().empty());
}

// A sender heard for the first time is held from the next refresh, whether or not anyone is
// held yet.
TEST(Inbox, ANewSenderIsHeldFromTheNextRefresh) {
  Inbox inbox;
  inbox.receive(Beacon{.sender_id = 5, .sent_s = 1.0, .p_W = Vec2(1, 0)});
  inbox.receive(Beacon{.sender_id = 3, .sent_s = 1.0, .p_W = Vec2(2, 0)});
  inbox.receive(Beacon{.sender_id = 5, .sent_s = 1.1, .p_W = Vec2(3, 0)});
  EXPECT_TRUE(inbox.neighbours().empty());
  inbox.refresh(0.0);
  ASSERT_EQ(inbox.neighbours().size(), 2u);
  EXPECT_EQ(inbox.neighbours()[0].p_W, Vec2(2, 0));
  EXPECT_EQ(inbox.neighbours()[1].p_W, Vec2(3, 0));
  inbox.receive(Beacon{.sender_id = 4, .sent_s = 1.2, .p_W = Vec2(4, 0)});
  EXPECT_EQ(inbox.neighbours().size(), 2u);
  inbox.refresh(0.0);
  ASSERT_EQ(inbox.neighbours().size(), 3u);
  EXPECT_EQ(inbox.neighbours()[1].sender_id, 4);
}

// Against a map of each sender's newest beacon: arrivals in any order, repeats, late and early
// beacons, senders appearing and timing out over many refreshes.
TEST(Inbox, HoldsWhatAMapOfEachSendersNewestBeaconHolds) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> sender(0, 40), count(0, 30);
  std::uniform_real_distribution<double> age(0.0, 1.5);
  Inbox inbox;
  std::map<AgentId, Beacon> newest;
  for (int round = 0; round < 300; ++round) {
    const double now = 0.1 * round;
    for (int k = count(rng); k > 0; --k) {
      const Beacon b{.sender_id = sender(rng), .sent_s = now - age(rng), .p_W = Vec2(now, k), .v_W = Vec2(round, 0)};
      inbox.receive(b);
      auto [at, inserted] = newest.try_emplace(b.sender_id, b);
      if (!inserted && b.sent_s >= at->second.sent_s) at->second = b;
    }
    inbox.refresh(now - 1.0);
    std::erase_if(newest, [&](const auto& entry) { return entry.second.sent_s < now - 1.0; });
    ASSERT_EQ(inbox.neighbours().size(), newest.size()) << "round " << round;
    std::size_t k = 0;
    for (const auto& [id, b] : newest) {
      const NeighbourReport& got = inbox.neighbours()[k++];
      EXPECT_EQ(got.sender_id, id);
      EXPECT_EQ(got.sent_s, b.sent_s);
    }
  }
}

// The news of virtual agents against a map of each sender's newest beacon that carried any:
// beacons with and without news, in any order, senders timing out.
TEST(Inbox, HoldsEachSendersNewestNewsOfAVirtualAgent) {
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> sender(0, 30), count(0, 20), coin(0, 1);
  std::uniform_real_distribution<double> age(0.0, 1.5);
  Inbox inbox;
  std::map<AgentId, Beacon> newest;
  for (int round = 0; round < 300; ++round) {
    const double now = 0.1 * round;
    for (int k = count(rng); k > 0; --k) {
      const double sent = now - age(rng);
      const bool news = coin(rng) == 1;
      const Beacon b{.sender_id = sender(rng), .sent_s = sent, .p_W = Vec2(now, k), .psi_stamp_s = news ? sent - 0.05 : kNoPsiNews, .psi_W = Vec2(k, round)};
      inbox.receive(b);
      if (!news) continue;
      auto [at, inserted] = newest.try_emplace(b.sender_id, b);
      if (!inserted && b.sent_s >= at->second.sent_s) at->second = b;
    }
    inbox.refresh(now - 1.0);
    std::erase_if(newest, [&](const auto& entry) { return entry.second.sent_s < now - 1.0; });
    ASSERT_EQ(inbox.news().size(), newest.size()) << "round " << round;
    std::size_t k = 0;
    for (const auto& [id, b] : newest) {
      const VirtualAgentNews& got = inbox.news()[k++];
      EXPECT_EQ(got.sender_id, id);
      EXPECT_EQ(got.psi_W, b.psi_W);
      EXPECT_EQ(got.psi_stamp_s, b.psi_stamp_s);
    }
  }
}

}  // namespace
}  // namespace voroswarm::agent
