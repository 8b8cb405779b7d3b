#include "server/match/trainer_client.hpp"

#include <string>
#include <utility>

#include <boost/asio/ip/address.hpp>
#include <boost/asio/post.hpp>

namespace hamr::server::match {

namespace asio = boost::asio;

std::shared_ptr<TrainerClient> TrainerClient::create(Executor executor, Options options,
                                                     ReplyHandler on_reply) {
  return std::make_shared<TrainerClient>(Token{}, executor, std::move(options),
                                         std::move(on_reply));
}

TrainerClient::TrainerClient(Token, Executor executor, Options options, ReplyHandler on_reply)
    : executor_(executor),
      options_(std::move(options)),
      socket_(executor),
      retry_timer_(executor),
      on_reply_(std::move(on_reply)) {}

void TrainerClient::start() {
  asio::post(executor_, [self = shared_from_this()] {
    boost::system::error_code error;
    const auto address = asio::ip::make_address(self->options_.host, error);
    if (!error) {
      self->server_ = asio::ip::udp::endpoint(address, self->options_.port);
      self->socket_.open(self->server_.protocol(), error);
    }
    if (error) {
      self->closed_ = true;
      if (self->on_reply_) {
        self->on_reply_("(error cannot_open_socket)");
      }
      return;
    }
    self->do_receive();
    self->do_send_init();
  });
}

void TrainerClient::do_send_init() {
  if (closed_ || connected_) {
    return;
  }
  if (tries_++ >= options_.attempts) {
    if (on_reply_) {
      on_reply_("(error no_answer_from_trainer_port)");
    }
    return;
  }
  send_now("(init (version 19))");
  retry_timer_.expires_after(options_.retry);
  retry_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& error) {
    self->on_retry(error);
  });
}

void TrainerClient::on_retry(const boost::system::error_code& error) {
  if (error == asio::error::operation_aborted) {
    return;
  }
  do_send_init();
}

void TrainerClient::send_now(const std::string& command) {
  boost::system::error_code ignored;
  socket_.send_to(asio::buffer(command.data(), command.size() + 1), server_, 0, ignored);
}

void TrainerClient::do_receive() {
  socket_.async_receive_from(
      asio::buffer(buffer_), from_,
      [self = shared_from_this()](const boost::system::error_code& error, std::size_t bytes) {
        self->on_receive(error, bytes);
      });
}

void TrainerClient::on_receive(const boost::system::error_code& error, std::size_t bytes) {
  if (closed_ || error == asio::error::operation_aborted) {
    return;
  }
  if (!error) {
    std::string reply(buffer_.data(), bytes);
    while (!reply.empty() && reply.back() == '\0') {
      reply.pop_back();
    }
    if (!connected_ && reply.starts_with("(init ok)")) {
      // The trainer's dedicated port: every command goes there from now on.
      connected_ = true;
      server_ = from_;
      retry_timer_.cancel();
      while (!pending_.empty()) {
        send_now(pending_.front());
        pending_.pop_front();
      }
    }
    // Parameter messages are noise for a trainer that only gives orders.
    const bool parameters = reply.starts_with("(server_param") ||
                            reply.starts_with("(player_param") || reply.starts_with("(player_type");
    if (!parameters && on_reply_) {
      on_reply_(reply);
    }
  }
  do_receive();
}

void TrainerClient::send(std::string command) {
  asio::post(executor_, [self = shared_from_this(), command = std::move(command)]() mutable {
    if (self->closed_) {
      return;
    }
    if (self->connected_) {
      self->send_now(command);
    } else {
      self->pending_.push_back(std::move(command));
    }
  });
}

void TrainerClient::disconnect_player(const std::string& team, int unum) {
  send("(disconnect_player " + team + " " + std::to_string(unum) + ")");
}

void TrainerClient::close() {
  asio::post(executor_, [self = shared_from_this()] {
    if (self->closed_) {
      return;
    }
    if (self->connected_) {
      self->send_now("(bye)");
    }
    self->closed_ = true;
    self->retry_timer_.cancel();
    boost::system::error_code ignored;
    self->socket_.close(ignored);
    self->on_reply_ = nullptr;
  });
}

}  // namespace hamr::server::match
