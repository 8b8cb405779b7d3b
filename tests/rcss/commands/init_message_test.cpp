#include "rcss/commands/init_message.hpp"

#include <gtest/gtest.h>

namespace hamr::rcss::commands {
namespace {

using namespace std::string_literals;

PlayerPortInit player_port(std::string_view text) {
  auto parsed = parse_player_port_init(text);
  EXPECT_TRUE(parsed) << text << " -> " << (parsed ? "" : parsed.error().token);
  return parsed ? *parsed : PlayerPortInit{};
}

std::string player_port_error(std::string_view text) {
  auto parsed = parse_player_port_init(text);
  EXPECT_FALSE(parsed) << text;
  return parsed ? "" : parsed.error().token;
}

TEST(InitMessageTest, ParsesPlayerInitWithOptionsInAnyOrder) {
  EXPECT_EQ(player_port("(init MyTeam)"), PlayerPortInit(PlayerInit{"MyTeam", 3.0, false}));
  EXPECT_EQ(player_port("(init MyTeam (version 19))"),
            PlayerPortInit(PlayerInit{"MyTeam", 19.0, false}));
  EXPECT_EQ(player_port("(init MyTeam (version 18.5) (goalie))"),
            PlayerPortInit(PlayerInit{"MyTeam", 18.5, true}));
  EXPECT_EQ(player_port("(init MyTeam (goalie)(version 7))"),
            PlayerPortInit(PlayerInit{"MyTeam", 7.0, true}));
  EXPECT_EQ(player_port("(init a+b-c_9 (goalie))"), PlayerPortInit(PlayerInit{"a+b-c_9", 3.0, true}));
  // sscanf's %lf, unlike the command grammar, takes `19.`.
  EXPECT_EQ(player_port("(init MyTeam (version 19.))"),
            PlayerPortInit(PlayerInit{"MyTeam", 19.0, false}));
  EXPECT_EQ(player_port("(init MyTeam (version  15 ) )"),
            PlayerPortInit(PlayerInit{"MyTeam", 15.0, false}));
}

TEST(InitMessageTest, StripsTheNewlineAndNulOfTheFirstDatagram) {
  EXPECT_EQ(player_port("(init MyTeam (version 19))\n"),
            PlayerPortInit(PlayerInit{"MyTeam", 19.0, false}));
  EXPECT_EQ(player_port("(init MyTeam (version 19))\0"s),
            PlayerPortInit(PlayerInit{"MyTeam", 19.0, false}));
}

TEST(InitMessageTest, ChecksTheTeamName) {
  EXPECT_EQ(player_port("(init ABCDEFGHIJKLMNO)"),
            PlayerPortInit(PlayerInit{"ABCDEFGHIJKLMNO", 3.0, false}));
  EXPECT_EQ(player_port_error("(init ABCDEFGHIJKLMNOP)"), "illegal_teamname_or_too_long_teamname");
  EXPECT_EQ(player_port_error("(init Team.A)"), "illegal_teamname_or_too_long_teamname");
  EXPECT_EQ(player_port_error("(init Team junk)"), "illegal_teamname_or_too_long_teamname");
  EXPECT_EQ(player_port_error("(init MyTeam"), "illegal_teamname_or_too_long_teamname");
  EXPECT_EQ(player_port_error("(init (version 19))"), "illegal_teamname");
  EXPECT_EQ(player_port_error("(init \"MyTeam\")"), "illegal_teamname");
  EXPECT_EQ(player_port_error("(init  )"), "illegal_teamname");
  EXPECT_TRUE(is_valid_team_name("HELIOS_base"));
  EXPECT_TRUE(is_valid_team_name("a"));
  EXPECT_FALSE(is_valid_team_name(""));
  EXPECT_FALSE(is_valid_team_name("ABCDEFGHIJKLMNOP"));
  EXPECT_FALSE(is_valid_team_name("Team A"));
  EXPECT_FALSE(is_valid_team_name("Team.A"));
}

TEST(InitMessageTest, RefusesBadOptions) {
  EXPECT_EQ(player_port_error("(init MyTeam (version))"), "illegal_command_form");
  EXPECT_EQ(player_port_error("(init MyTeam (version x))"), "illegal_command_form");
  EXPECT_EQ(player_port_error("(init MyTeam (version 19)"), "illegal_command_form");
  EXPECT_EQ(player_port_error("(init MyTeam (goalie)"), "illegal_command_form");
  EXPECT_EQ(player_port_error("(init MyTeam (goalie)x)"), "illegal_command_form");
  EXPECT_EQ(player_port_error("(init MyTeam (keeper))"), "illegal_command_form");
  EXPECT_EQ(player_port_error("(init MyTeam ( version 19))"), "illegal_command_form");
}

TEST(InitMessageTest, ParsesReconnect) {
  EXPECT_EQ(player_port("(reconnect MyTeam 5)"), PlayerPortInit(PlayerReconnect{"MyTeam", 5}));
  EXPECT_EQ(player_port("(reconnect MyTeam 11"), PlayerPortInit(PlayerReconnect{"MyTeam", 11}));
  EXPECT_EQ(player_port_error("(reconnect MyTeam)"), "illegal_command_form");
  EXPECT_EQ(player_port_error("(reconnect MyTeam x)"), "illegal_command_form");
  EXPECT_EQ(player_port_error("(reconnect )"), "illegal_command_form");
}

TEST(InitMessageTest, ParsesMonitorInit) {
  EXPECT_EQ(player_port("(dispinit)"), PlayerPortInit(MonitorInit{1.0}));
  EXPECT_EQ(player_port("(dispinit version 5)"), PlayerPortInit(MonitorInit{5.0}));
  EXPECT_EQ(player_port(" ( dispinit version 4 ) "), PlayerPortInit(MonitorInit{4.0}));
  EXPECT_EQ(player_port("(dispinit version -1)"), PlayerPortInit(MonitorInit{-1.0}));
  EXPECT_EQ(player_port_error("(dispinit version)"), "unknown_command");
}

TEST(InitMessageTest, AnswersUnknownCommandForAnythingElse) {
  EXPECT_EQ(player_port_error("(dash 100)"), "unknown_command");
  EXPECT_EQ(player_port_error("(init)"), "unknown_command");
  EXPECT_EQ(player_port_error(""), "unknown_command");
  EXPECT_EQ(player_port_error("init MyTeam"), "unknown_command");
  const CommandError error{"unknown_command", 0};
  EXPECT_EQ(error.reply(), "(error unknown_command)");
}

TEST(InitMessageTest, ParsesTrainerInit) {
  auto plain = parse_trainer_init("(init)");
  ASSERT_TRUE(plain);
  EXPECT_EQ(*plain, std::optional<TrainerInit>(TrainerInit{3.0}));
  auto versioned = parse_trainer_init("(init (version 19))");
  ASSERT_TRUE(versioned);
  EXPECT_EQ(*versioned, std::optional<TrainerInit>(TrainerInit{19.0}));
  // rcssserver's sscanf only needs the number; a mismatch keeps version 3.
  auto odd = parse_trainer_init("(init (verbose))");
  ASSERT_TRUE(odd);
  EXPECT_EQ(*odd, std::optional<TrainerInit>(TrainerInit{3.0}));
}

TEST(InitMessageTest, LeavesOtherTrainerCommandsToTheCommandParser) {
  auto start = parse_trainer_init("(start)");
  ASSERT_TRUE(start);
  EXPECT_EQ(*start, std::nullopt);
}

TEST(InitMessageTest, RefusesBadTrainerInit) {
  EXPECT_EQ(parse_trainer_init("(init (version 0.5))").error().token, "illegal_command_form");
  EXPECT_EQ(parse_trainer_init("(init").error().token, "illegal_command_form");
  EXPECT_EQ(parse_trainer_init("(init (vers").error().token, "illegal_command_form");
  EXPECT_EQ(parse_trainer_init("(init (version ").error().token, "illegal_command_form");
  EXPECT_EQ(parse_trainer_init("()").error().token, "illegal_command_form");
  EXPECT_EQ(parse_trainer_init("init").error().token, "illegal_command_form");
}

TEST(InitMessageTest, ParsesOnlineCoachInit) {
  auto plain = parse_online_coach_init("(init MyTeam (version 19))");
  ASSERT_TRUE(plain);
  EXPECT_EQ(*plain, (OnlineCoachInit{"MyTeam", "", 19.0}));
  auto named = parse_online_coach_init("(init MyTeam Coach_1 (version 15))");
  ASSERT_TRUE(named);
  EXPECT_EQ(*named, (OnlineCoachInit{"MyTeam", "Coach_1", 15.0}));
  auto default_version = parse_online_coach_init("(init MyTeam Coach)");
  ASSERT_TRUE(default_version);
  EXPECT_EQ(*default_version, (OnlineCoachInit{"MyTeam", "Coach", 5.0}));
}

TEST(InitMessageTest, RefusesBadOnlineCoachInit) {
  EXPECT_EQ(parse_online_coach_init("(look)").error().token, "illegal_command_form");
  EXPECT_EQ(parse_online_coach_init("(init (version 19))").error().token, "illegal_command_form");
  // rcssserver expects a coach name whenever no option follows the team.
  EXPECT_EQ(parse_online_coach_init("(init MyTeam)").error().token, "illegal_command_form");
  EXPECT_EQ(parse_online_coach_init("(init MyTeam Coach.A (version 19))").error().token,
            "illegal_coachname_or_too_long_coachname");
  EXPECT_EQ(parse_online_coach_init("(init MyTeam (version 4))").error().token,
            "illegal_client_version");
  EXPECT_EQ(parse_online_coach_init("(init MyTeam (version 19)x)").error().token,
            "illegal_client_version");
  EXPECT_EQ(parse_online_coach_init("(init MyTeam (version x))").error().token,
            "illegal_command_form");
}

}  // namespace
}  // namespace hamr::rcss::commands
