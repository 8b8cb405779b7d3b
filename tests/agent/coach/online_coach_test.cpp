#include "agent/coach/online_coach.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <string>

#include "rcss/params/player_params.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "tests/agent/net/fake_server.hpp"

namespace hamr::agent::coach {
namespace {

using std::chrono::milliseconds;

constexpr milliseconds kCoachWait{5000};

// The coach's whole session over the local transport, the server answering
// from a socket other than the welcome name's: every command after the
// init reaches that socket. (Over UDP against hamr-sim:
// tests/server/match.)
TEST(OnlineCoachTest, ChoosesTheTypesOverTheLocalTransport) {
  net::testing::FakeServer server(net::Transport::Local);
  CoachOptions options;
  options.transport = net::Transport::Local;
  options.host = "no-such-host.invalid";
  options.port = server.port();
  options.team = "HAMR";
  options.reply_timeout = kCoachWait;
  auto coach = std::async(std::launch::async, [&] { return choose_player_types(options); });

  EXPECT_EQ(server.receive_init(kCoachWait), "(init HAMR (version 19))");
  server.send("(init l ok)");
  server.send(rcss::params::ServerParams{}.to_message(19));
  rcss::params::PlayerParams player;
  player.player_types = 2;
  server.send(player.to_message(19));
  for (int id = 0; id < 2; ++id) {
    rcss::params::PlayerType type;
    type.id = id;
    server.send(type.to_message(19));
  }
  EXPECT_EQ(server.receive(kCoachWait), "(look)");
  server.send(R"((ok look 0 ((p "HAMR" 1 goalie) -50 0 0 0 0 0) ((p "HAMR" 9) 10 0 0 0 0 0)))");
  // One change_player_type per player, each confirmed before the next.
  for (int i = 0; i < 2; ++i) {
    const auto command = server.receive(kCoachWait);
    ASSERT_TRUE(command) << i;
    ASSERT_EQ(command->rfind("(change_player_type ", 0), 0U) << *command;
    server.send("(ok " + command->substr(1));
  }
  EXPECT_EQ(server.receive(kCoachWait), "(bye)");

  const auto report = coach.get();
  ASSERT_TRUE(report) << report.error();
  EXPECT_EQ(report->side, rcss::Side::Left);
  EXPECT_EQ(report->on_pitch, (std::vector<int>{1, 9}));
  EXPECT_EQ(report->chosen.size(), 2U);
  EXPECT_TRUE(report->refused.empty());
}

}  // namespace
}  // namespace hamr::agent::coach
