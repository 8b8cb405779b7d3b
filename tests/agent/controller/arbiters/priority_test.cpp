#include "agent/controller/arbiters/priority.hpp"

#include "tests/agent/controller/fixed_leaf.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace hamr::agent::controller::arbiters {
namespace {

using rcss::commands::Dash;
using rcss::commands::Kick;
using rcss::commands::Turn;

using testing::FixedLeaf;

TEST(PriorityTest, HighestPriorityWinsWhateverTheUtility) {
  FixedLeaf avoid("avoid", {}, 0);
  FixedLeaf go_to("go_to", {}, 0);
  const std::vector<Ballot> ballots = {
      {&go_to, {testing::body(Dash{100, 0}), 0.9}, 0.9, 1, 0},
      {&avoid, {testing::body(Turn{90}), 0.1}, 0.1, 5, 1},
  };
  const Arbitration result = Priority{}.arbitrate(ballots);
  EXPECT_EQ(result.vote.action.to_rcss(), "(turn 90)");
  EXPECT_EQ(result.vote.utility, 0.1);
  EXPECT_EQ(result.source(Channel::Body), &avoid);
}

TEST(PriorityTest, WinnerTakesAllChannelsEvenWhenOthersAreFree) {
  FixedLeaf top("top", {}, 0);
  FixedLeaf low("low", {}, 0);
  const std::vector<Ballot> ballots = {
      {&top, {testing::body(Kick{40, 0}), 0.2}, 0.2, 2, 0},
      {&low, {testing::neck(45), 0.7}, 0.7, 1, 1},
  };
  const Arbitration result = Priority{}.arbitrate(ballots);
  EXPECT_FALSE(result.vote.action.has(Channel::Neck));
  EXPECT_EQ(result.source(Channel::Neck), nullptr);
}

TEST(PriorityTest, EqualPrioritiesGoToTheCandidateAddedFirst) {
  FixedLeaf first("first", {}, 0);
  FixedLeaf second("second", {}, 0);
  const std::vector<Ballot> ballots = {
      {&second, {testing::body(Dash{50, 0}), 0.9}, 0.9, 3, 4},
      {&first, {testing::body(Turn{30}), 0.1}, 0.1, 3, 2},
  };
  EXPECT_EQ(Priority{}.arbitrate(ballots).source(Channel::Body), &first);
}

TEST(PriorityTest, NoBallotsGiveTheEmptyVote) {
  EXPECT_EQ(Priority{}.arbitrate({}).vote, Vote{});
}

}  // namespace
}  // namespace hamr::agent::controller::arbiters
