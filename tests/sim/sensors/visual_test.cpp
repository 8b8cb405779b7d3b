#include "sim/sensors/visual.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "tests/sim/sensors/test_world.hpp"

namespace hamr::sim::sensors {
namespace {

using rcss::geometry::deg_to_rad;
using rcss::geometry::polar;
using testing::join;
using testing::make_test_world;

std::string see(world::World& w, const world::Player& p) {
  std::string out;
  render_see(out, w, p, w.rng);
  return out;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The real v19 example of §3.1: observer at (−10, 0) facing 0, ball 1 m
// ahead, teammate 2 at 11 m / 27°, the opponent goalie 15 m ahead.
TEST(VisualTest, MatchesTheCapturedV19Example) {
  world::World w = make_test_world();
  world::Player& self = join(w, rcss::Side::Left, 1, {-10.0, 0.0});
  w.ball.pos = {-9.0, 0.0};
  join(w, rcss::Side::Left, 2, self.pos + polar(11.0, deg_to_rad(27.0)), 90.0);
  world::Player& goalie = join(w, rcss::Side::Right, 1, {5.0, 0.0}, 180.0);
  goalie.goalie = true;

  const std::string text = see(w, self);
  EXPECT_TRUE(starts_with(text,
                          "(see 0 ((f c) 10 0 0 0) ((f r t) 70.8 -29) ((f r b) 70.8 29) "
                          "((f g r b) 62.8 6) ((g r) 62.8 0) ((f g r t) 62.8 -6) "
                          "((f p r b) 50.4 24) ((f p r c) 46.1 0)"))
      << text;
  EXPECT_TRUE(ends_with(text,
                        "((f r b 30) 73.7 24) ((b) 1 0 0 0) ((p \"TeamA\" 2) 11 27 0 0 90 90) "
                        "((p \"TeamB\" 1 goalie) 14.9 0 0 0 180 180) ((l r) 62.8 90))"))
      << text;
}

TEST(VisualTest, QuantisesDistancesOnALogScale) {
  EXPECT_DOUBLE_EQ(quantize_log(15.0, 0.1), std::exp(2.7));
  EXPECT_NEAR(observed_distance(15.0, 15.0, 0.1), 14.9, 1e-9);
  EXPECT_NEAR(observed_distance(71.1547, 71.1547, 0.01), 70.8, 1e-9);
  EXPECT_EQ(observed_distance(0.0, 0.0, 0.1), 0.0);
  // A focus point elsewhere averages the two quantisation errors:
  // 15 − ((4 − e^1.4) + (15 − e^2.7))/2 = 14.967… → 15.
  const double expected = 15.0 - ((4.0 - std::exp(1.4)) + (15.0 - std::exp(2.7))) / 2.0;
  EXPECT_NEAR(expected, 14.967, 1e-3);
  EXPECT_NEAR(observed_distance(15.0, 4.0, 0.1), 15.0, 1e-9);
  // e^(round(ln 2.3 / 0.1)·0.1) = e^0.8 = 2.2255 → 2.2.
  EXPECT_NEAR(observed_distance(2.3, 2.3, 0.1), 2.2, 1e-9);
}

TEST(VisualTest, ReportsRelativeVelocityOfTheBall) {
  world::World w = make_test_world();
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  w.ball.pos = {10.0, 0.0};
  w.ball.vel = {-1.0, 0.5};
  const std::string text = see(w, self);
  // DISTCHG = 10 · round₀.₀₂(−1/10) = −1; DIRCHG = round₀.₁(deg(0.5/10)) = 2.9.
  EXPECT_NE(text.find(" ((b) 10 0 -1 2.9)"), std::string::npos) << text;
}

TEST(VisualTest, DropsBallVelocityWithTheDistanceProbability) {
  int with_velocity = 0;
  constexpr int kTrials = 2000;
  world::World w = make_test_world(7);
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  w.ball.pos = {30.0, 0.0};  // noisy 30 → p = (30 − 20)/(40 − 20) = ½
  for (int i = 0; i < kTrials; ++i) {
    const std::string text = see(w, self);
    if (text.find(" ((b) 30 0 0 0)") != std::string::npos) {
      ++with_velocity;
    } else {
      ASSERT_NE(text.find(" ((b) 30 0)"), std::string::npos) << text;
    }
  }
  EXPECT_GT(with_velocity, kTrials * 45 / 100);
  EXPECT_LT(with_velocity, kTrials * 55 / 100);

  w.ball.pos = {45.0, 0.0};  // p ≥ 1: never
  EXPECT_NE(see(w, self).find(" ((b) 44.7 0)"), std::string::npos);
  w.ball.pos = {15.0, 0.0};  // p ≤ 0: always
  EXPECT_NE(see(w, self).find(" ((b) 14.9 0 0 0)"), std::string::npos);
}

TEST(VisualTest, OldVersionsLoseTeamNamesBeyondFortyMetres) {
  world::World w = make_test_world(3);
  world::Player& self = join(w, rcss::Side::Left, 1, {-30.0, 0.0}, 0.0, 17);
  join(w, rcss::Side::Right, 4, {25.0, 0.0});  // 55 m: p(no team) = ¾
  int anonymous = 0;
  for (int i = 0; i < 400; ++i) {
    const std::string text = see(w, self);
    if (text.find(" ((p) 54.6 0)") != std::string::npos) {
      ++anonymous;
    } else {
      ASSERT_NE(text.find(" ((p \"TeamB\") 54.6 0)"), std::string::npos) << text;
    }
  }
  EXPECT_GT(anonymous, 400 * 65 / 100);
  EXPECT_LT(anonymous, 400 * 85 / 100);
}

TEST(VisualTest, V18KeepsTeamNamesAcrossThePitch) {
  world::World w = make_test_world(3);
  world::Player& self = join(w, rcss::Side::Left, 1, {-30.0, 0.0});
  join(w, rcss::Side::Right, 4, {25.0, 0.0});
  for (int i = 0; i < 50; ++i) {
    EXPECT_NE(see(w, self).find(" ((p \"TeamB\") 54.6 0)"), std::string::npos);
  }
}

TEST(VisualTest, ReplacesOpponentNamesWithTheFixedTeamName) {
  world::World w = make_test_world();
  w.params.fixed_teamname_r = "Opponent";
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  join(w, rcss::Side::Right, 4, {5.0, 0.0});
  join(w, rcss::Side::Left, 3, polar(5.0, deg_to_rad(40.0)));
  const std::string text = see(w, self);
  EXPECT_NE(text.find("((p \"Opponent\" 4) 5 0 0 0 0 0)"), std::string::npos) << text;
  EXPECT_NE(text.find("((p \"TeamA\" 3) 5 40 0 0 0 0)"), std::string::npos) << text;
}

TEST(VisualTest, ReportsCloseObjectsBehindTheHead) {
  world::World w = make_test_world();
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  w.ball.pos = {-2.0, 0.0};
  join(w, rcss::Side::Right, 2, {0.0, -2.5});
  const std::string text = see(w, self);
  EXPECT_NE(text.find(" ((B) 2 180)"), std::string::npos) << text;
  EXPECT_NE(text.find(" ((P) 2.5 -90)"), std::string::npos) << text;
  EXPECT_NE(text.find(" ((f c) 0 0 0 0)"), std::string::npos) << text;
}

TEST(VisualTest, LowQualityGivesDirectionsOnly) {
  world::World w = make_test_world();
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0}, 0.0, 17);
  self.view_quality = world::ViewQuality::Low;
  w.ball.pos = {5.0, 4.0};
  const std::string text = see(w, self);
  EXPECT_TRUE(starts_with(text, "(see 0 ((f c) 0) ((f r t) -33) ((f r b) 33)")) << text;
  EXPECT_NE(text.find(" ((b) 39)"), std::string::npos) << text;
  EXPECT_TRUE(ends_with(text, " ((l r) 90))")) << text;
}

TEST(VisualTest, ViewConeDependsOnWidthAndSeeMode) {
  world::World w = make_test_world();
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  w.ball.pos = polar(10.0, deg_to_rad(50.0));
  self.view_width = world::ViewWidth::Narrow;  // synch: 60° cone
  EXPECT_EQ(see(w, self).find(" ((b)"), std::string::npos);
  self.view_width = world::ViewWidth::Normal;  // synch: 120°
  EXPECT_NE(see(w, self).find(" ((b) 10 50"), std::string::npos);
  self.synch_see = false;  // async normal: 90°
  EXPECT_EQ(see(w, self).find(" ((b)"), std::string::npos);
}

TEST(VisualTest, SeesTwoLinesFromOutsideThePitchAndOneInside) {
  world::World w = make_test_world();
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, -36.0}, 90.0);
  std::string text = see(w, self);
  EXPECT_TRUE(ends_with(text, " ((l t) 2 90) ((l b) 70.1 90))")) << text;
  self.pos = {0.0, 0.0};
  text = see(w, self);
  EXPECT_TRUE(ends_with(text, " ((l b) 34.1 90))")) << text;
  // Looking 30° off the normal: DIST = |34 / cos 30°| = 39.26 → 39.3, DIR = 30 − 90 = −60.
  self.body = deg_to_rad(60.0);
  text = see(w, self);
  EXPECT_TRUE(ends_with(text, " ((l b) 39.3 -60))")) << text;
}

