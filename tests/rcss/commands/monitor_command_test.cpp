#include "rcss/commands/monitor_command.hpp"

#include <gtest/gtest.h>

namespace hamr::rcss::commands {
namespace {

MonitorCommand monitor_command(std::string_view text) {
  auto command = parse_monitor_command(text);
  EXPECT_TRUE(command) << text << " -> " << (command ? "" : command.error().token);
  return command ? *command : MonitorCommand{DispBye{}};
}

std::string monitor_error(std::string_view text) {
  auto command = parse_monitor_command(text);
  EXPECT_FALSE(command) << text;
  return command ? "" : command.error().token;
}

TEST(MonitorCommandTest, ParsesDispCommands) {
  EXPECT_EQ(monitor_command("(dispstart)"), MonitorCommand(DispStart{}));
  EXPECT_EQ(monitor_command("(dispbye)"), MonitorCommand(DispBye{}));
  EXPECT_EQ(monitor_command("(dispfoul 160 -320 1)"), MonitorCommand(DispFoul{160, -320, 1}));
  EXPECT_EQ(monitor_command("(dispfoul 0 0 0)"), MonitorCommand(DispFoul{0, 0, 0}));
  EXPECT_EQ(monitor_command("(dispplayer -1 5 800 16 90)"), MonitorCommand(DispPlayer{-1, 5, 800, 16, 90}));
  EXPECT_EQ(monitor_command("(dispdiscard 1 7)"), MonitorCommand(DispDiscard{1, 7}));
  EXPECT_EQ(monitor_command("(dispcard 1 7 yellow)"), MonitorCommand(DispCard{1, 7, Card::Yellow}));
  EXPECT_EQ(monitor_command("(dispcard -1 2 red)"), MonitorCommand(DispCard{-1, 2, Card::Red}));
  EXPECT_EQ(monitor_command("(compression 6)"), MonitorCommand(Compression{6}));
}

TEST(MonitorCommandTest, ParsesCoachModeCommands) {
  EXPECT_EQ(monitor_command("(start)"), MonitorCommand(Start{}));
  EXPECT_EQ(monitor_command("(change_mode play_on)"), MonitorCommand(ChangeMode{PlayMode::PlayOn}));
  EXPECT_EQ(monitor_command("(move (ball) 1 2)"),
            MonitorCommand(MoveBall{1, 2, std::nullopt, std::nullopt, std::nullopt}));
  EXPECT_EQ(monitor_command("(recover)"), MonitorCommand(Recover{}));
  EXPECT_EQ(monitor_command("(check_ball)"), MonitorCommand(CheckBall{}));
  EXPECT_EQ(monitor_error("(change_mode nonsense)"), "illegal_mode");
  EXPECT_EQ(monitor_error("(move (goal r) 1 2)"), "illegal_object_form");
}

TEST(MonitorCommandTest, RefusesMalformedCommands) {
  EXPECT_EQ(monitor_error("(dispstart) "), "illegal_command_form");
  EXPECT_EQ(monitor_error("(dispfoul 1.5 0 1)"), "illegal_command_form");
  EXPECT_EQ(monitor_error("(dispplayer 1 5 800 16)"), "illegal_command_form");
  EXPECT_EQ(monitor_error("(dispdiscard 1)"), "illegal_command_form");
  EXPECT_EQ(monitor_error("(dispcard 1 7 green)"), "illegal_command_form");
  EXPECT_EQ(monitor_error("(dispcard 1 7 red )"), "illegal_command_form");
  EXPECT_EQ(monitor_error("(compression 10)"), "illegal_command_form");
  EXPECT_EQ(monitor_error("(change_player_type TeamA 1 2)"), "illegal_command_form");
  EXPECT_EQ(monitor_error("(look)"), "illegal_command_form");
  EXPECT_EQ(monitor_error(""), "illegal_command_form");
}

TEST(MonitorCommandTest, RendersAndRoundTrips) {
  EXPECT_EQ(to_string(DispFoul{160, 0, -1}), "(dispfoul 160 0 -1)");
  EXPECT_EQ(to_string(DispCard{1, 3, Card::Red}), "(dispcard 1 3 red)");
  EXPECT_EQ(to_string(MonitorCommand{MoveBall{0, 0, std::nullopt, std::nullopt, std::nullopt}}),
            "(move (ball) 0 0)");
  const std::vector<MonitorCommand> commands = {
      DispStart{},
      DispFoul{-16, 32, 0},
      DispPlayer{1, 11, -840, 544, -180},
      DispDiscard{-1, 1},
      DispCard{1, 9, Card::Yellow},
      DispBye{},
      Compression{-1},
      Start{},
      ChangeMode{PlayMode::DropBall},
      MoveBall{3, 4, 0.0, 1.0, 2.0},
      MovePlayer{"TeamA", 3, 1, 2, 45.0, std::nullopt, std::nullopt},
      Recover{},
      CheckBall{},
  };
  for (const auto& command : commands) {
    EXPECT_EQ(monitor_command(to_string(command)), command) << to_string(command);
  }
}

}  // namespace
}  // namespace hamr::rcss::commands
