#include "sim/net/network.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <optional>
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

// A client of the local transport: an autobound AF_UNIX datagram socket
// that sends to a given address and remembers who answered.
class LocalPeer {
 public:
  LocalPeer() : fd_(::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0)) {
    const Endpoint autobind = local_autobind_address();
    EXPECT_EQ(::bind(fd_, autobind.data(), static_cast<socklen_t>(autobind.size())), 0);
  }
  ~LocalPeer() { ::close(fd_); }
  LocalPeer(const LocalPeer&) = delete;
  LocalPeer& operator=(const LocalPeer&) = delete;

  void send_to(const Endpoint& to, std::string_view text) {
    ASSERT_EQ(::sendto(fd_, text.data(), text.size(), 0, to.data(),
                       static_cast<socklen_t>(to.size())),
              static_cast<ssize_t>(text.size()));
  }
  // The next datagram within `timeout`; its sender becomes last_sender().
  std::optional<std::string> receive(milliseconds timeout) {
    pollfd readable{fd_, POLLIN, 0};
    if (::poll(&readable, 1, static_cast<int>(timeout.count())) <= 0) {
      return std::nullopt;
    }
    char buffer[kMaxDatagram];
    sockaddr_storage from{};
    socklen_t length = sizeof(from);
    const auto got = ::recvfrom(fd_, buffer, sizeof(buffer), 0,
                                reinterpret_cast<sockaddr*>(&from), &length);
    if (got < 0) {
      return std::nullopt;
    }
    last_sender_ = Endpoint(&from, length);
    return std::string(buffer, static_cast<std::size_t>(got));
  }
  const Endpoint& last_sender() const { return last_sender_; }

 private:
  int fd_;
  Endpoint last_sender_;
};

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
  EXPECT_EQ(udp_port(got[0].from), client.local_port());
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

TEST(NetworkTest, AWelcomePortWithALocalNameServesBothTransports) {
  Network network;
  const auto welcome = network.open(0);
  ASSERT_TRUE(welcome.has_value());
  ASSERT_TRUE(network.add_local_name(*welcome).has_value());
  const std::uint16_t port = network.local_port(*welcome);

  LocalPeer local;
  test_support::UdpClient udp(port);
  local.send_to(local_welcome_name(port), std::string("(init L)\0", 9));
  udp.send("(init U)");
  std::vector<Datagram> got;
  const auto deadline = in(milliseconds(2000));
  while (got.size() < 2 && std::chrono::steady_clock::now() < deadline) {
    for (auto& datagram : network.wait(deadline)) {
      got.push_back(std::move(datagram));
    }
  }
  ASSERT_EQ(got.size(), 2U);
  const Datagram& from_local = is_local(got[0].from) ? got[0] : got[1];
  const Datagram& from_udp = is_local(got[0].from) ? got[1] : got[0];
  EXPECT_EQ(from_local.socket, *welcome);
  EXPECT_EQ(from_local.text, std::string("(init L)\0", 9));
  EXPECT_EQ(from_udp.socket, *welcome);
  EXPECT_EQ(udp_port(from_udp.from), udp.local_port());

  // Each answer leaves by its own transport, from the welcome port.
  network.send(*welcome, from_local.from, "(error no_more_team)");
  network.send(*welcome, from_udp.from, "(error no_more_team)");
  network.flush();
  EXPECT_EQ(local.receive(milliseconds(2000)), std::string("(error no_more_team)\0", 21));
  EXPECT_EQ(local.last_sender(), local_welcome_name(port));
  EXPECT_EQ(udp.receive(milliseconds(2000)), "(error no_more_team)");
}

TEST(NetworkTest, ALocalClientGetsALocalSocketOfItsOwn) {
  Network network;
  const auto welcome = network.open(0);
  ASSERT_TRUE(welcome.has_value());
  ASSERT_TRUE(network.add_local_name(*welcome).has_value());
  LocalPeer client;
  client.send_to(local_welcome_name(network.local_port(*welcome)), "(init A)");
  const auto init = wait_for_traffic(network);
  ASSERT_EQ(init.size(), 1U);

  const auto own = network.open_for(init[0].from);
  ASSERT_TRUE(own.has_value()) << own.error();
  EXPECT_EQ(network.local_port(*own), 0);
  network.connect(*own, init[0].from);
  network.send(*own, init[0].from, "(init l 1 before_kick_off)");
  network.flush();
  EXPECT_EQ(client.receive(milliseconds(2000)), std::string("(init l 1 before_kick_off)\0", 27));
  const Endpoint own_address = client.last_sender();
  EXPECT_TRUE(is_local(own_address));
  EXPECT_NE(own_address, local_welcome_name(network.local_port(*welcome)));

  // The client answers the socket that answered it, as with UDP.
  client.send_to(own_address, "(dash 100)");
  const auto command = wait_for_traffic(network);
  ASSERT_EQ(command.size(), 1U);
  EXPECT_EQ(command[0].socket, *own);
  EXPECT_EQ(command[0].from, init[0].from);
  EXPECT_EQ(command[0].text, "(dash 100)");
}

