#include "server/match/datagram_handshake_client.hpp"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <boost/asio/ip/address.hpp>
#include <boost/asio/strand.hpp>
#include <gtest/gtest.h>

#include "tests/server/match/fake_rcss_port.hpp"
#include "tests/support/wait.hpp"
#include "rcss/local_address.hpp"

namespace hamr::server::match {
namespace {

using test_support::run_until;
using namespace std::chrono_literals;
using Answer = tl::expected<void, DatagramHandshakeError>;

// Owns a client saying "(init)" and records what it hears, as
// MonitorClient and TrainerClient do.
class Recorder : public DatagramHandshakeClient::Listener {
 public:
  Recorder(boost::asio::io_context& io, DatagramHandshakeClient::Target target,
           std::string answer_prefix)
      : client(boost::asio::make_strand(io), std::move(target),
               DatagramHandshakeClient::Protocol{"(init)", std::move(answer_prefix), 0}) {}

  void on_answer(const Answer& result) override { answer = result; }
  void on_datagram(std::string_view datagram) override { datagrams.emplace_back(datagram); }

  DatagramHandshakeClient client;
  std::optional<Answer> answer;
  std::vector<std::string> datagrams;
};

// A client of a FakeRcssPort. The test thread runs the io_context, so
// calling the client between runs is calling it on its strand; what a test
// leaves open ends with the io_context.
class DatagramHandshakeClientTest : public ::testing::Test {
 protected:
  std::shared_ptr<Recorder> start(std::string answer_prefix = "(init ok)",
                                  std::chrono::milliseconds retry = 100ms, int attempts = 50) {
    auto recorder = std::make_shared<Recorder>(
        io, DatagramHandshakeClient::Target{"127.0.0.1", server.port(), retry, attempts},
        std::move(answer_prefix));
    recorder->client.start(recorder);
    return recorder;
  }
  // Starts a client and answers its first hello with `text`; null when the
  // hello or the answer did not come.
  std::shared_ptr<Recorder> start_answered(const std::string& answer_prefix = "(init ok)",
                                           const std::string& text = "(init ok)") {
    auto recorder = start(answer_prefix);
    if (!run_until(io, [&] { return !server.heard().empty(); })) {
      return nullptr;
    }
    server.answer(text);
    if (!run_until(io, [&] { return recorder->answer.has_value(); })) {
      return nullptr;
    }
    return recorder;
  }

