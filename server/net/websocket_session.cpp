#include "server/net/websocket_session.hpp"

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core/buffers_to_string.hpp>
#include <boost/beast/version.hpp>
#include <boost/beast/websocket/error.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

namespace hamr::server::net {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;

WebSocketSession::WebSocketSession(beast::tcp_stream&& stream, EventHub& hub,
                                   std::shared_ptr<SessionRegistry> registry,
                                   const SessionLimits& limits)
    : ws_(std::move(stream)), hub_(hub), registry_(std::move(registry)), limits_(limits) {}

WebSocketSession::~WebSocketSession() {
  hub_.unsubscribe(this);
  if (registry_id_ != 0) {
    registry_->remove(registry_id_);
  }
}

void WebSocketSession::run(beast::http::request<beast::http::string_body> request,
                           Subscription subscription) {
  topics_ = std::move(subscription.topics);
  telemetry_kinds_ = std::move(subscription.telemetry_kinds);
  {
    const std::lock_guard lock(mutex_);
    for (const auto& message : subscription.initial) {
      enqueue_locked(message);
    }
  }
  registry_id_ = registry_->add(shared_from_this());
  // The websocket stream has its own timeouts (handshake, idle with pings);
  // the tcp_stream's were turned off by the HTTP session.
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& response) {
    response.set(beast::http::field::server, "hamr-manager");
  }));
  ws_.read_message_max(limits_.websocket_read_limit);
  ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
    self->on_accept(ec);
  });
}

void WebSocketSession::on_accept(beast::error_code ec) {
  if (ec) {
    spdlog::debug("WebSocket accept: {}", ec.message());
    const std::lock_guard lock(mutex_);
    closing_ = true;
    clear_queue_locked();
    return;
  }
  // Subscribing after the initial messages were queued keeps them first.
  for (const auto& topic : topics_) {
    hub_.subscribe(topic, shared_from_this());
  }
  bool close_now = false;
  bool write_now = false;
  {
    const std::lock_guard lock(mutex_);
    open_ = true;
    if (close_wanted_) {
      close_now = true;
    } else if (!queue_.empty() && !writing_) {
      writing_ = true;
      write_now = true;
    }
  }
  do_read();
  if (close_now) {
    do_close();
  } else if (write_now) {
    do_write();
  }
}

void WebSocketSession::enqueue_locked(const HubMessage& message) {
  // While a write is in flight queue_.front() belongs to it and must stay.
  const std::size_t first_free = writing_ ? 1 : 0;
  if (message.droppable && waiting_droppable_ && *waiting_droppable_ >= first_free) {
    // The newer snapshot takes the waiting one's place in line.
    queue_[*waiting_droppable_] = message;
    ++dropped_;
    return;
  }
  queue_.push_back(message);
  if (message.droppable) {
    waiting_droppable_ = queue_.size() - 1;
  }
  // Dropping events queues a gap notice unless one waits already: room is
  // made for it too, so the queue never exceeds the limit.
  const bool notice_waiting = waiting_gap_ && *waiting_gap_ >= first_free;
  std::uint64_t lost = 0;
  const auto over_limit = [&] {
    const std::size_t notice = lost > 0 && !notice_waiting ? 1 : 0;
    return queue_.size() + notice > limits_.websocket_queue_limit;
  };
  while (over_limit()) {
    const auto victim = oldest_event_locked(first_free);
    if (!victim) {
      break;
    }
    queue_.erase(queue_.begin() + static_cast<std::ptrdiff_t>(*victim));
    ++dropped_;
    ++lost;
    on_erased_locked(*victim);
  }
  if (lost > 0) {
    note_gap_locked(lost, first_free);
  }
}

std::optional<std::size_t> WebSocketSession::oldest_event_locked(std::size_t first_free) const {
  for (std::size_t index = first_free; index < queue_.size(); ++index) {
    if (index != waiting_droppable_ && index != waiting_gap_) {
      return index;
    }
  }
  return std::nullopt;
}

void WebSocketSession::note_gap_locked(std::uint64_t lost, std::size_t first_free) {
  const bool waiting = waiting_gap_ && *waiting_gap_ >= first_free;
  waiting_gap_count_ = waiting ? waiting_gap_count_ + lost : lost;
  auto notice = HubMessage::make(fmt::format(R"({{"dropped":{},"type":"gap"}})", waiting_gap_count_));
  if (waiting) {
    queue_[*waiting_gap_] = std::move(notice);
    return;
  }
  queue_.push_back(std::move(notice));
  waiting_gap_ = queue_.size() - 1;
}

