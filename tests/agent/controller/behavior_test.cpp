#include "agent/controller/behavior.hpp"

#include "tests/agent/controller/fixed_leaf.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace hamr::agent::controller {
namespace {

using rcss::commands::Dash;
using rcss::commands::Kick;

using testing::at_cycle;
using testing::FixedLeaf;

TEST(BehaviorTest, StartsIdle) {
  const FixedLeaf leaf("kick", testing::body(Kick{100, 0}), 0.5);
  EXPECT_EQ(leaf.last_status(), Status::Idle);
  EXPECT_EQ(leaf.last_cycle(), -1);
  EXPECT_EQ(leaf.last_utility(), 0.0);
  EXPECT_EQ(leaf.name(), "kick");
}

TEST(BehaviorTest, RecordsProposalStatusUtilityAndCycle) {
  FixedLeaf leaf("kick", testing::body(Kick{100, 0}), 0.5);
  const Vote vote = leaf.gen_action(at_cycle(12));
  EXPECT_EQ(vote.utility, 0.5);
  EXPECT_EQ(vote.action.to_rcss(), "(kick 100 0)");
  EXPECT_EQ(leaf.last_status(), Status::Proposed);
  EXPECT_EQ(leaf.last_utility(), 0.5);
  EXPECT_EQ(leaf.last_cycle(), 12);
  EXPECT_EQ(leaf.runs(), 1);
}

TEST(BehaviorTest, ZeroNegativeOrNanUtilityDeclines) {
  for (const double utility : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    FixedLeaf leaf("dash", testing::body(Dash{100, 0}), utility);
    const Vote vote = leaf.gen_action(at_cycle(3));
    EXPECT_TRUE(vote.action.empty());
    EXPECT_EQ(vote.utility, 0.0);
    EXPECT_EQ(leaf.last_status(), Status::Declined);
    EXPECT_EQ(leaf.last_utility(), 0.0);
  }
}

TEST(BehaviorTest, EmptyActionDeclinesWhateverItsUtility) {
  FixedLeaf leaf("nothing", Action{}, 0.9);
  EXPECT_EQ(leaf.gen_action(at_cycle(1)), Vote{});
  EXPECT_EQ(leaf.last_status(), Status::Declined);
}

TEST(BehaviorTest, StatusNames) {
  EXPECT_EQ(to_string(Status::Idle), "idle");
  EXPECT_EQ(to_string(Status::Proposed), "proposed");
  EXPECT_EQ(to_string(Status::Declined), "declined");
}

}  // namespace
}  // namespace hamr::agent::controller