  boost::asio::io_context io;
  testing::FakeRcssPort server{io};
};

TEST_F(DatagramHandshakeClientTest, AnsweredHelloIsReportedAndDelivered) {
  auto recorder = start_answered();
  ASSERT_TRUE(recorder);
  EXPECT_TRUE(recorder->answer->has_value());
  EXPECT_TRUE(recorder->client.answered());
  EXPECT_EQ(server.heard().front(), "(init)");
  EXPECT_EQ(recorder->datagrams, std::vector<std::string>{"(init ok)"});
}

TEST_F(DatagramHandshakeClientTest, AnyDatagramAnswersWithoutAPrefix) {
  auto recorder = start_answered("", "(server_param (goal_width 14.02))");
  ASSERT_TRUE(recorder);
  EXPECT_TRUE(recorder->answer->has_value());
  EXPECT_EQ(recorder->datagrams, std::vector<std::string>{"(server_param (goal_width 14.02))"});
}

TEST_F(DatagramHandshakeClientTest, OtherDatagramsAreDeliveredButDoNotAnswer) {
  auto recorder = start("(init ok)", 10ms);
  ASSERT_TRUE(run_until(io, [&] { return !server.heard().empty(); }));
  server.answer("(error illegal_command_form)");
  ASSERT_TRUE(run_until(io, [&] { return recorder->datagrams.size() == 1; }));
  EXPECT_FALSE(recorder->answer);
  EXPECT_FALSE(recorder->client.answered());
  // Still unanswered, so the hello goes on.
  const std::size_t hellos = server.heard().size();
  ASSERT_TRUE(run_until(io, [&] { return server.heard().size() > hellos; }));
  server.answer("(init ok)");
  ASSERT_TRUE(run_until(io, [&] { return recorder->answer.has_value(); }));
  EXPECT_EQ(recorder->datagrams,
            (std::vector<std::string>{"(error illegal_command_form)", "(init ok)"}));
}

TEST_F(DatagramHandshakeClientTest, TalksToThePortThatAnswered) {
  auto recorder = start_answered();
  ASSERT_TRUE(recorder);
  recorder->client.send("(start)");
  ASSERT_TRUE(run_until(io, [&] { return !server.heard_on_answer_port().empty(); }));
  EXPECT_EQ(server.heard_on_answer_port(), std::vector<std::string>{"(start)"});
  for (const auto& hello : server.heard()) {
    EXPECT_EQ(hello, "(init)");
  }
}

TEST_F(DatagramHandshakeClientTest, RetriesThenGivesUp) {
  auto recorder = start("(init ok)", 10ms, 3);
  ASSERT_TRUE(run_until(io, [&] { return recorder->answer.has_value(); }, 5s));
  ASSERT_FALSE(recorder->answer->has_value());
  EXPECT_EQ(recorder->answer->error().kind, DatagramHandshakeError::Kind::NoAnswer);
  EXPECT_TRUE(recorder->client.closed());
  ASSERT_TRUE(run_until(io, [&] { return server.heard().size() == 3; }, 5s));
  EXPECT_EQ(server.heard(), std::vector<std::string>(3, "(init)"));
}

TEST_F(DatagramHandshakeClientTest, AHostThatIsNoAddressCannotOpen) {
  auto recorder =
      std::make_shared<Recorder>(io, DatagramHandshakeClient::Target{"no host", 6000, 10ms, 3}, "");
  recorder->client.start(recorder);
  ASSERT_TRUE(recorder->answer);
  ASSERT_FALSE(recorder->answer->has_value());
  EXPECT_EQ(recorder->answer->error().kind, DatagramHandshakeError::Kind::CannotOpen);
  EXPECT_TRUE(recorder->answer->error().cause);
  EXPECT_TRUE(recorder->client.closed());
}

TEST_F(DatagramHandshakeClientTest, CloseSaysTheFarewellOnceAndEndsCallbacks) {
  auto recorder = start_answered();
  ASSERT_TRUE(recorder);
  recorder->client.close("(bye)");
  recorder->client.close("(bye)");
  recorder->client.send("(late)");
  EXPECT_TRUE(recorder->client.closed());
  server.answer("(ok late)");
  ASSERT_TRUE(run_until(io, [&] { return !server.heard_on_answer_port().empty(); }));
  io.restart();
  io.poll();
  EXPECT_EQ(server.heard_on_answer_port(), std::vector<std::string>{"(bye)"});
  EXPECT_EQ(recorder->datagrams, std::vector<std::string>{"(init ok)"});
}

TEST_F(DatagramHandshakeClientTest, CloseBeforeTheAnswerSaysNoFarewell) {
  auto recorder = start();
  ASSERT_TRUE(run_until(io, [&] { return !server.heard().empty(); }));
  recorder->client.close("(bye)");
  // A farewell would have been queued at the well-known port before this.
  using boost::asio::ip::udp;
  udp::socket probe(io, udp::endpoint(udp::v4(), 0));
  probe.send_to(boost::asio::buffer(std::string_view("(probe)")),
                udp::endpoint(boost::asio::ip::make_address("127.0.0.1"), server.port()));
  ASSERT_TRUE(run_until(io, [&] { return server.heard().back() == "(probe)"; }));
  for (std::size_t i = 0; i + 1 < server.heard().size(); ++i) {
    EXPECT_EQ(server.heard()[i], "(init)");
  }
  EXPECT_FALSE(recorder->answer);
}

TEST_F(DatagramHandshakeClientTest, DrainHandsOverWhatIsQueued) {
  auto recorder = start_answered();
  ASSERT_TRUE(recorder);
  // The io_context is not running: these wait in the socket's queue.
  server.answer("(a)");
  server.answer("(b)");
  server.answer("(c)");
  EXPECT_EQ(recorder->client.drain(2), 2U);
  EXPECT_EQ(recorder->datagrams, (std::vector<std::string>{"(init ok)", "(a)", "(b)"}));
  EXPECT_EQ(recorder->client.drain(5), 1U);
  EXPECT_EQ(recorder->datagrams.back(), "(c)");
  EXPECT_EQ(recorder->client.drain(5), 0U);
}

// hamr-sim's local transport seen from a client: a welcome socket at
// hamr-rcss:PORT and a second, autobound socket that answers, as hamr-sim
// answers each client from a socket of its own.
class FakeLocalPort {
 public:
  FakeLocalPort() : port_(static_cast<std::uint16_t>(30000 + ::getpid() % 20000)) {
    const auto welcome = rcss::local_welcome_address(port_);
    EXPECT_EQ(::bind(welcome_, welcome.data(), welcome.length), 0);
    const auto autobind = rcss::local_autobind_address();
    EXPECT_EQ(::bind(answering_, autobind.data(), autobind.length), 0);
  }
  ~FakeLocalPort() {
    ::close(welcome_);
    ::close(answering_);
  }
  FakeLocalPort(const FakeLocalPort&) = delete;
  FakeLocalPort& operator=(const FakeLocalPort&) = delete;