TEST(NetworkTest, ALocalNameAnotherSimulatorHoldsIsRefusedWithTheName) {
  Network first;
  const auto welcome = first.open(0);
  ASSERT_TRUE(welcome.has_value());
  ASSERT_TRUE(first.add_local_name(*welcome).has_value());
  const std::uint16_t port = first.local_port(*welcome);

  // Another address, the same port: UDP allows it, the local name does not.
  Network second("127.0.0.2");
  const auto other = second.open(port);
  ASSERT_TRUE(other.has_value()) << other.error();
  const auto refused = second.add_local_name(*other);
  ASSERT_FALSE(refused.has_value());
  EXPECT_NE(refused.error().find("hamr-rcss:" + std::to_string(port)), std::string::npos)
      << refused.error();
  EXPECT_NE(refused.error().find("in use"), std::string::npos) << refused.error();
}

// A local client that has not read yet holds max_dgram_qlen datagrams (10
// by default); the rest of a burst waits in the socket, not in the sender.
TEST(NetworkTest, ABurstToALocalPeerThatReadsLateArrivesWholeAndInOrder) {
  Network network;
  const auto welcome = network.open(0);
  ASSERT_TRUE(welcome.has_value());
  ASSERT_TRUE(network.add_local_name(*welcome).has_value());
  LocalPeer client;
  client.send_to(local_welcome_name(network.local_port(*welcome)), "(init A)");
  const auto init = wait_for_traffic(network);
  ASSERT_EQ(init.size(), 1U);
  const auto own = network.open_for(init[0].from);
  ASSERT_TRUE(own.has_value());
  network.connect(*own, init[0].from);

  constexpr int kBurst = 40;
  for (int i = 0; i < kBurst; ++i) {
    network.send(*own, init[0].from, "(player_type (id " + std::to_string(i) + "))");
  }
  // The flush returns at once although the peer's queue is full.
  EXPECT_TRUE(network.poll().empty());
  int received = 0;
  const auto deadline = in(milliseconds(2000));
  while (received < kBurst && std::chrono::steady_clock::now() < deadline) {
    if (auto text = client.receive(milliseconds(0))) {
      EXPECT_EQ(*text, "(player_type (id " + std::to_string(received) + "))" + std::string(1, '\0'));
      ++received;
    } else {
      // Reading made room: the socket's writability wait sends the rest.
      (void)network.wait(in(milliseconds(10)));
    }
  }
  EXPECT_EQ(received, kBurst);
}

TEST(NetworkTest, ALocalPeerThatNeverReadsCostsABoundedBacklogNotAStall) {
  Network network;
  const auto welcome = network.open(0);
  ASSERT_TRUE(welcome.has_value());
  ASSERT_TRUE(network.add_local_name(*welcome).has_value());
  LocalPeer client;
  client.send_to(local_welcome_name(network.local_port(*welcome)), "(init A)");
  const auto init = wait_for_traffic(network);
  ASSERT_EQ(init.size(), 1U);
  const auto own = network.open_for(init[0].from);
  ASSERT_TRUE(own.has_value());

  for (std::size_t i = 0; i < DatagramSocket::kMaxBacklog + 100; ++i) {
    network.send(*own, init[0].from, "(see " + std::to_string(i) + ")");
  }
  network.flush();
  // Over the bound the backlog is dropped: the peer finds only what its
  // queue took, and later datagrams still go out.
  int queued = 0;
  while (client.receive(milliseconds(0))) {
    ++queued;
  }
  EXPECT_GT(queued, 0);
  EXPECT_LT(queued, 100);
  network.send(*own, init[0].from, "(think)");
  network.flush();
  EXPECT_EQ(client.receive(milliseconds(2000)), std::string("(think)\0", 8));
}

TEST(NetworkTest, SendsToALocalPeerThatIsGoneAreDroppedWithoutAStall) {
  Network network;
  const auto welcome = network.open(0);
  ASSERT_TRUE(welcome.has_value());
  ASSERT_TRUE(network.add_local_name(*welcome).has_value());
  Endpoint gone;
  SocketId own = 0;
  {
    LocalPeer client;
    client.send_to(local_welcome_name(network.local_port(*welcome)), "(init A)");
    const auto init = wait_for_traffic(network);
    ASSERT_EQ(init.size(), 1U);
    gone = init[0].from;
    const auto opened = network.open_for(gone);
    ASSERT_TRUE(opened.has_value());
    own = *opened;
    network.connect(own, gone);
  }
  // Its name is unbound now: each send is refused for good (not the one-off
  // ICMP report of UDP), from the welcome port and from its own socket.
  network.send(*welcome, gone, "(error no_more_team)");
  network.send(own, gone, "(see 1)");
  network.send(own, gone, "(think)");
  network.flush();
  LocalPeer next;
  next.send_to(local_welcome_name(network.local_port(*welcome)), "(init B)");
  const auto after = wait_for_traffic(network);
  ASSERT_EQ(after.size(), 1U);
  EXPECT_EQ(after[0].text, "(init B)");
}

}  // namespace
}  // namespace hamr::sim::net
