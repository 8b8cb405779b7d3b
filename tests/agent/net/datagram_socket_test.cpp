#include "agent/net/datagram_socket.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tests/agent/net/fake_server.hpp"
#include "rcss/local_address.hpp"

namespace hamr::agent::net {
namespace {

using std::chrono::milliseconds;
using testing::FakeServer;

constexpr milliseconds kSocketWait{5000};

// A datagram as it is on the wire: the text and one NUL byte.
std::string on_the_wire(std::string_view text) { return std::string(text) + '\0'; }

TEST(DatagramSocketTest, NamesTheTransportsAndRefusesOthers) {
  EXPECT_EQ(parse_transport("udp"), Transport::Udp);
  EXPECT_EQ(parse_transport("local"), Transport::Local);
  for (const char* name : {"tcp", "UDP", "", "local "}) {
    const auto parsed = parse_transport(name);
    ASSERT_FALSE(parsed) << name;
    EXPECT_EQ(parsed.error(), "unknown transport '" + std::string(name) + "' (udp or local)");
  }
  EXPECT_EQ(to_string(Transport::Udp), "udp");
  EXPECT_EQ(to_string(Transport::Local), "local");
}

TEST(DatagramSocketTest, LocalWelcomeNameIsThePortInDecimal) {
  EXPECT_EQ(rcss::local_welcome_name(6000), "hamr-rcss:6000");
  EXPECT_EQ(rcss::local_welcome_name(7), "hamr-rcss:7");
  EXPECT_EQ(welcome_address(Transport::Local, "ignored", 6002), "@hamr-rcss:6002");
  EXPECT_EQ(welcome_address(Transport::Udp, "127.0.0.1", 6002), "127.0.0.1:6002");
}

TEST(DatagramSocketTest, LocalSocketSendsToTheWelcomeNameThenToTheSocketThatAnswered) {
  FakeServer server(Transport::Local);
  // The host is not looked at: it would not resolve.
  auto socket = DatagramSocket::open(Transport::Local, "no-such-host.invalid", server.port());
  ASSERT_TRUE(socket);
  EXPECT_EQ(socket->transport(), Transport::Local);
  EXPECT_EQ(socket->server_address(), "@hamr-rcss:" + std::to_string(server.port()));

  ASSERT_TRUE(socket->send_to_init_port("(init HAMR (version 19))"));
  EXPECT_EQ(server.receive_init(kSocketWait), "(init HAMR (version 19))");
  // The answer comes from the per-client socket, not the welcome one.
  server.send("(init l 1 before_kick_off)");
  auto reply = socket->receive(kSocketWait);
  ASSERT_TRUE(reply);
  EXPECT_EQ(*reply, "(init l 1 before_kick_off)");
  EXPECT_EQ(socket->server_address(), server.client_address());
  EXPECT_EQ(socket->server_port(), server.port());
  EXPECT_EQ(socket->local_port(), 0);

  // The next send reaches the socket that answered, text and NUL exact.
  ASSERT_TRUE(socket->send("(dash 80)(done)"));
  EXPECT_EQ(server.receive_datagram(kSocketWait), on_the_wire("(dash 80)(done)"));
  // And nothing went to the welcome name.
  EXPECT_FALSE(server.receive_init(milliseconds(0)));

  // Before a reconnect, sends go to the welcome name again.
  socket->reset_server_endpoint();
  ASSERT_TRUE(socket->send("(reconnect HAMR 1)"));
  EXPECT_EQ(server.receive_init(kSocketWait), "(reconnect HAMR 1)");
}

TEST(DatagramSocketTest, LocalReceiveTimesOutWhenNothingCame) {
  FakeServer server(Transport::Local);
  auto socket = DatagramSocket::open(Transport::Local, "", server.port());
  ASSERT_TRUE(socket);
  ASSERT_TRUE(socket->send_to_init_port("(init HAMR (version 19))"));
  ASSERT_TRUE(server.receive_init(kSocketWait));
  auto silent = socket->receive(milliseconds(30));
  ASSERT_FALSE(silent);
  EXPECT_EQ(silent.error(), SocketError::Timeout);
}

TEST(DatagramSocketTest, LocalSendToANameNobodyHoldsIsRefused) {
  std::uint16_t port = 0;
  {
    FakeServer gone(Transport::Local);
    port = gone.port();
  }
  auto socket = DatagramSocket::open(Transport::Local, "", port);
  ASSERT_TRUE(socket);
  auto sent = socket->send_to_init_port("(init HAMR (version 19))");
  ASSERT_FALSE(sent);
  EXPECT_EQ(sent.error(), SocketError::Refused);
}

TEST(DatagramSocketTest, LocalDatagramsFromAnUnnamedSocketAreDropped) {
  FakeServer server(Transport::Local);
  auto socket = DatagramSocket::open(Transport::Local, "", server.port());
  ASSERT_TRUE(socket);
  ASSERT_TRUE(socket->send_to_init_port("(init HAMR (version 19))"));
  ASSERT_TRUE(server.receive_init(kSocketWait));
  // Nobody could be answered at that one's address: not the server.
  server.send_from_unnamed("(init r 9 before_kick_off)");
  server.send("(init l 1 before_kick_off)");
  auto reply = socket->receive(kSocketWait);
  ASSERT_TRUE(reply);
  EXPECT_EQ(*reply, "(init l 1 before_kick_off)");
  EXPECT_EQ(socket->server_address(), server.client_address());
}

TEST(DatagramSocketTest, UdpSocketSendsToThePortThatAnswered) {
  FakeServer server;
  auto socket = DatagramSocket::open(Transport::Udp, "127.0.0.1", server.port());
  ASSERT_TRUE(socket);
  EXPECT_EQ(socket->server_address(), "127.0.0.1:" + std::to_string(server.port()));
  EXPECT_NE(socket->local_port(), 0);
  ASSERT_TRUE(socket->send_to_init_port("(init HAMR (version 19))"));
  ASSERT_TRUE(server.receive_init(kSocketWait));
  server.send("(init l 1 before_kick_off)");
  ASSERT_TRUE(socket->receive(kSocketWait));
  EXPECT_EQ(socket->server_port(), server.client_port());
  EXPECT_EQ(socket->server_address(), "127.0.0.1:" + std::to_string(server.client_port()));
  ASSERT_TRUE(socket->send("(turn 30)"));
  EXPECT_EQ(server.receive_datagram(kSocketWait), on_the_wire("(turn 30)"));
}

}  // namespace
}  // namespace hamr::agent::net
