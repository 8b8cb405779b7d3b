#include "server/match/trainer_client.hpp"

#include <string>
#include <utility>

#include <boost/asio/post.hpp>

namespace hamr::server::match {

namespace asio = boost::asio;

std::shared_ptr<TrainerClient> TrainerClient::create(Executor executor, Options options,
                                                     ReplyHandler on_reply,
                                                     ConnectHandler on_connect) {
  return std::make_shared<TrainerClient>(Token{}, executor, std::move(options),
                                         std::move(on_reply), std::move(on_connect));
}

TrainerClient::TrainerClient(Token, Executor executor, Options options, ReplyHandler on_reply,
                             ConnectHandler on_connect)
    : executor_(executor),
      link_(executor, std::move(options),
            DatagramHandshakeClient::Protocol{"(init (version 19))", "(init ok)", 0}),
      on_reply_(std::move(on_reply)),
      on_connect_(std::move(on_connect)) {}

void TrainerClient::start() {
  asio::post(executor_, [self = shared_from_this()] { self->link_.start(self); });
}

void TrainerClient::on_answer(const tl::expected<void, DatagramHandshakeError>& answer) {
  if (answer) {
    // The link now sends to the trainer's dedicated port.
    connected_ = true;
    while (!pending_.empty()) {
      link_.send(pending_.front());
      pending_.pop_front();
    }
    report_connect("");
    return;
  }
  pending_.clear();
  report_connect(answer.error().kind == DatagramHandshakeError::Kind::CannotOpen
                     ? "(error cannot_open_socket)"
                     : "(error no_answer_from_trainer_port)");
}

void TrainerClient::report_connect(const std::string& error) {
  if (auto handler = std::exchange(on_connect_, nullptr)) {
    handler(error);
  }
}

void TrainerClient::on_datagram(std::string_view datagram) {
  if (!connected_ && datagram.starts_with("(error")) {
    // The server refused the init (rcssserver and hamr-sim without a coach
    // mode answer every hello so): saying it again cannot help.
    link_.close("");
    pending_.clear();
    report_connect(std::string(datagram));
    return;
  }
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
    self->on_connect_ = nullptr;
  });
}

}  // namespace hamr::server::match
