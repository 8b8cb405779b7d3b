#include "server/match/monitor_client.hpp"

#include <cstdlib>
#include <future>
#include <memory>
#include <thread>

#include <boost/asio/post.hpp>
#include <boost/asio/strand.hpp>
#include <gtest/gtest.h>

#include "tests/server/match/fake_rcss_port.hpp"
#include "tests/server/match/client_bench.hpp"
#include "tests/support/wait.hpp"

namespace hamr::server::match {
namespace {

namespace asio = boost::asio;
using testing::ClientBench;
using testing::FakeRcssPort;
using test_support::run_until;
using namespace std::chrono_literals;

TEST(MonitorClientTest, FollowsAPlayingTeamOnHamrSim) {
  ClientBench bench;
  ASSERT_TRUE(bench.start_sim());
  ASSERT_TRUE(bench.add_team("Beta", 2));
  std::vector<Frame> frames;
  std::optional<std::string> connected;
  auto monitor = bench.monitor(
      bench.player_port(), [&](const Frame& frame) { frames.push_back(frame); },
      [&](const std::string& error) { connected = error; });
  monitor->start();
  ASSERT_TRUE(run_until(bench.io, [&] {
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
}

TEST(MonitorClientTest, GivesUpWhenNobodyAnswers) {
  ClientBench bench;
  FakeRcssPort silent(bench.io);
  std::optional<std::string> connected;
  auto monitor = bench.monitor(
      silent.port(), [](const Frame&) {}, [&](const std::string& error) { connected = error; },
      testing::kImpatient);
  monitor->start();
  ASSERT_TRUE(run_until(bench.io, [&] { return connected.has_value(); }, 5s));
  EXPECT_EQ(*connected, "the server did not answer the monitor");
  ASSERT_TRUE(run_until(bench.io, [&] { return silent.heard().size() == 3; }, 5s));
  EXPECT_EQ(silent.heard(), std::vector<std::string>(3, "(dispinit version 4)"));
  EXPECT_EQ(monitor->frames(), 0U);
}

TEST(MonitorClientTest, ReportsAHostThatIsNoAddress) {
  asio::io_context io;
  std::optional<std::string> connected;
  auto monitor = MonitorClient::create(
      asio::make_strand(io), MonitorClient::Options{"no host", 6000, 10ms, 3},
      [](const Frame&) {}, [&](const std::string& error) { connected = error; });
  monitor->start();
  ASSERT_TRUE(run_until(io, [&] { return connected.has_value(); }, 5s));
  EXPECT_TRUE(connected->starts_with("cannot open a monitor socket to no host: ")) << *connected;
}

// Regression: close() drained "while a datagram is available", which never
// ends while a server keeps sending (a synchronous hamr-sim without players
// runs as fast as it can once kicked off): the test hung in close().
TEST(MonitorClientTest, CloseEndsWhileTheServerKeepsSending) {
  ClientBench bench;
  ASSERT_TRUE(bench.start_sim());
  std::size_t frames = 0;
  auto monitor = bench.monitor(bench.player_port(), [&](const Frame&) { ++frames; });
  monitor->start();
  auto trainer = bench.trainer(bench.trainer_port());
  trainer->send("(start)");
  trainer->start();
  ASSERT_TRUE(run_until(bench.io, [&] { return frames > 200; }));
  monitor->close();
  trainer->close();
  // Runs after close()'s own handler on the same strand.
  auto closed = std::make_shared<std::promise<void>>();
  asio::post(bench.strand, [closed] { closed->set_value(); });
  std::thread runner([&bench] {
    bench.io.restart();
    bench.io.run_for(std::chrono::seconds(30));
  });
  const bool done = closed->get_future().wait_for(20s) == std::future_status::ready;
  if (!done) {
    // The io thread is stuck in close(): nothing can join it.
    ADD_FAILURE() << "close() did not return while the server kept sending";
    std::_Exit(1);
  }
  bench.io.stop();
  runner.join();
}

}  // namespace
}  // namespace hamr::server::match
