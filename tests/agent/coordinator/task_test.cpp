#include "agent/coordinator/task.hpp"

#include <gtest/gtest.h>

namespace hamr::agent::coordinator {
namespace {

TEST(TaskTest, KindNamesRoundTrip) {
  for (const TaskKind kind : {TaskKind::Mark, TaskKind::Guard, TaskKind::Goto, TaskKind::Intercept,
                              TaskKind::DefendGoal, TaskKind::PassTo, TaskKind::Formation,
                              TaskKind::Play}) {
    EXPECT_EQ(task_kind_from_string(to_string(kind)), kind);
  }
  EXPECT_EQ(to_string(TaskKind::DefendGoal), "defend_goal");
  EXPECT_EQ(to_string(TaskKind::PassTo), "pass_to");
  EXPECT_EQ(task_kind_from_string("dance"), std::nullopt);
}

TEST(TaskTest, StateNamesAndTerminalStates) {
  EXPECT_EQ(to_string(TaskState::Queued), "queued");
  EXPECT_EQ(to_string(TaskState::Bidding), "bidding");
  EXPECT_EQ(to_string(TaskState::Awarded), "awarded");
  EXPECT_EQ(to_string(TaskState::Underway), "underway");
  EXPECT_EQ(to_string(TaskState::Completed), "completed");
  EXPECT_EQ(to_string(TaskState::Failed), "failed");
  EXPECT_EQ(to_string(TaskState::Expired), "expired");
  EXPECT_FALSE(is_terminal(TaskState::Underway));
  EXPECT_FALSE(is_terminal(TaskState::Bidding));
  EXPECT_TRUE(is_terminal(TaskState::Completed));
  EXPECT_TRUE(is_terminal(TaskState::Failed));
  EXPECT_TRUE(is_terminal(TaskState::Expired));
}

}  // namespace
}  // namespace hamr::agent::coordinator
