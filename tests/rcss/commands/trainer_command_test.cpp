#include "rcss/commands/trainer_command.hpp"

#include <gtest/gtest.h>

namespace hamr::rcss::commands {
namespace {

TrainerCommand parsed(std::string_view text) {
  auto command = parse_trainer_command(text);
  EXPECT_TRUE(command) << text << " -> " << (command ? "" : command.error().token);
  return command ? *command : TrainerCommand{Done{}};
}

std::string error_token(std::string_view text) {
  auto command = parse_trainer_command(text);
  EXPECT_FALSE(command) << text;
  return command ? "" : command.error().token;
}

TEST(TrainerCommandTest, ParsesCommandsWithoutArguments) {
  EXPECT_EQ(parsed("(start)"), TrainerCommand(Start{}));
  EXPECT_EQ(parsed("(look)"), TrainerCommand(Look{}));
  EXPECT_EQ(parsed("(team_names)"), TrainerCommand(TeamNames{}));
  EXPECT_EQ(parsed("(check_ball)"), TrainerCommand(CheckBall{}));
  EXPECT_EQ(parsed("(recover)"), TrainerCommand(Recover{}));
  EXPECT_EQ(parsed("(done)"), TrainerCommand(Done{}));
  // rcssserver only looks at the command name for these.
  EXPECT_EQ(parsed(" ( start now)"), TrainerCommand(Start{}));
}

TEST(TrainerCommandTest, ParsesChangeMode) {
  EXPECT_EQ(parsed("(change_mode play_on)"), TrainerCommand(ChangeMode{PlayMode::PlayOn}));
  EXPECT_EQ(parsed("(change_mode free_kick_r)"), TrainerCommand(ChangeMode{PlayMode::FreeKickR}));
  EXPECT_EQ(error_token("(change_mode kick_off_x)"), "illegal_mode");
  EXPECT_EQ(error_token("(change_mode)"), "illegal_command_form");
}

TEST(TrainerCommandTest, ParsesBallMoves) {
  EXPECT_EQ(parsed("(move (ball) 0 0)"),
            TrainerCommand(MoveBall{0, 0, std::nullopt, std::nullopt, std::nullopt}));
  EXPECT_EQ(parsed("(move (ball) 1.5 -2 90)"),
            TrainerCommand(MoveBall{1.5, -2, 90.0, std::nullopt, std::nullopt}));
  EXPECT_EQ(parsed("(move (ball) 1 2 0 0.5 -0.5)"), TrainerCommand(MoveBall{1, 2, 0.0, 0.5, -0.5}));
  EXPECT_EQ(error_token("(move (ball) 1 2 0 0.5)"), "illegal_command_form");
  EXPECT_EQ(error_token("(move (ball) 1)"), "illegal_object_form");
  EXPECT_EQ(error_token("(move ball 1 2)"), "illegal_object_form");
}

TEST(TrainerCommandTest, ParsesPlayerMoves) {
  EXPECT_EQ(parsed("(move (player TeamA 1) -10 0)"),
            TrainerCommand(MovePlayer{"TeamA", 1, -10, 0, std::nullopt, std::nullopt,
                                      std::nullopt}));
  EXPECT_EQ(parsed("(move (player TeamA 11) -10 0 45)"),
            TrainerCommand(MovePlayer{"TeamA", 11, -10, 0, 45.0, std::nullopt, std::nullopt}));
  EXPECT_EQ(parsed("(move (player TeamB 2) 1 2 3 4 5)"),
            TrainerCommand(MovePlayer{"TeamB", 2, 1, 2, 3.0, 4.0, 5.0}));
  EXPECT_EQ(error_token("(move (player TeamA 12) 0 0)"), "illegal_object_form");
  EXPECT_EQ(error_token("(move (player TeamA 0) 0 0)"), "illegal_object_form");
  EXPECT_EQ(error_token("(move (player TeamA) 0 0)"), "illegal_object_form");
  EXPECT_EQ(error_token("(move (goal l) 0 0)"), "illegal_object_form");
  EXPECT_EQ(error_token("(move (player TeamA 1) 0 0 1 2)"), "illegal_command_form");
}

TEST(TrainerCommandTest, ParsesEyeEarSay) {
  EXPECT_EQ(parsed("(eye on)"), TrainerCommand(Eye{true}));
  EXPECT_EQ(parsed("(eye off)"), TrainerCommand(Eye{false}));
  EXPECT_EQ(parsed("(ear on)"), TrainerCommand(TrainerEar{true}));
  EXPECT_EQ(parsed("(ear off)"), TrainerCommand(TrainerEar{false}));
  EXPECT_EQ(error_token("(eye maybe)"), "illegal_command_form");
  EXPECT_EQ(error_token("(ear)"), "illegal_command_form");
  EXPECT_EQ(parsed("(say hello players)"), TrainerCommand(TrainerSay{"hello players"}));
  EXPECT_EQ(parsed("(say formation (4 4 2))"), TrainerCommand(TrainerSay{"formation (4 4 2)"}));
  // The trainer's say is unquoted: a quote is outside its scan set.
  EXPECT_EQ(error_token("(say \"hello\")"), "illegal_command_form");
}

TEST(TrainerCommandTest, ParsesPlayerTypesDisconnectAndCompression) {
  EXPECT_EQ(parsed("(change_player_type TeamA 3 7)"),
            TrainerCommand(TrainerChangePlayerType{"TeamA", 3, 7}));
  EXPECT_EQ(error_token("(change_player_type TeamA 3)"), "illegal_command_form");
  EXPECT_EQ(error_token("(change_player_type TeamA 3 goalie)"), "illegal_command_form");
  EXPECT_EQ(parsed("(disconnect_player TeamB 4)"), TrainerCommand(DisconnectPlayer{"TeamB", 4}));
  EXPECT_EQ(error_token("(disconnect_player TeamB)"), "illegal_command_form");
  EXPECT_EQ(parsed("(compression 9)"), TrainerCommand(Compression{9}));
  EXPECT_EQ(parsed("(compression -1)"), TrainerCommand(Compression{-1}));
  EXPECT_EQ(error_token("(compression 10)"), "illegal_command_form");
  EXPECT_EQ(error_token("(compression x)"), "illegal_command_form");
}

TEST(TrainerCommandTest, RefusesUnknownAndMalformedCommands) {
  EXPECT_EQ(error_token("(kick 10 0)"), "unknown_command");
  EXPECT_EQ(error_token("(startx)"), "unknown_command");
  EXPECT_EQ(error_token("start"), "illegal_command_form");
  EXPECT_EQ(error_token("()"), "illegal_command_form");
  EXPECT_EQ(error_token(""), "illegal_command_form");
}

TEST(TrainerCommandTest, RendersAndRoundTrips) {
  EXPECT_EQ(to_string(ChangeMode{PlayMode::KickOffL}), "(change_mode kick_off_l)");
  EXPECT_EQ(to_string(MoveBall{1, 2, std::nullopt, 0.5, -0.5}), "(move (ball) 1 2 0 0.5 -0.5)");
  EXPECT_EQ(to_string(MovePlayer{"TeamA", 1, -10, 0, 90.0, std::nullopt, std::nullopt}),
            "(move (player TeamA 1) -10 0 90)");
  EXPECT_EQ(to_string(TrainerSay{"go"}), "(say go)");
  const std::vector<TrainerCommand> commands = {
      Start{},
      ChangeMode{PlayMode::PenaltyKickR},
      MoveBall{0, 0, std::nullopt, std::nullopt, std::nullopt},
      MoveBall{1.25, -3, 10.0, 0.1, 0.2},
      MovePlayer{"Team-B", 7, 5.5, 6.5, std::nullopt, std::nullopt, std::nullopt},
      MovePlayer{"TeamA", 11, -52.5, 34, -180.0, 1e-3, 0.0},
      Look{},
      Eye{true},
      TrainerEar{false},
      TeamNames{},
      CheckBall{},
      Recover{},
      TrainerSay{"hello (world) 1+2"},
      TrainerChangePlayerType{"TeamA", 2, 17},
      DisconnectPlayer{"TeamB", 9},
      Done{},
      Compression{5},
  };
  for (const auto& command : commands) {
    EXPECT_EQ(parsed(to_string(command)), command) << to_string(command);
  }
}

}  // namespace
}  // namespace hamr::rcss::commands
