#include "sim/sensors/see_schedule.hpp"

#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "tests/sim/sensors/test_world.hpp"

namespace hamr::sim::sensors {
namespace {

// The ticks at which a see is due, over `ticks` questions.
std::string due_pattern(SeeSchedule& schedule, const world::Player& p, int ticks) {
  std::string pattern;
  for (int i = 0; i < ticks; ++i) {
    pattern.push_back(schedule.is_see_due(0, p) ? 'x' : '.');
  }
  return pattern;
}

TEST(SeeScheduleTest, SynchSeeEveryOneTwoOrThreeCycles) {
  world::Player p;
  p.synch_see = true;
  SeeSchedule schedule;
  p.view_width = world::ViewWidth::Narrow;
  EXPECT_EQ(due_pattern(schedule, p, 4), "xxxx");
  p.view_width = world::ViewWidth::Normal;
  EXPECT_EQ(due_pattern(schedule, p, 6), ".x.x.x");
  p.view_width = world::ViewWidth::Wide;
  EXPECT_EQ(due_pattern(schedule, p, 6), "..x..x");
}

TEST(SeeScheduleTest, AsyncSeeCountsVisualTicksHalvedForLowQuality) {
  world::Player p;
  SeeSchedule schedule;
  EXPECT_EQ(due_pattern(schedule, p, 8), "...x...x");
  p.view_quality = world::ViewQuality::Low;
  EXPECT_EQ(due_pattern(schedule, p, 4), ".x.x");
  p.view_width = world::ViewWidth::Wide;
  EXPECT_EQ(due_pattern(schedule, p, 8), "...x...x");
  p.view_quality = world::ViewQuality::High;
  EXPECT_EQ(due_pattern(schedule, p, 8), ".......x");
  schedule.reset(0);
  p.view_width = world::ViewWidth::Narrow;
  EXPECT_EQ(due_pattern(schedule, p, 4), ".x.x");
}

TEST(SeeScheduleTest, SlotsCountIndependently) {
  world::Player p;
  p.synch_see = true;
  SeeSchedule schedule;
  EXPECT_FALSE(schedule.is_see_due(3, p));
  EXPECT_FALSE(schedule.is_see_due(4, p));
  EXPECT_TRUE(schedule.is_see_due(3, p));
  EXPECT_TRUE(schedule.is_see_due(4, p));
}

TEST(SeeScheduleTest, VisibleAngleFollowsTheTable) {
  const rcss::params::ServerParams params;
  world::Player p;
  constexpr double kDeg = std::numbers::pi / 180.0;
  p.view_width = world::ViewWidth::Narrow;
  EXPECT_NEAR(visible_angle(params, p), 45.0 * kDeg, 1e-12);
  p.view_width = world::ViewWidth::Wide;
  EXPECT_NEAR(visible_angle(params, p), 180.0 * kDeg, 1e-12);
  p.synch_see = true;
  EXPECT_NEAR(visible_angle(params, p), 180.0 * kDeg, 1e-12);
  p.view_width = world::ViewWidth::Normal;
  EXPECT_NEAR(visible_angle(params, p), 120.0 * kDeg, 1e-12);
  p.view_width = world::ViewWidth::Narrow;
  EXPECT_NEAR(visible_angle(params, p), 60.0 * kDeg, 1e-12);
  EXPECT_EQ(see_interval(p), 1);
}

}  // namespace
}  // namespace hamr::sim::sensors
