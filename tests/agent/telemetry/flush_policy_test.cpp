#include "agent/telemetry/flush_policy.hpp"

#include <gtest/gtest.h>

namespace hamr::agent::telemetry {
namespace {

using std::chrono::milliseconds;

TEST(FlushPolicyTest, TheFirstFlushIsDueAndLaterOnesOncePerInterval) {
  FlushPolicy policy(milliseconds(20));
  const FlushPolicy::Clock::time_point start{};
  EXPECT_TRUE(policy.due(start));
  policy.woke(start);
  EXPECT_FALSE(policy.due(start));
  EXPECT_FALSE(policy.due(start + milliseconds(19)));
  EXPECT_TRUE(policy.due(start + milliseconds(20)));
  policy.woke(start + milliseconds(25));
  EXPECT_FALSE(policy.due(start + milliseconds(44)));
  EXPECT_TRUE(policy.due(start + milliseconds(45)));
}

TEST(FlushPolicyTest, AZeroIntervalMakesEveryFlushDue) {
  FlushPolicy policy(milliseconds(0));
  const FlushPolicy::Clock::time_point start{};
  policy.woke(start);
  EXPECT_TRUE(policy.due(start));
  policy.woke(start);
  EXPECT_TRUE(policy.due(start));
}

TEST(FlushPolicyTest, TheNextWakeIsDueAtOnceThenAnIntervalAfterTheLast) {
  FlushPolicy policy(milliseconds(20));
  const FlushPolicy::Clock::time_point start = FlushPolicy::Clock::time_point{} + milliseconds(500);
  EXPECT_TRUE(policy.due(policy.next_due()));
  EXPECT_LE(policy.next_due(), start);
  policy.woke(start);
  EXPECT_EQ(policy.next_due(), start + milliseconds(20));
  EXPECT_TRUE(policy.due(policy.next_due()));
}

}  // namespace
}  // namespace hamr::agent::telemetry
