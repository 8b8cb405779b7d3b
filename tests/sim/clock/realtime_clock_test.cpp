#include "sim/clock/realtime_clock.hpp"

#include <chrono>

#include <gtest/gtest.h>

namespace hamr::sim::clock {
namespace {

using std::chrono::milliseconds;

const TimePoint kStart = TimePoint{} + std::chrono::hours(1);

TEST(RealtimeClockTest, StepsEveryInterval) {
  RealtimeClock clock(milliseconds(100));
  clock.begin_cycle(kStart);
  EXPECT_EQ(clock.wake_time(), kStart + milliseconds(100));
  EXPECT_FALSE(clock.step_due(kStart + milliseconds(99)));
  EXPECT_TRUE(clock.step_due(kStart + milliseconds(100)));

  // A step that took 3 ms does not shift the grid.
  clock.begin_cycle(kStart + milliseconds(103));
  EXPECT_EQ(clock.wake_time(), kStart + milliseconds(200));
  EXPECT_EQ(clock.dropped_cycles(), 0);
}

TEST(RealtimeClockTest, SlowCycleDropsOverrunGridPointsWithoutCatchUpBurst) {
  RealtimeClock clock(milliseconds(100));
  clock.begin_cycle(kStart);
  // The step due at 100 ms ran late and finished at 350 ms: one step only,
  // the next on the grid at 400 ms; 200 and 300 are dropped.
  clock.begin_cycle(kStart + milliseconds(350));
  EXPECT_EQ(clock.wake_time(), kStart + milliseconds(400));
  EXPECT_FALSE(clock.step_due(kStart + milliseconds(399)));
  EXPECT_EQ(clock.dropped_cycles(), 2);
}

TEST(RealtimeClockTest, SlowDownFactorScalesTheInterval) {
  // simulator_step 100 × slow_down_factor 3.
  RealtimeClock clock(milliseconds(100 * 3));
  clock.begin_cycle(kStart);
  EXPECT_FALSE(clock.step_due(kStart + milliseconds(299)));
  EXPECT_TRUE(clock.step_due(kStart + milliseconds(300)));
}

TEST(RealtimeClockTest, IgnoresDoneMessages) {
  RealtimeClock clock(milliseconds(100));
  clock.begin_cycle(kStart);
  clock.expect(1);
  clock.done(1);
  EXPECT_FALSE(clock.step_due(kStart + milliseconds(50)));
}

}  // namespace
}  // namespace hamr::sim::clock
