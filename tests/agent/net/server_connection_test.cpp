#include "agent/net/server_connection.hpp"

#include <gtest/gtest.h>

#include <future>
#include <string>
#include <thread>

#include "rcss/params/player_params.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "tests/agent/net/fake_server.hpp"

namespace hamr::agent::net {
namespace {

using std::chrono::milliseconds;
using testing::FakeServer;

constexpr milliseconds kWait{5000};
constexpr const char* kSenseBody =
    "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
    "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))";

// Sends the parameter messages a v19 client receives, with `types` types.
void send_init_sequence(FakeServer& server, int types) {
  rcss::params::ServerParams params;
  params.synch_mode = true;
  params.say_msg_size = 12;
  server.send(params.to_message(19));
  rcss::params::PlayerParams player;
  player.player_types = types;
  server.send(player.to_message(19));
  for (int id = 0; id < types; ++id) {
    rcss::params::PlayerType type;
    type.id = id;
    server.send(type.to_message(19));
  }
}

ConnectOptions options_for(const FakeServer& server) {
  ConnectOptions options;
  options.port = server.port();
  options.team = "HAMR";
  options.reply_timeout = milliseconds(2000);
  options.attempts = 2;
  return options;
}

TEST(ServerConnectionTest, SendsInitLearnsThePortAndGathersTheInitSequence) {
  FakeServer server;
  auto options = options_for(server);
  options.goalie = true;
  auto client = std::async(std::launch::async, [&] { return ServerConnection::connect(options); });

  EXPECT_EQ(server.receive_init(kWait), "(init HAMR (version 19) (goalie))");
  server.send("(init r 1 before_kick_off)");
  send_init_sequence(server, 3);
  server.send(kSenseBody);

  auto connection = client.get();
  ASSERT_TRUE(connection) << connection.error().detail;
  EXPECT_EQ(connection->welcome().side, rcss::Side::Right);
  EXPECT_EQ(connection->welcome().unum, 1);
  EXPECT_EQ(connection->welcome().play_mode, rcss::PlayMode::BeforeKickOff);
  EXPECT_FALSE(connection->welcome().reconnected);
  EXPECT_EQ(connection->server_port(), server.client_port());
  EXPECT_EQ(connection->server_address(), "127.0.0.1:" + std::to_string(server.client_port()));
  ASSERT_TRUE(connection->info().complete());
  EXPECT_TRUE(connection->info().server()->synch_mode);
  EXPECT_EQ(connection->info().server()->say_msg_size, 12);
  EXPECT_EQ(connection->info().types().size(), 3U);
  // The reply and the five parameter messages, for the world model.
  ASSERT_EQ(connection->init_messages().size(), 6U);
  EXPECT_TRUE(std::holds_alternative<rcss::sensors::PlayerInitReply>(
      connection->init_messages().front()));
  EXPECT_TRUE(std::holds_alternative<rcss::sensors::PlayerTypeMessage>(
      connection->init_messages().back()));

  // The sense_body that came after the parameters is still there.
  auto first = connection->receive(kWait);
  ASSERT_TRUE(first);
  ASSERT_TRUE(first->message);
  EXPECT_TRUE(std::holds_alternative<rcss::sensors::SenseBody>(*first->message));

  // Commands go to the per-client port.
  ASSERT_TRUE(connection->send("(turn 30)"));
  EXPECT_EQ(server.receive(kWait), "(turn 30)");
}

TEST(ServerConnectionTest, AnswersThinkWithDoneOnThePerClientPort) {
  FakeServer server;
  auto client =
      std::async(std::launch::async, [&] { return ServerConnection::connect(options_for(server)); });
  ASSERT_TRUE(server.receive_init(kWait));
  server.send("(init l 4 before_kick_off)");
  send_init_sequence(server, 1);
  auto connection = client.get();
  ASSERT_TRUE(connection) << connection.error().detail;

  server.send("(think)");
  auto think = connection->receive(kWait);
  ASSERT_TRUE(think && think->message);
  EXPECT_TRUE(std::holds_alternative<rcss::sensors::Think>(*think->message));
  ASSERT_TRUE(connection->done());
  EXPECT_EQ(server.receive(kWait), "(done)");
  ASSERT_TRUE(connection->bye());
  EXPECT_EQ(server.receive(kWait), "(bye)");
}

TEST(ServerConnectionTest, SendsTheCommandsAndDoneInOneDatagram) {
  FakeServer server;
  auto client =
      std::async(std::launch::async, [&] { return ServerConnection::connect(options_for(server)); });
  ASSERT_TRUE(server.receive_init(kWait));
  server.send("(init l 4 before_kick_off)");
  send_init_sequence(server, 1);
  auto connection = client.get();
  ASSERT_TRUE(connection) << connection.error().detail;

  ASSERT_TRUE(connection->send_with_done("(dash 80)(turn_neck 30)"));
  EXPECT_EQ(server.receive(kWait), "(dash 80)(turn_neck 30)(done)");
  // Nothing to do this cycle: (done) alone.
  ASSERT_TRUE(connection->send_with_done(""));
  EXPECT_EQ(server.receive(kWait), "(done)");
}

TEST(ServerConnectionTest, DatagramsQueuedTogetherComeOutOneByOneInOrder) {
  FakeServer server;
  auto client =
      std::async(std::launch::async, [&] { return ServerConnection::connect(options_for(server)); });
  ASSERT_TRUE(server.receive_init(kWait));
  server.send("(init l 4 before_kick_off)");
  send_init_sequence(server, 1);
  auto connection = client.get();
  ASSERT_TRUE(connection) << connection.error().detail;

  // More than one batch of the socket (8) waits in the kernel at once, as a
  // cycle's sensations do: each comes out once, in the order sent.
  for (int i = 0; i < 12; ++i) {
    server.send("(hear " + std::to_string(i) + " referee play_on)");
  }
  server.send("(think)");
  for (int i = 0; i < 12; ++i) {
    auto hear = connection->receive(kWait);
    ASSERT_TRUE(hear) << i;
    EXPECT_EQ(hear->text, "(hear " + std::to_string(i) + " referee play_on)");
  }
  auto think = connection->receive(kWait);
  ASSERT_TRUE(think && think->message);
  EXPECT_TRUE(std::holds_alternative<rcss::sensors::Think>(*think->message));
  // Then nothing: the wait times out.
  auto silent = connection->receive(milliseconds(50));
  ASSERT_FALSE(silent);
  EXPECT_EQ(silent.error().kind, NetErrorKind::Silent);
}

TEST(ServerConnectionTest, RetriesTheInitUntilTheServerAnswers) {
  FakeServer server;
  auto options = options_for(server);
  options.reply_timeout = milliseconds(200);
  options.attempts = 3;
  auto client = std::async(std::launch::async, [&] { return ServerConnection::connect(options); });
  // The first init is lost (never answered); the second is.
  ASSERT_TRUE(server.receive_init(kWait));
  ASSERT_EQ(server.receive_init(kWait), "(init HAMR (version 19))");
  server.send("(init l 2 before_kick_off)");
  send_init_sequence(server, 1);
  auto connection = client.get();
  ASSERT_TRUE(connection) << connection.error().detail;
  EXPECT_EQ(connection->welcome().unum, 2);
}

TEST(ServerConnectionTest, ReportsARejectedInitWithTheServersReply) {
  FakeServer server;
  auto client =
      std::async(std::launch::async, [&] { return ServerConnection::connect(options_for(server)); });
  ASSERT_TRUE(server.receive_init(kWait));
  server.send("(error no_more_team_or_player_or_goalie)");
  auto connection = client.get();
  ASSERT_FALSE(connection);
  EXPECT_EQ(connection.error().kind, NetErrorKind::Rejected);
  EXPECT_EQ(connection.error().detail, "(error no_more_team_or_player_or_goalie)");
}

TEST(ServerConnectionTest, GivesUpWhenNobodyAnswers) {
  FakeServer server;
  auto options = options_for(server);
  options.reply_timeout = milliseconds(50);
  options.attempts = 2;
  auto connection = ServerConnection::connect(options);
  ASSERT_FALSE(connection);
  EXPECT_EQ(connection.error().kind, NetErrorKind::NoReply);
  // Both attempts reached the server.
  EXPECT_TRUE(server.receive_init(kWait));
  EXPECT_TRUE(server.receive_init(kWait));
}

TEST(ServerConnectionTest, FailsWhenTheParameterMessagesDoNotAllArrive) {
  FakeServer server;
  auto options = options_for(server);
  options.init_sequence_timeout = milliseconds(100);
  auto client = std::async(std::launch::async, [&] { return ServerConnection::connect(options); });
  ASSERT_TRUE(server.receive_init(kWait));
  server.send("(init l 2 before_kick_off)");
  server.send(rcss::params::ServerParams{}.to_message(19));
  auto connection = client.get();
  ASSERT_FALSE(connection);
  EXPECT_EQ(connection.error().kind, NetErrorKind::IncompleteInitSequence);
}

TEST(ServerConnectionTest, ReconnectsAsTheGivenUniformNumber) {
  FakeServer server;
  auto options = options_for(server);
  options.reconnect_unum = 7;
  auto client = std::async(std::launch::async, [&] { return ServerConnection::connect(options); });
  EXPECT_EQ(server.receive_init(kWait), "(reconnect HAMR 7)");
  server.send("(reconnect l play_on)");
  send_init_sequence(server, 1);
  auto connection = client.get();
  ASSERT_TRUE(connection) << connection.error().detail;
  EXPECT_TRUE(connection->welcome().reconnected);
  EXPECT_EQ(connection->welcome().unum, 7);
  EXPECT_EQ(connection->welcome().play_mode, rcss::PlayMode::PlayOn);
}

TEST(ServerConnectionTest, ReportsASilentServerAndKeepsGarbledTextsForTheLog) {
  FakeServer server;
  auto client =
      std::async(std::launch::async, [&] { return ServerConnection::connect(options_for(server)); });
  ASSERT_TRUE(server.receive_init(kWait));
  server.send("(init l 5 before_kick_off)");
  send_init_sequence(server, 1);
  auto connection = client.get();
  ASSERT_TRUE(connection) << connection.error().detail;

  server.send("(sense_body 3 (view_mode");
  auto garbled = connection->receive(kWait);
  ASSERT_TRUE(garbled);
  EXPECT_EQ(garbled->text, "(sense_body 3 (view_mode");
  EXPECT_FALSE(garbled->message);

  auto silent = connection->receive(milliseconds(30));
  ASSERT_FALSE(silent);
  EXPECT_EQ(silent.error().kind, NetErrorKind::Silent);
}

TEST(ServerConnectionTest, JoinsOverTheLocalTransport) {
  FakeServer server(Transport::Local);
  auto options = options_for(server);
  options.transport = Transport::Local;
  options.host = "no-such-host.invalid";
  auto client = std::async(std::launch::async, [&] { return ServerConnection::connect(options); });

  EXPECT_EQ(server.receive_init(kWait), "(init HAMR (version 19))");
  server.send("(init l 3 before_kick_off)");
  send_init_sequence(server, 2);
  auto connection = client.get();
  ASSERT_TRUE(connection) << connection.error().detail;
  EXPECT_EQ(connection->welcome().unum, 3);
  EXPECT_EQ(connection->info().types().size(), 2U);
  EXPECT_EQ(connection->server_address(), server.client_address());
  EXPECT_EQ(connection->server_port(), server.port());

  server.send("(think)");
  auto think = connection->receive(kWait);
  ASSERT_TRUE(think && think->message);
  EXPECT_TRUE(std::holds_alternative<rcss::sensors::Think>(*think->message));
  ASSERT_TRUE(connection->send_with_done("(turn 30)"));
  EXPECT_EQ(server.receive(kWait), "(turn 30)(done)");
}

TEST(ServerConnectionTest, ALocalSendTheDroppedPlayersSocketRefusesIsLostAsOverUdp) {
  FakeServer server(Transport::Local);
  auto options = options_for(server);
  options.transport = Transport::Local;
  auto client = std::async(std::launch::async, [&] { return ServerConnection::connect(options); });
  ASSERT_TRUE(server.receive_init(kWait));
  server.send("(init l 3 before_kick_off)");
  send_init_sequence(server, 1);
  auto connection = client.get();
  ASSERT_TRUE(connection) << connection.error().detail;

  // The server closed our player's socket: the kernel refuses what we send
  // there, and the connection takes it as UDP's silent loss (the manager
  // kills a dropped robot; it must not have left already).
  server.drop_client();
  EXPECT_TRUE(connection->send_with_done("(dash 80)"));
  EXPECT_TRUE(connection->bye());
}

TEST(ServerConnectionTest, RetriesALocalInitThatNobodyTookYet) {
  std::uint16_t port = 0;
  {
    FakeServer gone(Transport::Local);
    port = gone.port();
  }
  ConnectOptions options;
  options.transport = Transport::Local;
  options.port = port;
  options.reply_timeout = milliseconds(20);
  options.attempts = 2;
  // Each refused init counts as an unanswered attempt, as a lost UDP one.
  auto connection = ServerConnection::connect(options);
  ASSERT_FALSE(connection);
  EXPECT_EQ(connection.error().kind, NetErrorKind::NoReply);
  EXPECT_EQ(connection.error().detail,
            "no reply from @hamr-rcss:" + std::to_string(port) + " after 2 attempts");
}

}  // namespace
}  // namespace hamr::agent::net
