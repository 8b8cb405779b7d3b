#include "agent/sequencer/replan_reason.hpp"

#include <gtest/gtest.h>

namespace hamr::agent::sequencer {
namespace {

TEST(ReplanReasonTest, TelemetryNames) {
  EXPECT_EQ(to_string(ReplanReason::NoPlay), "no_play");
  EXPECT_EQ(to_string(ReplanReason::PlayDone), "play_done");
  EXPECT_EQ(to_string(ReplanReason::PlayTypeChanged), "play_type_changed");
  EXPECT_EQ(to_string(ReplanReason::DeadlinePassed), "deadline_passed");
  EXPECT_EQ(to_string(ReplanReason::Stuck), "stuck");
  EXPECT_EQ(to_string(ReplanReason::Looping), "looping");
  EXPECT_EQ(to_string(ReplanReason::CoordinatorAlert), "coordinator_alert");
}

}  // namespace
}  // namespace hamr::agent::sequencer
