#pragma once

#include <map>
#include <optional>
#include <string>

#include <tl/expected.hpp>

#include "rcss/params/player_params.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "rcss/sensors/server_message.hpp"

namespace hamr::agent::net {

// The parameters a server sends right after the init reply: server_param,
// player_param and one player_type per heterogeneous type. The robot reads
// every physical constant from here, never from compiled-in defaults of the
// server it happens to play on. A plain value; not synchronised.
class ServerInfo {
 public:
  // Takes the message if it is one of the three parameter messages. Returns
  // true when it was taken, false when `message` is something else, and an
  // error (the parameter reader's reason) when it was one but malformed;
  // a malformed message leaves the earlier values in place.
  [[nodiscard]] tl::expected<bool, std::string> absorb(const rcss::sensors::ServerMessage& message);

  // True once server_param, player_param and player_param.player_types
  // player_type messages arrived.
  [[nodiscard]] bool complete() const;

  [[nodiscard]] const std::optional<rcss::params::ServerParams>& server() const { return server_; }
  [[nodiscard]] const std::optional<rcss::params::PlayerParams>& player() const { return player_; }
  // The heterogeneous types by id (0 = the default type).
  [[nodiscard]] const std::map<int, rcss::params::PlayerType>& types() const { return types_; }

 private:
  std::optional<rcss::params::ServerParams> server_;
  std::optional<rcss::params::PlayerParams> player_;
  std::map<int, rcss::params::PlayerType> types_;
};

}  // namespace hamr::agent::net
