#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http/message.hpp>
#include <boost/beast/http/string_body.hpp>
#include <boost/beast/websocket/stream.hpp>

#include "server/net/event_hub.hpp"
#include "server/net/handler.hpp"
#include "server/net/session_limits.hpp"
#include "server/net/session_registry.hpp"
#include "server/net/subscriber.hpp"

namespace hamr::server::net {

// One WebSocket connection fed by the EventHub (Beast chat-multi's
// websocket_session): accepts the upgrade, sends the Subscription's initial
// messages, subscribes to its topics and writes every delivered message as a
// text frame, one write at a time. Client messages are read and discarded
// (reading keeps control frames and the close handshake going).
// Slow clients: a droppable message (a field frame) is a snapshot, so a
// newer one takes the place of one still waiting: a lagging client gets the
// newest frame each time it works through its backlog, never a stale one.
// Beyond limits.websocket_queue_limit waiting messages the oldest event
// (not the one being written, never the waiting frame) goes. Every drop is
// counted; memory stays bounded whatever the client does, and enqueueing is
// constant time. A client that lost events is told so: a gap notice,
// `{"type":"gap","dropped":N}`, waits behind the messages kept, N the events
// lost since the previous notice (while it waits, later losses add to it),
// so the client knows to read the stored history again. Telemetry kinds the
// subscription left out are never queued.
// Ownership: shared; kept alive by its pending read/write; the hub holds it
// by weak pointer.
// Thread-safety: network steps run on the socket's strand; deliver(),
// stats() and shutdown() may be called from any thread (the queue has its
// own mutex, so a publisher never waits for the network).
class WebSocketSession : public Subscriber,
                         public Closable,
                         public std::enable_shared_from_this<WebSocketSession> {
 public:
  WebSocketSession(boost::beast::tcp_stream&& stream, EventHub& hub,
                   std::shared_ptr<SessionRegistry> registry, const SessionLimits& limits);
  ~WebSocketSession() override;

  // Accepts the handshake for `request`, then sends and subscribes per
  // `subscription`.
  void run(boost::beast::http::request<boost::beast::http::string_body> request,
           Subscription subscription);

  void deliver(const HubMessage& message) override;
  [[nodiscard]] SubscriberStats stats() const override;

  // Closes with going_away after the frame being written.
  void shutdown() override;

 private:
  void on_accept(boost::beast::error_code ec);
  void do_read();
  void on_read(boost::beast::error_code ec, std::size_t bytes);
  void do_write();
  void on_write(boost::beast::error_code ec, std::size_t bytes);
  void do_close();
  void on_close(boost::beast::error_code ec);
  void enqueue_locked(const HubMessage& message);
  // The index of the oldest message that may be dropped: at or after
  // `first_free`, neither the waiting frame nor the waiting gap notice.
  [[nodiscard]] std::optional<std::size_t> oldest_event_locked(std::size_t first_free) const;
  // Adds `lost` events to the waiting gap notice, or queues a new one.
  void note_gap_locked(std::uint64_t lost, std::size_t first_free);
  // Keeps waiting_droppable_ and waiting_gap_ on their messages after the
  // one at `position` left the queue.
  void on_erased_locked(std::size_t position);
  void clear_queue_locked();

  boost::beast::websocket::stream<boost::beast::tcp_stream> ws_;
  boost::beast::flat_buffer buffer_;
  EventHub& hub_;
  std::shared_ptr<SessionRegistry> registry_;
  SessionLimits limits_;
  SessionRegistry::Id registry_id_ = 0;
  std::vector<std::string> topics_;
  std::optional<std::set<std::string, std::less<>>> telemetry_kinds_;

  mutable std::mutex mutex_;
  std::deque<HubMessage> queue_;
  std::optional<std::size_t> waiting_droppable_;  // its index in queue_
  std::optional<std::size_t> waiting_gap_;        // its index in queue_
  std::uint64_t waiting_gap_count_ = 0;           // the events it reports
  std::uint64_t dropped_ = 0;
  bool open_ = false;       // handshake done, not yet closing: writes may start
  bool writing_ = false;    // queue_.front() is being written
  bool close_wanted_ = false;
  bool closing_ = false;    // async_close started or the stream failed
};

}  // namespace hamr::server::net
