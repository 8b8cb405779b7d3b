#include "rcss/commands/online_coach_command.hpp"

#include <gtest/gtest.h>

#include "rcss/sexpr/reader.hpp"

namespace hamr::rcss::commands {
namespace {

OnlineCoachCommand coach_command(std::string_view text) {
  auto command = parse_online_coach_command(text);
  EXPECT_TRUE(command) << text << " -> " << (command ? "" : command.error().token);
  return command ? *command : OnlineCoachCommand{Done{}};
}

std::string coach_error(std::string_view text) {
  auto command = parse_online_coach_command(text);
  EXPECT_FALSE(command) << text;
  return command ? "" : command.error().token;
}

sexpr::Value value(std::string_view text) { return *sexpr::read_one(text); }

TEST(OnlineCoachCommandTest, ParsesSimpleCommands) {
  EXPECT_EQ(coach_command("(look)"), OnlineCoachCommand(Look{}));
  EXPECT_EQ(coach_command("(check_ball)"), OnlineCoachCommand(CheckBall{}));
  EXPECT_EQ(coach_command("(team_names)"), OnlineCoachCommand(TeamNames{}));
  EXPECT_EQ(coach_command("(eye on)"), OnlineCoachCommand(Eye{true}));
  EXPECT_EQ(coach_command("(eye off)"), OnlineCoachCommand(Eye{false}));
  EXPECT_EQ(coach_command("(done)"), OnlineCoachCommand(Done{}));
  EXPECT_EQ(coach_command("(bye)"), OnlineCoachCommand(Bye{}));
  EXPECT_EQ(coach_command("(compression 1)"), OnlineCoachCommand(Compression{1}));
  EXPECT_EQ(coach_error("(eye)"), "illegal_command_form");
  EXPECT_EQ(coach_error("(compression 10)"), "illegal_command_form");
}

TEST(OnlineCoachCommandTest, KeepsTheClangMessageOfSay) {
  EXPECT_EQ(coach_command("(say (freeform \"hi all\"))"),
            OnlineCoachCommand(CoachSay{value("(freeform \"hi all\")")}));
  EXPECT_EQ(coach_command("(say (info (6000 (true) (do our {2} (pos (rec (pt -10 -10) (pt 0 0)))))))"),
            OnlineCoachCommand(
                CoachSay{value("(info (6000 (true) (do our {2} (pos (rec (pt -10 -10) (pt 0 0))))))")}));
  EXPECT_EQ(coach_command("(say (define (definec \"Ours\" (true))))"),
            OnlineCoachCommand(CoachSay{value("(define (definec \"Ours\" (true)))")}));
}

TEST(OnlineCoachCommandTest, RefusesUnreadableSay) {
  EXPECT_EQ(coach_error("(say hello)"), "could_not_parse_say");
  EXPECT_EQ(coach_error("(say (freeform hi))"), "could_not_parse_say");
  EXPECT_EQ(coach_error("(say (freeform \"a\" \"b\"))"), "could_not_parse_say");
  EXPECT_EQ(coach_error("(say (shout \"a\"))"), "could_not_parse_say");
  EXPECT_EQ(coach_error("(say (freeform \"a\")"), "could_not_parse_say");
  EXPECT_EQ(coach_error("(say (info))"), "could_not_parse_say");
}

TEST(OnlineCoachCommandTest, ParsesChangePlayerType) {
  EXPECT_EQ(coach_command("(change_player_type 3 5)"),
            OnlineCoachCommand(CoachChangePlayerType{3, 5}));
  EXPECT_EQ(coach_command("(change_player_type 1 goalie)"),
            OnlineCoachCommand(CoachChangePlayerType{1, std::nullopt}));
  EXPECT_EQ(coach_error("(change_player_type 1 keeper)"), "illegal_command_form");
  EXPECT_EQ(coach_error("(change_player_type TeamA 1 2)"), "illegal_command_form");
}

TEST(OnlineCoachCommandTest, ParsesTeamGraphic) {
  EXPECT_EQ(coach_command("(team_graphic (0 1 \"8 8 1 1\" \"a c #ff0000\"))"),
            OnlineCoachCommand(TeamGraphic{0, 1, {"8 8 1 1", "a c #ff0000"}}));
  EXPECT_EQ(coach_error("(team_graphic (x 1 \"8 8 1 1\"))"), "illegal_command_form");
  EXPECT_EQ(coach_error("(team_graphic (1 1 xpm))"), "invalid_xpm_data");
}

TEST(OnlineCoachCommandTest, RefusesUnknownCommands) {
  EXPECT_EQ(coach_error("(start)"), "unknown_command");
  EXPECT_EQ(coach_error("(move (ball) 0 0)"), "unknown_command");
  EXPECT_EQ(coach_error("look"), "illegal_command_form");
}

TEST(OnlineCoachCommandTest, RendersAndRoundTrips) {
  EXPECT_EQ(to_string(CoachSay{value("(freeform \"hi all\")")}), "(say (freeform \"hi all\"))");
  EXPECT_EQ(to_string(CoachChangePlayerType{4, std::nullopt}), "(change_player_type 4 goalie)");
  EXPECT_EQ(to_string(TeamGraphic{2, 3, {"8 8 1 1", "a c #000000"}}),
            "(team_graphic (2 3 \"8 8 1 1\" \"a c #000000\"))");
  const std::vector<OnlineCoachCommand> commands = {
      Look{},
      CheckBall{},
      TeamNames{},
      Eye{true},
      CoachSay{value("(advice (6000 (true) (do our {7} (mark {9}))))")},
      CoachChangePlayerType{11, 17},
      CoachChangePlayerType{1, std::nullopt},
      TeamGraphic{31, 7, {"8 8 1 1", "a c #ffffff", "aaaaaaaa"}},
      Compression{0},
      Done{},
      Bye{},
  };
  for (const auto& command : commands) {
    EXPECT_EQ(coach_command(to_string(command)), command) << to_string(command);
  }
}

}  // namespace
}  // namespace hamr::rcss::commands
