#include "sim/log/show.hpp"

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "tests/sim/sensors/test_world.hpp"

namespace hamr::sim::log {
namespace {

using sensors::testing::join;
using sensors::testing::make_test_world;

// The real v5 monitor frame of §9.2 (ball and first player), rebuilt.
world::World example_world() {
  world::World w = make_test_world();
  w.time = 13;
  w.play_mode = rcss::PlayMode::PlayOn;
  w.ball.pos = {17.29651, -0.617649};
  w.ball.vel = {1.287704, -0.04181};
  world::Player& p = join(w, rcss::Side::Left, 1, {-1.0, 0.0});
  p.counts.kick = 1;
  p.counts.move = 1;
  return w;
}

TEST(ShowTest, MatchesTheCapturedV5Frame) {
  const world::World w = example_world();
  std::string out;
  render_show(out, w, 5);
  EXPECT_EQ(out.substr(0, out.find(" ((l 2)")),
            "(show 13 (pm 3) (tm TeamA TeamB 0 0) ((b) 17.2965 -0.6176 1.2877 -0.0418) "
            "((l 1) 0 0x1 -1 0 0 0 0 0 (v h 120) (fp 0 0) (s 8000 1 1 130600) "
            "(c 1 0 0 0 1 0 0 0 0 0 0 0))");
  // Unconnected slots are present with state 0 at their waiting positions.
  EXPECT_NE(out.find(" ((l 2) 0 0 -6 -37 0 0 0 0 (v h 90) (fp 0 0) (s 8000 1 1 130600) "
                     "(c 0 0 0 0 0 0 0 0 0 0 0 0))"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find(" ((r 11) 0 0 33 -37 "), std::string::npos) << out;
  EXPECT_EQ(out.back(), ')');
}

TEST(ShowTest, OlderMonitorVersionsDropFocusCapacityAndACount) {
  const world::World w = example_world();
  std::string v4;
  render_show(v4, w, 4);
  EXPECT_NE(v4.find("((l 1) 0 0x1 -1 0 0 0 0 0 (v h 120) (s 8000 1 1 130600) (c 1 0 0 0 1 0 0 0 0 0 0))"),
            std::string::npos)
      << v4;
  std::string v3;
  render_show(v3, w, 3);
  EXPECT_NE(v3.find("((l 1) 0 0x1 -1 0 0 0 0 0 (v h 120) (s 8000 1 1) (c 1 0 0 0 1 0 0 0 0 0 0))"),
            std::string::npos)
      << v3;
}

TEST(ShowTest, StateBitsArmFocusAndPenalties) {
  world::World w = make_test_world();
  w.teams[0].penalty_scored = 2;
  w.teams[0].penalty_missed = 1;
  w.teams[1].name.clear();
  world::Player& g = join(w, rcss::Side::Left, 1, {1.0, 2.0}, 45.0);
  g.goalie = true;
  g.state = world::state_bits::kCatch | world::state_bits::kYellowCard;
  g.neck = rcss::geometry::deg_to_rad(-12.3456);
  g.arm_target = Eigen::Vector2d(10.123456, -3.0);
  g.attention_side = rcss::Side::Right;
  g.attention_unum = 9;
  g.view_quality = world::ViewQuality::Low;
  g.synch_see = false;
  std::string out;
  render_show(out, w, 5);
  EXPECT_NE(out.find("(tm TeamA null 0 0 2 1 0 0)"), std::string::npos) << out;
  EXPECT_NE(out.find("((l 1) 0 0x40019 1 2 0 0 45 -12.346 10.1235 -3 (v l 90) (fp 0 0) "
                     "(s 8000 1 1 130600) (f r 9) (c "),
            std::string::npos)
      << out;
}

TEST(ShowTest, LogLinesForModeTeamAndMessages) {
  world::World w = make_test_world();
  w.time = 1;
  w.play_mode = rcss::PlayMode::KickOffL;
  std::string out;
  render_playmode(out, w);
  out += '|';
  render_team(out, w);
  out += '|';
  render_msg(out, 1, 2, "(change_player_type l 1 3)");
  out += '|';
  render_show_body(out, w, 5);
  EXPECT_EQ(out.substr(0, out.find("((l 1)")),
            "(playmode 1 kick_off_l)|(team 1 TeamA TeamB 0 0)|"
            "(msg 1 2 \"(change_player_type l 1 3)\")|(show 1 ((b) 0 0 0 0) ");
}

}  // namespace
}  // namespace hamr::sim::log