  std::uint16_t port() const { return port_; }
  // A datagram waiting on the welcome socket (its sender becomes the
  // client), without waiting.
  std::optional<std::string> hello() { return take(welcome_, true); }
  // A datagram waiting on the answering socket, without waiting.
  std::optional<std::string> command() { return take(answering_, false); }
  // Sends `text` from the answering socket to the client without waiting:
  // false when the client's queue was full (EAGAIN) or the send failed.
  bool answer(std::string_view text) {
    return ::sendto(answering_, text.data(), text.size(), MSG_DONTWAIT,
                    reinterpret_cast<const sockaddr*>(&client_), client_length_) ==
           static_cast<ssize_t>(text.size());
  }

 private:
  std::optional<std::string> take(int fd, bool remember_sender) {
    char buffer[8192];
    sockaddr_un from{};
    socklen_t length = sizeof(from);
    const auto got = ::recvfrom(fd, buffer, sizeof(buffer), MSG_DONTWAIT,
                                reinterpret_cast<sockaddr*>(&from), &length);
    if (got < 0) {
      return std::nullopt;
    }
    if (remember_sender) {
      client_ = from;
      client_length_ = length;
    }
    std::string text(buffer, static_cast<std::size_t>(got));
    while (!text.empty() && text.back() == '\0') {
      text.pop_back();
    }
    return text;
  }

  std::uint16_t port_;
  int welcome_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  int answering_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_un client_{};
  socklen_t client_length_ = 0;
};

TEST(DatagramHandshakeClientLocalTest, TalksToTheAnsweringSocketAndTakesABurstWhole) {
  boost::asio::io_context io;
  FakeLocalPort server;
  auto recorder = std::make_shared<Recorder>(
      io, DatagramHandshakeClient::Target{"unused", server.port(), 100ms, 50, true}, "(init ok)");
  recorder->client.start(recorder);
  std::optional<std::string> hello;
  ASSERT_TRUE(run_until(io, [&] { return (hello = server.hello()).has_value(); }));
  EXPECT_EQ(hello, "(init)");
  ASSERT_TRUE(server.answer(std::string("(init ok)\0", 10)));
  ASSERT_TRUE(run_until(io, [&] { return recorder->answer.has_value(); }));
  EXPECT_TRUE(recorder->answer->has_value());

  // Connected to the answering socket, the client's queue takes more than
  // an unconnected AF_UNIX socket's 11 datagrams before it reads.
  constexpr int kBurst = 40;
  for (int i = 0; i < kBurst; ++i) {
    ASSERT_TRUE(server.answer("(show " + std::to_string(i) + ")")) << i << ": " << errno;
  }
  ASSERT_TRUE(run_until(io, [&] { return recorder->datagrams.size() == 1 + kBurst; }));
  EXPECT_EQ(recorder->datagrams.back(), "(show " + std::to_string(kBurst - 1) + ")");

  recorder->client.send("(look)");
  std::optional<std::string> command;
  ASSERT_TRUE(run_until(io, [&] { return (command = server.command()).has_value(); }));
  EXPECT_EQ(command, "(look)");
  recorder->client.close("(bye)");
}

}  // namespace
}  // namespace hamr::server::match
