#include "voroswarm/agent/inbox.hpp"

#include <gtest/gtest.h>

namespace voroswarm::agent {
namespace {

TEST(Inbox, KeepsTheNewestBeaconPerSenderAndForgetsStaleOnes) {
  Inbox inbox;
  inbox.receive(Beacon{4, Vec2(1, 1), Vec2::Zero(), 0.0});
  inbox.receive(Beacon{2, Vec2(2, 2), Vec2::Zero(), 0.5});
  inbox.receive(Beacon{4, Vec2(3, 3), Vec2::Zero(), 0.7});
  inbox.refresh(0.0);
  ASSERT_EQ(inbox.neighbours().size(), 2u);
  EXPECT_EQ(inbox.neighbours()[0].sender_id, 2);
  EXPECT_EQ(inbox.neighbours()[1].p_W, Vec2(3, 3));
  inbox.receive(Beacon{4, Vec2(9, 9), Vec2::Zero(), 0.6});  // late arrival of an older beacon: ignored
  inbox.refresh(0.6);                          // sender 2 was last heard at 0.5: forgotten
  ASSERT_EQ(inbox.neighbours().size(), 1u);
  EXPECT_EQ(inbox.neighbours()[0].p_W, Vec2(3, 3));
  inbox.refresh(2.0);
  EXPECT_TRUE(inbox.neighbours().empty());
}

}  // namespace
}  // namespace voroswarm::agent
