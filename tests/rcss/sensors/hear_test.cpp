#include "rcss/sensors/hear.hpp"

#include <gtest/gtest.h>

#include "rcss/sexpr/document.hpp"
#include "rcss/sexpr/reader.hpp"

namespace hamr::rcss::sensors {
namespace {

Hear hear(std::string_view text) {
  sexpr::Document document;
  auto value = document.read_one(text);
  EXPECT_TRUE(value) << text;
  auto parsed = parse_hear(*value);
  EXPECT_TRUE(parsed) << text << ": " << (parsed ? "" : parsed.error().message);
  return parsed ? *parsed : Hear{};
}

Hear expected(int time, HearSource source, std::string message) {
  Hear h;
  h.time = time;
  h.source = source;
  h.message = std::move(message);
  return h;
}

TEST(HearTest, ReadsRefereeTrainerAndSelf) {
  EXPECT_EQ(hear("(hear 0 referee kick_off_l)"), expected(0, HearSource::Referee, "kick_off_l"));
  EXPECT_EQ(hear("(hear 3000 referee goal_l_1)"), expected(3000, HearSource::Referee, "goal_l_1"));
  EXPECT_EQ(hear("(hear 0 referee training Keepaway 1)"),
            expected(0, HearSource::Referee, "training Keepaway 1"));
  EXPECT_EQ(hear("(hear 12 coach \"go team\")"), expected(12, HearSource::Trainer, "go team"));
  EXPECT_EQ(hear("(hear 12 self \"pass\")"), expected(12, HearSource::Self, "pass"));
}

TEST(HearTest, ReadsOnlineCoachClang) {
  Hear left = expected(0, HearSource::OnlineCoachLeft, "(freeform \"hi all\")");
  left.clang = *sexpr::read_one("(freeform \"hi all\")");
  EXPECT_EQ(hear("(hear 0 online_coach_left (freeform \"hi all\"))"), left);
  Hear unsupported = expected(5, HearSource::OnlineCoachRight, "(unsupported_clang)");
  unsupported.clang = *sexpr::read_one("(unsupported_clang)");
  EXPECT_EQ(hear("(hear 5 online_coach_right (unsupported_clang))"), unsupported);
}

TEST(HearTest, ReadsCompleteAndPartialPlayerMessages) {
  Hear ally = expected(57, HearSource::Teammate, "pass to 7");
  ally.direction = -45;
  ally.unum = 3;
  EXPECT_EQ(hear("(hear 57 -45 our 3 \"pass to 7\")"), ally);
  Hear opponent = expected(57, HearSource::Opponent, "x");
  opponent.direction = 120;
  EXPECT_EQ(hear("(hear 57 120 opp \"x\")"), opponent);
  Hear partial_ally = expected(8, HearSource::Teammate, "");
  partial_ally.partial = true;
  partial_ally.unum = 10;
  EXPECT_EQ(hear("(hear 8 our 10)"), partial_ally);
  Hear partial_opp = expected(8, HearSource::Opponent, "");
  partial_opp.partial = true;
  EXPECT_EQ(hear("(hear 8 opp)"), partial_opp);
}

TEST(HearTest, ReadsOldAndCoachForms) {
  Hear v7 = expected(20, HearSource::Player, "hello");
  v7.direction = 30;
  EXPECT_EQ(hear("(hear 20 30 \"hello\")"), v7);
  Hear v6 = expected(20, HearSource::Player, "hello there");
  v6.direction = -30;
  EXPECT_EQ(hear("(hear 20 -30 hello there)"), v6);
  Hear named = expected(31, HearSource::NamedPlayer, "msg");
  named.team = "TeamA";
  named.unum = 4;
  EXPECT_EQ(hear("(hear 31 (p \"TeamA\" 4) \"msg\")"), named);
  EXPECT_EQ(hear("(hear referee 15 play_on)"), expected(15, HearSource::Referee, "play_on"));
}

TEST(HearTest, RefusesMalformedMessages) {
  for (const char* text : {
           "(hear)",
           "(hear 1)",
           "(hear x referee play_on)",
           "(hear 1 stranger \"hi\")",
           "(hear 1 referee)",
           "(hear 1 our)",
           "(hear 1 our 3 4)",
           "(hear 1 opp 2)",
           "(hear 1 30 our \"x\")",
           "(hear 1 30 opp)",
           "(hear 1 30)",
           "(hear 1 (p \"T\") \"x\")",
           "(see 1 referee play_on)",
       }) {
    sexpr::Document document;
    auto value = document.read_one(text);
    ASSERT_TRUE(value) << text;
    EXPECT_FALSE(parse_hear(*value)) << text;
  }
}

}  // namespace
}  // namespace hamr::rcss::sensors
