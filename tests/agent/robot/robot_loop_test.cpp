#include "agent/robot/robot_loop.hpp"

#include <gtest/gtest.h>

#include <future>
#include <sstream>

#include "agent/robot/reactive_layers.hpp"
#include "rcss/params/player_params.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "tests/agent/net/fake_server.hpp"

namespace hamr::agent::robot {
namespace {

using net::testing::FakeServer;
using net::testing::sense_body;
using std::chrono::milliseconds;

constexpr milliseconds kWait{5000};

// A fake server, a connected robot and the loop running on another thread.
struct Session {
  FakeServer server;
  std::ostringstream out;
  telemetry::Telemetry telemetry{out, "HAMR"};
  Robot robot{RobotConfig{}, std::make_unique<ReactiveLayers>(rcss::params::ServerParams{}),
              telemetry};
  std::atomic<bool> stop{false};
  std::optional<net::ServerConnection> connection;

  explicit Session(bool synch) {
    net::ConnectOptions options;
    options.port = server.port();
    auto client = std::async(std::launch::async, [&] { return net::ServerConnection::connect(options); });
    EXPECT_TRUE(server.receive_init(kWait));
    server.send("(init l 5 before_kick_off)");
    rcss::params::ServerParams params;
    params.synch_mode = synch;
    server.send(params.to_message(19));
    rcss::params::PlayerParams player;
    player.player_types = 1;
    server.send(player.to_message(19));
    server.send(rcss::params::PlayerType{}.to_message(19));
    auto connected = client.get();
    EXPECT_TRUE(connected);
    connection.emplace(std::move(*connected));
  }

  std::future<ExitReason> run(milliseconds silence = milliseconds(5000)) {
    return std::async(std::launch::async, [this, silence] {
      return run_robot(*connection, robot, nullptr, stop, LoopOptions{silence, milliseconds(20)});
    });
  }
};

TEST(RobotLoopTest, SynchronousModeDecidesOnThinkAndAnswersDoneWithTheCommands) {
  Session session(true);
  auto loop = session.run();
  session.server.send(sense_body(0));
  session.server.send("(think)");
  // The commands and (done) in one datagram.
  EXPECT_EQ(session.server.receive(kWait), "(move -35 20)(done)");
  session.server.send("(hear 0 referee time_over)");
  ASSERT_EQ(loop.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(loop.get(), ExitReason::TimeOver);
}

TEST(RobotLoopTest, RealTimeModeDecidesOnSenseBodyWithoutDone) {
  Session session(false);
  auto loop = session.run();
  session.server.send(sense_body(0));
  EXPECT_EQ(session.server.receive(kWait), "(move -35 20)");
  // Garbage is skipped, not fatal.
  session.server.send("(see 0 ((b) 1");
  session.server.send(sense_body(0));
  EXPECT_EQ(session.server.receive(kWait), "(move -35 20)");
  session.stop = true;
  ASSERT_EQ(loop.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(loop.get(), ExitReason::Stopped);
  EXPECT_EQ(session.server.receive(kWait), "(bye)");
}

TEST(RobotLoopTest, ASilentServerEndsTheLoop) {
  Session session(true);
  auto loop = session.run(milliseconds(100));
  ASSERT_EQ(loop.wait_for(kWait), std::future_status::ready);
  EXPECT_EQ(loop.get(), ExitReason::ServerSilent);
}

}  // namespace
}  // namespace hamr::agent::robot
