#include "agent/controller/arbiters/highest_utility.hpp"

#include "tests/agent/controller/fixed_leaf.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace hamr::agent::controller::arbiters {
namespace {

using rcss::commands::Dash;
using rcss::commands::Kick;
using rcss::commands::Turn;
using rcss::commands::TurnNeck;
using rcss::commands::ViewWidth;

using testing::FixedLeaf;

TEST(HighestUtilityTest, NoBallotsGiveTheEmptyVote) {
  const Arbitration result = HighestUtility{}.arbitrate({});
  EXPECT_EQ(result.vote, Vote{});
  EXPECT_EQ(result.source(Channel::Body), nullptr);
}

TEST(HighestUtilityTest, WinnerTakesItsWholeActionAndNothingElse) {
  FixedLeaf kick("kick", {}, 0);
  FixedLeaf look("look", {}, 0);
  Action kick_and_neck = testing::body(Kick{100, 0});
  kick_and_neck.neck = TurnNeck{20};
  const std::vector<Ballot> ballots = {
      {&look, {testing::view(ViewWidth::Wide), 0.3}, 0.3, 9, 0},
      {&kick, {kick_and_neck, 0.8}, 0.8, 0, 1},
  };
  const Arbitration result = HighestUtility{}.arbitrate(ballots);
  EXPECT_EQ(result.vote.action, kick_and_neck);
  EXPECT_EQ(result.vote.utility, 0.8);
  EXPECT_EQ(result.source(Channel::Body), &kick);
  EXPECT_EQ(result.source(Channel::Neck), &kick);
  EXPECT_EQ(result.source(Channel::View), nullptr);
}

TEST(HighestUtilityTest, TieGoesToTheCandidateAddedFirst) {
  FixedLeaf first("first", {}, 0);
  FixedLeaf second("second", {}, 0);
  // Presented out of order to show that `order`, not position, decides.
  const std::vector<Ballot> ballots = {
      {&second, {testing::body(Dash{50, 0}), 0.5}, 0.5, 0, 1},
      {&first, {testing::body(Turn{30}), 0.5}, 0.5, 0, 0},
  };
  const Arbitration result = HighestUtility{}.arbitrate(ballots);
  EXPECT_EQ(result.vote.action.to_rcss(), "(turn 30)");
  EXPECT_EQ(result.source(Channel::Body), &first);
}

TEST(HighestUtilityTest, UsesTheWeightedUtilityNotTheRawVote) {
  FixedLeaf raw_high("raw_high", {}, 0);
  FixedLeaf weighted_high("weighted_high", {}, 0);
  const std::vector<Ballot> ballots = {
      {&raw_high, {testing::body(Dash{50, 0}), 0.9}, 0.45, 0, 0},
      {&weighted_high, {testing::body(Turn{10}), 0.3}, 0.6, 0, 1},
  };
  const Arbitration result = HighestUtility{}.arbitrate(ballots);
  EXPECT_EQ(result.source(Channel::Body), &weighted_high);
  EXPECT_EQ(result.vote.utility, 0.6);
}

}  // namespace
}  // namespace hamr::agent::controller::arbiters
