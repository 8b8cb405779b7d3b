#include "sim/sensors/coach_visual.hpp"

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "tests/sim/sensors/test_world.hpp"

namespace hamr::sim::sensors {
namespace {

using rcss::geometry::deg_to_rad;
using rcss::geometry::polar;
using testing::join;
using testing::make_test_world;

world::World example_world() {
  world::World w = make_test_world();
  w.time = 10;
  w.ball.pos = {-3.00568, 0.0880932};
  w.ball.vel = {0.648677, -0.00871911};
  world::Player& p = join(w, rcss::Side::Left, 1, {-9.12796, -0.00430022});
  p.vel = {0.106009, -0.000906607};
  p.neck = deg_to_rad(30.0);
  p.arm_target = p.pos + polar(20.0, deg_to_rad(54.2));
  return w;
}

// The real see_global example of §8.1.
TEST(CoachVisualTest, MatchesTheCapturedSeeGlobalExample) {
  const world::World w = example_world();
  std::string out;
  render_see_global(out, w, 19, std::nullopt);
  EXPECT_EQ(out,
            "(see_global 10 ((g r) 52.5 0) ((g l) -52.5 0) ((b) -3.00568 0.0880932 0.648677 "
            "-0.00871911) ((p \"TeamA\" 1) -9.12796 -0.00430022 0.106009 -0.000906607 0 30 54))");
}

TEST(CoachVisualTest, LookAnswersWithoutPointingBeforeV13) {
  const world::World w = example_world();
  std::string out;
  render_look(out, w, 12, std::nullopt);
  EXPECT_EQ(out,
            "(ok look 10 ((g r) 52.5 0) ((g l) -52.5 0) ((b) -3.00568 0.0880932 0.648677 "
            "-0.00871911) ((p \"TeamA\" 1) -9.12796 -0.00430022 0.106009 -0.000906607 0 30))");
  out.clear();
  render_look(out, w, 19, std::nullopt);
  EXPECT_NE(out.find("-0.000906607 0 30 54))"), std::string::npos) << out;
}

TEST(CoachVisualTest, FlagsAndFixedNamesForTheOnlineCoach) {
  world::World w = make_test_world();
  w.params.fixed_teamname_r = "Opp";
  world::Player& a = join(w, rcss::Side::Left, 3, {1.0, 1.0});
  a.goalie = true;
  a.kicked_last_cycle = true;
  a.card = world::Card::Yellow;
  world::Player& b = join(w, rcss::Side::Right, 5, {2.0, 2.0}, 90.0);
  b.foul_charged_cycles = 3;
  std::string out;
  render_see_global(out, w, 19, rcss::Side::Left);
  EXPECT_NE(out.find(" ((p \"TeamA\" 3 goalie) 1 1 0 0 0 0 k y)"), std::string::npos) << out;
  EXPECT_NE(out.find(" ((p \"Opp\" 5) 2 2 0 0 90 0 f))"), std::string::npos) << out;
  out.clear();
  render_see_global(out, w, 19, std::nullopt);  // the trainer sees real names
  EXPECT_NE(out.find(" ((p \"TeamB\" 5) 2 2 0 0 90 0 f))"), std::string::npos) << out;
  out.clear();
  render_see_global(out, w, 3, std::nullopt);  // v1 layout for old trainers
  EXPECT_EQ(out,
            "(see 0 ((goal r) 52.5 0) ((goal l) -52.5 0) ((ball) 0 0 0 0) "
            "((player TeamA 3) 1 1 0 0 0 0) ((player TeamB 5) 2 2 90 0 0 0))");
}

}  // namespace
}  // namespace hamr::sim::sensors
