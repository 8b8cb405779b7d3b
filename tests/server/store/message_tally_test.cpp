#include "server/store/message_tally.hpp"

#include <gtest/gtest.h>

namespace hamr::server::store {
namespace {

constexpr std::int64_t kMatch = 1;

// The non-zero count changes, so a heard moved out of "unknown" and back
// reads as nothing.
MessageTally::Deltas changes(MessageTally& tally) {
  auto deltas = tally.take();
  std::erase_if(deltas, [](const auto& entry) { return entry.second == 0; });
  return deltas;
}

TEST(MessageTallyTest, HeardTakesTheLayerOfTheSayItRepeats) {
  MessageTally tally;
  tally.said(kMatch, "left", 1, 10, "x", "coordinator");
  tally.heard(kMatch, "left", 1, 12, "x");
  tally.blocked(kMatch, "left", "sequencer");
  EXPECT_EQ(changes(tally), (MessageTally::Deltas{{{kMatch, "left", "coordinator", "sent"}, 1},
                                                  {{kMatch, "left", "coordinator", "heard"}, 1},
                                                  {{kMatch, "left", "sequencer", "blocked"}, 1}}));
}

TEST(MessageTallyTest, HeardOutsideTheWindowOrFromAnotherRobotIsUnknown) {
  MessageTally tally;
  tally.said(kMatch, "left", 1, 10, "x", "coordinator");
  (void)tally.take();
  tally.heard(kMatch, "left", 1, 13, "x");   // three cycles later
  tally.heard(kMatch, "left", 2, 11, "x");   // robot 2 never said it
  tally.heard(kMatch, "right", 1, 11, "x");  // the other team's robot 1
  tally.heard(kMatch, "left", 1, 11, "y");   // another text
  EXPECT_EQ(changes(tally), (MessageTally::Deltas{{{kMatch, "left", "unknown", "heard"}, 3},
                                                  {{kMatch, "right", "unknown", "heard"}, 1}}));
}

TEST(MessageTallyTest, LatestMatchingSayWins) {
  MessageTally tally;
  tally.said(kMatch, "left", 1, 10, "x", "coordinator");
  tally.said(kMatch, "left", 1, 11, "x", "sequencer");
  (void)tally.take();
  tally.heard(kMatch, "left", 1, 12, "x");
  EXPECT_EQ(changes(tally), (MessageTally::Deltas{{{kMatch, "left", "sequencer", "heard"}, 1}}));
}

TEST(MessageTallyTest, HeardBeforeItsSayMovesFromUnknownWhenTheSayArrives) {
  MessageTally tally;
  tally.heard(kMatch, "left", 1, 12, "x");
  EXPECT_EQ(changes(tally), (MessageTally::Deltas{{{kMatch, "left", "unknown", "heard"}, 1}}));
  tally.said(kMatch, "left", 1, 11, "x", "coordinator");
  EXPECT_EQ(changes(tally), (MessageTally::Deltas{{{kMatch, "left", "unknown", "heard"}, -1},
                                                  {{kMatch, "left", "coordinator", "sent"}, 1},
                                                  {{kMatch, "left", "coordinator", "heard"}, 1}}));
  // Resolved once: a second say of the text does not move it again.
  tally.said(kMatch, "left", 1, 12, "x", "sequencer");
  EXPECT_EQ(changes(tally), (MessageTally::Deltas{{{kMatch, "left", "sequencer", "sent"}, 1}}));
}

TEST(MessageTallyTest, UnresolvedHeardStaysUnknownOnceTheSenderIsPastIt) {
  MessageTally tally;
  tally.heard(kMatch, "left", 1, 12, "x");
  tally.said(kMatch, "left", 1, 13, "y", "coordinator");
  tally.said(kMatch, "left", 1, 14, "x", "coordinator");
  EXPECT_EQ(changes(tally), (MessageTally::Deltas{{{kMatch, "left", "unknown", "heard"}, 1},
                                                  {{kMatch, "left", "coordinator", "sent"}, 2}}));
}

TEST(MessageTallyTest, HeardOfAnEarlierCycleThanTheSendersLatestSayIsNotKeptPending) {
  MessageTally tally;
  tally.said(kMatch, "left", 1, 20, "y", "coordinator");
  tally.heard(kMatch, "left", 1, 15, "x");
  tally.said(kMatch, "left", 1, 20, "x", "coordinator");
  EXPECT_EQ(changes(tally), (MessageTally::Deltas{{{kMatch, "left", "coordinator", "sent"}, 2},
                                                  {{kMatch, "left", "unknown", "heard"}, 1}}));
}

TEST(MessageTallyTest, ForgetDropsTheMatchsSays) {
  MessageTally tally;
  tally.said(kMatch, "left", 1, 10, "x", "coordinator");
  tally.said(kMatch + 1, "left", 1, 10, "x", "coordinator");
  tally.forget(kMatch);
  (void)tally.take();
  tally.heard(kMatch, "left", 1, 11, "x");
  tally.heard(kMatch + 1, "left", 1, 11, "x");
  EXPECT_EQ(changes(tally),
            (MessageTally::Deltas{{{kMatch, "left", "unknown", "heard"}, 1},
                                  {{kMatch + 1, "left", "coordinator", "heard"}, 1}}));
}

TEST(MessageTallyTest, SaysOlderThanTheMemoryAreForgotten) {
  MessageTally tally;
  tally.said(kMatch, "left", 1, 10, "x", "coordinator");
  tally.said(kMatch, "left", 1, 11 + MessageTally::kSayMemoryCycles, "y", "coordinator");
  (void)tally.take();
  tally.heard(kMatch, "left", 1, 11, "x");
  EXPECT_EQ(changes(tally), (MessageTally::Deltas{{{kMatch, "left", "unknown", "heard"}, 1}}));
}

}  // namespace
}  // namespace hamr::server::store