TEST(VisualTest, FlagsTacklingAndKickingPlayers) {
  world::World w = make_test_world();
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  world::Player& a = join(w, rcss::Side::Left, 2, {5.0, 0.0});
  world::Player& b = join(w, rcss::Side::Right, 3, polar(5.0, deg_to_rad(-40.0)));
  a.tackle_cycles = 3;
  a.kicked_last_cycle = true;
  b.kicked_last_cycle = true;
  const std::string text = see(w, self);
  EXPECT_NE(text.find("((p \"TeamA\" 2) 5 0 0 0 0 0 t)"), std::string::npos) << text;
  EXPECT_NE(text.find("((p \"TeamB\" 3) 5 -40 0 0 0 0 k)"), std::string::npos) << text;
  self.version = 12;  // no k before v13
  EXPECT_NE(see(w, self).find("((p \"TeamB\" 3) 5 -40 0 0 0 0)"), std::string::npos);
}

TEST(VisualTest, PointingDirectionIsNoisyButCloseForNearPlayers) {
  world::World w = make_test_world(11);
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  world::Player& pointer = join(w, rcss::Side::Left, 2, {5.0, 0.0});
  pointer.arm_target = Eigen::Vector2d(5.0, 10.0);  // global 90°
  // σ at 5 m ≈ 1.25°: the printed direction stays within a few degrees of 90.
  for (int i = 0; i < 100; ++i) {
    const std::string text = see(w, self);
    const std::string prefix = "((p \"TeamA\" 2) 5 0 0 0 0 0 ";
    const std::size_t at = text.find(prefix);
    ASSERT_NE(at, std::string::npos) << text;
    const int dir = std::stoi(text.substr(at + prefix.size()));
    EXPECT_GE(dir, 84);
    EXPECT_LE(dir, 96);
  }
}

