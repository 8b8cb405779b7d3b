#include "rcss/params/player_type.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "rcss/sexpr/reader.hpp"

namespace hamr::rcss::params {
namespace {

// Type 1 as rcssserver 19.0.0 sent it to a v19 client (spec §1.5), one line.
constexpr std::string_view kCapturedType1 =
    "(player_type (id 1)(player_speed_max 1.05)(stamina_inc_max 42.388)(player_decay 0.339996)"
    "(inertia_moment 3.4999)(dash_power_rate 0.00643533)(player_size 0.3)"
    "(kickable_margin 0.620042)(kick_rand 0.0200417)(extra_stamina 55.2881)"
    "(effort_max 0.978848)(effort_min 0.578848)(kick_power_rate 0.027)"
    "(foul_detect_probability 0.5)(catchable_area_l_stretch 1.04737)(unum_far_length 20)"
    "(unum_too_far_length 40)(team_far_length 125.096)(team_too_far_length 125.096)"
    "(player_max_observation_length 125.096)(ball_vel_far_length 20)"
    "(ball_vel_too_far_length 40)(ball_max_observation_length 125.096)"
    "(flag_chg_far_length 20)(flag_chg_too_far_length 40)(flag_max_observation_length 125.096)"
    "(dist_noise_rate 0.0125)(focus_dist_noise_rate 0.0125)(land_dist_noise_rate 0.00125)"
    "(land_focus_dist_noise_rate 0.00125))";

PlayerType captured_type1() {
  PlayerType type = PlayerType::from_defaults(ServerParams());
  type.id = 1;
  type.stamina_inc_max = 42.388;
  type.player_decay = 0.339996;
  type.inertia_moment = 3.4999;
  type.dash_power_rate = 0.00643533;
  type.kickable_margin = 0.620042;
  type.kick_rand = 0.0200417;
  type.extra_stamina = 55.2881;
  type.effort_max = 0.978848;
  type.effort_min = 0.578848;
  type.catchable_area_l_stretch = 1.04737;
  return type;
}

TEST(PlayerTypeTest, DefaultsFollowServerParameters) {
  ServerParams server;
  server.stamina_inc_max = 50.0;
  server.effort_init = 0.9;
  server.dist_noise_rate = 0.02;
  const PlayerType type = PlayerType::from_defaults(server);
  EXPECT_EQ(type.id, 0);
  EXPECT_DOUBLE_EQ(type.stamina_inc_max, 50.0);
  EXPECT_DOUBLE_EQ(type.effort_max, 0.9);
  EXPECT_DOUBLE_EQ(type.dist_noise_rate, 0.02);
  EXPECT_DOUBLE_EQ(type.catchable_area_l_stretch, 1.0);
  EXPECT_EQ(type.team_far_length, std::sqrt(105.0 * 105.0 + 68.0 * 68.0));
  EXPECT_NEAR(type.kickable_area(server), 1.085, 1e-12);
  EXPECT_NEAR(PlayerType::from_defaults(ServerParams()).reachable_speed(ServerParams()), 1.0,
              1e-12);
}

TEST(PlayerTypeTest, MessageMatchesCapturedRcssserverOutputByteForByte) {
  EXPECT_EQ(captured_type1().to_message(19), kCapturedType1);
}

TEST(PlayerTypeTest, OlderClientsGetFewerFields) {
  const PlayerType type = captured_type1();
  const std::string full(kCapturedType1);
  EXPECT_EQ(type.to_message(18), full.substr(0, full.find("(dist_noise")) + ")");
  EXPECT_EQ(type.to_message(14), full.substr(0, full.find("(unum_far_length")) + ")");
  EXPECT_EQ(type.to_message(13),
            "(player_type (id 1)(player_speed_max 1.05)(stamina_inc_max 42.388)"
            "(player_decay 0.339996)(inertia_moment 3.4999)(dash_power_rate 0.00643533)"
            "(player_size 0.3)(kickable_margin 0.620042)(kick_rand 0.0200417)"
            "(extra_stamina 55.2881)(effort_max 0.978848)(effort_min 0.578848))");
}

TEST(PlayerTypeTest, ReadsCapturedMessage) {
  auto value = sexpr::read_one(kCapturedType1);
  ASSERT_TRUE(value);
  auto parsed = PlayerType::from_message(*value);
  ASSERT_TRUE(parsed) << parsed.error();
  EXPECT_EQ(parsed->id, 1);
  EXPECT_DOUBLE_EQ(parsed->player_decay, 0.339996);
  EXPECT_DOUBLE_EQ(parsed->catchable_area_l_stretch, 1.04737);
  EXPECT_DOUBLE_EQ(parsed->team_far_length, 125.096);
  EXPECT_DOUBLE_EQ(parsed->land_focus_dist_noise_rate, 0.00125);
  EXPECT_EQ(parsed->to_message(19), kCapturedType1);
}

TEST(PlayerTypeTest, FromMessageKeepsDefaultsForOlderProtocols) {
  auto value = sexpr::read_one("(player_type (id 3)(player_decay 0.45)(future_field 9))");
  ASSERT_TRUE(value);
  auto parsed = PlayerType::from_message(*value);
  ASSERT_TRUE(parsed) << parsed.error();
  EXPECT_EQ(parsed->id, 3);
  EXPECT_DOUBLE_EQ(parsed->player_decay, 0.45);
  EXPECT_DOUBLE_EQ(parsed->kick_power_rate, 0.027);
  EXPECT_DOUBLE_EQ(parsed->land_dist_noise_rate, 0.00125);
}

TEST(PlayerTypeTest, FromMessageRejectsMalformedMessages) {
  for (std::string_view text : {"(player_type (player_decay 0.4))", "(player_type (id x))",
                                "(player_type (id -1))", "(player_type (id 1)(player_decay fast))",
                                "(player_type (id 1)(player_decay 1 2))", "(player_param (id 1))"}) {
    auto value = sexpr::read_one(text);
    ASSERT_TRUE(value) << text;
    EXPECT_FALSE(PlayerType::from_message(*value)) << text;
  }
}

}  // namespace
}  // namespace hamr::rcss::params
