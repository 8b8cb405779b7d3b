#include "sim/match/options.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hamr::sim::match {
namespace {

TEST(OptionsTest, DefaultsAreRcssserversAndLoopback) {
  const auto options = parse_options({});
  ASSERT_TRUE(options.has_value());
  EXPECT_EQ(options->server.port, 6000);
  EXPECT_FALSE(options->server.synch_mode);
  EXPECT_EQ(options->bind_address, "127.0.0.1");
  EXPECT_FALSE(options->local_sockets);
  EXPECT_EQ(options->synch_timeout_ms, 200);
  EXPECT_FALSE(options->seed.has_value());
  EXPECT_FALSE(options->help);
}

TEST(OptionsTest, AcceptsEveryRcssserverSpelling) {
  const auto options = parse_options({"server::synch_mode=true", "--server::port=7000",
                                      "-server::coach_port", "7001", "--server::half_time", "20",
                                      "player::pt_max=2"});
  ASSERT_TRUE(options.has_value()) << options.error();
  EXPECT_TRUE(options->server.synch_mode);
  EXPECT_EQ(options->server.port, 7000);
  EXPECT_EQ(options->server.coach_port, 7001);
  EXPECT_EQ(options->server.half_time, 20);
  EXPECT_EQ(options->player.pt_max, 2);
}

TEST(OptionsTest, BooleanWithoutValueMeansTrue) {
  const auto options = parse_options({"server::auto_mode", "server::synch_mode"});
  ASSERT_TRUE(options.has_value()) << options.error();
  EXPECT_TRUE(options->server.auto_mode);
  EXPECT_TRUE(options->server.synch_mode);
}

TEST(OptionsTest, OwnOptions) {
  const auto options =
      parse_options({"hamr::bind_address=0.0.0.0", "hamr::seed=42",
                     "server::synch_timeout_ms=50", "hamr::result_file=/tmp/r.json", "--help"});
  ASSERT_TRUE(options.has_value()) << options.error();
  EXPECT_EQ(options->bind_address, "0.0.0.0");
  EXPECT_EQ(options->seed, 42U);
  EXPECT_EQ(options->synch_timeout_ms, 50);
  EXPECT_EQ(options->result_file, "/tmp/r.json");
  EXPECT_TRUE(options->help);
}

TEST(OptionsTest, LocalSocketsIsABoolean) {
  const auto given = parse_options({"hamr::local_sockets=true"});
  ASSERT_TRUE(given.has_value()) << given.error();
  EXPECT_TRUE(given->local_sockets);
  const auto bare = parse_options({"hamr::local_sockets", "server::synch_mode"});
  ASSERT_TRUE(bare.has_value()) << bare.error();
  EXPECT_TRUE(bare->local_sockets);
  const auto bad = parse_options({"hamr::local_sockets=maybe"});
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().find("hamr::local_sockets"), std::string::npos) << bad.error();
}

TEST(OptionsTest, ErrorsNameTheArgument) {
  const auto unknown = parse_options({"server::no_such_thing=1"});
  ASSERT_FALSE(unknown.has_value());
  EXPECT_NE(unknown.error().find("no_such_thing"), std::string::npos);

  const auto bad = parse_options({"server::port=abc"});
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().find("port"), std::string::npos);

  const auto missing = parse_options({"server::port"});
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error(), "option server::port needs a value");

  const auto stray = parse_options({"port=6000"});
  ASSERT_FALSE(stray.has_value());
  EXPECT_EQ(stray.error(), "unknown argument 'port=6000' (see --help)");

  EXPECT_FALSE(parse_options({"server::synch_timeout_ms=0"}).has_value());
  EXPECT_FALSE(parse_options({"hamr::seed=-1"}).has_value());
  EXPECT_FALSE(parse_options({"hamr::nothing=1"}).has_value());
}

TEST(OptionsTest, CheckOptionsParsesWithTheSameRules) {
  // Issue 9: the manager asks hamr-sim about a match's options before it
  // starts the match (server::drop_ball_time=abc used to fail the match
  // later, its reason only in server.log).
  const auto fine = parse_options({"--check-options", "server::drop_ball_time=100"});
  ASSERT_TRUE(fine.has_value()) << fine.error();
  EXPECT_TRUE(fine->check_only);
  EXPECT_EQ(fine->server.drop_ball_time, 100);
  EXPECT_FALSE(parse_options({}).value().check_only);
  const auto bad = parse_options({"--check-options", "server::drop_ball_time=abc"});
  ASSERT_FALSE(bad.has_value());
  EXPECT_EQ(bad.error(), "bad value 'abc' for drop_ball_time (expects an integer)");
}

TEST(OptionsTest, HelpListsEveryParameterWithItsDefault) {
  const std::string help = options_help();
  EXPECT_NE(help.find("server::synch_timeout_ms"), std::string::npos);
  EXPECT_NE(help.find("hamr::bind_address"), std::string::npos);
  // Names padded to 34 columns, then the default as rcssserver prints it.
  const auto line = [](std::string name, std::string value) {
    return "  server::" + name + std::string(35 - name.size(), ' ') + value + "\n";
  };
  EXPECT_NE(help.find(line("port", "6000")), std::string::npos);
  EXPECT_NE(help.find(line("ball_decay", "0.94")), std::string::npos);
  EXPECT_NE(help.find(line("synch_mode", "false")), std::string::npos);
  EXPECT_NE(help.find(line("game_log_dir", "'./'")), std::string::npos);
  EXPECT_NE(help.find("player::pt_max"), std::string::npos);
}

}  // namespace
}  // namespace hamr::sim::match
