#include "sim/net/datagram_io.hpp"

#include <poll.h>
#include <sys/ioctl.h>

#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/address.hpp>
#include <boost/asio/ip/udp.hpp>
#include <gtest/gtest.h>

#include "tests/support/udp_client.hpp"

namespace hamr::sim::net {
namespace {

using std::chrono::milliseconds;
using test_support::UdpClient;

// A non-blocking UDP socket on 127.0.0.1, as UdpSocket opens them.
struct LoopbackSocket {
  LoopbackSocket()
      : socket(io, boost::asio::ip::udp::endpoint(boost::asio::ip::make_address("127.0.0.1"), 0)) {
    socket.non_blocking(true);
  }
  int fd() { return socket.native_handle(); }
  std::uint16_t port() const { return socket.local_endpoint().port(); }

  boost::asio::io_context io;
  boost::asio::ip::udp::socket socket;
};

// Receives on `socket` until `count` datagrams arrived or two seconds
// passed (loopback delivery may lag the send under load).
std::deque<Datagram> receive_at_least(DatagramIo& io, LoopbackSocket& socket, std::size_t count) {
  std::deque<Datagram> inbox;
  const auto deadline = std::chrono::steady_clock::now() + milliseconds(2000);
  while (inbox.size() < count && std::chrono::steady_clock::now() < deadline) {
    pollfd readable{socket.fd(), POLLIN, 0};
    if (::poll(&readable, 1, 100) > 0) {
      io.receive(socket.fd(), 7, inbox);
    }
  }
  return inbox;
}

TEST(DatagramIoTest, DrainsMoreThanABatchInOrderWithSenderAndSocket) {
  DatagramIo io;
  LoopbackSocket server;
  UdpClient client(server.port());
  const std::size_t count = DatagramIo::kBatch * 2 + 5;
  for (std::size_t i = 0; i < count; ++i) {
    client.send("(dash " + std::to_string(i) + ")");
  }
  const auto inbox = receive_at_least(io, server, count);
  ASSERT_EQ(inbox.size(), count);
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_EQ(inbox[i].socket, 7);
    EXPECT_EQ(udp_port(inbox[i].from), client.local_port());
    EXPECT_EQ(inbox[i].text, "(dash " + std::to_string(i) + ")" + std::string(1, '\0'));
  }
}

TEST(DatagramIoTest, NothingWaitingReturnsAtOnce) {
  DatagramIo io;
  LoopbackSocket server;
  std::deque<Datagram> inbox;
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(io.receive(server.fd(), 1, inbox), 0U);
  EXPECT_LT(std::chrono::steady_clock::now() - start, milliseconds(100));
  EXPECT_TRUE(inbox.empty());
}

TEST(DatagramIoTest, ManySendersEachKeepTheirOrder) {
  DatagramIo io;
  LoopbackSocket server;
  std::vector<std::unique_ptr<UdpClient>> clients;
  for (int i = 0; i < 6; ++i) {
    clients.push_back(std::make_unique<UdpClient>(server.port()));
  }
  const int per_sender = 15;
  for (int n = 0; n < per_sender; ++n) {
    for (auto& client : clients) {
      client->send_raw(std::to_string(n));
    }
  }
  const auto inbox = receive_at_least(io, server, clients.size() * per_sender);
  ASSERT_EQ(inbox.size(), clients.size() * per_sender);
  for (auto& client : clients) {
    int expected = 0;
    for (const auto& datagram : inbox) {
      if (udp_port(datagram.from) == client->local_port()) {
        EXPECT_EQ(datagram.text, std::to_string(expected));
        ++expected;
      }
    }
    EXPECT_EQ(expected, per_sender);
  }
}

TEST(DatagramIoTest, TruncatesLongDatagramsAndDropsEmptyOnes) {
  DatagramIo io;
  LoopbackSocket server;
  UdpClient client(server.port());
  client.send_raw(std::string(kMaxDatagram + 100, 'x'));
  client.send_raw("");
  client.send_raw(std::string(kMaxDatagram, 'y'));
  client.send_raw("after");
  const auto inbox = receive_at_least(io, server, 3);
  ASSERT_EQ(inbox.size(), 3U);
  EXPECT_EQ(inbox[0].text, std::string(kMaxDatagram, 'x'));
  EXPECT_EQ(inbox[1].text, std::string(kMaxDatagram, 'y'));
  EXPECT_EQ(inbox[2].text, "after");
}

TEST(DatagramIoTest, SendsAnOutboxInOrderAcrossBatchesAndNulTerminates) {
  DatagramIo io;
  LoopbackSocket server;
  UdpClient client(server.port());
  client.send("hello");
  const auto hello = receive_at_least(io, server, 1);
  ASSERT_EQ(hello.size(), 1U);

  Outbox outbox;
  const std::size_t count = DatagramIo::kBatch + 3;
  for (std::size_t i = 0; i < count; ++i) {
    outbox.push(hello[0].from, "(see " + std::to_string(i) + ")", true);
  }
  outbox.push(hello[0].from, std::string("raw\x01", 4), false);
  io.send(server.fd(), outbox);
  EXPECT_TRUE(outbox.empty());
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_EQ(client.receive_raw(milliseconds(2000)),
              "(see " + std::to_string(i) + ")" + std::string(1, '\0'));
  }
  EXPECT_EQ(client.receive_raw(milliseconds(2000)), std::string("raw\x01", 4));
}

