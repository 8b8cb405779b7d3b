#pragma once

#include "agent/controller/channel.hpp"
#include "rcss/commands/player_command.hpp"

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hamr::agent::controller {

// One of the commands that share the server's single body slot per cycle.
using BodyCommand =
    std::variant<rcss::commands::Dash, rcss::commands::BipedalDash, rcss::commands::Turn,
                 rcss::commands::Kick, rcss::commands::Tackle, rcss::commands::Catch,
                 rcss::commands::Move>;

// What a behavior wants the robot to do this cycle: at most one command per
// actuator channel, as the RCSS protocol's own command types
// (rcss/commands/player_command.hpp). A plain value (copyable, no shared
// state); an empty Action means "nothing to do".
struct Action {
  std::optional<BodyCommand> body;
  std::optional<rcss::commands::TurnNeck> neck;
  std::optional<rcss::commands::ChangeView> view;
  std::optional<rcss::commands::Say> say;
  std::optional<rcss::commands::PointTo> point;

  // True when `channel` carries a command.
  [[nodiscard]] bool has(Channel channel) const;
  // True when no channel carries a command.
  [[nodiscard]] bool empty() const;
  // Replaces this action's command on `channel` with `other`'s (clearing it
  // when `other` has none there). Other channels are untouched.
  void take(Channel channel, const Action& other);
  // The commands to send, in channel order body, neck, view, say, point.
  [[nodiscard]] std::vector<rcss::commands::PlayerCommand> commands() const;
  // Those commands as one datagram in the protocol library's canonical
  // text, e.g. `(dash 80 0)(turn_neck 30)(say "eBj403-33")`; "" if empty.
  [[nodiscard]] std::string to_rcss() const;

  bool operator==(const Action&) const = default;
};

}  // namespace hamr::agent::controller
