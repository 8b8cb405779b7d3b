#include "server/match/trainer_client.hpp"

#include <algorithm>

#include <boost/asio/strand.hpp>
#include <gtest/gtest.h>

#include "server/match/monitor_client.hpp"
#include "tests/server/match/hamr_sim_process.hpp"
#include "tests/support/wait.hpp"

namespace hamr::server::match {
namespace {

namespace asio = boost::asio;
using testing::HamrSimProcess;
using test_support::run_until;
using namespace std::chrono_literals;

bool has_reply(const std::vector<std::string>& replies, const std::string& text) {
  return std::find(replies.begin(), replies.end(), text) != replies.end();
}

TEST(TrainerClientTest, StartKicksOffOnHamrSim) {
  HamrSimProcess sim;
  ASSERT_TRUE(sim.start());
  asio::io_context io;
  auto strand = asio::make_strand(io);
  std::vector<std::string> replies;
  std::vector<Frame> frames;
  auto monitor = MonitorClient::create(
      strand, MonitorClient::Options{"127.0.0.1", sim.player_port, 100ms, 50},
      [&](const Frame& frame) { frames.push_back(frame); }, [](const std::string&) {});
  monitor->start();
  auto trainer = TrainerClient::create(
      strand, TrainerClient::Options{"127.0.0.1", sim.trainer_port, 100ms, 50},
      [&](const std::string& reply) { replies.push_back(reply); });
  // Queued until the server accepted the trainer.
  trainer->send("(start)");
  trainer->start();
  ASSERT_TRUE(run_until(io, [&] { return has_reply(replies, "(ok start)"); })) << replies.size();
  EXPECT_TRUE(trainer->connected());
  EXPECT_EQ(replies.front(), "(init ok)");
  ASSERT_TRUE(run_until(io, [&] {
    return !frames.empty() && frames.back().play_mode != rcss::PlayMode::BeforeKickOff;
  }));
  EXPECT_EQ(frames.back().play_mode, rcss::PlayMode::KickOffL);
  trainer->close();
  monitor->close();
  io.restart();
  io.poll();
}

TEST(TrainerClientTest, DisconnectsAPlayer) {
  HamrSimProcess sim;
  ASSERT_TRUE(sim.start());
  auto team = test_support::ChildProcess::spawn(
      {HAMR_TEST_TEAM_PATH, "Beta", std::to_string(sim.player_port), "2"});
  ASSERT_TRUE(team);
  asio::io_context io;
  auto strand = asio::make_strand(io);
  std::vector<std::string> replies;
  std::size_t on_field = 0;
  auto monitor = MonitorClient::create(
      strand, MonitorClient::Options{"127.0.0.1", sim.player_port, 100ms, 50},
      [&](const Frame& frame) { on_field = frame.players.size(); }, [](const std::string&) {});
  monitor->start();
  ASSERT_TRUE(run_until(io, [&] { return on_field == 2; }));
  auto trainer = TrainerClient::create(
      strand, TrainerClient::Options{"127.0.0.1", sim.trainer_port, 100ms, 50},
      [&](const std::string& reply) { replies.push_back(reply); });
  trainer->start();
  trainer->disconnect_player("Beta", 2);
  trainer->disconnect_player("Nobody", 1);
  ASSERT_TRUE(run_until(io, [&] { return has_reply(replies, "(ok disconnect_player Beta 2)"); }));
  ASSERT_TRUE(run_until(io, [&] { return on_field == 1; }));
  ASSERT_TRUE(run_until(io, [&] { return has_reply(replies, "(warning no_team_found)"); }));
  trainer->close();
  monitor->close();
  io.restart();
  io.poll();
}

}  // namespace
}  // namespace hamr::server::match
