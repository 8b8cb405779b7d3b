#include "rcss/geometry/angles.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace hamr::rcss::geometry {
namespace {

TEST(AnglesTest, ConvertsLikeRcssserver) {
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), kPi);
  EXPECT_DOUBLE_EQ(rad_to_deg(kPi / 2.0), 90.0);
  // (turn_neck 30) reports (head_angle 29): 30° through radians and back
  // lands just below 30, and head_angle truncates.
  EXPECT_LT(rad_to_deg(deg_to_rad(30.0)), 30.0);
  EXPECT_EQ(static_cast<int>(rad_to_deg(deg_to_rad(30.0))), 29);
}

TEST(AnglesTest, NormalizesRadians) {
  EXPECT_DOUBLE_EQ(normalize_rad(0.5), 0.5);
  EXPECT_DOUBLE_EQ(normalize_rad(kPi + 0.5), -kPi + 0.5);
  EXPECT_DOUBLE_EQ(normalize_rad(-kPi - 0.5), kPi - 0.5);
  EXPECT_NEAR(normalize_rad(5.0 * kPi + 0.25), -kPi + 0.25, 1e-12);
  EXPECT_DOUBLE_EQ(normalize_rad(kPi), kPi);
  EXPECT_DOUBLE_EQ(normalize_rad(-kPi), -kPi);
}

TEST(AnglesTest, NormalizesDegrees) {
  EXPECT_DOUBLE_EQ(normalize_deg(190.0), -170.0);
  EXPECT_DOUBLE_EQ(normalize_deg(-190.0), 170.0);
  EXPECT_DOUBLE_EQ(normalize_deg(180.0), 180.0);
  EXPECT_DOUBLE_EQ(normalize_deg(-180.0), -180.0);
  EXPECT_DOUBLE_EQ(normalize_deg(725.0), 5.0);
  EXPECT_DOUBLE_EQ(normalize_deg(-540.0), -180.0);
}

TEST(AnglesTest, PolarAndAngleOfAreInverse) {
  const Eigen::Vector2d v = polar(2.0, deg_to_rad(90.0));
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(v.y(), 2.0);
  EXPECT_DOUBLE_EQ(angle_of(Eigen::Vector2d(-1.0, 0.0)), kPi);
  EXPECT_DOUBLE_EQ(angle_of(Eigen::Vector2d(1.0, -1.0)), -kPi / 4.0);
  EXPECT_DOUBLE_EQ(angle_of(Eigen::Vector2d::Zero()), 0.0);
  const double angle = deg_to_rad(-123.0);
  EXPECT_NEAR(angle_of(polar(7.5, angle)), angle, 1e-12);
  EXPECT_NEAR(polar(7.5, angle).norm(), 7.5, 1e-12);
}

}  // namespace
}  // namespace hamr::rcss::geometry