TEST(VisualTest, GaussianModelGivesUnroundedNoisyDistances) {
  world::World w = make_test_world(5);
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  self.gaussian_see = true;
  w.ball.pos = {20.0, 0.0};
  // σ = 20·0.0125 + 20·0.0125 = 0.5.
  double sum = 0.0;
  constexpr int kTrials = 500;
  for (int i = 0; i < kTrials; ++i) {
    const std::string text = see(w, self);
    const std::size_t at = text.find(" ((b) ");
    ASSERT_NE(at, std::string::npos);
    const double dist = std::stod(text.substr(at + 6));
    EXPECT_GT(dist, 17.5);
    EXPECT_LT(dist, 22.5);
    sum += dist;
  }
  EXPECT_NEAR(sum / kTrials, 20.0, 0.1);

  world::World again = make_test_world(5);
  world::Player& self2 = join(again, rcss::Side::Left, 1, {0.0, 0.0});
  self2.gaussian_see = true;
  again.ball.pos = {20.0, 0.0};
  world::World first = make_test_world(5);
  world::Player& self1 = join(first, rcss::Side::Left, 1, {0.0, 0.0});
  self1.gaussian_see = true;
  first.ball.pos = {20.0, 0.0};
  EXPECT_EQ(see(first, self1), see(again, self2));
}

