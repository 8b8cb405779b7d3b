#include "rcss/params/server_params.hpp"

#include <gtest/gtest.h>

#include "rcss/sexpr/reader.hpp"

namespace hamr::rcss::params {
namespace {

TEST(ServerParamsTest, DefaultsAreRcssserverV19) {
  const ServerParams params;
  EXPECT_EQ(params.port, 6000);
  EXPECT_EQ(params.coach_port, 6001);
  EXPECT_EQ(params.olcoach_port, 6002);
  EXPECT_DOUBLE_EQ(params.ball_decay, 0.94);
  EXPECT_DOUBLE_EQ(params.stamina_capacity, 130600.0);
  EXPECT_EQ(params.say_msg_size, 10);
  EXPECT_FALSE(params.synch_mode);
  EXPECT_TRUE(params.use_offside);
  EXPECT_EQ(params.game_log_fixed_name, "rcssserver");
  EXPECT_EQ(params.half_time_cycles(), 3000);
  EXPECT_EQ(params.extra_half_time_cycles(), 1000);
  EXPECT_NEAR(params.kickable_area(), 1.085, 1e-12);
}

TEST(ServerParamsTest, MessageMatchesCapturedRcssserverOutput) {
  const std::string message = ServerParams().to_message(19);
  EXPECT_EQ(message.rfind("(server_param (audio_cut_dist 50)(auto_mode 0)(back_dash_rate 0.7)"
                          "(back_passes 1)(ball_accel_max 2.7)(ball_decay 0.94)(ball_rand 0.05)"
                          "(ball_size 0.085)(ball_speed_max 3)",
                          0),
            0u);
  EXPECT_TRUE(message.ends_with("(wind_random 0))"));
  EXPECT_EQ(message.find("coach_msg_file"), std::string::npos);
  EXPECT_EQ(message.find("max_monitors"), std::string::npos);
  EXPECT_NE(message.find("(fixed_teamname_l \"\")"), std::string::npos);
}

TEST(ServerParamsTest, OlderClientsGetFewerParameters) {
  const std::string v15 = ServerParams().to_message(15);
  EXPECT_EQ(v15.find("dist_noise_rate"), std::string::npos);
  EXPECT_EQ(v15.find("fixed_teamname_l"), std::string::npos);
  EXPECT_NE(v15.find("red_card_probability"), std::string::npos);
  EXPECT_NE(ServerParams().to_message(ServerParams::kMonitorVersion).find("max_monitors"),
            std::string::npos);
}

TEST(ServerParamsTest, SetsFromOptionText) {
  ServerParams params;
  ASSERT_TRUE(params.set("synch_mode", "true"));
  ASSERT_TRUE(params.set("port", "7000"));
  ASSERT_TRUE(params.set("ball_decay", "0.9"));
  ASSERT_TRUE(params.set("game_log_dir", "\"/tmp/logs\""));
  EXPECT_TRUE(params.synch_mode);
  EXPECT_EQ(params.port, 7000);
  EXPECT_DOUBLE_EQ(params.ball_decay, 0.9);
  EXPECT_EQ(params.game_log_dir, "/tmp/logs");
}

TEST(ServerParamsTest, RejectsUnknownNamesAndBadValues) {
  ServerParams params;
  auto unknown = params.set("warp_speed", "1");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error(), "unknown parameter warp_speed");
  EXPECT_FALSE(params.set("port", "60.5"));
  EXPECT_FALSE(params.set("synch_mode", "maybe"));
  EXPECT_FALSE(params.set("ball_decay", "fast"));
  EXPECT_EQ(params.port, 6000);
}

TEST(ServerParamsTest, ReadsItsOwnMessage) {
  ServerParams original;
  original.half_time = 10;
  original.ball_decay = 0.5;
  original.fixed_teamname_l = "Left";
  auto value = sexpr::read_one(original.to_message(19));
  ASSERT_TRUE(value);
  auto parsed = ServerParams::from_message(*value);
  ASSERT_TRUE(parsed) << parsed.error();
  EXPECT_EQ(parsed->half_time, 10);
  EXPECT_DOUBLE_EQ(parsed->ball_decay, 0.5);
  EXPECT_EQ(parsed->fixed_teamname_l, "Left");
  EXPECT_EQ(parsed->to_message(19), original.to_message(19));
}

TEST(ServerParamsTest, FromMessageSkipsUnknownAndRejectsWrongTypes) {
  auto unknown = sexpr::read_one("(server_param (future_param 3)(port 6500))");
  ASSERT_TRUE(unknown);
  auto parsed = ServerParams::from_message(*unknown);
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->port, 6500);

  auto wrong = sexpr::read_one("(server_param (port abc))");
  ASSERT_TRUE(wrong);
  EXPECT_FALSE(ServerParams::from_message(*wrong));
}

}  // namespace
}  // namespace hamr::rcss::params
