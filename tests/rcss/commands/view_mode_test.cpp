#include "rcss/commands/view_mode.hpp"

#include <gtest/gtest.h>

namespace hamr::rcss::commands {
namespace {

// rcssserver's synch-see cones for the default visible_angle of 90°.
TEST(ViewModeTest, SynchSeeConesAreSixtyAHundredTwentyAndAHundredEightyDegrees) {
  EXPECT_DOUBLE_EQ(synch_see_view_angle(90.0, ViewWidth::Narrow), 60.0);
  EXPECT_DOUBLE_EQ(synch_see_view_angle(90.0, ViewWidth::Normal), 120.0);
  EXPECT_DOUBLE_EQ(synch_see_view_angle(90.0, ViewWidth::Wide), 180.0);
}

}  // namespace
}  // namespace hamr::rcss::commands
