#include "rcss/commands/trainer_command.hpp"

#include <gtest/gtest.h>

namespace hamr::rcss::commands {
namespace {

TrainerCommand trainer_command(std::string_view text) {
  auto command = parse_trainer_command(text);
  EXPECT_TRUE(command) << text << " -> " << (command ? "" : command.error().token);
  return command ? *command : TrainerCommand{Done{}};
}

std::string trainer_error(std::string_view text) {
  auto command = parse_trainer_command(text);
  EXPECT_FALSE(command) << text;
  return command ? "" : command.error().token;
}

TEST(TrainerCommandTest, ParsesCommandsWithoutArguments) {
  EXPECT_EQ(trainer_command("(start)"), TrainerCommand(Start{}));
  EXPECT_EQ(trainer_command("(look)"), TrainerCommand(Look{}));
  EXPECT_EQ(trainer_command("(team_names)"), TrainerCommand(TeamNames{}));
  EXPECT_EQ(trainer_command("(check_ball)"), TrainerCommand(CheckBall{}));
  EXPECT_EQ(trainer_command("(recover)"), TrainerCommand(Recover{}));
  EXPECT_EQ(trainer_command("(done)"), TrainerCommand(Done{}));
  // rcssserver only looks at the command name for these.
  EXPECT_EQ(trainer_command(" ( start now)"), TrainerCommand(Start{}));
}

TEST(TrainerCommandTest, ParsesChangeMode) {
  EXPECT_EQ(trainer_command("(change_mode play_on)"), TrainerCommand(ChangeMode{PlayMode::PlayOn}));
  EXPECT_EQ(trainer_command("(change_mode free_kick_r)"), TrainerCommand(ChangeMode{PlayMode::FreeKickR}));
  EXPECT_EQ(trainer_error("(change_mode kick_off_x)"), "illegal_mode");
  EXPECT_EQ(trainer_error("(change_mode)"), "illegal_command_form");
}

TEST(TrainerCommandTest, ParsesBallMoves) {
  EXPECT_EQ(trainer_command("(move (ball) 0 0)"),
            TrainerCommand(MoveBall{0, 0, std::nullopt, std::nullopt, std::nullopt}));
  EXPECT_EQ(trainer_command("(move (ball) 1.5 -2 90)"),
            TrainerCommand(MoveBall{1.5, -2, 90.0, std::nullopt, std::nullopt}));
  EXPECT_EQ(trainer_command("(move (ball) 1 2 0 0.5 -0.5)"), TrainerCommand(MoveBall{1, 2, 0.0, 0.5, -0.5}));
  EXPECT_EQ(trainer_error("(move (ball) 1 2 0 0.5)"), "illegal_command_form");
  EXPECT_EQ(trainer_error("(move (ball) 1)"), "illegal_object_form");
  EXPECT_EQ(trainer_error("(move ball 1 2)"), "illegal_object_form");
}

TEST(TrainerCommandTest, ParsesPlayerMoves) {
  EXPECT_EQ(trainer_command("(move (player TeamA 1) -10 0)"),
            TrainerCommand(MovePlayer{"TeamA", 1, -10, 0, std::nullopt, std::nullopt,
                                      std::nullopt}));
  EXPECT_EQ(trainer_command("(move (player TeamA 11) -10 0 45)"),
            TrainerCommand(MovePlayer{"TeamA", 11, -10, 0, 45.0, std::nullopt, std::nullopt}));
  EXPECT_EQ(trainer_command("(move (player TeamB 2) 1 2 3 4 5)"),
            TrainerCommand(MovePlayer{"TeamB", 2, 1, 2, 3.0, 4.0, 5.0}));
  EXPECT_EQ(trainer_error("(move (player TeamA 12) 0 0)"), "illegal_object_form");
  EXPECT_EQ(trainer_error("(move (player TeamA 0) 0 0)"), "illegal_object_form");
  EXPECT_EQ(trainer_error("(move (player TeamA) 0 0)"), "illegal_object_form");
  EXPECT_EQ(trainer_error("(move (goal l) 0 0)"), "illegal_object_form");
  EXPECT_EQ(trainer_error("(move (player TeamA 1) 0 0 1 2)"), "illegal_command_form");
}

TEST(TrainerCommandTest, ParsesEyeEarSay) {
  EXPECT_EQ(trainer_command("(eye on)"), TrainerCommand(Eye{true}));
  EXPECT_EQ(trainer_command("(eye off)"), TrainerCommand(Eye{false}));
  EXPECT_EQ(trainer_command("(ear on)"), TrainerCommand(TrainerEar{true}));
  EXPECT_EQ(trainer_command("(ear off)"), TrainerCommand(TrainerEar{false}));
  EXPECT_EQ(trainer_error("(eye maybe)"), "illegal_command_form");
  EXPECT_EQ(trainer_error("(ear)"), "illegal_command_form");
  EXPECT_EQ(trainer_command("(say hello players)"), TrainerCommand(TrainerSay{"hello players"}));
  EXPECT_EQ(trainer_command("(say formation (4 4 2))"), TrainerCommand(TrainerSay{"formation (4 4 2)"}));
  // The trainer's say is unquoted: a quote is outside its scan set.
  EXPECT_EQ(trainer_error("(say \"hello\")"), "illegal_command_form");
}

TEST(TrainerCommandTest, ParsesPlayerTypesDisconnectAndCompression) {
  EXPECT_EQ(trainer_command("(change_player_type TeamA 3 7)"),
            TrainerCommand(TrainerChangePlayerType{"TeamA", 3, 7}));
  EXPECT_EQ(trainer_error("(change_player_type TeamA 3)"), "illegal_command_form");
  EXPECT_EQ(trainer_error("(change_player_type TeamA 3 goalie)"), "illegal_command_form");
  EXPECT_EQ(trainer_command("(disconnect_player TeamB 4)"), TrainerCommand(DisconnectPlayer{"TeamB", 4}));
  EXPECT_EQ(trainer_error("(disconnect_player TeamB)"), "illegal_command_form");
  EXPECT_EQ(trainer_command("(compression 9)"), TrainerCommand(Compression{9}));
  EXPECT_EQ(trainer_command("(compression -1)"), TrainerCommand(Compression{-1}));
  EXPECT_EQ(trainer_error("(compression 10)"), "illegal_command_form");
  EXPECT_EQ(trainer_error("(compression x)"), "illegal_command_form");
}

TEST(TrainerCommandTest, RefusesUnknownAndMalformedCommands) {
  EXPECT_EQ(trainer_error("(kick 10 0)"), "unknown_command");
  EXPECT_EQ(trainer_error("(startx)"), "unknown_command");
  EXPECT_EQ(trainer_error("start"), "illegal_command_form");
  EXPECT_EQ(trainer_error("()"), "illegal_command_form");
  EXPECT_EQ(trainer_error(""), "illegal_command_form");
}

TEST(TrainerCommandTest, RendersAndRoundTrips) {
  EXPECT_EQ(to_string(TrainerCommand{ChangeMode{PlayMode::KickOffL}}), "(change_mode kick_off_l)");
  EXPECT_EQ(to_string(TrainerCommand{MoveBall{1, 2, std::nullopt, 0.5, -0.5}}), "(move (ball) 1 2 0 0.5 -0.5)");
  EXPECT_EQ(to_string(TrainerCommand{MovePlayer{"TeamA", 1, -10, 0, 90.0, std::nullopt, std::nullopt}}),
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
    EXPECT_EQ(trainer_command(to_string(command)), command) << to_string(command);
  }
}

}  // namespace
}  // namespace hamr::rcss::commands
