#include "agent/controller/arbiters/utility_fusion.hpp"

#include "tests/agent/controller/fixed_leaf.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace hamr::agent::controller::arbiters {
namespace {

using rcss::commands::ChangeView;
using rcss::commands::Dash;
using rcss::commands::Turn;
using rcss::commands::TurnNeck;
using rcss::commands::ViewQuality;
using rcss::commands::ViewWidth;

using testing::FixedLeaf;

TEST(UtilityFusionTest, EachChannelGoesToItsHighestUtilityClaim) {
  FixedLeaf intercept("intercept", {}, 0);
  FixedLeaf track("track", {}, 0);
  FixedLeaf scan("scan", {}, 0);
  Action dash_and_neck = testing::body(Dash{100, 0});
  dash_and_neck.neck = TurnNeck{15};
  Action neck_and_view = testing::neck(-40);
  neck_and_view.view = ChangeView{ViewWidth::Wide, ViewQuality::High};
  const std::vector<Ballot> ballots = {
      {&intercept, {dash_and_neck, 0.7}, 0.7, 9, 0},
      {&track, {neck_and_view, 0.8}, 0.8, 0, 1},
      {&scan, {testing::view(ViewWidth::Narrow), 0.3}, 0.3, 0, 2},
  };
  const Arbitration result = UtilityFusion{}.arbitrate(ballots);
  EXPECT_EQ(result.vote.action.to_rcss(), "(dash 100 0)(turn_neck -40)(change_view wide high)");
  EXPECT_EQ(result.source(Channel::Body), &intercept);
  EXPECT_EQ(result.source(Channel::Neck), &track);
  EXPECT_EQ(result.source(Channel::View), &track);
  EXPECT_EQ(result.vote.utility, 0.8);
}

TEST(UtilityFusionTest, PriorityIsIgnored) {
  FixedLeaf urgent("urgent", {}, 0);
  FixedLeaf useful("useful", {}, 0);
  const std::vector<Ballot> ballots = {
      {&urgent, {testing::body(Turn{90}), 0.2}, 0.2, 100, 0},
      {&useful, {testing::body(Dash{60, 0}), 0.6}, 0.6, 0, 1},
  };
  EXPECT_EQ(UtilityFusion{}.arbitrate(ballots).source(Channel::Body), &useful);
}

TEST(UtilityFusionTest, TiedClaimsGoToTheCandidateAddedFirst) {
  FixedLeaf first("first", {}, 0);
  FixedLeaf second("second", {}, 0);
  const std::vector<Ballot> ballots = {
      {&second, {testing::body(Dash{60, 0}), 0.5}, 0.5, 0, 7},
      {&first, {testing::body(Turn{5}), 0.5}, 0.5, 0, 3},
  };
  EXPECT_EQ(UtilityFusion{}.arbitrate(ballots).source(Channel::Body), &first);
}

}  // namespace
}  // namespace hamr::agent::controller::arbiters
