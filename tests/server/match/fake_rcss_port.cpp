#include "tests/server/match/fake_rcss_port.hpp"

#include <boost/asio/buffer.hpp>
#include <boost/asio/ip/address.hpp>

namespace hamr::server::match::testing {

namespace asio = boost::asio;
using asio::ip::udp;

FakeRcssPort::Port::Port(asio::io_context& io)
    : socket(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0)) {}

FakeRcssPort::FakeRcssPort(asio::io_context& io) : well_known_(io), answering_(io) {
  do_receive(well_known_);
  do_receive(answering_);
}

void FakeRcssPort::answer(std::string_view text) {
  if (client_.port() == 0) {
    return;
  }
  std::string datagram(text);
  datagram.push_back('\0');
  boost::system::error_code ignored;
  answering_.socket.send_to(asio::buffer(datagram), client_, 0, ignored);
}

void FakeRcssPort::do_receive(Port& port) {
  // The receive the destructor aborts may run after this object is gone:
  // it returns before touching it.
  port.socket.async_receive_from(
      asio::buffer(port.buffer), port.from,
      [this, &port](const boost::system::error_code& error, std::size_t bytes) {
        if (error == asio::error::operation_aborted) {
          return;
        }
        if (!error) {
          std::string text(port.buffer.data(), bytes);
          while (!text.empty() && text.back() == '\0') {
            text.pop_back();
          }
          port.heard.push_back(std::move(text));
          if (&port == &well_known_) {
            client_ = port.from;
          }
        }
        do_receive(port);
      });
}

}  // namespace hamr::server::match::testing
