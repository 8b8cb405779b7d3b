#include "server/match/datagram_handshake_client.hpp"

#include <string>
#include <utility>

#include <boost/asio/ip/address.hpp>
#include <boost/asio/ip/udp.hpp>

#include "rcss/local_address.hpp"

namespace hamr::server::match {

namespace asio = boost::asio;

DatagramHandshakeClient::DatagramHandshakeClient(Executor executor, Target target, Protocol protocol)
    : target_(std::move(target)),
      protocol_(std::move(protocol)),
      socket_(executor),
      retry_timer_(executor) {}

void DatagramHandshakeClient::start(const std::shared_ptr<Listener>& listener) {
  if (started_ || closed_) {
    return;
  }
  started_ = true;
  listener_ = listener;
  boost::system::error_code error = open();
  if (!error && protocol_.receive_buffer_bytes > 0) {
    // A smaller queue than asked for still works: the kernel's cap is no
    // reason to fail.
    boost::system::error_code ignored;
    socket_.set_option(asio::socket_base::receive_buffer_size(protocol_.receive_buffer_bytes),
                       ignored);
  }
  if (error) {
    give_up(DatagramHandshakeError{DatagramHandshakeError::Kind::CannotOpen, error});
    return;
  }
  do_receive();
  do_say_hello();
}

boost::system::error_code DatagramHandshakeClient::open() {
  boost::system::error_code error;
  if (!target_.local) {
    const auto address = asio::ip::make_address(target_.host, error);
    if (!error) {
      server_ = Endpoint(asio::ip::udp::endpoint(address, target_.port));
      socket_.open(server_.protocol(), error);
    }
    return error;
  }
  const auto welcome = rcss::local_welcome_address(target_.port);
  server_ = Endpoint(welcome.data(), welcome.length);
  socket_.open(server_.protocol(), error);
  if (!error) {
    const auto autobind = rcss::local_autobind_address();
    socket_.bind(Endpoint(autobind.data(), autobind.length), error);
  }
  return error;
}

void DatagramHandshakeClient::do_say_hello() {
  if (closed_ || answered_) {
    return;
  }
  if (hellos_++ >= target_.attempts) {
    give_up(DatagramHandshakeError{DatagramHandshakeError::Kind::NoAnswer, {}});
    return;
  }
  send(protocol_.hello);
  retry_timer_.expires_after(target_.retry);
  retry_timer_.async_wait([this, listener = listener_.lock()](
                              const boost::system::error_code& error) { on_retry(error); });
}

void DatagramHandshakeClient::on_retry(const boost::system::error_code& error) {
  if (error == asio::error::operation_aborted) {
    return;
  }
  do_say_hello();
}

void DatagramHandshakeClient::send(std::string_view text) {
  if (closed_) {
    return;
  }
  static constexpr char kNul = '\0';
  const std::array<asio::const_buffer, 2> datagram = {asio::buffer(text.data(), text.size()),
                                                      asio::buffer(&kNul, 1)};
  // A datagram to a port (or local name) nobody binds yet fails or is lost;
  // the hello is repeated, and the server's answers tell whether later
  // commands arrived.
  boost::system::error_code ignored;
  socket_.send_to(datagram, server_, 0, ignored);
}

void DatagramHandshakeClient::do_receive() {
  socket_.async_receive_from(
      asio::buffer(buffer_), from_,
      [this, listener = listener_.lock()](const boost::system::error_code& error,
                                          std::size_t bytes) { on_receive(error, bytes); });
}

void DatagramHandshakeClient::on_receive(const boost::system::error_code& error, std::size_t bytes) {
  if (closed_ || error == asio::error::operation_aborted) {
    return;
  }
  // An error here is ICMP port unreachable for a hello sent before the
  // server bound its port: the retry goes on.
  if (!error) {
    take(std::string_view(buffer_.data(), bytes), from_);
  }
  if (!closed_) {
    do_receive();
  }
}

void DatagramHandshakeClient::take(std::string_view datagram, const Endpoint& from) {
  while (!datagram.empty() && datagram.back() == '\0') {
    datagram.remove_suffix(1);
  }
  if (!answered_ && datagram.starts_with(protocol_.answer_prefix)) {
    // Every later datagram to the server goes to the port it answered from.
    answered_ = true;
    server_ = from;
    if (target_.local) {
      // Connected, the server's socket may queue to ours past
      // max_dgram_qlen; a refusal leaves it unconnected, which still works.
      boost::system::error_code ignored;
      socket_.connect(server_, ignored);
    }
    retry_timer_.cancel();
    if (auto listener = listener_.lock()) {
      listener->on_answer({});
    }
  }
  // A listener that closed the client in on_answer() is forgotten.
  if (auto listener = listener_.lock()) {
    listener->on_datagram(datagram);
  }
}

std::size_t DatagramHandshakeClient::drain(std::size_t most) {
  // Not buffer_: the pending receive may fill that one from another thread
  // of the io_context.
  std::array<char, kDatagramBytes> buffer{};
  Endpoint from;
  std::size_t drained = 0;
  boost::system::error_code error;
  while (drained < most && answered_ && !closed_ && socket_.available(error) > 0 && !error) {
    const std::size_t bytes = socket_.receive_from(asio::buffer(buffer), from, 0, error);
    if (error) {
      break;
    }
    ++drained;
    take(std::string_view(buffer.data(), bytes), from);
  }
  return drained;
}

void DatagramHandshakeClient::close(std::string_view farewell) {
  if (closed_) {
    return;
  }
  if (answered_ && !farewell.empty()) {
    send(farewell);
  }
  closed_ = true;
  retry_timer_.cancel();
  boost::system::error_code ignored;
  socket_.close(ignored);
  listener_.reset();
}

void DatagramHandshakeClient::give_up(DatagramHandshakeError error) {
  const auto listener = listener_.lock();
  close("");
  if (listener) {
    listener->on_answer(tl::unexpected(std::move(error)));
  }
}

}  // namespace hamr::server::match
