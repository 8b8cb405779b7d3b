#include "sim/net/network.hpp"

#include <chrono>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/udp_client.hpp"

namespace hamr::sim::net {
namespace {

using std::chrono::milliseconds;

clock::TimePoint in(milliseconds delay) { return std::chrono::steady_clock::now() + delay; }

// Waits until something arrives (bounded, so a broken server fails the test
// instead of hanging it).
std::vector<Datagram> wait_for_traffic(Network& network) {
  const auto deadline = in(milliseconds(2000));
  std::vector<Datagram> got;
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    got = network.wait(deadline);
  }
  return got;
}

TEST(NetworkTest, ReceivesDatagramsWithSenderAndSocket) {
  Network network;
  const auto socket = network.open(0);
  ASSERT_TRUE(socket.has_value()) << socket.error();
  const auto port = network.local_port(*socket);
  ASSERT_NE(port, 0);

  test_support::UdpClient client(port);
  client.send("(init A (version 19))");
  const auto got = wait_for_traffic(network);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].socket, *socket);
  EXPECT_EQ(got[0].from.port(), client.local_port());
  EXPECT_EQ(got[0].text, std::string("(init A (version 19))\0", 22));
}

TEST(NetworkTest, SendsNulTerminatedText) {
  Network network;
  const auto socket = network.open(0);
  ASSERT_TRUE(socket.has_value());
  test_support::UdpClient client(network.local_port(*socket));
  client.send("hello");
  const auto got = wait_for_traffic(network);
  ASSERT_EQ(got.size(), 1U);

  network.send(*socket, got[0].from, "(init l 1 before_kick_off)");
  network.flush();
  const auto reply = client.receive_raw(milliseconds(2000));
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(*reply, std::string("(init l 1 before_kick_off)\0", 27));
  EXPECT_EQ(client.server_port(), network.local_port(*socket));
}

TEST(NetworkTest, KeepsReceivingAfterEachDrain) {
  Network network;
  const auto socket = network.open(0);
  ASSERT_TRUE(socket.has_value());
  test_support::UdpClient client(network.local_port(*socket));
  for (int round = 0; round < 5; ++round) {
    client.send_raw("a" + std::to_string(round));
    client.send_raw("b" + std::to_string(round));
    std::vector<Datagram> got;
    const auto deadline = in(milliseconds(2000));
    while (got.size() < 2 && std::chrono::steady_clock::now() < deadline) {
      for (auto& datagram : network.wait(deadline)) {
        got.push_back(std::move(datagram));
      }
    }
    ASSERT_EQ(got.size(), 2U) << round;
    EXPECT_EQ(got[0].text, "a" + std::to_string(round));
    EXPECT_EQ(got[1].text, "b" + std::to_string(round));
  }
}

TEST(NetworkTest, SendsAreQueuedUntilTheNextFlushWaitOrPoll) {
  Network network;
  const auto socket = network.open(0);
  ASSERT_TRUE(socket.has_value());
  test_support::UdpClient client(network.local_port(*socket));
  client.send("hello");
  const auto got = wait_for_traffic(network);
  ASSERT_EQ(got.size(), 1U);

  network.send(*socket, got[0].from, "(sense_body 1)");
  network.send(*socket, got[0].from, "(see 1)");
  EXPECT_FALSE(client.receive(milliseconds(50)).has_value());
  EXPECT_TRUE(network.poll().empty());
  EXPECT_EQ(client.receive(milliseconds(2000)), "(sense_body 1)");
  EXPECT_EQ(client.receive(milliseconds(2000)), "(see 1)");

  network.send(*socket, got[0].from, "(think)");
  EXPECT_TRUE(network.wait(in(milliseconds(1))).empty());
  EXPECT_EQ(client.receive(milliseconds(2000)), "(think)");
}

