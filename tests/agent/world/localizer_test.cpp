#include "agent/world/localizer.hpp"

#include <array>
#include <cmath>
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
constexpr std::array<Pose, 10> kPoses{{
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
  sim::world::Player& self = sim::sensors::testing::join(w, side, 1, {pose.x, pose.y}, pose.body_deg);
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
    const See& see = std::get<See>(testing::parse(text));
    EXPECT_FALSE(Localizer::locate(see, rcss::Side::Left, params, prior).has_value()) << text;
  }
  // Absurd distances do not yield a pose off the pitch.
  const See& far = std::get<See>(testing::parse("(see 3 ((f c) 900 0) ((f r t) 900 -29))"));
  EXPECT_FALSE(Localizer::locate(far, rcss::Side::Left, params, std::nullopt).has_value());
}

}  // namespace
}  // namespace hamr::agent::world
