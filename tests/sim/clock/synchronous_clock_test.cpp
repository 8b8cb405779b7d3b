#include "sim/clock/synchronous_clock.hpp"

#include <chrono>
#include <vector>

#include <gtest/gtest.h>

namespace hamr::sim::clock {
namespace {

using std::chrono::milliseconds;

const TimePoint kSynchronousStart = TimePoint{} + std::chrono::hours(1);

TEST(SynchronousClockTest, StepsWhenEveryExpectedClientIsDone) {
  SynchronousClock clock(milliseconds(200));
  clock.begin_cycle(kSynchronousStart);
  clock.expect(1);
  clock.expect(2);
  EXPECT_FALSE(clock.step_due(kSynchronousStart));
  EXPECT_EQ(clock.wake_time(), kSynchronousStart + milliseconds(200));
  clock.done(2);
  EXPECT_FALSE(clock.step_due(kSynchronousStart + milliseconds(1)));
  clock.done(1);
  EXPECT_TRUE(clock.step_due(kSynchronousStart + milliseconds(1)));
  EXPECT_FALSE(clock.timed_out(kSynchronousStart + milliseconds(1)));
}

TEST(SynchronousClockTest, NobodyToWaitForMeansStepAtOnce) {
  SynchronousClock clock(milliseconds(200));
  clock.begin_cycle(kSynchronousStart);
  EXPECT_TRUE(clock.step_due(kSynchronousStart));
  EXPECT_EQ(clock.wake_time(), kSynchronousStart);
}

TEST(SynchronousClockTest, TimeoutEndsTheWaitAndNamesTheLateClients) {
  SynchronousClock clock(milliseconds(200));
  clock.begin_cycle(kSynchronousStart);
  clock.expect(7);
  clock.expect(3);
  clock.done(3);
  EXPECT_FALSE(clock.step_due(kSynchronousStart + milliseconds(199)));
  EXPECT_TRUE(clock.step_due(kSynchronousStart + milliseconds(200)));
  EXPECT_TRUE(clock.timed_out(kSynchronousStart + milliseconds(200)));
  EXPECT_EQ(clock.waiting(), std::vector<ClientId>{7});
}

TEST(SynchronousClockTest, BeginCycleForgetsLastCyclesExpectations) {
  SynchronousClock clock(milliseconds(200));
  clock.begin_cycle(kSynchronousStart);
  clock.expect(7);
  clock.begin_cycle(kSynchronousStart + milliseconds(200));
  EXPECT_TRUE(clock.step_due(kSynchronousStart + milliseconds(200)));
}

TEST(SynchronousClockTest, MinimumCycleHoldsTheStepBack) {
  SynchronousClock clock(milliseconds(200));
  clock.set_minimum_cycle(milliseconds(50));
  clock.begin_cycle(kSynchronousStart);
  EXPECT_FALSE(clock.step_due(kSynchronousStart + milliseconds(49)));
  EXPECT_EQ(clock.wake_time(), kSynchronousStart + milliseconds(50));
  EXPECT_TRUE(clock.step_due(kSynchronousStart + milliseconds(50)));
  clock.set_minimum_cycle(milliseconds(0));
  clock.begin_cycle(kSynchronousStart + milliseconds(50));
  EXPECT_TRUE(clock.step_due(kSynchronousStart + milliseconds(50)));
}

}  // namespace
}  // namespace hamr::sim::clock
