#include "sim/log/log_name.hpp"

#include <gtest/gtest.h>

#include "tests/sim/sensors/test_world.hpp"

namespace hamr::sim::log {
namespace {

using sensors::testing::make_test_world;

std::tm log_start_time() {
  std::tm t{};
  t.tm_year = 2026 - 1900;
  t.tm_mon = 11;
  t.tm_mday = 14;
  t.tm_hour = 23;
  t.tm_min = 5;
  t.tm_sec = 9;
  return t;
}

TEST(LogNameTest, NamesScoresAndCoaches) {
  world::World w = make_test_world();
  w.teams[0].score = 3;
  w.teams[1].score = 1;
  EXPECT_EQ(team_name_score(w, {"", ""}), "TeamA_3-vs-TeamB_1");
  EXPECT_EQ(team_name_score(w, {"Coachy", ""}), "TeamA_Coachy_3-vs-TeamB_1");
  w.teams[1].name.clear();
  EXPECT_EQ(team_name_score(w, {"", ""}), "TeamA_3-vs-null");
}

TEST(LogNameTest, PenaltiesOnlyWhenLevelAndBothShot) {
  world::World w = make_test_world();
  w.teams[0].score = 1;
  w.teams[1].score = 1;
  w.teams[0].penalty_scored = 4;
  w.teams[0].penalty_missed = 1;
  w.teams[1].penalty_scored = 3;
  w.teams[1].penalty_missed = 2;
  EXPECT_EQ(team_name_score(w, {"", ""}), "TeamA_1_4w-vs-TeamB_1_3");
  w.teams[1].score = 2;
  EXPECT_EQ(team_name_score(w, {"", ""}), "TeamA_1-vs-TeamB_2");
}

TEST(LogNameTest, DatedAndUndatedPaths) {
  const std::tm t = log_start_time();
  EXPECT_EQ(final_log_path("logs", true, "%Y%m%d%H%M%S-", t, "A_1-vs-B_0", ".rcg"),
            "logs/20261214230509-A_1-vs-B_0.rcg");
  EXPECT_EQ(final_log_path("logs/", false, "%Y%m%d%H%M%S-", t, "A_1-vs-B_0", ".rcl"),
            "logs/A_1-vs-B_0.rcl");
}

}  // namespace
}  // namespace hamr::sim::log
