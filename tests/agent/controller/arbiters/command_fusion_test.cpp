#include "agent/controller/arbiters/command_fusion.hpp"

#include "tests/agent/controller/fixed_leaf.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace hamr::agent::controller::arbiters {
namespace {

using rcss::commands::Dash;
using rcss::commands::Kick;
using rcss::commands::Say;
using rcss::commands::TurnNeck;
using rcss::commands::ViewWidth;

using testing::FixedLeaf;

TEST(CommandFusionTest, HigherRankedClaimKeepsEachChannelLowerOnesFillTheRest) {
  FixedLeaf kick("kick", {}, 0);
  FixedLeaf dash("dash", {}, 0);
  FixedLeaf look("look", {}, 0);
  Action dash_and_neck = testing::body(Dash{100, 0});
  dash_and_neck.neck = TurnNeck{-30};
  const std::vector<Ballot> ballots = {
      {&look, {testing::view(ViewWidth::Narrow), 0.2}, 0.2, 0, 0},
      {&dash, {dash_and_neck, 0.9}, 0.9, 1, 1},
      {&kick, {testing::body(Kick{100, 10}), 0.4}, 0.4, 2, 2},
  };
  const Arbitration result = CommandFusion{}.arbitrate(ballots);
  EXPECT_EQ(result.vote.action.to_rcss(), "(kick 100 10)(turn_neck -30)(change_view narrow high)");
  EXPECT_EQ(result.source(Channel::Body), &kick);
  EXPECT_EQ(result.source(Channel::Neck), &dash);
  EXPECT_EQ(result.source(Channel::View), &look);
  EXPECT_EQ(result.source(Channel::Say), nullptr);
  // The merged action is worth the best of its contributors.
  EXPECT_EQ(result.vote.utility, 0.9);
}

TEST(CommandFusionTest, EqualPrioritiesRankByInsertionOrder) {
  FixedLeaf first("first", {}, 0);
  FixedLeaf second("second", {}, 0);
  const std::vector<Ballot> ballots = {
      {&second, {testing::neck(10), 0.9}, 0.9, 0, 1},
      {&first, {testing::neck(-10), 0.1}, 0.1, 0, 0},
  };
  const Arbitration result = CommandFusion{}.arbitrate(ballots);
  EXPECT_EQ(result.vote.action.to_rcss(), "(turn_neck -10)");
  EXPECT_EQ(result.source(Channel::Neck), &first);
  EXPECT_EQ(result.vote.utility, 0.1);
}

TEST(CommandFusionTest, NoBallotsGiveTheEmptyVote) {
  EXPECT_EQ(CommandFusion{}.arbitrate({}).vote, Vote{});
}

}  // namespace
}  // namespace hamr::agent::controller::arbiters
