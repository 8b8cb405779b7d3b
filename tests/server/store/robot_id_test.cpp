#include "server/store/robot_id.hpp"

#include <gtest/gtest.h>

namespace hamr::server::store {
namespace {

TEST(RobotIdTest, ParsesSideAndUnum) {
  EXPECT_EQ(RobotId::parse("left-7"), (RobotId{"left", 7}));
  EXPECT_EQ(RobotId::parse("right-11"), (RobotId{"right", 11}));
  EXPECT_EQ((RobotId{"right", 3}).str(), "right-3");
}

TEST(RobotIdTest, RefusesEverythingElse) {
  for (const char* bad : {"", "left", "left-", "left-0", "left-12", "left-07", "mid-3", "left-3x",
                          "left--3", "Left-3", "left-+3"}) {
    EXPECT_FALSE(RobotId::parse(bad)) << bad;
  }
}

}  // namespace
}  // namespace hamr::server::store
