#include "sim/sensors/fullstate.hpp"

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "tests/sim/sensors/test_world.hpp"

namespace hamr::sim::sensors {
namespace {

using rcss::geometry::deg_to_rad;
using rcss::geometry::polar;
using testing::join;
using testing::make_test_world;

// The real v19 example of §3.4 (first two players), rebuilt from its state:
// goalie l 1 at (−3, −37) pointing 5 m away at 30° relative to its head.
TEST(FullstateTest, MatchesTheCapturedV19Example) {
  world::World w = make_test_world();
  world::Player& g = join(w, rcss::Side::Left, 1, {-3.0, -37.0});
  g.goalie = true;
  g.arm_target = g.pos + polar(5.0, deg_to_rad(30.0));
  g.arm_expires_cycles = 15;
  g.counts.pointto = 1;
  join(w, rcss::Side::Left, 2, {-6.0, -37.0});
  std::string out;
  render_fullstate(out, w, g);
  EXPECT_EQ(out,
            "(fullstate 0 (pmode before_kick_off) (vmode high normal) (count 0 0 0 0 0 0 0 0 0) "
            "(arm (movable 0) (expires 15) (target 5 30) (count 1)) (score 0 0) ((b) 0 0 0 0) "
            "((p l 1 g 0) -3 -37 0 0 0 0 5 0.523599 (focus_point 0 0) (stamina 8000 1 1 130600)) "
            "((p l 2 0) -6 -37 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)))");
}

TEST(FullstateTest, ListsOwnScoreFirstAndFlags) {
  world::World w = make_test_world();
  w.time = 200;
  w.play_mode = rcss::PlayMode::PlayOn;
  w.teams[0].score = 2;
  w.teams[1].score = 1;
  world::Player& r = join(w, rcss::Side::Right, 9, {1.0, 2.0}, 180.0, 14);
  r.type = 3;
  r.foul_charged_cycles = 2;
  r.card = world::Card::Red;
  std::string out;
  render_fullstate(out, w, r);
  EXPECT_NE(out.find("(score 1 2)"), std::string::npos) << out;
  EXPECT_NE(out.find("(count 0 0 0 0 0 0 0 0)"), std::string::npos) << out;
  EXPECT_NE(out.find("((p r 9 3) 1 2 0 0 180 0 (stamina 8000 1 1 130600) f r)"), std::string::npos)
      << out;
}

TEST(FullstateTest, NamesTheFreeKickAfterACatch) {
  world::World w = make_test_world();
  world::Player& g = join(w, rcss::Side::Right, 1, {50.0, 0.0});
  w.play_mode = rcss::PlayMode::FreeKickR;
  std::string out;
  render_fullstate(out, w, g);
  EXPECT_NE(out.find("(pmode free_kick_r)"), std::string::npos) << out;
  w.ball_holder = 11;
  out.clear();
  render_fullstate(out, w, g);
  EXPECT_NE(out.find("(pmode goalie_catch_ball_r)"), std::string::npos) << out;
}

TEST(FullstateTest, OldClientsGetTheV5Form) {
  world::World w = make_test_world();
  w.time = 50;
  w.play_mode = rcss::PlayMode::PlayOn;
  w.teams[0].score = 1;
  w.teams[1].score = 2;
  w.ball.pos = {1.23456, -0.5};
  world::Player& p = join(w, rcss::Side::Left, 4, {-10.00049, 3.0}, 90.0, 7);
  p.stamina = 7999.9;
  p.effort = 0.87654;
  std::string out;
  render_fullstate(out, w, p);
  EXPECT_EQ(out,
            "(fullstate 50 (pmode play_on) (vmode high normal) (score 2 0) (ball 1.235 -0.5 0 0) "
            "(l_4 -10 3 0 0 90 0 7999 0.8765 1))");
  p.version = 4;
  out.clear();
  render_fullstate(out, w, p);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace hamr::sim::sensors
