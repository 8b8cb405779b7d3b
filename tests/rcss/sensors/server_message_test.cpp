#include "rcss/sensors/server_message.hpp"

#include <gtest/gtest.h>

#include "rcss/sexpr/reader.hpp"

namespace hamr::rcss::sensors {
namespace {

using namespace std::string_literals;

ServerMessage message(std::string_view text) {
  auto parsed = parse_server_message(text);
  EXPECT_TRUE(parsed) << text << ": " << (parsed ? "" : parsed.error().message);
  return parsed ? *parsed : ServerMessage{Think{}};
}

std::vector<sexpr::Value> values(std::string_view text) { return *sexpr::read_all(text); }

TEST(ServerMessageTest, DispatchesTheSensors) {
  EXPECT_TRUE(std::holds_alternative<See>(message("(see 0 ((b) 1 0))")));
  EXPECT_TRUE(std::holds_alternative<SenseBody>(
      message("(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) "
              "(head_angle 0) (kick 0) (dash 0) (turn 0) (say 0))")));
  EXPECT_TRUE(std::holds_alternative<Hear>(message("(hear 0 referee kick_off_l)")));
  EXPECT_TRUE(std::holds_alternative<Fullstate>(message("(fullstate 0 ((b) 0 0 0 0))")));
}

TEST(ServerMessageTest, ReadsInitAndReconnectReplies) {
  EXPECT_EQ(message("(init l 1 before_kick_off)"),
            ServerMessage(PlayerInitReply{Side::Left, 1, "before_kick_off", PlayMode::BeforeKickOff}));
  EXPECT_EQ(message("(init r 11 play_on)\0"s),
            ServerMessage(PlayerInitReply{Side::Right, 11, "play_on", PlayMode::PlayOn}));
  EXPECT_EQ(message("(reconnect r kick_off_l)"),
            ServerMessage(ReconnectReply{Side::Right, "kick_off_l", PlayMode::KickOffL}));
  EXPECT_EQ(message("(init ok)"), ServerMessage(CoachInitReply{std::nullopt}));
  EXPECT_EQ(message("(init l ok)"), ServerMessage(CoachInitReply{Side::Left}));
}

TEST(ServerMessageTest, ReadsOkErrorWarningWithTheirTokens) {
  EXPECT_EQ(message("(ok synch_see)"), ServerMessage(Ok{"synch_see", {}}));
  EXPECT_EQ(message("(ok compression 1)"), ServerMessage(Ok{"compression", values("1")}));
  EXPECT_EQ(message("(ok clang (ver 7 8))"), ServerMessage(Ok{"clang", values("(ver 7 8)")}));
  EXPECT_EQ(message("(ok team_names (team l TeamA) (team r TeamB))"),
            ServerMessage(Ok{"team_names", values("(team l TeamA) (team r TeamB)")}));
  EXPECT_EQ(message("(error illegal_command_form)"),
            ServerMessage(Error{"illegal_command_form", {}}));
  EXPECT_EQ(message("(error no team with name X)"),
            ServerMessage(Error{"no", values("team with name X")}));
  EXPECT_EQ(message("(warning message_not_null_terminated)"),
            ServerMessage(Warning{"message_not_null_terminated", {}}));
  EXPECT_EQ(message("(think)"), ServerMessage(Think{}));
}

TEST(ServerMessageTest, ReadsTypeChangesAndScore) {
  EXPECT_EQ(message("(change_player_type 3 5)"),
            ServerMessage(ChangePlayerType{std::nullopt, 3, 5, false}));
  EXPECT_EQ(message("(change_player_type 3)"),
            ServerMessage(ChangePlayerType{std::nullopt, 3, std::nullopt, false}));
  EXPECT_EQ(message("(change_player_type l 1 goalie)"),
            ServerMessage(ChangePlayerType{Side::Left, 1, std::nullopt, true}));
  EXPECT_EQ(message("(score 2999 1 0)"), ServerMessage(Score{2999, 1, 0}));
}

TEST(ServerMessageTest, KeepsParameterMessagesAsValues) {
  const std::string server = "(server_param (audio_cut_dist 50)(auto_mode 0)(back_dash_rate 0.7))";
  EXPECT_EQ(message(server), ServerMessage(ServerParamMessage{*sexpr::read_one(server)}));
  const std::string player = "(player_param (allow_mult_default_type 0)(player_types 18))";
  EXPECT_EQ(message(player), ServerMessage(PlayerParamMessage{*sexpr::read_one(player)}));
  const std::string type =
      "(player_type (id 1)(player_speed_max 1.05)(stamina_inc_max 42.388)(player_decay "
      "0.339996)(dash_power_rate 0.00643533)(kick_rand 4.04541e-05))";
  EXPECT_EQ(message(type), ServerMessage(PlayerTypeMessage{1, *sexpr::read_one(type)}));
}

TEST(ServerMessageTest, RefusesMalformedOrUnknownMessages) {
  for (const std::string& text : {
           ""s,
           "   "s,
           "init"s,
           "(init"s,
           "(see 0)(see 1)"s,
           "(\"see\" 0)"s,
           "((see) 0)"s,
           "(unknown 1 2)"s,
           "(init x 1 play_on)"s,
           "(init l one play_on)"s,
           "(init l 1)"s,
           "(reconnect l)"s,
           "(think now)"s,
           "(ok)"s,
           "(error (nested))"s,
           "(change_player_type x)"s,
           "(change_player_type l 1 keeper)"s,
           "(score 1 2)"s,
           "(player_type (kind 1))"s,
           "(see 0\0 ((b) 1 0))"s,
           std::string(9000, '('),
       }) {
    EXPECT_FALSE(parse_server_message(text)) << text;
  }
}

}  // namespace
}  // namespace hamr::rcss::sensors
