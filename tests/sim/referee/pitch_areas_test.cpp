#include "sim/referee/pitch_areas.hpp"

#include <gtest/gtest.h>

namespace hamr::sim::referee::pitch_areas {
namespace {

using rcss::Side;

TEST(PitchAreasTest, PenaltyAreas) {
  EXPECT_TRUE(in_penalty_area(Side::Left, {-40.0, 10.0}));
  EXPECT_FALSE(in_penalty_area(Side::Right, {-40.0, 10.0}));
  EXPECT_TRUE(in_penalty_area(std::nullopt, {40.0, -20.0}));
  EXPECT_FALSE(in_penalty_area(Side::Right, {35.95, 0.0}));
  EXPECT_TRUE(in_penalty_area(Side::Right, {35.95, 0.0}, 0.085));
  EXPECT_FALSE(in_penalty_area(Side::Left, {-40.0, 21.0}));
}

TEST(PitchAreasTest, GoalAreas) {
  EXPECT_TRUE(in_goal_area(Side::Left, {-50.0, 9.0}));
  EXPECT_FALSE(in_goal_area(Side::Left, {-46.0, 0.0}));
  EXPECT_TRUE(in_goal_area(Side::Right, {48.0, -9.0}));
}

TEST(PitchAreasTest, TruncateToPitch) {
  EXPECT_EQ(truncate_to_pitch({60.0, -40.0}), Eigen::Vector2d(52.5, -34.0));
  EXPECT_EQ(truncate_to_pitch({1.0, 2.0}), Eigen::Vector2d(1.0, 2.0));
}

TEST(PitchAreasTest, MoveOutOfPenaltyGoesToTheAreaCorner) {
  const Eigen::Vector2d out = move_out_of_penalty(Side::Right, {45.0, 5.0});
  EXPECT_NEAR(out.x(), 36.0, 1e-9);
  EXPECT_NEAR(out.y(), 20.16, 1e-9);
  EXPECT_EQ(move_out_of_penalty(Side::Left, {45.0, 5.0}), Eigen::Vector2d(45.0, 5.0));
}

TEST(PitchAreasTest, MoveOutOfGoalAreaMovesOnlyX) {
  const Eigen::Vector2d out = move_out_of_goal_area(std::nullopt, {-50.0, -3.0});
  EXPECT_NEAR(out.x(), -47.0, 1e-9);
  EXPECT_DOUBLE_EQ(out.y(), -3.0);
}

}  // namespace
}  // namespace hamr::sim::referee::pitch_areas
