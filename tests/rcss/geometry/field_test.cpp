#include "rcss/geometry/field.hpp"

#include <gtest/gtest.h>

namespace hamr::rcss::geometry {
namespace {

using Eigen::Vector2d;

TEST(FieldTest, ConstantsMatchTheSpec) {
  EXPECT_DOUBLE_EQ(kPitchHalfLength, 52.5);
  EXPECT_DOUBLE_EQ(kPitchHalfWidth, 34.0);
  EXPECT_DOUBLE_EQ(kGoalWidth / 2.0, 7.01);
  EXPECT_DOUBLE_EQ(kPitchHalfLength - kPenaltyAreaLength, 36.0);
  EXPECT_DOUBLE_EQ(kPenaltyAreaWidth / 2.0, 20.16);
  EXPECT_DOUBLE_EQ(kPitchHalfLength - kGoalAreaLength, 47.0);
  EXPECT_DOUBLE_EQ(kGoalAreaWidth / 2.0, 9.16);
  EXPECT_DOUBLE_EQ(kCenterCircleRadius, 9.15);
}

TEST(FieldTest, InPitchIncludesTheLinesAndOptionalMargin) {
  EXPECT_TRUE(in_pitch(Vector2d(0.0, 0.0)));
  EXPECT_TRUE(in_pitch(Vector2d(52.5, -34.0)));
  EXPECT_FALSE(in_pitch(Vector2d(52.51, 0.0)));
  EXPECT_FALSE(in_pitch(Vector2d(0.0, -34.01)));
  EXPECT_TRUE(in_pitch(Vector2d(57.5, 39.0), kPitchMargin));
  EXPECT_FALSE(in_pitch(Vector2d(57.6, 0.0), kPitchMargin));
}

TEST(FieldTest, PenaltyAreaBelongsToTheSideDefendingIt) {
  EXPECT_TRUE(in_penalty_area(Side::Left, Vector2d(-40.0, 10.0)));
  EXPECT_FALSE(in_penalty_area(Side::Right, Vector2d(-40.0, 10.0)));
  EXPECT_TRUE(in_penalty_area(Side::Right, Vector2d(36.0, -20.16)));
  EXPECT_FALSE(in_penalty_area(Side::Right, Vector2d(35.9, 0.0)));
  EXPECT_FALSE(in_penalty_area(Side::Right, Vector2d(40.0, 20.2)));
  EXPECT_FALSE(in_penalty_area(Side::Left, Vector2d(-52.6, 0.0)));
}

TEST(FieldTest, GoalAreaIsInsideThePenaltyArea) {
  EXPECT_TRUE(in_goal_area(Side::Left, Vector2d(-47.0, 9.16)));
  EXPECT_FALSE(in_goal_area(Side::Left, Vector2d(-46.9, 0.0)));
  EXPECT_FALSE(in_goal_area(Side::Left, Vector2d(-50.0, 9.2)));
  EXPECT_TRUE(in_goal_area(Side::Right, Vector2d(50.0, -9.0)));
  EXPECT_FALSE(in_goal_area(Side::Right, Vector2d(-50.0, 0.0)));
}

TEST(FieldTest, InGoalFollowsRcssserversBallCheck) {
  // The goal rectangle starts ball_size behind the line and spans
  // |y| ≤ (14.02 + 0.06)/2 = 7.04.
  constexpr double kBallSize = 0.085;
  EXPECT_TRUE(in_goal(Side::Right, Vector2d(52.6, 0.0), kGoalWidth, kBallSize));
  EXPECT_FALSE(in_goal(Side::Right, Vector2d(52.55, 0.0), kGoalWidth, kBallSize));
  EXPECT_TRUE(in_goal(Side::Right, Vector2d(55.0, 7.04), kGoalWidth, kBallSize));
  EXPECT_FALSE(in_goal(Side::Right, Vector2d(55.0, 7.05), kGoalWidth, kBallSize));
  EXPECT_FALSE(in_goal(Side::Right, Vector2d(55.1, 0.0), kGoalWidth, kBallSize));
  EXPECT_TRUE(in_goal(Side::Left, Vector2d(-53.0, -3.0), kGoalWidth, kBallSize));
  EXPECT_FALSE(in_goal(Side::Left, Vector2d(53.0, -3.0), kGoalWidth, kBallSize));
  EXPECT_TRUE(in_goal(Side::Left, Vector2d(-53.0, 7.5), 15.0, kBallSize));
}

TEST(FieldTest, SideFrameMirrorsForTheRightTeam) {
  EXPECT_EQ(side_frame(Side::Left, Vector2d(-10.0, 5.0)), Vector2d(-10.0, 5.0));
  EXPECT_EQ(side_frame(Side::Right, Vector2d(-10.0, 5.0)), Vector2d(10.0, -5.0));
  EXPECT_EQ(side_frame(Side::Right, side_frame(Side::Right, Vector2d(3.0, -4.0))),
            Vector2d(3.0, -4.0));
}

TEST(FieldTest, GoalCentresAndCornerKickSpots) {
  EXPECT_EQ(goal_center(Side::Left), Vector2d(-52.5, 0.0));
  EXPECT_EQ(goal_center(Side::Right), Vector2d(52.5, 0.0));
  EXPECT_EQ(corner_kick_spot(Vector2d(53.0, -35.0)), Vector2d(51.5, -33.0));
  EXPECT_EQ(corner_kick_spot(Vector2d(-40.0, 20.0)), Vector2d(-51.5, 33.0));
  EXPECT_EQ(corner_kick_spot(Vector2d(-40.0, 20.0), 2.0), Vector2d(-50.5, 32.0));
  EXPECT_EQ(corner_kick_spot(Vector2d(53.0, 0.0)), Vector2d(51.5, -33.0));
}

}  // namespace
}  // namespace hamr::rcss::geometry
