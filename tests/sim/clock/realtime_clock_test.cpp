#include "sim/clock/realtime_clock.hpp"

#include <chrono>

#include <gtest/gtest.h>

namespace hamr::sim::clock {
namespace {

using std::chrono::milliseconds;

const TimePoint kRealtimeStart = TimePoint{} + std::chrono::hours(1);

TEST(RealtimeClockTest, StepsEveryInterval) {
  RealtimeClock clock(milliseconds(100));
  clock.begin_cycle(kRealtimeStart);
  EXPECT_EQ(clock.wake_time(), kRealtimeStart + milliseconds(100));
  EXPECT_FALSE(clock.step_due(kRealtimeStart + milliseconds(99)));
  EXPECT_TRUE(clock.step_due(kRealtimeStart + milliseconds(100)));

  // A step that took 3 ms does not shift the grid.
  clock.begin_cycle(kRealtimeStart + milliseconds(103));
  EXPECT_EQ(clock.wake_time(), kRealtimeStart + milliseconds(200));
  EXPECT_EQ(clock.dropped_cycles(), 0);
}

TEST(RealtimeClockTest, SlowCycleDropsOverrunGridPointsWithoutCatchUpBurst) {
  RealtimeClock clock(milliseconds(100));
  clock.begin_cycle(kRealtimeStart);
  // The step due at 100 ms ran late and finished at 350 ms: one step only,
  // the next on the grid at 400 ms; 200 and 300 are dropped.
  clock.begin_cycle(kRealtimeStart + milliseconds(350));
  EXPECT_EQ(clock.wake_time(), kRealtimeStart + milliseconds(400));
  EXPECT_FALSE(clock.step_due(kRealtimeStart + milliseconds(399)));
  EXPECT_EQ(clock.dropped_cycles(), 2);
}

TEST(RealtimeClockTest, SlowDownFactorScalesTheInterval) {
  // simulator_step 100 × slow_down_factor 3.
  RealtimeClock clock(milliseconds(100 * 3));
  clock.begin_cycle(kRealtimeStart);
  EXPECT_FALSE(clock.step_due(kRealtimeStart + milliseconds(299)));
  EXPECT_TRUE(clock.step_due(kRealtimeStart + milliseconds(300)));
}

TEST(RealtimeClockTest, IgnoresDoneMessages) {
  RealtimeClock clock(milliseconds(100));
  clock.begin_cycle(kRealtimeStart);
  clock.expect(1);
  clock.done(1);
  EXPECT_FALSE(clock.step_due(kRealtimeStart + milliseconds(50)));
}

}  // namespace
}  // namespace hamr::sim::clock
