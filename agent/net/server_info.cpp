#include "agent/net/server_info.hpp"

namespace hamr::agent::net {

tl::expected<bool, std::string> ServerInfo::absorb(const rcss::sensors::ServerMessage& message) {
  namespace sensors = rcss::sensors;
  namespace params = rcss::params;
  if (const auto* server = std::get_if<sensors::ServerParamMessage>(&message)) {
    auto parsed = params::ServerParams::from_message(server->value);
    if (!parsed) {
      return tl::make_unexpected("server_param: " + parsed.error());
    }
    server_ = std::move(*parsed);
    return true;
  }
  if (const auto* player = std::get_if<sensors::PlayerParamMessage>(&message)) {
    auto parsed = params::PlayerParams::from_message(player->value);
    if (!parsed) {
      return tl::make_unexpected("player_param: " + parsed.error());
    }
    player_ = std::move(*parsed);
    return true;
  }
  if (const auto* type = std::get_if<sensors::PlayerTypeMessage>(&message)) {
    auto parsed = params::PlayerType::from_message(type->value);
    if (!parsed) {
      return tl::make_unexpected("player_type: " + parsed.error());
    }
    types_.insert_or_assign(type->id, std::move(*parsed));
    return true;
  }
  return false;
}

bool ServerInfo::complete() const {
  return server_ && player_ && static_cast<int>(types_.size()) >= player_->player_types;
}

}  // namespace hamr::agent::net