TEST(VisualTest, FocusPointShiftsTheQuantisation) {
  world::World w = make_test_world();
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  w.ball.pos = {15.0, 0.0};
  self.focus_dist = 11.0;  // F = (11, 0): f = 4 → 14.967 → 15 (14.9 without focus)
  EXPECT_NE(see(w, self).find(" ((b) 15 0"), std::string::npos) << see(w, self);
  w.ball.pos = {2.3, 0.0};
  self.focus_dist = 2.3;  // f = 0: 2.3 − ((0 − 0) + (2.3 − 2.2255))/2 = 2.2627 → 2.3
  EXPECT_NE(see(w, self).find(" ((b) 2.3 0"), std::string::npos) << see(w, self);
  self.focus_dist = 0.0;
  EXPECT_NE(see(w, self).find(" ((b) 2.2 0"), std::string::npos);
}

TEST(VisualTest, VersionsBeforeSevenTruncateAndBeforeSixUseLongNames) {
  world::World w = make_test_world();
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0}, 0.0, 7);
  w.ball.pos = polar(10.0, deg_to_rad(20.7));
  EXPECT_NE(see(w, self).find(" ((b) 10 21 "), std::string::npos);
  self.version = 6;
  EXPECT_NE(see(w, self).find(" ((b) 10 20 "), std::string::npos);
  self.version = 5;
  const std::string text = see(w, self);
  EXPECT_NE(text.find(" ((ball) 10 20 "), std::string::npos) << text;
  EXPECT_NE(text.find(" ((flag r t) "), std::string::npos) << text;
  EXPECT_NE(text.find(" ((line r) 52.5 90))"), std::string::npos) << text;
}

TEST(VisualTest, OldVersionsHaveNoBodyOrHeadDirections) {
  world::World w = make_test_world();
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0}, 0.0, 4);
  join(w, rcss::Side::Left, 2, {5.0, 0.0}, 30.0).neck = deg_to_rad(10.0);
  // Before v7 degrees are truncated: 30° → 29.999… → 29.
  EXPECT_NE(see(w, self).find(" ((player TeamA 2) 5 0 0 0 29)"), std::string::npos) << see(w, self);
  self.version = 3;
  EXPECT_NE(see(w, self).find(" ((player TeamA 2) 5 0 0 0)"), std::string::npos);
  self.version = 7;
  EXPECT_NE(see(w, self).find(" ((p \"TeamA\" 2) 5 0 0 0 30 40)"), std::string::npos);
}

TEST(VisualTest, GaussianVelocityScalesWithTheNoisyDistance) {
  world::World w = make_test_world(9);
  world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  self.gaussian_see = true;
  w.ball.pos = {10.0, 0.0};
  w.ball.vel = {-1.0, 0.0};
  const std::string text = see(w, self);
  const std::size_t at = text.find(" ((b) ");
  ASSERT_NE(at, std::string::npos);
  double dist = 0.0;
  double dir = 0.0;
  double dist_chg = 0.0;
  ASSERT_EQ(std::sscanf(text.c_str() + at, " ((b) %lf %lf %lf", &dist, &dir, &dist_chg), 3) << text;
  // DISTCHG = round₀.₀₁(−1 · DIST/10).
  EXPECT_NEAR(dist_chg, std::round(-dist / 10.0 * 100.0) / 100.0, 1e-9) << text;
}

}  // namespace
}  // namespace hamr::sim::sensors