void WebSocketSession::on_erased_locked(std::size_t position) {
  for (auto* waiting : {&waiting_droppable_, &waiting_gap_}) {
    if (!*waiting) {
      continue;
    }
    if (**waiting == position) {
      waiting->reset();
    } else if (**waiting > position) {
      --**waiting;
    }
  }
}

void WebSocketSession::clear_queue_locked() {
  queue_.clear();
  waiting_droppable_.reset();
  waiting_gap_.reset();
}

void WebSocketSession::deliver(const HubMessage& message) {
  bool start = false;
  {
    const std::lock_guard lock(mutex_);
    if (closing_ || close_wanted_) {
      return;
    }
    if (!message.telemetry_kind.empty() && telemetry_kinds_ &&
        !telemetry_kinds_->contains(message.telemetry_kind)) {
      return;
    }
    enqueue_locked(message);
    if (open_ && !writing_) {
      writing_ = true;
      start = true;
    }
  }
  if (start) {
    // Writes happen on the session's strand, never on the publisher's thread.
    asio::post(ws_.get_executor(), [self = shared_from_this()] { self->do_write(); });
  }
}

SubscriberStats WebSocketSession::stats() const {
  const std::lock_guard lock(mutex_);
  return SubscriberStats{queue_.size(), dropped_};
}

void WebSocketSession::shutdown() {
  asio::post(ws_.get_executor(), [self = shared_from_this()] {
    bool close_now = false;
    {
      const std::lock_guard lock(self->mutex_);
      self->close_wanted_ = true;
      // Before the handshake completes on_accept closes; during a write
      // on_write does.
      close_now = self->open_ && !self->writing_;
    }
    if (close_now) {
      self->do_close();
    }
  });
}

void WebSocketSession::do_read() {
  ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t bytes) {
    self->on_read(ec, bytes);
  });
}

void WebSocketSession::on_read(beast::error_code ec, std::size_t /*bytes*/) {
  if (ec) {
    if (ec != websocket::error::closed && ec != asio::error::operation_aborted) {
      spdlog::debug("WebSocket read: {}", ec.message());
    }
    const std::lock_guard lock(mutex_);
    closing_ = true;
    open_ = false;
    return;
  }
  // Client messages carry nothing the server acts on; reading them keeps
  // pings, pongs and the close handshake flowing.
  buffer_.consume(buffer_.size());
  do_read();
}

void WebSocketSession::do_write() {
  std::shared_ptr<const std::string> text;
  {
    const std::lock_guard lock(mutex_);
    if (queue_.empty() || closing_) {
      writing_ = false;
      return;
    }
    text = queue_.front().text;
  }
  ws_.text(true);
  ws_.async_write(asio::buffer(*text),
                  [self = shared_from_this(), text](beast::error_code ec, std::size_t bytes) {
                    self->on_write(ec, bytes);
                  });
}

void WebSocketSession::on_write(beast::error_code ec, std::size_t /*bytes*/) {
  bool next = false;
  bool close_now = false;
  {
    const std::lock_guard lock(mutex_);
    if (!queue_.empty()) {
      queue_.pop_front();
      on_erased_locked(0);
    }
    if (ec) {
      if (ec != asio::error::operation_aborted && ec != websocket::error::closed) {
        spdlog::debug("WebSocket write: {}", ec.message());
      }
      writing_ = false;
      closing_ = true;
      open_ = false;
      clear_queue_locked();
      return;
    }
    if (close_wanted_) {
      writing_ = false;
      close_now = true;
    } else if (queue_.empty()) {
      writing_ = false;
    } else {
      next = true;
    }
  }
  if (close_now) {
    do_close();
  } else if (next) {
    do_write();
  }
}

void WebSocketSession::do_close() {
  {
    const std::lock_guard lock(mutex_);
    if (closing_) {
      return;
    }
    closing_ = true;
    open_ = false;
    clear_queue_locked();
  }
  hub_.unsubscribe(this);
  ws_.async_close(websocket::close_code::going_away,
                  [self = shared_from_this()](beast::error_code ec) { self->on_close(ec); });
}

void WebSocketSession::on_close(beast::error_code ec) {
  if (ec && ec != asio::error::operation_aborted) {
    spdlog::debug("WebSocket close: {}", ec.message());
  }
}

}  // namespace hamr::server::net