TEST(NetworkTest, OneDestinationKeepsItsOrderAcrossSockets) {
  Network network;
  const auto init_port = network.open(0);
  const auto own = network.open(0);
  ASSERT_TRUE(init_port.has_value() && own.has_value());
  test_support::UdpClient client(network.local_port(*init_port));
  client.send("(init A)");
  const auto got = wait_for_traffic(network);
  ASSERT_EQ(got.size(), 1U);

  network.send(*own, got[0].from, "1");
  network.send(*init_port, got[0].from, "2");
  network.send(*own, got[0].from, "3");
  network.flush();
  EXPECT_EQ(client.receive(milliseconds(2000)), "1");
  EXPECT_EQ(client.receive(milliseconds(2000)), "2");
  EXPECT_EQ(client.receive(milliseconds(2000)), "3");
}

TEST(NetworkTest, AConnectedSocketServesItsPeerOnly) {
  Network network;
  const auto socket = network.open(0);
  ASSERT_TRUE(socket.has_value());
  test_support::UdpClient peer(network.local_port(*socket));
  test_support::UdpClient stranger(network.local_port(*socket));
  peer.send("(init A)");
  const auto got = wait_for_traffic(network);
  ASSERT_EQ(got.size(), 1U);
  network.connect(*socket, got[0].from);

  network.send(*socket, got[0].from, "(see 1)");
  network.flush();
  EXPECT_EQ(peer.receive(milliseconds(2000)), "(see 1)");
  stranger.send("(dash 100)");
  peer.send("(turn 30)");
  const auto after = wait_for_traffic(network);
  ASSERT_EQ(after.size(), 1U);
  EXPECT_EQ(after[0].from, got[0].from);
  EXPECT_EQ(after[0].text, std::string("(turn 30)\0", 10));
}

TEST(NetworkTest, ClosingASocketSendsWhatIsQueuedFirst) {
  Network network;
  const auto socket = network.open(0);
  ASSERT_TRUE(socket.has_value());
  test_support::UdpClient client(network.local_port(*socket));
  client.send("hello");
  const auto got = wait_for_traffic(network);
  ASSERT_EQ(got.size(), 1U);
  network.send(*socket, got[0].from, "(ok bye)");
  network.close(*socket);
  EXPECT_EQ(client.receive(milliseconds(2000)), "(ok bye)");
}

TEST(NetworkTest, WaitReturnsAtTheDeadlineWhenNothingArrives) {
  Network network;
  ASSERT_TRUE(network.open(0).has_value());
  const auto start = std::chrono::steady_clock::now();
  const auto got = network.wait(start + milliseconds(30));
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_TRUE(got.empty());
  EXPECT_GE(waited, milliseconds(29));
  EXPECT_LT(waited, milliseconds(1000));
}

TEST(NetworkTest, TruncatesDatagramsAtTheReceiveBufferSize) {
  Network network;
  const auto socket = network.open(0);
  ASSERT_TRUE(socket.has_value());
  test_support::UdpClient client(network.local_port(*socket));
  client.send_raw(std::string(kMaxDatagram + 100, 'x'));
  const auto got = wait_for_traffic(network);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].text.size(), kMaxDatagram);
}

TEST(NetworkTest, BindingABusyPortIsAnError) {
  Network network;
  const auto first = network.open(0);
  ASSERT_TRUE(first.has_value());
  const auto second = network.open(network.local_port(*first));
  ASSERT_FALSE(second.has_value());
  EXPECT_NE(second.error().find("cannot bind"), std::string::npos);
}

TEST(NetworkTest, BadBindAddressIsAnError) {
  Network network("not-an-address");
  const auto socket = network.open(0);
  ASSERT_FALSE(socket.has_value());
  EXPECT_NE(socket.error().find("bad bind address"), std::string::npos);
}

TEST(NetworkTest, ClosedSocketNoLongerReceives) {
  Network network;
  const auto keep = network.open(0);
  const auto drop = network.open(0);
  ASSERT_TRUE(keep.has_value() && drop.has_value());
  test_support::UdpClient to_drop(network.local_port(*drop));
  test_support::UdpClient to_keep(network.local_port(*keep));
  network.close(*drop);
  EXPECT_EQ(network.local_port(*drop), 0);
  to_drop.send("lost");
  to_keep.send("kept");
  const auto got = wait_for_traffic(network);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].socket, *keep);
}

}  // namespace
}  // namespace hamr::sim::net
