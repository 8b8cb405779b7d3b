#include "server/match/trainer_client.hpp"

#include <string>
#include <utility>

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
      link_(executor, std::move(options),
            UdpHandshakeClient::Protocol{"(init (version 19))", "(init ok)", 0}),
      on_reply_(std::move(on_reply)) {}

void TrainerClient::start() {
  asio::post(executor_, [self = shared_from_this()] { self->link_.start(self); });
}

void TrainerClient::on_answer(const tl::expected<void, UdpHandshakeError>& answer) {
  if (answer) {
    // The link now sends to the trainer's dedicated port.
    connected_ = true;
    while (!pending_.empty()) {
      link_.send(pending_.front());
      pending_.pop_front();
    }
    return;
  }
  pending_.clear();
  if (on_reply_) {
    on_reply_(answer.error().kind == UdpHandshakeError::Kind::CannotOpen
                  ? "(error cannot_open_socket)"
                  : "(error no_answer_from_trainer_port)");
  }
}

void TrainerClient::on_datagram(std::string_view datagram) {
  // Parameter messages are noise for a trainer that only gives orders.
  const bool parameters = datagram.starts_with("(server_param") ||
                          datagram.starts_with("(player_param") ||
                          datagram.starts_with("(player_type");
  if (!parameters && on_reply_) {
    on_reply_(std::string(datagram));
  }
}

void TrainerClient::send(std::string command) {
  asio::post(executor_, [self = shared_from_this(), command = std::move(command)]() mutable {
    if (self->link_.closed()) {
      return;
    }
    if (self->connected_) {
      self->link_.send(command);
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
    self->link_.close("(bye)");
    self->pending_.clear();
    self->on_reply_ = nullptr;
  });
}

}  // namespace hamr::server::match
