#include "server/match/monitor_client.hpp"

#include <string>

#include <gtest/gtest.h>

namespace hamr::server::match {
namespace {

// A v4 show as hamr-sim writes it: a goalie on the left, an empty slot,
// a right player pointing (arm target) and attending (f).
constexpr const char* kShow =
    "(show 12 (pm 3) (tm HAMR Reactive 1 0) ((b) 1.5 -3.25 0.1 0)"
    " ((l 1) 0 0x9 -50 0 0 0 10 5 (v h 90) (s 7800 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0))"
    " ((l 2) 0 0 0 0 0 0 0 0 (v h 90) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0))"
    " ((r 3) 2 0x1 10 -2 0 0 180 -20 12 3 (v l 180) (s 6500.5 1 1 130600) (f l 1)"
    " (c 1 2 3 4 5 6 7 8 9 10 11)))";

TEST(MonitorParserTest, ReadsAShowFrame) {
  MonitorParser parser;
  auto frame = parser.parse(std::string(kShow) + '\0');
  ASSERT_TRUE(frame) << frame.error().message;
  ASSERT_TRUE(*frame);
  const Frame& f = **frame;
  EXPECT_EQ(f.cycle, 12);
  EXPECT_EQ(f.play_mode, rcss::PlayMode::PlayOn);
  EXPECT_EQ(f.left_team, "HAMR");
  EXPECT_EQ(f.right_team, "Reactive");
  EXPECT_EQ(f.left_score, 1);
  EXPECT_EQ(f.right_score, 0);
  EXPECT_DOUBLE_EQ(f.ball_x, 1.5);
  EXPECT_DOUBLE_EQ(f.ball_y, -3.25);
  EXPECT_DOUBLE_EQ(f.ball_vx, 0.1);
  ASSERT_EQ(f.players.size(), 2U);
  EXPECT_EQ(f.players[0].side, rcss::Side::Left);
  EXPECT_EQ(f.players[0].unum, 1);
  EXPECT_TRUE(f.players[0].goalie);
  EXPECT_DOUBLE_EQ(f.players[0].x, -50.0);
  EXPECT_DOUBLE_EQ(f.players[0].body, 10.0);
  EXPECT_DOUBLE_EQ(f.players[0].neck, 5.0);
  EXPECT_EQ(f.players[0].stamina, 7800.0);
  EXPECT_EQ(f.players[1].side, rcss::Side::Right);
  EXPECT_EQ(f.players[1].unum, 3);
  EXPECT_FALSE(f.players[1].goalie);
  EXPECT_DOUBLE_EQ(f.players[1].y, -2.0);
  EXPECT_DOUBLE_EQ(f.players[1].neck, -20.0);
  EXPECT_EQ(f.players[1].stamina, 6500.5);
}

// Written by hand after what rcssserver 19.0.0 sent a v4 monitor with
// HELIOS base on the left: its goalie (0x9) attending (f l 5), "-0"
// velocities, heterogeneous types; the right side not connected yet, shown
// as rcssserver shows a disabled player (state 0, parked off the pitch at
// x = -3 unum * side, y = -37).
constexpr const char* kRcssserverShow =
    "(show 27 (pm 4) (tm HEL_A null 0 0) ((b) 0 0 0 0)"
    " ((l 1) 0 0x9 -49.4135 0.0234 -0 -0 90.883 -90 (v h 180) (s 8000 1 1 130555) (f l 5)"
    " (c 0 1 132 0 1 134 1 3 0 0 27))"
    " ((l 2) 7 0x1 -15.4262 -4.3184 0 0 15.736 -45 (v h 60) (s 8000 0.940064 1 129703) (f l 11)"
    " (c 0 9 106 0 1 116 3 3 0 0 27))"
    " ((r 1) 0 0 3 -37 0 0 0 0 (v h 90) (s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0)))";

TEST(MonitorParserTest, ReadsAShowFrameAsRcssserverWritesIt) {
  MonitorParser parser;
  auto frame = parser.parse(std::string(kRcssserverShow) + '\0');
  ASSERT_TRUE(frame) << frame.error().message;
  ASSERT_TRUE(*frame);
  const Frame& f = **frame;
  EXPECT_EQ(f.cycle, 27);
  EXPECT_EQ(f.play_mode, rcss::PlayMode::KickOffL);
  EXPECT_EQ(f.left_team, "HEL_A");
  EXPECT_EQ(f.right_team, "");
  // The disabled right player is not on the pitch.
  ASSERT_EQ(f.players.size(), 2U);
  EXPECT_TRUE(f.players[0].goalie);
  EXPECT_DOUBLE_EQ(f.players[0].x, -49.4135);
  EXPECT_DOUBLE_EQ(f.players[0].neck, -90.0);
  EXPECT_EQ(f.players[1].unum, 2);
  EXPECT_FALSE(f.players[1].goalie);
  EXPECT_EQ(f.players[1].stamina, 8000.0);
}

TEST(MonitorParserTest, ParametersAndMessagesYieldNoFrame) {
  MonitorParser parser;
  for (const char* text : {"(server_param (goal_width 14.02))", "(player_param (player_types 18))",
                           "(player_type (id 0) (player_speed_max 1.05))",
                           "(msg 0 1 \"(change_player_type l 1 0)\")"}) {
    auto result = parser.parse(text);
    ASSERT_TRUE(result) << text << ": " << result.error().message;
    EXPECT_FALSE(*result) << text;
  }
}

TEST(MonitorParserTest, RemembersTeamAndPlayModeLinesForLaterFrames) {
  MonitorParser parser;
  ASSERT_TRUE(parser.parse("(team 30 Alpha null 2 1)"));
  ASSERT_TRUE(parser.parse("(playmode 30 kick_off_r)"));
  auto frame = parser.parse("(show 31 ((b) 0 0 0 0))");
  ASSERT_TRUE(frame && *frame);
  EXPECT_EQ((*frame)->left_team, "Alpha");
  EXPECT_EQ((*frame)->right_team, "");
  EXPECT_EQ((*frame)->left_score, 2);
  EXPECT_EQ((*frame)->right_score, 1);
  EXPECT_EQ((*frame)->play_mode, rcss::PlayMode::KickOffR);
  EXPECT_TRUE((*frame)->players.empty());
}

TEST(MonitorParserTest, RefusesBadDatagrams) {
  MonitorParser parser;
  for (const char* text : {"", "(show", "(show x ((b) 0 0 0 0))", "(show 1 (pm 99) ((b) 0 0 0 0))",
                           "(show 1)", "(show 1 ((b) 0 zero 0 0))",
                           "(show 1 ((b) 0 0 0 0) ((l 12) 0 0x1 0 0 0 0 0 0))",
                           "(show 1 ((b) 0 0 0 0) ((l 1) 0 0xZ 0 0 0 0 0 0))",
                           "(show 1 ((b) 0 0 0 0) ((x 1) 0 0x1 0 0 0 0 0 0))",
                           "(playmode 1 no_such_mode)", "(see 0 ((b) 1 2))", "hello"}) {
    EXPECT_FALSE(parser.parse(text)) << text;
  }
}

}  // namespace
}  // namespace hamr::server::match
