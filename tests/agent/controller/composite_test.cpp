#include "agent/controller/composite.hpp"

#include "agent/controller/arbiters/command_fusion.hpp"
#include "agent/controller/arbiters/highest_utility.hpp"
#include "agent/controller/arbiters/priority.hpp"
#include "agent/controller/arbiters/utility_fusion.hpp"
#include "tests/agent/controller/fixed_leaf.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace hamr::agent::controller {
namespace {

using rcss::commands::Dash;
using rcss::commands::Kick;
using rcss::commands::Turn;
using rcss::commands::ViewWidth;

using testing::at_cycle;
using testing::FixedLeaf;

TEST(CompositeTest, RunsEveryCandidateAndProposesTheArbitersChoice) {
  FixedLeaf kick("kick", testing::body(Kick{100, 0}), 0.4);
  FixedLeaf dash("dash", testing::body(Dash{80, 0}), 0.7);
  FixedLeaf idle("idle", Action{}, 0.0);
  Composite root("root", std::make_unique<arbiters::HighestUtility>());
  ASSERT_TRUE(root.add(kick));
  ASSERT_TRUE(root.add(dash));
  ASSERT_TRUE(root.add(idle));

  const Vote vote = root.gen_action(at_cycle(5));
  EXPECT_EQ(vote.action.to_rcss(), "(dash 80 0)");
  EXPECT_EQ(vote.utility, 0.7);
  EXPECT_EQ(kick.runs(), 1);
  EXPECT_EQ(idle.runs(), 1);
  EXPECT_EQ(kick.last_status(), Status::Proposed);
  EXPECT_EQ(idle.last_status(), Status::Declined);
  EXPECT_EQ(root.last_status(), Status::Proposed);
  EXPECT_EQ(root.last_arbitration().source(Channel::Body), &dash);
}

TEST(CompositeTest, WeightScalesCandidateUtility) {
  FixedLeaf kick("kick", testing::body(Kick{100, 0}), 0.4);
  FixedLeaf dash("dash", testing::body(Dash{80, 0}), 0.7);
  Composite root("root", std::make_unique<arbiters::HighestUtility>());
  ASSERT_TRUE(root.add(kick, 2.0));
  ASSERT_TRUE(root.add(dash, 1.0));
  const Vote vote = root.gen_action(at_cycle(1));
  EXPECT_EQ(vote.action.to_rcss(), "(kick 100 0)");
  EXPECT_DOUBLE_EQ(vote.utility, 0.8);
}

TEST(CompositeTest, NonPositiveWeightDisablesACandidateButItStillRuns) {
  FixedLeaf kick("kick", testing::body(Kick{100, 0}), 0.9);
  Composite root("root", std::make_unique<arbiters::HighestUtility>());
  ASSERT_TRUE(root.add(kick, 0.0));
  EXPECT_EQ(root.gen_action(at_cycle(1)), Vote{});
  EXPECT_EQ(kick.runs(), 1);
  EXPECT_EQ(root.last_status(), Status::Declined);
}

TEST(CompositeTest, PriorityPassedToTheArbiter) {
  FixedLeaf go_to("go_to", testing::body(Dash{100, 0}), 0.9);
  FixedLeaf avoid("avoid", testing::body(Turn{60}), 0.2);
  Composite root("root", std::make_unique<arbiters::Priority>());
  ASSERT_TRUE(root.add(go_to, 1.0, 0));
  ASSERT_TRUE(root.add(avoid, 1.0, 10));
  EXPECT_EQ(root.gen_action(at_cycle(1)).action.to_rcss(), "(turn 60)");
}

TEST(CompositeTest, NestedCompositesFuseChannelsAcrossLevels) {
  // body: highest-utility choice between kick and dash; beside it, neck and
  // view behaviors fused by utility at the top.
  FixedLeaf kick("kick", testing::body(Kick{100, 0}), 0.6);
  FixedLeaf dash("dash", testing::body(Dash{80, 0}), 0.5);
  FixedLeaf neck("neck", testing::neck(-20), 0.3);
  FixedLeaf view("view", testing::view(ViewWidth::Wide), 0.1);
  Composite body("body", std::make_unique<arbiters::HighestUtility>());
  ASSERT_TRUE(body.add(kick));
  ASSERT_TRUE(body.add(dash));
  Composite top("top", std::make_unique<arbiters::UtilityFusion>());
  ASSERT_TRUE(top.add(body));
  ASSERT_TRUE(top.add(neck));
  ASSERT_TRUE(top.add(view));

  const Vote vote = top.gen_action(at_cycle(9));
  EXPECT_EQ(vote.action.to_rcss(), "(kick 100 0)(turn_neck -20)(change_view wide high)");
  EXPECT_EQ(vote.utility, 0.6);
  // At the top the body channel comes from the inner composite.
  EXPECT_EQ(top.last_arbitration().source(Channel::Body), &body);
  EXPECT_EQ(body.last_arbitration().source(Channel::Body), &kick);

  // A change of vote deep down changes the choice on the next cycle.
  dash.set_utility(0.95);
  EXPECT_EQ(top.gen_action(at_cycle(10)).action.to_rcss(),
            "(dash 80 0)(turn_neck -20)(change_view wide high)");
}

TEST(CompositeTest, InnerCommandFusionFeedsOuterPriority) {
  FixedLeaf kick("kick", testing::body(Kick{30, 0}), 0.2);
  FixedLeaf neck("neck", testing::neck(40), 0.2);
  FixedLeaf wander("wander", testing::body(Dash{40, 90}), 0.9);
  Composite with_ball("with_ball", std::make_unique<arbiters::CommandFusion>());
  ASSERT_TRUE(with_ball.add(kick));
  ASSERT_TRUE(with_ball.add(neck));
  Composite top("top", std::make_unique<arbiters::Priority>());
  ASSERT_TRUE(top.add(wander, 1.0, 0));
  ASSERT_TRUE(top.add(with_ball, 1.0, 1));
  EXPECT_EQ(top.gen_action(at_cycle(1)).action.to_rcss(), "(kick 30 0)(turn_neck 40)");
}

TEST(CompositeTest, RefusesDuplicatesAndCycles) {
  FixedLeaf kick("kick", testing::body(Kick{100, 0}), 0.4);
  Composite outer("outer", std::make_unique<arbiters::HighestUtility>());
  Composite inner("inner", std::make_unique<arbiters::HighestUtility>());
  ASSERT_TRUE(outer.add(inner));
  ASSERT_TRUE(inner.add(kick));

  const auto duplicate = outer.add(inner);
  ASSERT_FALSE(duplicate);
  EXPECT_EQ(duplicate.error(), AddError::Duplicate);
  const auto self = outer.add(outer);
  ASSERT_FALSE(self);
  EXPECT_EQ(self.error(), AddError::Cycle);
  const auto loop = inner.add(outer);
  ASSERT_FALSE(loop);
  EXPECT_EQ(loop.error(), AddError::Cycle);
  EXPECT_EQ(inner.candidates().size(), 1U);
  EXPECT_EQ(to_string(AddError::Cycle), "cycle");
  EXPECT_EQ(to_string(AddError::Duplicate), "duplicate");
}

TEST(CompositeTest, ClearRemovesCandidatesAndTheNextRunDeclines) {
  FixedLeaf kick("kick", testing::body(Kick{100, 0}), 0.4);
  Composite root("root", std::make_unique<arbiters::HighestUtility>());
  ASSERT_TRUE(root.add(kick));
  root.clear();
  EXPECT_TRUE(root.children().empty());
  EXPECT_EQ(root.gen_action(at_cycle(2)), Vote{});
  EXPECT_EQ(kick.runs(), 0);
  EXPECT_EQ(root.label(), "root<HighestUtility>");
}

}  // namespace
}  // namespace hamr::agent::controller
