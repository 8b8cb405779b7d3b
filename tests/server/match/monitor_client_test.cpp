#include "server/match/monitor_client.hpp"

#include <cstdlib>
#include <future>
#include <memory>
#include <thread>

#include <boost/asio/ip/udp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>
#include <gtest/gtest.h>

#include "server/match/trainer_client.hpp"
#include "tests/server/match/hamr_sim_process.hpp"
#include "tests/support/wait.hpp"

namespace hamr::server::match {
namespace {

namespace asio = boost::asio;
using testing::HamrSimProcess;
using test_support::run_until;
using namespace std::chrono_literals;

TEST(MonitorClientTest, FollowsAPlayingTeamOnHamrSim) {
  HamrSimProcess sim;
  ASSERT_TRUE(sim.start());
  auto team = test_support::ChildProcess::spawn(
      {HAMR_TEST_TEAM_PATH, "Beta", std::to_string(sim.player_port), "2"});
  ASSERT_TRUE(team);
  asio::io_context io;
  std::vector<Frame> frames;
  std::optional<std::string> connected;
  auto monitor = MonitorClient::create(
      asio::make_strand(io), MonitorClient::Options{"127.0.0.1", sim.player_port, 100ms, 50},
      [&](const Frame& frame) { frames.push_back(frame); },
      [&](const std::string& error) { connected = error; });
  monitor->start();
  ASSERT_TRUE(run_until(io, [&] {
    return !frames.empty() && frames.back().players.size() == 2;
  }));
  ASSERT_TRUE(connected);
  EXPECT_EQ(*connected, "");
  const Frame& frame = frames.back();
  EXPECT_EQ(frame.left_team, "Beta");
  EXPECT_EQ(frame.play_mode, rcss::PlayMode::BeforeKickOff);
  EXPECT_EQ(frame.players[0].side, rcss::Side::Left);
  EXPECT_EQ(frame.players[0].unum, 1);
  EXPECT_TRUE(frame.players[0].goalie);
  EXPECT_EQ(frame.players[1].unum, 2);
  EXPECT_FALSE(frame.players[1].goalie);
  ASSERT_TRUE(frame.players[1].stamina);
  EXPECT_GT(*frame.players[1].stamina, 0.0);
  for (std::size_t i = 1; i < frames.size(); ++i) {
    EXPECT_GE(frames[i].cycle, frames[i - 1].cycle);
  }
  EXPECT_EQ(monitor->bad_datagrams(), 0U);
  monitor->close();
  io.restart();
  io.poll();
}

TEST(MonitorClientTest, GivesUpWhenNobodyAnswers) {
  asio::io_context io;
  // A bound socket that never answers: the port exists, nobody speaks.
  asio::ip::udp::socket silent(io, asio::ip::udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  std::optional<std::string> connected;
  auto monitor = MonitorClient::create(
      asio::make_strand(io),
      MonitorClient::Options{"127.0.0.1", silent.local_endpoint().port(), 10ms, 3},
      [](const Frame&) {}, [&](const std::string& error) { connected = error; });
  monitor->start();
  ASSERT_TRUE(run_until(io, [&] { return connected.has_value(); }, 5s));
  EXPECT_FALSE(connected->empty());
  EXPECT_EQ(monitor->frames(), 0U);
}

// Regression: close() drained "while a datagram is available", which never
// ends while a server keeps sending (a synchronous hamr-sim without players
// runs as fast as it can once kicked off): the test hung in close().
TEST(MonitorClientTest, CloseEndsWhileTheServerKeepsSending) {
  HamrSimProcess sim;
  ASSERT_TRUE(sim.start());
  asio::io_context io;
  auto strand = asio::make_strand(io);
  std::size_t frames = 0;
  auto monitor = MonitorClient::create(
      strand, MonitorClient::Options{"127.0.0.1", sim.player_port, 100ms, 50},
      [&](const Frame&) { ++frames; }, [](const std::string&) {});
  monitor->start();
  auto trainer = TrainerClient::create(
      strand, TrainerClient::Options{"127.0.0.1", sim.trainer_port, 100ms, 50},
      [](const std::string&) {});
  trainer->send("(start)");
  trainer->start();
  ASSERT_TRUE(run_until(io, [&] { return frames > 200; }));
  monitor->close();
  trainer->close();
  // Runs after close()'s own handler on the same strand.
  auto closed = std::make_shared<std::promise<void>>();
  asio::post(strand, [closed] { closed->set_value(); });
  std::thread runner([&io] {
    io.restart();
    io.run_for(std::chrono::seconds(30));
  });
  const bool done = closed->get_future().wait_for(20s) == std::future_status::ready;
  if (!done) {
    // The io thread is stuck in close(): nothing can join it.
    ADD_FAILURE() << "close() did not return while the server kept sending";
    std::_Exit(1);
  }
  io.stop();
  runner.join();
}

}  // namespace
}  // namespace hamr::server::match
