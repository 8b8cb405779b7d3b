#include "agent/controller/behavior_set.hpp"

#include "agent/controller/arbiters/highest_utility.hpp"
#include "agent/controller/arbiters/utility_fusion.hpp"
#include "agent/controller/composite.hpp"
#include "tests/agent/controller/fixed_leaf.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace hamr::agent::controller {
namespace {

using rcss::commands::Dash;
using rcss::commands::Kick;
using rcss::commands::Turn;

using testing::FixedLeaf;

TEST(BehaviorSetTest, WithoutRootProposesNothing) {
  BehaviorSet set;
  State state;
  EXPECT_EQ(set.gen_action(state), Vote{});
  EXPECT_EQ(set.describe(), "");
  EXPECT_EQ(set.root(), nullptr);
}

TEST(BehaviorSetTest, OwnsNodesRunsTheRootAndDescribesTheTree) {
  BehaviorSet set;
  auto& kick = set.emplace<FixedLeaf>("kick", testing::body(Kick{100, 0}), 0.8);
  auto& dash = set.emplace<FixedLeaf>("dash", testing::body(Dash{60, 0}), 0.5);
  auto& search = set.emplace<FixedLeaf>("search", Action{}, 0.0);
  auto& neck = set.emplace<FixedLeaf>("neck", testing::neck(30), 0.25);
  auto& body = set.emplace<Composite>("body", std::make_unique<arbiters::HighestUtility>());
  auto& root = set.emplace<Composite>("root", std::make_unique<arbiters::UtilityFusion>());
  ASSERT_TRUE(body.add(kick));
  ASSERT_TRUE(body.add(dash));
  ASSERT_TRUE(body.add(search));
  ASSERT_TRUE(root.add(body));
  ASSERT_TRUE(root.add(neck));
  ASSERT_TRUE(set.set_root(root));
  EXPECT_EQ(set.size(), 6U);

  EXPECT_EQ(set.describe(),
            "root<UtilityFusion>=-[body<HighestUtility>=-[kick=- dash=- search=-] neck=-]");
  State state;
  state.cycle = 42;
  const Vote vote = set.gen_action(state);
  EXPECT_EQ(vote.action.to_rcss(), "(kick 100 0)(turn_neck 30)");
  EXPECT_EQ(set.describe(),
            "root<UtilityFusion>=0.8[body<HighestUtility>=0.8[kick=0.8 dash=0.5 search=-] neck=0.25]");
  EXPECT_EQ(set.find("dash"), &dash);
  EXPECT_EQ(set.find("missing"), nullptr);
}

TEST(BehaviorSetTest, RefusesARootItDoesNotOwn) {
  BehaviorSet set;
  FixedLeaf stranger("stranger", testing::body(Turn{1}), 1.0);
  EXPECT_FALSE(set.set_root(stranger));
  EXPECT_EQ(set.root(), nullptr);
}

}  // namespace
}  // namespace hamr::agent::controller
