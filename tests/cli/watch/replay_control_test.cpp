#include "cli/watch/replay_control.hpp"

#include <gtest/gtest.h>

namespace hamr::cli::watch {
namespace {

using Kind = ReplayControl::Command::Kind;

TEST(ReplayControlTest, SpacePausesAndPlaysAndAtTheEndPlaysAgainFromTheStart) {
  ReplayControl control(1, {}, 600);
  EXPECT_TRUE(control.playing());
  EXPECT_EQ(control.key(' ', 100).kind, Kind::Changed);
  EXPECT_FALSE(control.playing());
  EXPECT_EQ(control.status_line(),
            "replay: paused at 1x  space play  s speed  , . 100 cycles  [ ] event  q quit");
  EXPECT_EQ(control.key(' ', 100).kind, Kind::Changed);
  EXPECT_TRUE(control.playing());
  // The log's last frame may come before the match's last cycle.
  control.ended();
  EXPECT_EQ(control.key('s', 598).kind, Kind::Changed);
  const auto again = control.key(' ', 598);
  EXPECT_EQ(again.kind, Kind::Seek);
  EXPECT_EQ(again.cycle, 0);
  EXPECT_TRUE(control.playing());
  EXPECT_EQ(control.key(' ', 10).kind, Kind::Changed) << "after the restart space pauses again";
}

TEST(ReplayControlTest, TheSpeedStepsThroughOneFourSixteen) {
  ReplayControl control(1, {}, 600);
  (void)control.key('s', 0);
  EXPECT_EQ(control.speed(), 4);
  (void)control.key('s', 0);
  EXPECT_EQ(control.speed(), 16);
  (void)control.key('s', 0);
  EXPECT_EQ(control.speed(), 1);
  ReplayControl fast(50, {}, 600);
  (void)fast.key('s', 0);
  EXPECT_EQ(fast.speed(), 1) << "past 16x the next step is 1x";
}

TEST(ReplayControlTest, SeeksByAHundredCyclesAndFromEventToEvent) {
  ReplayControl control(1, {900, 120, 400, 400}, 1000);
  EXPECT_EQ(control.key(',', 50).cycle, 0);
  EXPECT_EQ(control.key('.', 950).cycle, 1000);
  EXPECT_EQ(control.key('.', 300).cycle, 400);
  const auto next = control.key(']', 120);
  EXPECT_EQ(next.kind, Kind::Seek);
  EXPECT_EQ(next.cycle, 400);
  EXPECT_EQ(control.key('[', 400).cycle, 120);
  EXPECT_EQ(control.key('[', 120).kind, Kind::None) << "nothing before the first event";
  EXPECT_EQ(control.key(']', 900).kind, Kind::None);
  EXPECT_EQ(control.key('q', 0).kind, Kind::Quit);
  EXPECT_EQ(control.key('x', 0).kind, Kind::None);
}

}  // namespace
}  // namespace hamr::cli::watch
