#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tl/expected.hpp>

namespace hamr::cli::net {

// One call of the manager's REST API: method, target (path and query,
// e.g. "/api/v1/matches?limit=5") and an optional JSON body (serialised).
struct ApiRequest {
  std::string method;
  std::string target;
  std::optional<std::string> body;
  friend bool operator==(const ApiRequest&, const ApiRequest&) = default;
};

// What the manager answered: HTTP status, Content-Type and body.
struct ApiResponse {
  int status = 0;
  std::string content_type;
  std::string body;
};

// Why a call did not produce a response.
struct TransportError {
  enum class Kind {
    // The host name did not resolve.
    Resolve,
    // Nobody accepted the connection (manager not running, wrong port).
    Connect,
    // No answer within the timeout.
    Timeout,
    // The connection broke, or the peer spoke something that is not HTTP
    // or WebSocket.
    Io,
    // The manager answered a WebSocket handshake with an HTTP response
    // instead of switching protocols; `declined` holds that response.
    Declined,
  };
  Kind kind = Kind::Io;
  std::string message;
  std::optional<ApiResponse> declined;
};

// An open WebSocket to /api/v1/stream: text messages in arrival order.
// Owned by the caller; closing happens in the destructor. Not thread-safe.
class Stream {
 public:
  virtual ~Stream() = default;
  // Waits for the next text message. An error when the connection closed
  // or broke (a clean close by the server is Kind::Io with "closed").
  [[nodiscard]] virtual tl::expected<std::string, TransportError> next() = 0;
};

// How hamrctl reaches the manager: one request at a time and streams.
// Implementations decide timeouts and authentication; hamrctl's commands
// only see requests and responses, so tests can stand in for the network.
class Transport {
 public:
  virtual ~Transport() = default;
  // Sends `request` and waits for the whole response.
  [[nodiscard]] virtual tl::expected<ApiResponse, TransportError> send(
      const ApiRequest& request) = 0;
  // Opens a WebSocket at `target` (e.g. "/api/v1/stream?match=1").
  [[nodiscard]] virtual tl::expected<std::unique_ptr<Stream>, TransportError> open_stream(
      const std::string& target) = 0;
};

}  // namespace hamr::cli::net
