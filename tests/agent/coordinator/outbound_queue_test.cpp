#include "agent/coordinator/outbound_queue.hpp"

#include <gtest/gtest.h>

namespace hamr::agent::coordinator {
namespace {

TEST(OutboundQueueTest, PicksTheHighestPriorityFirstPushedOnTiesAndBlocksTheRest) {
  OutboundQueue queue;
  for (const Layer layer : kAllLayers) {
    queue.set_enabled(layer, true);
  }
  queue.push({Layer::Controller, 10, "ball_status", "a1"});
  queue.push({Layer::Coordinator, 40, "bid", "a2"});
  queue.push({Layer::Sequencer, 40, "behaviors", "a3"});
  const auto pick = queue.pick();
  ASSERT_TRUE(pick.said);
  EXPECT_EQ(pick.said->text, "a2");
  ASSERT_EQ(pick.blocked.size(), 2U);
  EXPECT_EQ(pick.blocked[0].text, "a1");
  EXPECT_EQ(pick.blocked[1].text, "a3");
  EXPECT_EQ(queue.size(), 0U);
  EXPECT_FALSE(queue.pick().said);
}

TEST(OutboundQueueTest, OnlyTheCoordinatorTalksByDefault) {
  OutboundQueue queue;
  EXPECT_TRUE(queue.enabled(Layer::Coordinator));
  EXPECT_FALSE(queue.enabled(Layer::Controller));
  queue.push({Layer::Controller, 90, "ball_status", "a1"});
  queue.push({Layer::Coordinator, 1, "utility", "a2"});
  const auto pick = queue.pick();
  ASSERT_TRUE(pick.said);
  EXPECT_EQ(pick.said->text, "a2");
  EXPECT_TRUE(pick.blocked.empty());
  EXPECT_EQ(pick.muted, 1);
}

TEST(OutboundQueueTest, WithholdSaysNothingBlocksEnabledLayersAndEmpties) {
  OutboundQueue queue;
  queue.push({Layer::Coordinator, 40, "bid", "a2"});
  queue.push({Layer::Controller, 90, "ball_status", "a1"});
  const auto pick = queue.withhold();
  EXPECT_FALSE(pick.said);
  ASSERT_EQ(pick.blocked.size(), 1U);
  EXPECT_EQ(pick.blocked[0].text, "a2");
  EXPECT_EQ(pick.muted, 1);
  EXPECT_EQ(queue.size(), 0U);
}

TEST(OutboundQueueTest, LayerNamesRoundTrip) {
  for (const Layer layer : kAllLayers) {
    EXPECT_EQ(layer_from_string(to_string(layer)), layer);
  }
  EXPECT_FALSE(layer_from_string("kernel"));
}

}  // namespace
}  // namespace hamr::agent::coordinator
