#include "rcss/commands/player_command.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace hamr::rcss::commands {
namespace {

// Parses a datagram that must be fully valid and hold exactly one command.
PlayerCommand only(std::string_view text) {
  auto parsed = parse_player_commands(text);
  EXPECT_FALSE(parsed.error) << text << " failed at " << parsed.error->offset;
  EXPECT_EQ(parsed.commands.size(), 1u) << text;
  return parsed.commands.empty() ? PlayerCommand{Bye{}} : parsed.commands.front();
}

// The error offset of a datagram that must fail.
std::size_t error_offset(std::string_view text) {
  auto parsed = parse_player_commands(text);
  EXPECT_TRUE(parsed.error) << text;
  if (!parsed.error) {
    return std::string_view::npos;
  }
  EXPECT_EQ(parsed.error->token, "illegal_command_form");
  EXPECT_EQ(parsed.error->reply(), "(error illegal_command_form)");
  return parsed.error->offset;
}

TEST(PlayerCommandTest, ParsesDashForms) {
  EXPECT_EQ(only("(dash 100)"), PlayerCommand(Dash{100.0, std::nullopt}));
  EXPECT_EQ(only("(dash 80.5 -90)"), PlayerCommand(Dash{80.5, -90.0}));
  EXPECT_EQ(only("(dash -.5 1e2)"), PlayerCommand(Dash{-0.5, 100.0}));
  EXPECT_EQ(only("(dash +1.5E-1 0)"), PlayerCommand(Dash{0.15, 0.0}));
}

TEST(PlayerCommandTest, ParsesBipedalDashInEitherOrder) {
  EXPECT_EQ(only("(dash (l 100 0) (r 50 30))"),
            PlayerCommand(BipedalDash{LegDash{100, 0}, LegDash{50, 30}}));
  EXPECT_EQ(only("(dash (r 50 30)(left 100 0))"),
            PlayerCommand(BipedalDash{LegDash{100, 0}, LegDash{50, 30}}));
  EXPECT_EQ(only("(dash (l 10 -20))"), PlayerCommand(BipedalDash{LegDash{10, -20}, std::nullopt}));
  EXPECT_EQ(only("(dash (right 10 -20))"),
            PlayerCommand(BipedalDash{std::nullopt, LegDash{10, -20}}));
  error_offset("(dash (l 1 2) (l 3 4))");
  error_offset("(dash (l 1))");
  error_offset("(dash ())");
}

TEST(PlayerCommandTest, ParsesEveryCommand) {
  EXPECT_EQ(only("(turn 30)"), PlayerCommand(Turn{30}));
  EXPECT_EQ(only("(turn_neck -45.5)"), PlayerCommand(TurnNeck{-45.5}));
  EXPECT_EQ(only("(kick 50 0)"), PlayerCommand(Kick{50, 0}));
  EXPECT_EQ(only("(long_kick 100 10)"), PlayerCommand(LongKick{100, 10}));
  EXPECT_EQ(only("(tackle 30)"), PlayerCommand(Tackle{30, std::nullopt}));
  EXPECT_EQ(only("(tackle 30 on)"), PlayerCommand(Tackle{30, true}));
  EXPECT_EQ(only("(tackle -30 false)"), PlayerCommand(Tackle{-30, false}));
  EXPECT_EQ(only("(tackle 0 true)"), PlayerCommand(Tackle{0, true}));
  EXPECT_EQ(only("(tackle 0 off)"), PlayerCommand(Tackle{0, false}));
  EXPECT_EQ(only("(catch -45)"), PlayerCommand(Catch{-45}));
  EXPECT_EQ(only("(move -10 0)"), PlayerCommand(Move{-10, 0}));
  EXPECT_EQ(only("(change_view wide)"), PlayerCommand(ChangeView{ViewWidth::Wide, std::nullopt}));
  EXPECT_EQ(only("(change_view narrow low)"),
            PlayerCommand(ChangeView{ViewWidth::Narrow, ViewQuality::Low}));
  EXPECT_EQ(only("(change_view normal high)"),
            PlayerCommand(ChangeView{ViewWidth::Normal, ViewQuality::High}));
  EXPECT_EQ(only("(pointto 10 -30)"), PlayerCommand(PointTo{PointTo::Target{10, -30}}));
  EXPECT_EQ(only("(pointto off)"), PlayerCommand(PointTo{}));
  EXPECT_EQ(only("(change_focus 5 -10)"), PlayerCommand(ChangeFocus{5, -10}));
  EXPECT_EQ(only("(synch_see)"), PlayerCommand(SynchSee{}));
  EXPECT_EQ(only("(gaussian_see)"), PlayerCommand(GaussianSee{}));
  EXPECT_EQ(only("(sense_body)"), PlayerCommand(SenseBody{}));
  EXPECT_EQ(only("(score)"), PlayerCommand(Score{}));
  EXPECT_EQ(only("(clang (ver 7 8))"), PlayerCommand(Clang{7, 8}));
  EXPECT_EQ(only("(compression 3)"), PlayerCommand(Compression{3}));
  EXPECT_EQ(only("(compression -1)"), PlayerCommand(Compression{-1}));
  EXPECT_EQ(only("(done)"), PlayerCommand(Done{}));
  EXPECT_EQ(only("(bye)"), PlayerCommand(Bye{}));
}

TEST(PlayerCommandTest, ParsesAttentionToTargets) {
  using Target = AttentionTo::Target;
  EXPECT_EQ(only("(attentionto off)"), PlayerCommand(AttentionTo{}));
  EXPECT_EQ(only("(attentionto our 5)"),
            PlayerCommand(AttentionTo{Target{TeamRef{TeamSelector::Our, ""}, 5}}));
  EXPECT_EQ(only("(attentionto opp 11)"),
            PlayerCommand(AttentionTo{Target{TeamRef{TeamSelector::Opp, ""}, 11}}));
  EXPECT_EQ(only("(attentionto l 2)"),
            PlayerCommand(AttentionTo{Target{TeamRef{TeamSelector::Left, ""}, 2}}));
  EXPECT_EQ(only("(attentionto right 2)"),
            PlayerCommand(AttentionTo{Target{TeamRef{TeamSelector::Right, ""}, 2}}));
  EXPECT_EQ(only("(attentionto HELIOS_base 7)"),
            PlayerCommand(AttentionTo{Target{TeamRef{TeamSelector::Named, "HELIOS_base"}, 7}}));
  // rcssserver keeps the quotes of a quoted team name (and so never finds it).
  EXPECT_EQ(only("(attentionto \"TeamA\" 7)"),
            PlayerCommand(AttentionTo{Target{TeamRef{TeamSelector::Named, "\"TeamA\""}, 7}}));
  error_offset("(attentionto our 5.0)");
  error_offset("(attentionto our)");
}

TEST(PlayerCommandTest, ParsesEveryEarForm) {
  EXPECT_EQ(only("(ear (on))"), PlayerCommand(Ear{true, std::nullopt, std::nullopt}));
  EXPECT_EQ(only("(ear (off our))"),
            PlayerCommand(Ear{false, TeamRef{TeamSelector::Our, ""}, std::nullopt}));
  EXPECT_EQ(only("(ear (on opp partial))"),
            PlayerCommand(Ear{true, TeamRef{TeamSelector::Opp, ""}, EarMode::Partial}));
  EXPECT_EQ(only("(ear (on l c))"),
            PlayerCommand(Ear{true, TeamRef{TeamSelector::Left, ""}, EarMode::Complete}));
  EXPECT_EQ(only("(ear (off TeamB p))"),
            PlayerCommand(Ear{false, TeamRef{TeamSelector::Named, "TeamB"}, EarMode::Partial}));
  EXPECT_EQ(only("(ear (on complete))"), PlayerCommand(Ear{true, std::nullopt, EarMode::Complete}));
  error_offset("(ear on)");
  error_offset("(ear (maybe))");
  error_offset("(ear (on our partial extra))");
}

TEST(PlayerCommandTest, ParsesQuotedAndUnquotedSay) {
  EXPECT_EQ(only("(say \"hello\")"), PlayerCommand(Say{"hello"}));
  EXPECT_EQ(only("(say \"pass (to) 7 +-*/?<>_.\")"), PlayerCommand(Say{"pass (to) 7 +-*/?<>_."}));
  EXPECT_EQ(only("(say hello)"), PlayerCommand(Say{"hello"}));
  EXPECT_EQ(only("(say hello world)"), PlayerCommand(Say{"hello world"}));
  // A bare word is a STR token too, so `(say  word )` is the ordinary form.
  EXPECT_EQ(only("(say \"a\" )"), PlayerCommand(Say{"a"}));
}

TEST(PlayerCommandTest, UnquotedSayConsumesTheRestOfTheDatagram) {
  auto parsed = parse_player_commands("(turn 10)(say hi)(dash 100)");
  ASSERT_FALSE(parsed.error);
  ASSERT_EQ(parsed.commands.size(), 2u);
  EXPECT_EQ(parsed.commands[0], PlayerCommand(Turn{10}));
  EXPECT_EQ(parsed.commands[1], PlayerCommand(Say{"hi)(dash 100"}));
}

TEST(PlayerCommandTest, UnquotedSayEndsAtTheLastParenthesisOfItsRun) {
  EXPECT_EQ(only("(say (say hi))"), PlayerCommand(Say{"(say hi)"}));
  auto parsed = parse_player_commands("(say hi) \"x");
  ASSERT_TRUE(parsed.error);
  EXPECT_EQ(parsed.error->offset, 9u);
  EXPECT_EQ(parsed.commands, std::vector<PlayerCommand>{Say{"hi"}});
  std::string nested;
  for (int i = 0; i < 1500; ++i) {
    nested += "(say ";
  }
  EXPECT_EQ(error_offset(nested), 5u);
}

TEST(PlayerCommandTest, QuotedSayRefusesCharactersOutsideItsSet) {
  EXPECT_EQ(error_offset("(say \"a,b\")"), 5u);
  EXPECT_EQ(error_offset("(say \"\")"), 5u);
  EXPECT_EQ(error_offset("(say \"hi\" \"there\")"), 10u);
}

TEST(PlayerCommandTest, ParsesSeveralCommandsPerDatagram) {
  auto parsed = parse_player_commands("(turn_neck 30)(kick 50 0)(say \"hi\")");
  ASSERT_FALSE(parsed.error);
  ASSERT_EQ(parsed.commands.size(), 3u);
  EXPECT_EQ(parsed.commands[0], PlayerCommand(TurnNeck{30}));
  EXPECT_EQ(parsed.commands[1], PlayerCommand(Kick{50, 0}));
  EXPECT_EQ(parsed.commands[2], PlayerCommand(Say{"hi"}));
}

TEST(PlayerCommandTest, AcceptsWhitespaceAndTrailingNul) {
  using namespace std::string_literals;
  EXPECT_EQ(only(" \t(dash\n100 \t 20 ) \n"), PlayerCommand(Dash{100, 20}));
  EXPECT_EQ(only("(dash 100)\0"s), PlayerCommand(Dash{100, std::nullopt}));
  // The parser reads a C string: text after a NUL is never seen.
  EXPECT_EQ(only("(dash 100)\0(garbage"s), PlayerCommand(Dash{100, std::nullopt}));
}

TEST(PlayerCommandTest, KeepsCommandsBeforeTheError) {
  auto parsed = parse_player_commands("(dash 100)(turn 30)(kick 100.)(turn 10)");
  ASSERT_TRUE(parsed.error);
  EXPECT_EQ(parsed.error->token, "illegal_command_form");
  EXPECT_EQ(parsed.error->offset, 28u);  // the '.' after 100
  ASSERT_EQ(parsed.commands.size(), 2u);
  EXPECT_EQ(parsed.commands[0], PlayerCommand(Dash{100, std::nullopt}));
  EXPECT_EQ(parsed.commands[1], PlayerCommand(Turn{30}));
}

TEST(PlayerCommandTest, RefusesMalformedDatagrams) {
  EXPECT_EQ(error_offset(""), 0u);
  EXPECT_EQ(error_offset("   "), 3u);
  EXPECT_EQ(error_offset("(dash 100.)"), 9u);
  EXPECT_EQ(error_offset("(dash)"), 5u);
  EXPECT_EQ(error_offset("(dash 1 2 3)"), 10u);
  EXPECT_EQ(error_offset("(dash 100"), 9u);
  EXPECT_EQ(error_offset("dash 100"), 0u);
  EXPECT_EQ(error_offset("(run 100)"), 1u);
  EXPECT_EQ(error_offset("(dashx 100)"), 1u);
  EXPECT_EQ(error_offset("(dash 100abc)"), 6u);
  EXPECT_EQ(error_offset("(dash 1e)"), 6u);
  EXPECT_EQ(error_offset("(turn nan)"), 6u);
  EXPECT_EQ(error_offset("(turn 0x10)"), 6u);
  EXPECT_EQ(error_offset("(compression 1.5)"), 13u);
  EXPECT_EQ(error_offset("(clang (ver 7.0 8))"), 12u);
  EXPECT_EQ(error_offset("(change_view medium)"), 13u);
  EXPECT_EQ(error_offset("(dash 100)\r"), 10u);
  EXPECT_EQ(error_offset("(dash 100))"), 10u);
  EXPECT_EQ(error_offset("(tackle 10 maybe)"), 11u);
  EXPECT_EQ(error_offset("(pointto 10)"), 11u);
  EXPECT_EQ(error_offset("(move 1)"), 7u);
  EXPECT_EQ(error_offset("(say)"), 4u);
}

TEST(PlayerCommandTest, ReadsHugeIntegersWithoutOverflow) {
  EXPECT_EQ(only("(compression 99999999999999999999)"),
            PlayerCommand(Compression{2147483647}));
  EXPECT_EQ(only("(compression -99999999999999999999)"),
            PlayerCommand(Compression{-2147483647 - 1}));
  EXPECT_EQ(only("(dash 12345678901234567890)"),
            PlayerCommand(Dash{12345678901234567890.0, std::nullopt}));
  // Like atof: out-of-range reals become infinities or zero; the simulator
  // clamps them.
  EXPECT_EQ(only("(dash 1e999)"), PlayerCommand(Dash{std::numeric_limits<double>::infinity(),
                                                     std::nullopt}));
  EXPECT_EQ(only("(turn -1.5e400)"), PlayerCommand(Turn{-std::numeric_limits<double>::infinity()}));
  EXPECT_EQ(only("(turn 1e-400)"), PlayerCommand(Turn{0.0}));
  EXPECT_EQ(only("(turn 0.000000000000000000000000000000000000000000000000000000000000000000000000"
                 "00000000000000000000000000000000000000000000000000000000000000000000000000000000"
                 "00000000000000000000000000000000000000000000000000000000000000000000000000000000"
                 "00000000000000000000000000000000000000000000000000000000000000000000000000000000"
                 "000000000000000000000000000000000000000000000000000000000000000000000000000001)"),
            PlayerCommand(Turn{0.0}));
  EXPECT_EQ(only("(turn 0.1e99999999999999999999)"),
            PlayerCommand(Turn{std::numeric_limits<double>::infinity()}));
}

TEST(PlayerCommandTest, RendersCanonicalText) {
  EXPECT_EQ(to_string(Dash{100, std::nullopt}), "(dash 100)");
  EXPECT_EQ(to_string(Dash{80.5, -90}), "(dash 80.5 -90)");
  EXPECT_EQ(to_string(BipedalDash{LegDash{100, 0}, LegDash{50, 30}}),
            "(dash (l 100 0) (r 50 30))");
  EXPECT_EQ(to_string(BipedalDash{std::nullopt, LegDash{1, 2}}), "(dash (r 1 2))");
  EXPECT_EQ(to_string(Turn{30}), "(turn 30)");
  EXPECT_EQ(to_string(TurnNeck{-0.25}), "(turn_neck -0.25)");
  EXPECT_EQ(to_string(Kick{50, 1e-7}), "(kick 50 1e-07)");
  EXPECT_EQ(to_string(LongKick{1, 2}), "(long_kick 1 2)");
  EXPECT_EQ(to_string(Tackle{30, std::nullopt}), "(tackle 30)");
  EXPECT_EQ(to_string(Tackle{30, true}), "(tackle 30 on)");
  EXPECT_EQ(to_string(Tackle{30, false}), "(tackle 30 off)");
  EXPECT_EQ(to_string(Catch{-45}), "(catch -45)");
  EXPECT_EQ(to_string(Move{-10, 0.1}), "(move -10 0.1)");
  EXPECT_EQ(to_string(Say{"hello"}), "(say \"hello\")");
  EXPECT_EQ(to_string(AttentionTo{}), "(attentionto off)");
  EXPECT_EQ(to_string(AttentionTo{AttentionTo::Target{TeamRef{TeamSelector::Left, ""}, 3}}),
            "(attentionto l 3)");
  EXPECT_EQ(to_string(AttentionTo{AttentionTo::Target{TeamRef{TeamSelector::Named, "X"}, 3}}),
            "(attentionto X 3)");
  EXPECT_EQ(to_string(ChangeView{ViewWidth::Wide, std::nullopt}), "(change_view wide)");
  EXPECT_EQ(to_string(ChangeView{ViewWidth::Narrow, ViewQuality::Low}), "(change_view narrow low)");
  EXPECT_EQ(to_string(PointTo{}), "(pointto off)");
  EXPECT_EQ(to_string(PointTo{PointTo::Target{10, -30}}), "(pointto 10 -30)");
  EXPECT_EQ(to_string(ChangeFocus{5, -10}), "(change_focus 5 -10)");
  EXPECT_EQ(to_string(Ear{true, std::nullopt, std::nullopt}), "(ear (on))");
  EXPECT_EQ(to_string(Ear{false, TeamRef{TeamSelector::Opp, ""}, EarMode::Partial}),
            "(ear (off opp partial))");
  EXPECT_EQ(to_string(Ear{true, TeamRef{TeamSelector::Right, ""}, EarMode::Complete}),
            "(ear (on r complete))");
  EXPECT_EQ(to_string(SynchSee{}), "(synch_see)");
  EXPECT_EQ(to_string(GaussianSee{}), "(gaussian_see)");
  EXPECT_EQ(to_string(SenseBody{}), "(sense_body)");
  EXPECT_EQ(to_string(Score{}), "(score)");
  EXPECT_EQ(to_string(Clang{7, 8}), "(clang (ver 7 8))");
  EXPECT_EQ(to_string(PlayerCommand{Compression{9}}), "(compression 9)");
  EXPECT_EQ(to_string(PlayerCommand{Done{}}), "(done)");
  EXPECT_EQ(to_string(PlayerCommand{Bye{}}), "(bye)");
}

TEST(PlayerCommandTest, RoundTripsThroughText) {
  const std::vector<PlayerCommand> commands = {
      Dash{100, std::nullopt},
      Dash{33.333333333333336, -179.99},
      BipedalDash{LegDash{100, 0}, LegDash{-50, 30}},
      BipedalDash{LegDash{1.5, 2.25}, std::nullopt},
      Turn{-180},
      TurnNeck{0.1},
      Kick{100, 1e-300},
      LongKick{1e20, -0.0},
      Tackle{12.5, true},
      Tackle{-90, std::nullopt},
      Catch{45},
      Move{-52.5, 34},
      Say{"pass to 7 (now)"},
      AttentionTo{},
      AttentionTo{AttentionTo::Target{TeamRef{TeamSelector::Opp, ""}, 9}},
      AttentionTo{AttentionTo::Target{TeamRef{TeamSelector::Named, "Team-A_1"}, 1}},
      ChangeView{ViewWidth::Normal, ViewQuality::High},
      PointTo{PointTo::Target{3.14159, 2.71828}},
      PointTo{},
      ChangeFocus{40, -45},
      Ear{false, TeamRef{TeamSelector::Left, ""}, EarMode::Complete},
      Ear{true, TeamRef{TeamSelector::Named, "Rivals"}, std::nullopt},
      SynchSee{},
      GaussianSee{},
      SenseBody{},
      Score{},
      Clang{-1, 2147483647},
      Compression{0},
      Done{},
      Bye{},
  };
  std::string datagram;
  for (const auto& command : commands) {
    const std::string text = to_string(command);
    EXPECT_EQ(only(text), command) << text;
    datagram += text;
  }
  auto all = parse_player_commands(datagram);
  EXPECT_FALSE(all.error);
  EXPECT_EQ(all.commands, commands);
}

}  // namespace
}  // namespace hamr::rcss::commands
