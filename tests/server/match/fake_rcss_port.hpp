#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

namespace hamr::server::match::testing {

// A stand-in for one port of an RCSS server on 127.0.0.1, run on the test's
// io_context: it records the datagrams that come to its well-known port and
// to a second, answering port, and answers from the answering port, as
// rcssserver answers each client from a socket of its own. It says nothing
// unless told to. Owns both sockets; not thread-safe.
class FakeRcssPort {
 public:
  explicit FakeRcssPort(boost::asio::io_context& io);
  FakeRcssPort(const FakeRcssPort&) = delete;
  FakeRcssPort& operator=(const FakeRcssPort&) = delete;

  std::uint16_t port() const { return well_known_.socket.local_endpoint().port(); }
  std::uint16_t answer_port() const { return answering_.socket.local_endpoint().port(); }

  // What came to each port so far, in order, without trailing NULs.
  const std::vector<std::string>& heard() const { return well_known_.heard; }
  const std::vector<std::string>& heard_on_answer_port() const { return answering_.heard; }

  // Sends `text` and a NUL from the answering port to the client that last
  // spoke to the well-known port (none yet: nothing is sent).
  void answer(std::string_view text);

 private:
  struct Port {
    explicit Port(boost::asio::io_context& io);
    boost::asio::ip::udp::socket socket;
    boost::asio::ip::udp::endpoint from;
    std::array<char, 8192> buffer{};
    std::vector<std::string> heard;
  };

  void do_receive(Port& port);

  Port well_known_;
  Port answering_;
  boost::asio::ip::udp::endpoint client_;
};

}  // namespace hamr::server::match::testing
