#include "agent/world/localizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <variant>

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"
#include "rcss/sensors/server_message.hpp"
#include "tests/agent/world/sim_messages.hpp"
#include "tests/sim/sensors/test_world.hpp"

namespace hamr::agent::world {
namespace {

using rcss::geometry::deg_to_rad;
using rcss::geometry::normalize_deg;
using rcss::geometry::rad_to_deg;
using rcss::sensors::See;

struct Pose {
  double x;
  double y;
  double body_deg;
  double neck_deg;
};

// Poses all over the pitch, looking every way, with the neck turned.
constexpr std::array<Pose, 13> kPoses{{
    // Where a player stands when it connects: outside the top touch line.
    {-6.0, -37.0, 90.0, 0.0},
    {-33.0, -37.0, 0.0, 45.0},
    // Behind the right goal line, looking back in.
    {54.0, 10.0, 170.0, 0.0},
    {-10.0, 0.0, 0.0, 0.0},
    {0.0, 0.0, 90.0, 0.0},
    {25.3, -17.8, 135.0, -45.0},
    {-48.0, 30.0, -30.0, 60.0},
    {40.0, 12.5, 180.0, 0.0},
    {-5.5, -31.0, -100.0, 90.0},
    {51.0, -33.0, -135.0, -20.0},
    {-30.2, 8.7, 45.0, -90.0},
    {12.0, 20.0, -160.0, 30.0},
    {-51.0, 0.5, 10.0, -10.0},
}};

See see_at(rcss::Side side, const Pose& pose, unsigned seed) {
  sim::world::World w = sim::sensors::testing::make_test_world(seed);
  sim::world::Player& self =
      sim::sensors::testing::join(w, side, 1, {pose.x, pose.y}, pose.body_deg);
  self.neck = deg_to_rad(pose.neck_deg);
  return std::get<See>(testing::see_of(w, self));
}

double angle_error_deg(double a_rad, double b_deg) {
  return std::fabs(normalize_deg(rad_to_deg(a_rad) - b_deg));
}

TEST(LocalizerTest, FixesLeftSidePosesFromSimulatorSeeWithinQuantisation) {
  const rcss::params::ServerParams params;
  for (const Pose& pose : kPoses) {
    const See see = see_at(rcss::Side::Left, pose, 7);
    const auto fix = Localizer::locate(see, rcss::Side::Left, params, std::nullopt);
    ASSERT_TRUE(fix.has_value()) << pose.x << "," << pose.y;
    EXPECT_LE((fix->position - Eigen::Vector2d(pose.x, pose.y)).norm(), 0.5)
        << pose.x << "," << pose.y << " got " << fix->position.transpose();
    EXPECT_LE(angle_error_deg(fix->head, pose.body_deg + pose.neck_deg), 2.0)
        << pose.x << "," << pose.y;
    EXPECT_GE(fix->landmarks, 3);
  }
}

TEST(LocalizerTest, FixesRightSidePosesInTheTeamFrame) {
  const rcss::params::ServerParams params;
  for (const Pose& pose : kPoses) {
    const See see = see_at(rcss::Side::Right, pose, 11);
    const auto fix = Localizer::locate(see, rcss::Side::Right, params, std::nullopt);
    ASSERT_TRUE(fix.has_value()) << pose.x << "," << pose.y;
    // The team frame negates both coordinates and turns angles by 180°.
    EXPECT_LE((fix->position - Eigen::Vector2d(-pose.x, -pose.y)).norm(), 0.5)
        << pose.x << "," << pose.y << " got " << fix->position.transpose();
    EXPECT_LE(angle_error_deg(fix->head, pose.body_deg + pose.neck_deg + 180.0), 2.0)
        << pose.x << "," << pose.y;
  }
}

TEST(LocalizerTest, LeastSquaresBeatsTheNearestFlagAlone) {
  // The fit over all flags is more accurate than placing ourselves from the
  // single nearest flag: averaged over the poses, well under 0.2 m.
  const rcss::params::ServerParams params;
  double total = 0.0;
  for (const Pose& pose : kPoses) {
    const See see = see_at(rcss::Side::Left, pose, 3);
    const auto fix = Localizer::locate(see, rcss::Side::Left, params, std::nullopt);
    ASSERT_TRUE(fix.has_value());
    total += (fix->position - Eigen::Vector2d(pose.x, pose.y)).norm();
  }
  EXPECT_LT(total / static_cast<double>(kPoses.size()), 0.2);
}

TEST(LocalizerTest, FixesPosesUnderTheGaussianSeeModel) {
  const rcss::params::ServerParams params;
  for (const Pose& pose : kPoses) {
    sim::world::World w = sim::sensors::testing::make_test_world(13);
    sim::world::Player& self =
        sim::sensors::testing::join(w, rcss::Side::Left, 1, {pose.x, pose.y}, pose.body_deg);
    self.neck = deg_to_rad(pose.neck_deg);
    self.gaussian_see = true;
    const See see = std::get<See>(testing::see_of(w, self));
    const auto fix = Localizer::locate(see, rcss::Side::Left, params, std::nullopt);
    ASSERT_TRUE(fix.has_value()) << pose.x << "," << pose.y;
    EXPECT_LE((fix->position - Eigen::Vector2d(pose.x, pose.y)).norm(), 0.5)
        << pose.x << "," << pose.y << " got " << fix->position.transpose();
    EXPECT_LE(angle_error_deg(fix->head, pose.body_deg + pose.neck_deg), 2.0);
  }
}

TEST(LocalizerTest, ErrorBoundsOverRandomPosesBothSides) {
  // 400 poses drawn with a fixed seed over the pitch, any body and neck
  // angle, either side, no prior: every fix within 0.3 m and 1° (the issue
  // asks for 0.5 m and 2°), about 0.05 m and 0.07° on average.
  const rcss::params::ServerParams params;
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> x(-52.0, 52.0);
  std::uniform_real_distribution<double> y(-33.5, 33.5);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  std::uniform_real_distribution<double> neck(-90.0, 90.0);
  double position_sum = 0.0;
  double head_sum = 0.0;
  double position_max = 0.0;
  double head_max = 0.0;
  constexpr int kCount = 400;
  for (int i = 0; i < kCount; ++i) {
    const rcss::Side side = i % 2 == 0 ? rcss::Side::Left : rcss::Side::Right;
    const Pose pose{x(rng), y(rng), angle(rng), neck(rng)};
    const See see = see_at(side, pose, static_cast<unsigned>(i));
    const auto fix = Localizer::locate(see, side, params, std::nullopt);
    ASSERT_TRUE(fix.has_value()) << pose.x << "," << pose.y << " " << pose.body_deg;
    const Eigen::Vector2d truth = rcss::geometry::side_frame(side, {pose.x, pose.y});
    const double head = pose.body_deg + pose.neck_deg + (side == rcss::Side::Left ? 0.0 : 180.0);
    const double position_error = (fix->position - truth).norm();
    const double head_error = angle_error_deg(fix->head, head);
    position_sum += position_error;
    head_sum += head_error;
    position_max = std::max(position_max, position_error);
    head_max = std::max(head_max, head_error);
  }
  EXPECT_LE(position_max, 0.3);
  EXPECT_LE(head_max, 1.0);
  EXPECT_LE(position_sum / kCount, 0.1);
  EXPECT_LE(head_sum / kCount, 0.2);
  std::printf("localisation: mean %.3f m / %.3f deg, max %.3f m / %.3f deg\n",
              position_sum / kCount, head_sum / kCount, position_max, head_max);
}

TEST(LocalizerTest, ReadsTheSpecExampleSee) {
  // §3.1: the observer stands at (−10, 0) facing 0.
  const auto message = testing::parse(
      "(see 0 ((f c) 10 0 0 0) ((f r t) 70.8 -29) ((f r b) 70.8 29) ((f g r b) 62.8 6) "
      "((g r) 62.8 0) ((f g r t) 62.8 -6) ((f p r b) 50.4 24) ((f p r c) 46.1 0) "
      "((f r b 30) 73.7 24) ((b) 1 0 0 0) ((p \"TeamA\" 2) 11 27 0 0 90 90) "
      "((p \"TeamB\" 1 goalie) 14.9 0 0 0 180 180) ((l r) 62.8 90))");
  const auto fix = Localizer::locate(std::get<See>(message), rcss::Side::Left,
                                     rcss::params::ServerParams{}, std::nullopt);
  ASSERT_TRUE(fix.has_value());
  EXPECT_NEAR(fix->position.x(), -10.0, 0.3);
  EXPECT_NEAR(fix->position.y(), 0.0, 0.3);
  EXPECT_NEAR(rad_to_deg(fix->head), 0.0, 1.0);
  EXPECT_EQ(fix->landmarks, 10);
}

TEST(LocalizerTest, OneFlagAndALineSufficeWithoutPrior) {
  // Facing the right goal line from (40, 0): (g r) at 12.5 m, line r at 90°.
  const auto message = testing::parse("(see 5 ((g r) 12.5 0) ((l r) 12.5 90))");
  const auto fix = Localizer::locate(std::get<See>(message), rcss::Side::Left,
                                     rcss::params::ServerParams{}, std::nullopt);
  ASSERT_TRUE(fix.has_value());
  EXPECT_NEAR(fix->position.x(), 40.0, 0.1);
  EXPECT_NEAR(fix->position.y(), 0.0, 0.2);
  EXPECT_NEAR(rad_to_deg(fix->head), 0.0, 0.6);
}

TEST(LocalizerTest, ReadsTheLongNamesOfOldProtocolVersions) {
  const auto message =
      testing::parse("(see 0 ((flag c) 10 0) ((goal r) 62.5 0) ((line r) 62.5 90))");
  const auto fix = Localizer::locate(std::get<See>(message), rcss::Side::Left,
                                     rcss::params::ServerParams{}, std::nullopt);
  ASSERT_TRUE(fix.has_value());
  EXPECT_NEAR(fix->position.x(), -10.0, 0.1);
  EXPECT_NEAR(fix->position.y(), 0.0, 0.1);
  EXPECT_EQ(fix->landmarks, 3);
}

TEST(LocalizerTest, UsesThePriorHeadWhenOnlyOneFlagIsSeen) {
  const auto message = testing::parse("(see 5 ((f c) 10 0))");
  const See& see = std::get<See>(message);
  EXPECT_FALSE(Localizer::locate(see, rcss::Side::Left, {}, std::nullopt).has_value());
  const Localizer::Prior prior{{-9.0, 1.0}, deg_to_rad(0.0), 2.0, 0.05};
  const auto fix = Localizer::locate(see, rcss::Side::Left, {}, prior);
  ASSERT_TRUE(fix.has_value());
  EXPECT_NEAR(fix->position.x(), -10.0, 0.2);
  EXPECT_NEAR(fix->position.y(), 0.0, 0.3);
}

TEST(LocalizerTest, DirectionsAloneFixTheLowQualityViewWithAPrior) {
  sim::world::World w = sim::sensors::testing::make_test_world(5);
  sim::world::Player& self =
      sim::sensors::testing::join(w, rcss::Side::Left, 1, {-20.0, 10.0}, 20.0, 12);
  self.synch_see = false;
  self.view_quality = sim::world::ViewQuality::Low;
  self.view_width = sim::world::ViewWidth::Wide;
  const See see = std::get<See>(testing::see_of(w, self));
  ASSERT_FALSE(see.objects.empty());
  EXPECT_FALSE(see.objects.front().distance.has_value());
  const Localizer::Prior prior{{-18.0, 11.5}, deg_to_rad(25.0), 3.0, 0.2};
  const auto fix = Localizer::locate(see, rcss::Side::Left, {}, prior);
  ASSERT_TRUE(fix.has_value());
  EXPECT_LE((fix->position - Eigen::Vector2d(-20.0, 10.0)).norm(), 0.5);
  EXPECT_LE(angle_error_deg(fix->head, 20.0), 2.0);
}

TEST(LocalizerTest, NothingToGoOnGivesNoFix) {
  const rcss::params::ServerParams params;
  const Localizer::Prior prior;
  for (const char* text : {"(see 3)", "(see 3 ((b) 2 10) ((p \"X\" 4) 5 5))",
                           "(see 3 ((l t) 20 -45))", "(see 3 ((F) 2 100) ((G) 1 -120))",
                           "(see 3 ((f x y z) 5 5))"}) {
    const See see = std::get<See>(testing::parse(text));
    EXPECT_FALSE(Localizer::locate(see, rcss::Side::Left, params, prior).has_value()) << text;
  }
  // Absurd distances do not yield a pose off the pitch.
  const See far = std::get<See>(testing::parse("(see 3 ((f c) 900 0) ((f r t) 900 -29))"));
  EXPECT_FALSE(Localizer::locate(far, rcss::Side::Left, params, std::nullopt).has_value());
}

}  // namespace
}  // namespace hamr::agent::world
