#include "rcss/sensors/fullstate.hpp"

#include <gtest/gtest.h>

#include "rcss/sexpr/document.hpp"
#include "rcss/sexpr/reader.hpp"

namespace hamr::rcss::sensors {
namespace {

tl::expected<Fullstate, SensorError> fullstate(std::string_view text) {
  sexpr::Document document;
  auto value = document.read_one(text);
  EXPECT_TRUE(value) << text;
  return parse_fullstate(*value);
}

Fullstate::Player player(Side side, int unum, double x, double y) {
  Fullstate::Player p;
  p.side = side;
  p.unum = unum;
  p.x = x;
  p.y = y;
  return p;
}

TEST(FullstateTest, ReadsTheRealV19Example) {
  auto parsed = fullstate(
      "(fullstate 0 (pmode before_kick_off) (vmode high normal) (count 0 0 0 0 0 0 0 0 0) "
      "(arm (movable 0) (expires 15) (target 5 30) (count 1)) (score 0 0) ((b) 0 0 0 0) "
      "((p l 1 g 0) -3 -37 0 0 0 0 5 0.523599 (focus_point 0 0) (stamina 8000 1 1 130600)) "
      "((p l 2 0) -6 -37 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600)))");
  ASSERT_TRUE(parsed) << parsed.error().message;
  Fullstate expected;
  expected.time = 0;
  expected.play_mode_name = "before_kick_off";
  expected.play_mode = PlayMode::BeforeKickOff;
  expected.counts = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  expected.arm = Fullstate::Arm{0, 15, 5, 30, 1};
  expected.score_our = 0;
  expected.score_opp = 0;
  auto goalie = player(Side::Left, 1, -3, -37);
  goalie.goalie = true;
  goalie.type = 0;
  goalie.arm_distance = 5;
  goalie.arm_direction = 0.523599;
  goalie.focus_distance = 0;
  goalie.focus_direction = 0;
  goalie.stamina = 8000;
  goalie.effort = 1;
  goalie.recovery = 1;
  goalie.stamina_capacity = 130600;
  auto second = player(Side::Left, 2, -6, -37);
  second.type = 0;
  second.focus_distance = 0;
  second.focus_direction = 0;
  second.stamina = 8000;
  second.effort = 1;
  second.recovery = 1;
  second.stamina_capacity = 130600;
  expected.players = {goalie, second};
  EXPECT_EQ(*parsed, expected);
}

TEST(FullstateTest, ReadsStateFlagsAndTheGoalieCatchMode) {
  auto parsed = fullstate(
      "(fullstate 300 (pmode goalie_catch_ball_r) (vmode low wide) (score 1 2) "
      "((b) 1.5 -2.25 0.1 0) ((p r 3 5) 10 5 0.1 0.2 180 -30 (stamina 3900 0.95 1 120000) t y) "
      "((p r 4 2) 0 0 0 0 0 0 (stamina 1 1 1 1) k) ((p l 5 1) 0 0 0 0 0 0 (stamina 1 1 1 1) f r))");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(parsed->play_mode_name, "goalie_catch_ball_r");
  EXPECT_EQ(parsed->play_mode, std::nullopt);
  EXPECT_EQ(parsed->view_quality, commands::ViewQuality::Low);
  EXPECT_EQ(parsed->view_width, commands::ViewWidth::Wide);
  EXPECT_EQ(parsed->score_opp, 2);
  EXPECT_EQ(parsed->ball, (Fullstate::Ball{1.5, -2.25, 0.1, 0}));
  ASSERT_EQ(parsed->players.size(), 3u);
  EXPECT_TRUE(parsed->players[0].tackling);
  EXPECT_EQ(parsed->players[0].card, commands::Card::Yellow);
  EXPECT_EQ(parsed->players[0].type, 5);
  EXPECT_EQ(parsed->players[0].neck, -30);
  EXPECT_TRUE(parsed->players[1].kicking);
  EXPECT_TRUE(parsed->players[2].foul_charged);
  EXPECT_EQ(parsed->players[2].card, commands::Card::Red);
}

TEST(FullstateTest, ReadsTheVersion5Form) {
  auto parsed = fullstate(
      "(fullstate 10 (pmode play_on) (vmode high normal) (score 1 0) (ball 1 2 0.5 0) "
      "(l_1 -50 0 0 0 0 0 4000 1 1) (r_11 10 5 0.1 0.2 180 -30 3900 0.95 1))");
  ASSERT_TRUE(parsed) << parsed.error().message;
  ASSERT_EQ(parsed->players.size(), 2u);
  auto right = player(Side::Right, 11, 10, 5);
  right.vx = 0.1;
  right.vy = 0.2;
  right.body = 180;
  right.neck = -30;
  right.stamina = 3900;
  right.effort = 0.95;
  right.recovery = 1;
  EXPECT_EQ(parsed->players[1], right);
  EXPECT_EQ(parsed->ball, (Fullstate::Ball{1, 2, 0.5, 0}));
  EXPECT_TRUE(parsed->counts.empty());
}

TEST(FullstateTest, RefusesMalformedStates) {
  for (const char* text : {
           "(fullstate)",
           "(fullstate 0 (pmode play_on))",
           "(fullstate 0 ((b) 0 0 0))",
           "(fullstate 0 ((b) 0 0 0 0) ((p x 1 0) 0 0 0 0 0 0 (stamina 1 1 1 1)))",
           "(fullstate 0 ((b) 0 0 0 0) ((p l 1 0) 0 0 0 0 0 (stamina 1 1 1 1)))",
           "(fullstate 0 ((b) 0 0 0 0) ((p l 1 0) 0 0 0 0 0 0 0 (stamina 1 1 1 1)))",
           "(fullstate 0 ((b) 0 0 0 0) ((p l 1 0) 0 0 0 0 0 0 (stamina 1 1 1 1) z))",
           "(fullstate 0 ((b) 0 0 0 0) (l_12 0 0 0 0 0 0 1 1 1))",
           "(fullstate 0 ((b) 0 0 0 0) (count 1 x))",
           "(fullstate 0 ((b) 0 0 0 0) (vmode high))",
           "(fullstate 0 ((b) 0 0 0 0) (arm (movable 0)))",
           "(fullstate 0 ((b) 0 0 0 0) what)",
       }) {
    sexpr::Document document;
    auto value = document.read_one(text);
    ASSERT_TRUE(value) << text;
    EXPECT_FALSE(parse_fullstate(*value)) << text;
  }
}

}  // namespace
}  // namespace hamr::rcss::sensors
