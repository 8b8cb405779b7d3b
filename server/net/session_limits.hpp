#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>

namespace hamr::server::net {

// Per-connection bounds shared by every HTTP and WebSocket session of a
// Server. Plain values, copied into each session.
struct SessionLimits {
  // Largest request header block; beyond it 431 request.too_large, then close.
  std::uint32_t header_limit = 16 * 1024;
  // Largest request body; beyond it 413 request.too_large, then close.
  std::uint64_t body_limit = 1024 * 1024;
  // Time allowed to receive a whole request (also the keep-alive idle time)
  // and to write a response; on expiry the connection is closed.
  std::chrono::milliseconds read_timeout = std::chrono::seconds(30);
  // Responses queued on one connection before the session stops reading
  // further pipelined requests until the client takes some.
  std::size_t pipeline_limit = 8;
  // Largest WebSocket message accepted from a client.
  std::size_t websocket_read_limit = 64 * 1024;
  // WebSocket queue: at most one droppable message (a frame) waits, a newer
  // one replaces it; beyond `websocket_queue_limit` waiting messages the
  // oldest goes, and a gap notice (one more message) tells the client how
  // many. Both drops are counted.
  std::size_t websocket_queue_limit = 1024;
};

}  // namespace hamr::server::net
