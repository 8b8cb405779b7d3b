#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include <boost/asio/io_context.hpp>
#include <boost/asio/generic/datagram_protocol.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/system/error_code.hpp>
#include <tl/expected.hpp>

namespace hamr::server::match {

// Why a DatagramHandshakeClient's hello got no answer.
struct DatagramHandshakeError {
  enum class Kind {
    // The host is not an IP address, or the socket did not open.
    CannotOpen,
    // Every one of the `attempts` hellos went unanswered.
    NoAnswer,
  };
  Kind kind = Kind::NoAnswer;
  // The system's reason for CannotOpen; empty for NoAnswer.
  boost::system::error_code cause;
};

// A datagram client of one port of an RCSS server (hamr-sim or rcssserver),
// over UDP or hamr-sim's local transport (AF_UNIX datagrams at the
// abstract name hamr-rcss:PORT, docs/simulator.md). It says its hello to
// the server's well-known port every `retry` until a datagram answers (or
// `attempts` hellos went unanswered), then talks to the socket the answer
// came from: rcssserver answers each client from a socket of its own.
// Locally it then connects its socket to that one, so the server's sends
// are not held to the 11 datagrams an unconnected AF_UNIX socket queues:
// a monitor gets every frame however late its thread reads them. What the hello, the answer and the farewell are, and
// what the datagrams mean, belongs to its listener (MonitorClient,
// TrainerClient).
//
// Ownership: a member of its listener, which start() takes as a shared_ptr.
// Every pending operation holds the listener, so both live until the last
// operation ended; close() ends them, and so does destroying the
// io_context. The client itself only finds the listener (a weak_ptr), and
// forgets it on close() or when it gives up.
// Thread-safety: none of its own. Every method must be called on the
// strand given to the constructor (a single-threaded test may call them
// while no handler runs); the listener is called on that strand.
class DatagramHandshakeClient {
 public:
  using Executor = boost::asio::strand<boost::asio::io_context::executor_type>;
  using Endpoint = boost::asio::generic::datagram_protocol::endpoint;

  // What the client reports.
  class Listener {
   public:
    virtual ~Listener() = default;
    // Once: a value when a datagram answered the hello; the error when the
    // socket did not open or no hello was answered (the client is then
    // closed).
    virtual void on_answer(const tl::expected<void, DatagramHandshakeError>& answer) = 0;
    // Every datagram from the server without its trailing NULs, those before
    // the answer too; the answer comes right after on_answer().
    virtual void on_datagram(std::string_view datagram) = 0;
  };

  // Where the server listens and how patiently the hello is repeated.
  struct Target {
    std::string host = "127.0.0.1";
    // The well-known port: rcssserver's player port 6000, trainer 6001.
    std::uint16_t port = 6000;
    std::chrono::milliseconds retry{200};
    int attempts = 50;
    // Reach hamr-sim's local transport at hamr-rcss:`port` instead of UDP
    // (`host` is then not used).
    bool local = false;
  };

  // What the client says and what it takes for an answer.
  struct Protocol {
    // Sent with a NUL, as rcssserver's own clients do.
    std::string hello;
    // How the answer starts; empty: the first datagram of any kind answers.
    std::string answer_prefix;
    // The receive queue to ask the kernel for (capped by rmem_max); 0 keeps
    // the system default.
    int receive_buffer_bytes = 0;
  };

  DatagramHandshakeClient(Executor executor, Target target, Protocol protocol);
  DatagramHandshakeClient(const DatagramHandshakeClient&) = delete;
  DatagramHandshakeClient& operator=(const DatagramHandshakeClient&) = delete;

  // Opens the socket and says the hello; `listener` hears what follows.
  // Does nothing after close() or a second time.
  void start(const std::shared_ptr<Listener>& listener);
  // Sends `text` and a NUL to the port that answered (before the answer: to
  // the well-known port). Nothing once closed.
  void send(std::string_view text);
  // Hands the datagrams already queued on the socket, at most `most`, to the
  // listener now; returns how many. Nothing before the answer or
  // once closed.
  std::size_t drain(std::size_t most);
  // Says `farewell` (unless empty) if the server answered, closes the socket
  // and forgets the listener: no calls afterwards. A second call does
  // nothing.
  void close(std::string_view farewell);

  bool answered() const { return answered_; }
  bool closed() const { return closed_; }

 private:
  void do_say_hello();
  void on_retry(const boost::system::error_code& error);
  void do_receive();
  void on_receive(const boost::system::error_code& error, std::size_t bytes);
  // Takes one datagram that came from `from`: as the answer if it is one,
  // then to the listener.
  void take(std::string_view datagram, const Endpoint& from);
  void give_up(DatagramHandshakeError error);

  // Opens the socket for target_ and sets server_ to its well-known port.
  [[nodiscard]] boost::system::error_code open();

  Target target_;
  Protocol protocol_;
  boost::asio::generic::datagram_protocol::socket socket_;
  boost::asio::steady_timer retry_timer_;
  Endpoint server_;
  Endpoint from_;
  // The largest RCSS datagram: rcssserver sends from an 8192-byte buffer.
  static constexpr std::size_t kDatagramBytes = 8192;
  std::array<char, kDatagramBytes> buffer_{};
  std::weak_ptr<Listener> listener_;
  bool started_ = false;
  bool answered_ = false;
  bool closed_ = false;
  int hellos_ = 0;
};

}  // namespace hamr::server::match