TEST(DatagramIoTest, ARefusedDatagramIsDroppedAndTheRestStillSent) {
  DatagramIo io;
  LoopbackSocket server;
  UdpClient client(server.port());
  client.send("hello");
  const auto hello = receive_at_least(io, server, 1);
  ASSERT_EQ(hello.size(), 1U);

  // Over UDP's 65507-byte limit: sendmmsg sends "first", stops at the long
  // one (EMSGSIZE), and the rest must follow in a later call.
  Outbox outbox;
  outbox.push(hello[0].from, "first", false);
  outbox.push(hello[0].from, std::string(70000, 'z'), false);
  outbox.push(hello[0].from, "second", false);
  outbox.push(hello[0].from, std::string(70000, 'z'), false);
  outbox.push(hello[0].from, "third", false);
  io.send(server.fd(), outbox);
  EXPECT_EQ(client.receive_raw(milliseconds(2000)), "first");
  EXPECT_EQ(client.receive_raw(milliseconds(2000)), "second");
  EXPECT_EQ(client.receive_raw(milliseconds(2000)), "third");
  EXPECT_FALSE(client.receive_raw(milliseconds(50)).has_value());
}

TEST(DatagramIoTest, SendingToAVanishedPeerDoesNotStopReceiving) {
  DatagramIo io;
  LoopbackSocket server;
  Endpoint vanished;
  {
    LoopbackSocket gone;
    vanished = Endpoint(gone.socket.local_endpoint());
  }
  Outbox outbox;
  outbox.push(vanished, "anyone?", true);
  io.send(server.fd(), outbox);
  UdpClient client(server.port());
  client.send_raw("1");
  client.send_raw("2");
  const auto inbox = receive_at_least(io, server, 2);
  ASSERT_EQ(inbox.size(), 2U);
  EXPECT_EQ(inbox[0].text, "1");
  EXPECT_EQ(inbox[1].text, "2");
}

// A socket connected to a port nobody listens on, with the refusal of one
// datagram sent there pending (the kernel's port-unreachable error becomes
// the connected socket's ECONNREFUSED), and the peer then back on its port.
struct RefusedThenBack {
  RefusedThenBack() {
    {
      LoopbackSocket gone;
      udp_peer = gone.socket.local_endpoint();
    }
    peer_address = Endpoint(udp_peer);
    server.socket.connect(udp_peer);
    Outbox outbox;
    outbox.push(peer_address, "anyone?", true);
    io.send(server.fd(), outbox, &peer_address);
    peer = std::make_unique<boost::asio::ip::udp::socket>(context, udp_peer);
    peer->non_blocking(true);
  }
  // What the peer received within two seconds, or nothing.
  std::optional<std::string> peer_receive() {
    pollfd readable{peer->native_handle(), POLLIN, 0};
    if (::poll(&readable, 1, 2000) <= 0) {
      return std::nullopt;
    }
    char buffer[64];
    boost::asio::ip::udp::endpoint from;
    const auto length = peer->receive_from(boost::asio::buffer(buffer), from);
    return std::string(buffer, length);
  }

  DatagramIo io;
  LoopbackSocket server;
  boost::asio::ip::udp::endpoint udp_peer;
  Endpoint peer_address;
  boost::asio::io_context context;
  std::unique_ptr<boost::asio::ip::udp::socket> peer;
};

TEST(DatagramIoTest, AConnectedSocketSendsPastAPendingRefusal) {
  RefusedThenBack socket;
  Outbox outbox;
  outbox.push(socket.peer_address, "hello", true);
  socket.io.send(socket.server.fd(), outbox, &socket.peer_address);
  EXPECT_EQ(socket.peer_receive(), std::string("hello\0", 6));
}

TEST(DatagramIoTest, AConnectedSocketReceivesPastAPendingRefusal) {
  RefusedThenBack socket;
  socket.peer->send_to(boost::asio::buffer(std::string_view("(done)")),
                       socket.server.socket.local_endpoint());
  // Once the datagram is queued (FIONREAD leaves the pending error alone),
  // one drain must return it, not stop at the error.
  int queued = 0;
  const auto deadline = std::chrono::steady_clock::now() + milliseconds(2000);
  while (::ioctl(socket.server.fd(), FIONREAD, &queued) == 0 && queued == 0 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::yield();
  }
  std::deque<Datagram> inbox;
  EXPECT_EQ(socket.io.receive(socket.server.fd(), 7, inbox), 1U);
  ASSERT_EQ(inbox.size(), 1U);
  EXPECT_EQ(inbox[0].text, "(done)");
}

}  // namespace
}  // namespace hamr::sim::net
