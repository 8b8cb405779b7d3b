#include "rcss/params/player_params.hpp"

#include <gtest/gtest.h>

#include "rcss/sexpr/reader.hpp"

namespace hamr::rcss::params {
namespace {

// Captured from rcssserver 19.0.0 with default options (spec §1.4).
constexpr std::string_view kCapturedV19 =
    "(player_param (allow_mult_default_type 0)(catchable_area_l_stretch_max 1.3)"
    "(catchable_area_l_stretch_min 1)(dash_power_rate_delta_max 0)(dash_power_rate_delta_min 0)"
    "(effort_max_delta_factor -0.004)(effort_min_delta_factor -0.004)"
    "(extra_stamina_delta_max 50)(extra_stamina_delta_min 0)"
    "(foul_detect_probability_delta_factor 0)(inertia_moment_delta_factor 25)"
    "(kick_power_rate_delta_max 0)(kick_power_rate_delta_min 0)(kick_rand_delta_factor 1)"
    "(kickable_margin_delta_max 0.1)(kickable_margin_delta_min -0.1)"
    "(new_dash_power_rate_delta_max 0.0008)(new_dash_power_rate_delta_min -0.0012)"
    "(new_stamina_inc_max_delta_factor -6000)(player_decay_delta_max 0.1)"
    "(player_decay_delta_min -0.1)(player_size_delta_factor -100)"
    "(player_speed_max_delta_max 0)(player_speed_max_delta_min 0)(player_types 18)(pt_max 1)"
    "(random_seed 1797289217)(stamina_inc_max_delta_factor 0)(subs_max 3))";

TEST(PlayerParamsTest, DefaultsAreRcssserverV19) {
  const PlayerParams params;
  EXPECT_EQ(params.player_types, 18);
  EXPECT_EQ(params.subs_max, 3);
  EXPECT_EQ(params.pt_max, 1);
  EXPECT_EQ(params.random_seed, -1);
  EXPECT_FALSE(params.allow_mult_default_type);
  EXPECT_DOUBLE_EQ(params.player_decay_delta_min, -0.1);
  EXPECT_DOUBLE_EQ(params.new_dash_power_rate_delta_min, -0.0012);
  EXPECT_DOUBLE_EQ(params.new_stamina_inc_max_delta_factor, -6000.0);
  EXPECT_DOUBLE_EQ(params.catchable_area_l_stretch_max, 1.3);
}

TEST(PlayerParamsTest, MessageMatchesCapturedRcssserverOutputByteForByte) {
  PlayerParams params;
  params.random_seed = 1797289217;
  EXPECT_EQ(params.to_message(19), kCapturedV19);
}

TEST(PlayerParamsTest, OlderClientsGetFewerParameters) {
  PlayerParams params;
  const std::string v13 = params.to_message(13);
  EXPECT_EQ(v13.find("kick_power_rate_delta_max"), std::string::npos);
  EXPECT_EQ(v13.find("catchable_area_l_stretch"), std::string::npos);
  EXPECT_NE(v13.find("(allow_mult_default_type 0)"), std::string::npos);
  const std::string v11 = params.to_message(11);
  EXPECT_EQ(v11.find("allow_mult_default_type"), std::string::npos);
  EXPECT_NE(v11.find("(random_seed -1)"), std::string::npos);
  EXPECT_TRUE(v11.starts_with("(player_param (dash_power_rate_delta_max 0)"));
  EXPECT_EQ(params.to_message(14), params.to_message(19));
}

TEST(PlayerParamsTest, SetsFromOptionText) {
  PlayerParams params;
  ASSERT_TRUE(params.set("pt_max", "2"));
  ASSERT_TRUE(params.set("allow_mult_default_type", "on"));
  ASSERT_TRUE(params.set("player_decay_delta_max", "0.25"));
  ASSERT_TRUE(params.set("random_seed", "-7"));
  EXPECT_EQ(params.pt_max, 2);
  EXPECT_TRUE(params.allow_mult_default_type);
  EXPECT_DOUBLE_EQ(params.player_decay_delta_max, 0.25);
  EXPECT_EQ(params.random_seed, -7);
}

TEST(PlayerParamsTest, RejectsUnknownNamesAndBadValues) {
  PlayerParams params;
  auto unknown = params.set("player_wings", "2");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error(), "unknown parameter player_wings");
  auto bad = params.set("subs_max", "3.5");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error(), "bad value '3.5' for subs_max (expects an integer)");
  EXPECT_FALSE(params.set("allow_mult_default_type", "yes"));
  EXPECT_FALSE(params.set("kick_rand_delta_factor", "high"));
  EXPECT_EQ(params.subs_max, 3);
  EXPECT_DOUBLE_EQ(params.kick_rand_delta_factor, 1.0);
  EXPECT_TRUE(PlayerParams::has("subs_max"));
  EXPECT_FALSE(PlayerParams::has("port"));
}

TEST(PlayerParamsTest, ReadsCapturedMessage) {
  auto value = sexpr::read_one(kCapturedV19);
  ASSERT_TRUE(value);
  auto parsed = PlayerParams::from_message(*value);
  ASSERT_TRUE(parsed) << parsed.error();
  EXPECT_EQ(parsed->random_seed, 1797289217);
  EXPECT_EQ(parsed->player_types, 18);
  EXPECT_DOUBLE_EQ(parsed->effort_max_delta_factor, -0.004);
  EXPECT_EQ(parsed->to_message(19), kCapturedV19);
}

TEST(PlayerParamsTest, FromMessageSkipsUnknownAndRejectsMalformed) {
  auto unknown = sexpr::read_one("(player_param (future_param 3)(pt_max 4))");
  ASSERT_TRUE(unknown);
  auto parsed = PlayerParams::from_message(*unknown);
  ASSERT_TRUE(parsed) << parsed.error();
  EXPECT_EQ(parsed->pt_max, 4);

  auto wrong_type = sexpr::read_one("(player_param (pt_max many))");
  ASSERT_TRUE(wrong_type);
  EXPECT_FALSE(PlayerParams::from_message(*wrong_type));

  auto not_pair = sexpr::read_one("(player_param (pt_max 1 2))");
  ASSERT_TRUE(not_pair);
  EXPECT_FALSE(PlayerParams::from_message(*not_pair));

  auto other = sexpr::read_one("(server_param (pt_max 1))");
  ASSERT_TRUE(other);
  EXPECT_FALSE(PlayerParams::from_message(*other));
}

}  // namespace
}  // namespace hamr::rcss::params
